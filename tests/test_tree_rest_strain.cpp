// Prestrain set at the rest on tree models (model/tree_rest_strain.h): the strains at the
// solved rest are the targets along paths with via points and with a held coordinate, a
// tree with its second joint welded gives the two-body rest-strain model's slack lengths
// and response, and an impossible target fails with the two-body path's reasons.
#include <gtest/gtest.h>

#include <cmath>

#include "description/joint_types.h"
#include "description/validate.h"
#include "model/load_sweep.h"
#include "model/multibody_statics.h"
#include "model/pose_angles.h"
#include "model/rest_strain.h"
#include "model/tree_rest_strain.h"
#include "support/reference_model.h"
#include "support/split_calcaneus.h"
#include "xml/model_reader.h"

namespace ankle {
namespace {

ModelDescription withRestStrains(ModelDescription m, double strain) {
    for (Ligament& l : m.ligaments) {
        l.slack_kind = SlackKind::RestStrain;
        l.slack_value = strain;
    }
    validateModel(m);
    return m;
}

// Every ligament's strain along its path at configuration q.
std::vector<double> strainsAt(const MultibodySystem& system, const Eigen::VectorXd& q) {
    Configuration c;
    system.configure(q, c);
    const MultibodyForces& f = system.forces();
    std::vector<double> out;
    for (int i = 0; i < f.ligamentCount(); ++i) {
        const MultibodyElement& e = f.elements()[i];
        out.push_back(f.measure(e, c) / e.slack_mm - 1);
    }
    return out;
}

// The rest solves with every ligament at its target, away from the reference, and the tree
// statics from it, with those slack lengths, take it as their rest.
void expectTargetsAtTheRest(const ModelDescription& model, double strain) {
    MultibodySystem system(model);
    const TreeRestStrainSolution rs = solveTreeRestStrains(system);
    ASSERT_TRUE(rs.solved) << rs.detail;
    for (double s : strainsAt(system, rs.q)) EXPECT_NEAR(s, strain, 1e-10);
    // Newton alone (a search would add its own steps): the bounded steps to a rest some
    // 10–20° off, then quadratic convergence, which a Jacobian without the slack lengths'
    // share would not give.
    EXPECT_LE(rs.iterations, 15);
    EXPECT_GT((rs.q - system.start()).cwiseAbs().maxCoeff(), 1e-4) << "the strains had to be balanced";
    const TreeSweep sweep = solveTreeSweep(system, model.load, model.solver, rs.q);
    ASSERT_TRUE(sweep.rest.solved);
    for (double s : strainsAt(system, sweep.rest.q)) EXPECT_NEAR(s, strain, 1e-10);
}

TEST(TreeRestStrain, SubtalarAnkleHoldsEveryStrainAtItsRest) {
    expectTargetsAtTheRest(withRestStrains(test::referenceModel("ankle_subtalar.xml"), 0.02), 0.02);
}

TEST(TreeRestStrain, ViaPointPathsHoldTheirStrainsAtTheRest) {
    ModelDescription m = readModelFile(std::string(ANKLE_SOURCE_DIR) + "/tests/data/three_body_planar.xml");
    ASSERT_FALSE(m.ligaments[4].via.empty());
    expectTargetsAtTheRest(withRestStrains(m, 0.03), 0.03);
}

// Only the rest-strain ligaments follow the rest; the others keep their slack lengths.
TEST(TreeRestStrain, MixesWithTheOtherSlackKinds) {
    ModelDescription m = withRestStrains(test::referenceModel("ankle_subtalar.xml"), 0.02);
    for (std::size_t i = 6; i < m.ligaments.size(); ++i) {
        m.ligaments[i].slack_kind = SlackKind::Factor;
        m.ligaments[i].slack_value = 0.99;
    }
    MultibodySystem system(m);
    const TreeRestStrainSolution rs = solveTreeRestStrains(system);
    ASSERT_TRUE(rs.solved) << rs.detail;
    const std::vector<double> strains = strainsAt(system, rs.q);
    for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(strains[i], 0.02, 1e-10) << i;
    for (std::size_t i = 6; i < m.ligaments.size(); ++i)
        EXPECT_NEAR(rs.slack_mm[i], 0.99 * referenceLength(m, m.ligaments[i]), 1e-12) << i;
}

// A held coordinate stays where it is held, the free ones balance the strains.
TEST(TreeRestStrain, HeldCoordinateStaysHeld) {
    ModelDescription m = withRestStrains(test::referenceModel("ankle_subtalar.xml"), 0.02);
    Hold h;
    h.coordinate = "subtalar.theta";
    h.value = 2;
    m.load.holds.push_back(h);
    validateModel(m);
    MultibodySystem system(m);
    const TreeRestStrainSolution rs = solveTreeRestStrains(system);
    ASSERT_TRUE(rs.solved) << rs.detail;
    const CoordinateRef ref = findCoordinate(m, "subtalar.theta");
    EXPECT_EQ(rs.q[system.kinematics().firstCoordinate(ref.joint) + ref.coordinate], 2 * M_PI / 180);
    for (double s : strainsAt(system, rs.q)) EXPECT_NEAR(s, 0.02, 1e-10);
}

// The planar ankle's calcaneus as a body of its own, welded to the talus: the same
// ligaments at the same rest strains give the two-body model's slack lengths and response.
TEST(TreeRestStrain, WeldedThirdBodyGivesTheTwoBodyRestStrainModel) {
    ModelDescription two = withRestStrains(test::referenceModel(), 0.02);
    two.solver.tolerance = 1e-10;
    ModelDescription three = test::withCalcaneus(two, JointType::Weld, {0, -24, 0}, {"TC", "CF"});
    validateModel(three);
    ASSERT_TRUE(fitsTwoBodyPath(two));
    ASSERT_FALSE(fitsTwoBodyPath(three));

    AnkleSystem two_system(two);
    const RestStrainSolution expected = solveRestStrains(two_system, two);
    ASSERT_TRUE(expected.solved) << expected.detail;
    const SweepResult two_sweep = solveSweep(two_system, two.load, two.solver);
    ASSERT_TRUE(two_sweep.complete());

    MultibodySystem system(three);
    const TreeRestStrainSolution rs = solveTreeRestStrains(system);
    ASSERT_TRUE(rs.solved) << rs.detail;
    ASSERT_EQ(rs.slack_mm.size(), expected.slack_mm.size());
    for (std::size_t i = 0; i < rs.slack_mm.size(); ++i) EXPECT_NEAR(rs.slack_mm[i], expected.slack_mm[i], 1e-9) << i;
    const TreeSweep sweep = solveTreeSweep(system, three.load, three.solver, rs.q);
    ASSERT_TRUE(sweep.complete());

    Configuration c;
    system.configure(sweep.rest.q, c);
    const double rest_deg = system.response(c);
    EXPECT_NEAR(rest_deg, jointAngles(two_sweep.rest.pose).flexion_deg, 1e-9);
    EXPECT_GT(std::abs(rest_deg), 1e-3) << "the rest is not the reference";
    ASSERT_EQ(sweep.points.size(), two_sweep.points.size());
    double largest = 0;
    for (std::size_t k = 0; k < sweep.points.size(); ++k) {
        system.configure(sweep.points[k].equilibrium.q, c);
        const double expected_deg = jointAngles(two_sweep.points[k].equilibrium.pose).flexion_deg;
        EXPECT_NEAR(system.response(c), expected_deg, 1e-9) << "step " << k;
        largest = std::max(largest, std::abs(expected_deg - rest_deg));
    }
    EXPECT_GT(largest, 1.0);
}

// A strain no rest can hold: the ligaments all 30 % short of their paths pull the bones
// together harder than any pose of the search balances, and the solve says why as the
// two-body path does.
TEST(TreeRestStrain, ImpossibleTargetsFailWithTheTwoBodyReasons) {
    const ModelDescription model = withRestStrains(test::referenceModel("ankle_subtalar.xml"), 0.3);
    MultibodySystem system(model);
    const TreeRestStrainSolution rs = solveTreeRestStrains(system);
    EXPECT_FALSE(rs.solved);
    EXPECT_EQ(rs.failure, RestStrainFailure::LigamentsUnbalanced);
    EXPECT_STREQ(restStrainFailureName(rs.failure), "ligaments_unbalanced");
    EXPECT_NE(rs.detail.find("no rest found within 90° and 10 mm of the reference pose"), std::string::npos)
        << rs.detail;
}

}  // namespace
}  // namespace ankle
