// The sweep's response and its derivatives (model/response_derivatives.h): its value is
// MultibodySystem::response's, and its gradient and Hessian are central differences of
// the value and of the gradient, for every kind of response (a force's displacement and
// each angle of the z–x–y sequence) on a body behind two free joints, turned well away
// from their reference; and a positive load moves each response the way
// ResponseQuantity::risesWithLoad says, for either sign of its axis.
#include <gtest/gtest.h>

#include "description/response_quantity.h"
#include "model/response_derivatives.h"
#include "support/split_calcaneus.h"
#include "xml/model_reader.h"

namespace ankle {
namespace {

// The 3D ankle with its calcaneus on a free subtalar joint: the loaded calcaneus's angles
// are not its own coordinates but those of the product of two rotations.
ModelDescription twoFreeJoints() {
    ModelDescription m = readModelFile(std::string(ANKLE_SOURCE_DIR) + "/xml/ankle_3d.xml");
    m = test::withCalcaneus(m, JointType::Free, {-5, -30, 0}, {"TC", "CF"});
    m.joints.front().name = "talocrural";
    return m;
}

struct Derivatives {
    double value = 0;
    Eigen::VectorXd g;
    Eigen::MatrixXd H;
};

Derivatives at(const MultibodySystem& system, const Eigen::VectorXd& q) {
    const int n = system.kinematics().coordinateCount();
    Derivatives d;
    d.g = Eigen::VectorXd::Zero(n);
    d.H = Eigen::MatrixXd::Zero(n, n);
    Configuration c;
    system.configure(q, c);
    d.value = addResponseDerivatives(system, c, 1, d.g, d.H);
    EXPECT_DOUBLE_EQ(d.value, system.response(c));
    return d;
}

void expectDerivativesAreDifferences(const ModelDescription& model) {
    const MultibodySystem system(model);
    const int n = system.kinematics().coordinateCount();
    // Every coordinate away from the reference: rotations by 0.2–0.5 rad, translations by mm.
    Eigen::VectorXd q = system.start();
    for (int i = 0; i < n; ++i)
        q[i] += (i % 2 == 0 ? 1 : -1) * (system.kinematics().mobilities()[i].rotation ? 0.2 + 0.1 * (i % 4) : 1.5);
    const Derivatives d = at(system, q);
    constexpr double h = 1e-6;
    for (int i = 0; i < n; ++i) {
        Eigen::VectorXd up = q, down = q;
        up[i] += h;
        down[i] -= h;
        const Derivatives a = at(system, up), b = at(system, down);
        const double scale = std::max(1.0, d.g.cwiseAbs().maxCoeff());
        EXPECT_NEAR(d.g[i], (a.value - b.value) / (2 * h), 1e-6 * scale) << "coordinate " << i;
        const Eigen::VectorXd column = (a.g - b.g) / (2 * h);
        const double h_scale = std::max(1.0, d.H.cwiseAbs().maxCoeff());
        for (int k = 0; k < n; ++k) EXPECT_NEAR(d.H(k, i), column[k], 1e-6 * h_scale) << k << ", " << i;
    }
    // Not a vacuous check: the response moves with the coordinates and curves.
    EXPECT_GT(d.g.cwiseAbs().maxCoeff(), 1e-3);
    EXPECT_GT(d.H.cwiseAbs().maxCoeff(), 1e-3);
}

ModelDescription withMomentAbout(Eigen::Vector3d axis) {
    ModelDescription m = twoFreeJoints();
    m.load.sweep_axis = axis;
    return m;
}

TEST(ResponseDerivatives, InversionMatchesDifferences) {
    const ModelDescription m = withMomentAbout(Eigen::Vector3d::UnitX());
    ASSERT_EQ(generalResponse(m.load).motion, ResponseQuantity::Motion::Inversion);
    expectDerivativesAreDifferences(m);
}

TEST(ResponseDerivatives, InternalRotationMatchesDifferences) {
    const ModelDescription m = withMomentAbout(Eigen::Vector3d::UnitY());
    ASSERT_EQ(generalResponse(m.load).motion, ResponseQuantity::Motion::InternalRotation);
    expectDerivativesAreDifferences(m);
}

TEST(ResponseDerivatives, FlexionMatchesDifferences) {
    const ModelDescription m = withMomentAbout(Eigen::Vector3d::UnitZ());
    ASSERT_EQ(generalResponse(m.load).motion, ResponseQuantity::Motion::Flexion);
    expectDerivativesAreDifferences(m);
}

TEST(ResponseDerivatives, DisplacementMatchesDifferences) {
    ModelDescription m = twoFreeJoints();
    m.load.force_sweep = true;
    m.load.force_min_N = -100;
    m.load.force_max_N = 100;
    m.load.sweep_axis = Eigen::Vector3d(0.906308, -0.422618, 0);
    m.load.point_mm = Eigen::Vector3d(3, -20, 4);
    ASSERT_EQ(generalResponse(m.load).motion, ResponseQuantity::Motion::Displacement);
    expectDerivativesAreDifferences(m);
}

TEST(ResponseDerivatives, APositiveLoadMovesTheResponseAsRisesWithLoadSays) {
    // A load's generalized force ∂Q/∂s is where it pushes the coordinates (the power of a
    // unit load along a motion δq is ∂Q/∂s · δq): a positive load drives the response up
    // where ∇r · ∂Q/∂s > 0.
    for (const bool force : {false, true})
        for (int axis = 0; axis < 3; ++axis)
            for (const double sign : {1.0, -1.0}) {
                ModelDescription m = twoFreeJoints();
                m.load.force_sweep = force;
                m.load.force_min_N = -10;
                m.load.force_max_N = 10;
                m.load.sweep_axis = sign * Eigen::Vector3d::Unit(axis);
                const MultibodySystem system(m);
                Configuration c;
                system.configure(system.start(), c);
                const int n = system.kinematics().coordinateCount();
                Eigen::VectorXd g = Eigen::VectorXd::Zero(n), dQ;
                Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
                addResponseDerivatives(system, c, 1, g, H);
                system.freeSweepDerivative(c, dQ);
                double rate = 0;
                const std::vector<int>& free = system.freeCoordinates();
                for (std::size_t i = 0; i < free.size(); ++i) rate += g[free[i]] * dQ[static_cast<Eigen::Index>(i)];
                const bool rises = generalResponse(m.load).risesWithLoad(m.load);
                EXPECT_EQ(rate > 0, rises) << (force ? "force" : "moment") << " along " << sign << " axis " << axis;
                EXPECT_GT(std::abs(rate), 1e-6);
            }
}

}  // namespace
}  // namespace ankle
