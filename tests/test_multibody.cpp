// The general statics of any tree of bodies: a welded third body changes nothing, the
// kinematics and generalized forces are Simbody's, the exact stiffness of via-point paths,
// sphere–plane contacts and loads is the derivative of the generalized forces, and a held
// coordinate stays where it is held.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "description/joint_types.h"
#include "description/validate.h"
#include "model/ankle_system.h"
#include "model/load_sweep.h"
#include "model/multibody_statics.h"
#include "model/pose_angles.h"
#include "model/tree_rest.h"
#include "support/split_calcaneus.h"
#include "xml/model_reader.h"
#include "xml/model_writer.h"

namespace ankle {
namespace {

ModelDescription planarAnkle() { return readModelFile(std::string(ANKLE_SOURCE_DIR) + "/xml/planar_ankle.xml"); }
ModelDescription threeBodyPlanar() {
    return readModelFile(std::string(ANKLE_SOURCE_DIR) + "/tests/data/three_body_planar.xml");
}

// The planar ankle with every ligament prestrained: a unique, stiff rest.
ModelDescription prestrainedAnkle() {
    ModelDescription m = planarAnkle();
    for (Ligament& l : m.ligaments) l.slack_value = 0.95;
    m.solver.tolerance = 1e-10;
    return m;
}

// The same with the calcaneus a body of its own, welded to the talus: the tibiocalcaneal
// and calcaneofibular ligaments insert on it.
ModelDescription weldedCalcaneus() {
    ModelDescription m = test::withCalcaneus(prestrainedAnkle(), JointType::Weld, {0, -24, 0}, {"TC", "CF"});
    m.joints.front().name = "talocrural";
    validateModel(m);
    return m;
}

std::vector<double> twoBodyResponse(const ModelDescription& m) {
    AnkleSystem system(m);
    const SweepResult sweep = solveSweep(system, m.load, m.solver);
    EXPECT_TRUE(sweep.complete());
    std::vector<double> out;
    const double rest = jointAngles(sweep.rest.pose).flexion_deg;
    for (const SweepPoint& p : sweep.points) out.push_back(jointAngles(p.equilibrium.pose).flexion_deg - rest);
    return out;
}

std::vector<double> treeResponse(const MultibodySystem& system) {
    const TreeSweep sweep = solveTreeSweep(system, system.description().load, system.description().solver);
    EXPECT_TRUE(sweep.complete());
    Configuration c;
    system.configure(sweep.rest.q, c);
    const double rest = system.response(c);
    std::vector<double> out;
    for (const TreeSweepPoint& p : sweep.points) {
        system.configure(p.equilibrium.q, c);
        out.push_back(system.response(c) - rest);
    }
    return out;
}

// The same response to 1e-9° at every step, of a sweep that moves the joint.
void expectMovingResponse(const std::vector<double>& got, const std::vector<double>& expected) {
    ASSERT_EQ(got.size(), expected.size());
    double largest = 0;
    for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_NEAR(got[i], expected[i], 1e-9) << "step " << i;
        largest = std::max(largest, std::abs(expected[i]));
    }
    EXPECT_GT(largest, 1.0);
}

TEST(Multibody, ThreeBodyModelWithAWeldGivesTheTwoBodyResponse) {
    const ModelDescription two = prestrainedAnkle();
    const ModelDescription three = weldedCalcaneus();
    ASSERT_TRUE(fitsTwoBodyPath(two));
    ASSERT_FALSE(fitsTwoBodyPath(three));
    const std::vector<double> expected = twoBodyResponse(two);
    const MultibodySystem system(three);
    ASSERT_EQ(system.kinematics().coordinateCount(), 3);
    expectMovingResponse(treeResponse(system), expected);
}

TEST(Multibody, GeneralPathOnTheTwoBodyModelGivesItsResponse) {
    const ModelDescription two = prestrainedAnkle();
    const std::vector<double> expected = twoBodyResponse(two);
    const MultibodySystem system(two);
    const std::vector<double> got = treeResponse(system);
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], expected[i], 1e-9) << "step " << i;
}

// The subtalar ankle with its subtalar joint welded is the reference ankle: the ligaments
// and the facet between the welded bones carry only internal forces. Both are strain-free,
// so the sweep starts where nothing is stiff; a tighter tolerance than the files' keeps the
// solutions' own error well under the comparison's.
TEST(Multibody, SubtalarAnkleWithItsSubtalarWeldedGivesThePlanarAnklesResponse) {
    ModelDescription two = planarAnkle();
    ModelDescription three = readModelFile(std::string(ANKLE_SOURCE_DIR) + "/xml/ankle_subtalar.xml");
    for (ModelDescription* m : {&two, &three}) m->solver.tolerance = 1e-10;
    for (Joint& j : three.joints)
        if (j.name == "subtalar") j.type = JointType::Weld;
    validateModel(three);
    ASSERT_TRUE(fitsTwoBodyPath(two));
    ASSERT_FALSE(fitsTwoBodyPath(three));
    const std::vector<double> expected = twoBodyResponse(two);
    const MultibodySystem system(three);
    ASSERT_EQ(system.kinematics().coordinateCount(), 3);
    expectMovingResponse(treeResponse(system), expected);
}

// The subtalar ankle itself solves at every step, its rest at the strain-free reference.
TEST(Multibody, SubtalarAnkleSweepSolves) {
    const MultibodySystem system(readModelFile(std::string(ANKLE_SOURCE_DIR) + "/xml/ankle_subtalar.xml"));
    const TreeSweep sweep = solveTreeSweep(system, system.description().load, system.description().solver);
    EXPECT_TRUE(sweep.complete());
    EXPECT_EQ(sweep.rest.q.cwiseAbs().maxCoeff(), 0.0);
}

// A configuration away from the reference, every coordinate moved.
Eigen::VectorXd someConfiguration(int n) {
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) q[i] = 0.07 * std::sin(1.3 * i + 0.4) + 0.02;
    return q;
}

TEST(Multibody, PosesAndGeneralizedForcesAreSimbodys) {
    MultibodySystem system(threeBodyPlanar());
    const int n = system.kinematics().coordinateCount();
    ASSERT_EQ(n, 4);  // planar (θ, x, y) and pin (θ)
    const Eigen::VectorXd q = someConfiguration(n);
    Configuration c;
    system.configure(q, c);
    const std::vector<Pose> simbody = system.simbodyPoses(q);
    for (std::size_t b = 0; b < simbody.size(); ++b) {
        EXPECT_LT((simbody[b].R - c.bodies[b].R).cwiseAbs().maxCoeff(), 1e-14) << "body " << b;
        EXPECT_LT((simbody[b].p_mm - c.bodies[b].p_mm).cwiseAbs().maxCoeff(), 1e-12) << "body " << b;
    }
    // Planar and pin mobilities are the coordinates' rates: Simbody's mobility forces are Q.
    MultibodyLoads loads;
    system.forces().evaluate(c, 3.0, loads, false);
    const Eigen::VectorXd f = system.simbodyMobilityForces(q, 3.0);
    ASSERT_EQ(f.size(), n);
    EXPECT_GT(loads.Q.norm(), 1.0);
    EXPECT_LT((f - loads.Q).norm(), 1e-9 * loads.Q.norm());
}

// K = −dQ/dq against central differences of Q, with Q = −dE/dq for the elastic part.
void expectExactStiffness(const MultibodySystem& system, const Eigen::VectorXd& q, double sweep, double tolerance) {
    const int n = system.kinematics().coordinateCount();
    Configuration c;
    system.configure(q, c);
    MultibodyLoads at;
    system.forces().evaluate(c, sweep, at, true);
    ASSERT_GT(at.K.norm(), 1.0);
    const double h = 1e-6;
    Eigen::MatrixXd fd(n, n);
    for (int j = 0; j < n; ++j) {
        Eigen::VectorXd qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        MultibodyLoads lp, lm;
        Configuration cp, cm;
        system.configure(qp, cp);
        system.configure(qm, cm);
        system.forces().evaluate(cp, sweep, lp, false);
        system.forces().evaluate(cm, sweep, lm, false);
        fd.col(j) = -(lp.Q - lm.Q) / (2 * h);
    }
    EXPECT_LT((fd - at.K).cwiseAbs().maxCoeff(), tolerance * at.K.cwiseAbs().maxCoeff()) << "K\n"
                                                                                         << at.K << "\nFD\n"
                                                                                         << fd;
}

double elasticEnergy(const MultibodySystem& system, const Eigen::VectorXd& q) {
    Configuration c;
    system.configure(q, c);
    double E = 0;
    for (const MultibodyElement& e : system.forces().elements()) E += system.forces().report(e, c).energy_Nmm;
    return E;
}

// Q = −dE/dq for the elements alone (no sweep load, no constant load).
void expectForcesFromEnergy(const MultibodySystem& system, const Eigen::VectorXd& q) {
    const int n = system.kinematics().coordinateCount();
    Configuration c;
    system.configure(q, c);
    MultibodyLoads at;
    system.forces().evaluate(c, 0.0, at, false);
    ASSERT_GT(at.Q.norm(), 1e-3);
    const double h = 1e-6;
    for (int j = 0; j < n; ++j) {
        Eigen::VectorXd qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        const double dE = (elasticEnergy(system, qp) - elasticEnergy(system, qm)) / (2 * h);
        EXPECT_NEAR(at.Q[j], -dE, 1e-6 * at.Q.cwiseAbs().maxCoeff()) << "coordinate " << j;
    }
}

TEST(Multibody, ViaPointPathStiffnessIsTheDerivativeOfItsForces) {
    const MultibodySystem system(threeBodyPlanar());
    ASSERT_EQ(system.forces().elements()[4].points.size(), 3u);  // CF over its via point
    const Eigen::VectorXd q = someConfiguration(system.kinematics().coordinateCount());
    expectExactStiffness(system, q, 2.0, 1e-6);
    expectForcesFromEnergy(system, q);
}

// Q is linear in the sweep, along what the continuation's predictor takes as ∂Q/∂s: for a
// moment sweep and a force sweep.
TEST(Multibody, SweepDerivativeIsTheChangeOfTheForcesPerSweep) {
    for (const bool force : {false, true}) {
        ModelDescription m = threeBodyPlanar();
        m.load.force_sweep = force;
        m.load.point_mm = {10, -30, 0};
        m.load.sweep_axis = force ? Eigen::Vector3d(0.6, -0.8, 0) : Eigen::Vector3d::UnitZ();
        const MultibodySystem system(m);
        Configuration c;
        system.configure(someConfiguration(system.kinematics().coordinateCount()), c);
        Eigen::VectorXd Q0, Q1, dQ;
        Eigen::MatrixXd K;
        system.freeLoads(c, 1.5, Q0, K, false);
        system.freeLoads(c, 4.0, Q1, K, false);
        system.freeSweepDerivative(c, dQ);
        ASSERT_GT(dQ.norm(), 0.0) << (force ? "force" : "moment");
        EXPECT_LT((Q1 - Q0 - 2.5 * dQ).norm(), 1e-9 * Q1.norm()) << (force ? "force" : "moment");
    }
}

double totalEnergy(const MultibodySystem& system, const Eigen::VectorXd& q, double sweep) {
    Configuration c;
    system.configure(q, c);
    return elasticEnergy(system, q) + system.forces().loadPotential(c, sweep);
}

ModelDescription spatialTree();

// The loads' potential is minus their work: Q = −d(E + V)/dq with every load on, for a
// moment about the plane's normal and for a force in the plane, each with a constant
// moment and force, and for a force in space. A moment in space has none.
TEST(Multibody, LoadPotentialIsTheLoadsWorkNegated) {
    std::vector<ModelDescription> models;
    for (const bool force : {false, true}) {
        ModelDescription m = threeBodyPlanar();
        m.load.force_sweep = force;
        m.load.point_mm = {10, -30, 0};
        m.load.sweep_axis = force ? Eigen::Vector3d(0.6, -0.8, 0) : Eigen::Vector3d::UnitZ();
        m.load.constant_force_N = {2, -3, 0};
        m.load.constant_moment_Nm = {0, 0, 0.4};
        models.push_back(m);
    }
    ModelDescription spatial = spatialTree();
    EXPECT_FALSE(MultibodySystem(spatial).forces().loadsHavePotential());
    spatial.load.force_sweep = true;
    spatial.load.point_mm = {4, -30, 6};
    spatial.load.sweep_axis = Eigen::Vector3d(0.3, -0.9, 0.3).normalized();
    models.push_back(spatial);
    for (const ModelDescription& m : models) {
        const MultibodySystem system(m);
        ASSERT_TRUE(system.forces().loadsHavePotential()) << m.name;
        const Eigen::VectorXd q = someConfiguration(system.kinematics().coordinateCount());
        Configuration c;
        system.configure(q, c);
        MultibodyLoads at;
        system.forces().evaluate(c, 2.5, at, false);
        const double h = 1e-6;
        for (int j = 0; j < q.size(); ++j) {
            Eigen::VectorXd qp = q, qm = q;
            qp[j] += h;
            qm[j] -= h;
            const double dV = (totalEnergy(system, qp, 2.5) - totalEnergy(system, qm, 2.5)) / (2 * h);
            EXPECT_NEAR(at.Q[j], -dV, 1e-6 * at.Q.cwiseAbs().maxCoeff()) << m.name << " coordinate " << j;
        }
    }
}

ModelDescription slackAtRest() {
    return readModelFile(std::string(ANKLE_SOURCE_DIR) + "/tests/data/subtalar_slack_at_rest.xml");
}

// Under a load, the energy's minimisation from the rest, where ligaments sit at their
// slack length and the stiffness is zero, reaches the equilibrium Newton reaches from the
// next load step's, on the stiff side of the kink.
TEST(Multibody, LoadedEnergyMinimumIsNewtonsEquilibrium) {
    const ModelDescription m = slackAtRest();
    const MultibodySystem system(m);
    const TreeSweep sweep = solveTreeSweep(system, m.load, m.solver);
    ASSERT_TRUE(sweep.rest.solved);
    for (const double sweep_Nm : {-0.2, 0.2}) {
        const TreeEquilibrium least = minimiseTreeEnergy(system, sweep.rest.q, m.solver, 500, sweep_Nm);
        ASSERT_TRUE(least.solved) << sweep_Nm;
        EXPECT_TRUE(least.minimised);
        EXPECT_LT(least.residual, m.solver.tolerance);
        // The sweep's point at twice the moment, a step further out.
        const auto beyond = std::find_if(sweep.points.begin(), sweep.points.end(), [&](const TreeSweepPoint& p) {
            return std::abs(p.sweep - 2 * sweep_Nm) < 1e-9;
        });
        ASSERT_NE(beyond, sweep.points.end());
        ASSERT_TRUE(beyond->equilibrium.solved);
        const TreeEquilibrium newton = solveTree(system, beyond->equilibrium.q, sweep_Nm, m.solver, 500);
        ASSERT_TRUE(newton.solved) << sweep_Nm;
        EXPECT_LT((least.q - newton.q).cwiseAbs().maxCoeff(), 1e-7) << sweep_Nm;
    }
}

// Where Newton cycles across that kink from both of its starts, the sweep goes on by the
// energy's minimisation: every point solved, each an equilibrium, the calcaneus turned
// further by each larger moment.
TEST(Multibody, SweepAcrossASlackLengthKinkSolves) {
    const ModelDescription m = slackAtRest();
    const MultibodySystem system(m);
    const TreeSweep sweep = solveTreeSweep(system, m.load, m.solver);
    ASSERT_TRUE(sweep.complete());
    Configuration c;
    double last = -1e9;
    for (const TreeSweepPoint& p : sweep.points) {
        EXPECT_LT(p.equilibrium.residual, m.solver.tolerance) << p.sweep;
        system.configure(p.equilibrium.q, c);
        EXPECT_GT(system.response(c), last) << p.sweep;
        last = system.response(c);
    }
}

// A spatial model: the ankle's free joint, a calcaneus on a free subtalar joint, a via
// point and a sphere on a plane, a moment about x and a constant force.
ModelDescription spatialTree() {
    ModelDescription m = test::withCalcaneus(readModelFile(std::string(ANKLE_SOURCE_DIR) + "/xml/ankle_3d.xml"),
                                             JointType::Free, {2, -24, 3}, {"TC"});
    for (Ligament& l : m.ligaments) {
        l.slack_kind = SlackKind::Factor;
        l.slack_value = 0.95;
    }
    m.ligaments[1].via.push_back({"talus", {3, -15, -12}, 0});
    ContactPair floor;
    floor.name = "subtalar_facet";
    floor.geometry = ContactGeometry::SpherePlane;
    floor.second = {"talus", {0, -20, 0}, 8, 30, 0.4, false, 0};
    floor.plane = {"calcaneus", {0, -27.9, 0}, {0.1, 1, 0.05}, 30, 0.4, 0};
    m.contacts.push_back(floor);
    m.load.sweep_axis = Eigen::Vector3d::UnitX();
    m.load.constant_force_N = {3, -5, 2};
    m.load.holds.clear();
    validateModel(m);
    return m;
}

TEST(Multibody, SpherePlaneAndSpatialStiffnessIsTheDerivativeOfTheForces) {
    const MultibodySystem system(spatialTree());
    ASSERT_EQ(system.kinematics().coordinateCount(), 12);
    Eigen::VectorXd q = someConfiguration(12);
    // The calcaneus pressed onto the talus's sphere, so that the plane contact is loaded.
    q[system.kinematics().firstCoordinate(1) + 4] = 0.5;
    Configuration c;
    system.configure(q, c);
    const MultibodyElement& facet = system.forces().elements().back();
    ASSERT_EQ(facet.geometry, ContactGeometry::SpherePlane);
    ASSERT_GT(system.forces().report(facet, c).force_N, 1.0);
    expectExactStiffness(system, q, 2.0, 1e-6);
    // The energy's derivative is the elements' force alone: without the constant force.
    ModelDescription unloaded = spatialTree();
    unloaded.load.constant_force_N.setZero();
    expectForcesFromEnergy(MultibodySystem(unloaded), q);
}

TEST(Multibody, SpherePlaneLawIsTheConvexPairsWithAnInfiniteRadius) {
    const HertzLaw plane = HertzLaw::spherePlane(8, 30, 0.4, 20, 0.3);
    const double far = 1e7;  // the second radius [mm]: 1/R differs from the plane's by 1e-7
    const HertzLaw pair = HertzLaw::sphereSphere(false, 8, far, 30, 0.4, 20, 0.3);
    const double s = 7.7;  // δ = 0.3 mm
    const LawValue a = plane.at(s);
    const LawValue b = pair.at(s + far);
    EXPECT_NEAR(a.tension_N, b.tension_N, 1e-5 * std::abs(b.tension_N));
    EXPECT_NEAR(a.energy_Nmm, b.energy_Nmm, 1e-5 * b.energy_Nmm);
    // F = (4/3) E* √R δ^{3/2}
    const double E_star = 1 / ((1 - 0.16) / 30 + (1 - 0.09) / 20);
    EXPECT_NEAR(-a.tension_N, 4.0 / 3.0 * E_star * std::sqrt(8.0) * std::pow(0.3, 1.5), 1e-12);
}

TEST(Multibody, HeldCoordinateStaysAtItsValue) {
    ModelDescription m = threeBodyPlanar();
    m.load.holds.push_back({"subtalar.theta", 3.0, 0});
    m.load.force_sweep = true;
    m.load.force_min_N = -20;
    m.load.force_max_N = 20;
    m.load.sweep_axis = Eigen::Vector3d::UnitX();
    m.load.point_mm = {0, -35, 0};
    validateModel(m);
    const MultibodySystem system(m);
    ASSERT_EQ(system.freeCoordinates().size(), 3u);
    const TreeSweep sweep = solveTreeSweep(system, m.load, m.solver);
    ASSERT_TRUE(sweep.complete());
    const int held = system.kinematics().firstCoordinate(1);
    EXPECT_NEAR(system.coordinateValue(sweep.rest.q, held), 3.0, 1e-12);
    Configuration rest, c;
    system.configure(sweep.rest.q, rest);
    for (const TreeSweepPoint& p : sweep.points) EXPECT_NEAR(system.coordinateValue(p.equilibrium.q, held), 3.0, 1e-12);
    // A drawer force moves the load point along it, the more the larger the force.
    system.configure(sweep.points.back().equilibrium.q, c);
    const double forward = system.response(c) - system.response(rest);
    system.configure(sweep.points.front().equilibrium.q, c);
    const double backward = system.response(c) - system.response(rest);
    EXPECT_GT(forward, 0.01);
    EXPECT_LT(backward, -0.01);
    EXPECT_EQ(system.responseColumn(), "displacement_mm");
}

TEST(Multibody, ThreeBodyPlanarSweepSolves) {
    const MultibodySystem system(threeBodyPlanar());
    const TreeSweep sweep = solveTreeSweep(system, system.description().load, system.description().solver);
    EXPECT_TRUE(sweep.complete());
    EXPECT_EQ(system.coordinateColumns(), (std::vector<std::string>{"talocrural.theta_deg", "talocrural.x_mm",
                                                                    "talocrural.y_mm", "subtalar.theta_deg"}));
}

// As the study solves a sweep (EigenvalueReport::WhenUndecided): every point the same to
// the bit and judged the same, its eigenvalue left out only where a Cholesky test certifies
// the verdict.
TEST(Multibody, SweepWithoutEigenvaluesIsTheSameSweep) {
    for (const ModelDescription& m :
         {threeBodyPlanar(), readModelFile(std::string(ANKLE_SOURCE_DIR) + "/xml/knee_lachman.xml")}) {
        const MultibodySystem system(m);
        const TreeSweep all = solveTreeSweep(system, m.load, m.solver, system.start(), EigenvalueReport::Always);
        const TreeSweep study =
            solveTreeSweep(system, m.load, m.solver, system.start(), EigenvalueReport::WhenUndecided);
        ASSERT_EQ(all.points.size(), study.points.size());
        int left_out = 0;
        for (std::size_t i = 0; i < all.points.size(); ++i) {
            const TreeEquilibrium &a = all.points[i].equilibrium, &b = study.points[i].equilibrium;
            EXPECT_EQ(a.solved, b.solved) << m.name << " point " << i;
            EXPECT_EQ(a.reason, b.reason);
            EXPECT_EQ(a.iterations, b.iterations);
            ASSERT_EQ(a.q.size(), b.q.size());
            EXPECT_EQ(0, std::memcmp(a.q.data(), b.q.data(), sizeof(double) * static_cast<std::size_t>(a.q.size())));
            if (std::isnan(b.min_eigenvalue)) {
                ++left_out;
                EXPECT_GT(a.min_eigenvalue, 0.0);  // certified: positive definite
            } else {
                EXPECT_EQ(a.min_eigenvalue, b.min_eigenvalue);
            }
        }
        EXPECT_GT(left_out, 0) << m.name;
    }
}

TEST(Multibody, NewElementsWriteAndReadBack) {
    const ModelDescription m = spatialTree();
    const ModelDescription back = readModelString(writeModelString(m), "written");
    EXPECT_EQ(writeModelString(back), writeModelString(m));
    ASSERT_EQ(back.joints.size(), 2u);
    EXPECT_EQ(back.joints[1].centre_mm, m.joints[1].centre_mm);
    EXPECT_EQ(back.ligaments[1].via.size(), 1u);
    EXPECT_EQ(back.contacts.back().geometry, ContactGeometry::SpherePlane);
    EXPECT_EQ(back.load.body, "calcaneus");
}

}  // namespace
}  // namespace ankle
