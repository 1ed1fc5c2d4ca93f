// Prestrain set at the rest (model/rest_strain.h): the strains at the solved rest are the
// targets, and the model written with explicit slack lengths gives back the same rest.
#include <gtest/gtest.h>

#include "model/ankle_system.h"
#include "model/load_sweep.h"
#include "model/pose_angles.h"
#include "model/rest_strain.h"
#include "support/reference_model.h"
#include "xml/model_reader.h"
#include "xml/model_writer.h"

namespace ankle {
namespace {

ModelDescription withRestStrains(const std::vector<double>& strains, double other_factor = 1.0) {
    ModelDescription m = test::referenceModel();
    for (size_t i = 0; i < m.ligaments.size(); ++i) {
        if (i < strains.size()) {
            m.ligaments[i].slack_kind = SlackKind::RestStrain;
            m.ligaments[i].slack_value = strains[i];
        } else {
            m.ligaments[i].slack_value = other_factor;
        }
    }
    return m;
}

double strainAt(const JointForces& f, int i, const Pose& pose) {
    const double s = f.ligament(i).slack_mm;
    return (f.ligament(i).distance(pose) - s) / s;
}

TEST(RestStrain, StrainsAtTheSolvedRestAreTheTargets) {
    const std::vector<double> targets(6, 0.02);
    const ModelDescription model = withRestStrains(targets);
    AnkleSystem system(model);
    const RestStrainSolution rs = solveRestStrains(system, model);
    ASSERT_TRUE(rs.solved) << rs.detail;
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(strainAt(system.forces(), i, rs.rest), targets[i], 1e-9) << i;
    // The rest is not the reference pose: the 2 % strains had to be balanced.
    EXPECT_GT(std::abs(jointAngles(rs.rest).flexion_deg) + rs.rest.p_mm.norm(), 1e-3);
    // The sweep's own rest, found from the reference pose with these slack lengths, is it.
    const SweepResult sweep = solveSweep(system, model.load, model.solver);
    ASSERT_TRUE(sweep.complete());
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(strainAt(system.forces(), i, sweep.rest.pose), targets[i], 1e-9) << i;
}

TEST(RestStrain, MixesWithTheOtherSlackKinds) {
    const std::vector<double> targets{0.02, 0.01, 0.03, 0.02};
    const ModelDescription model = withRestStrains(targets, 1.01);
    AnkleSystem system(model);
    const RestStrainSolution rs = solveRestStrains(system, model);
    ASSERT_TRUE(rs.solved) << rs.detail;
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(strainAt(system.forces(), i, rs.rest), targets[i], 1e-9) << i;
    for (int i = 4; i < 6; ++i)  // slack_factor 1.01 of the reference length, untouched
        EXPECT_NEAR(system.forces().ligament(i).slack_mm, 1.01 * system.forces().ligament(i).distance(Pose{}), 1e-12);
}

TEST(RestStrain, WrittenModelGivesTheSameRestAndResponse) {
    const ModelDescription model = withRestStrains({0.02, 0.01, 0.03, 0.0, 0.02, 0.04});
    AnkleSystem system(model);
    ASSERT_TRUE(solveRestStrains(system, model).solved);
    const SweepResult sweep = solveSweep(system, model.load, model.solver);
    ASSERT_TRUE(sweep.complete());
    ModelDescription solved = model;
    for (size_t i = 0; i < solved.ligaments.size(); ++i) {
        solved.ligaments[i].slack_kind = SlackKind::Length;
        solved.ligaments[i].slack_value = system.forces().ligament(static_cast<int>(i)).slack_mm;
    }
    const ModelDescription again = readModelString(writeModelString(solved), "written.xml");
    for (const Ligament& l : again.ligaments) EXPECT_EQ(l.slack_kind, SlackKind::Length);
    AnkleSystem system2(again);
    const SweepResult sweep2 = solveSweep(system2, again.load, again.solver);
    ASSERT_TRUE(sweep2.complete());
    EXPECT_NEAR(jointAngles(sweep2.rest.pose).flexion_deg, jointAngles(sweep.rest.pose).flexion_deg, 1e-9);
    EXPECT_NEAR((sweep2.rest.pose.p_mm - sweep.rest.pose.p_mm).norm(), 0, 1e-9);
    for (size_t k = 0; k < sweep.points.size(); ++k)
        EXPECT_NEAR(jointAngles(sweep2.points[k].equilibrium.pose).flexion_deg,
                    jointAngles(sweep.points[k].equilibrium.pose).flexion_deg, 1e-6)
            << k;
}

TEST(RestStrain, ReaderTakesRestStrainAndTheWriterKeepsIt) {
    const ModelDescription model = withRestStrains({0.02});
    const ModelDescription again = readModelString(writeModelString(model), "written.xml");
    EXPECT_EQ(again.ligaments[0].slack_kind, SlackKind::RestStrain);
    EXPECT_EQ(again.ligaments[0].slack_value, 0.02);
}

// --- Where no rest holds the strains, the failure says which cause ----------------------

TEST(RestStrain, WhereNewtonRunsOutTheSearchFindsTheSameRest) {
    // One Newton step fewer than 2 % on every ligament needs: the search's Levenberg–
    // Marquardt finishes, at the same rest.
    ModelDescription model = withRestStrains(std::vector<double>(6, 0.02));
    AnkleSystem solved(model);
    const RestStrainSolution direct = solveRestStrains(solved, model);
    ASSERT_TRUE(direct.solved);
    ASSERT_GE(direct.iterations, 2);
    model.solver.max_newton_iterations = direct.iterations - 1;
    AnkleSystem system(model);
    const RestStrainSolution rs = solveRestStrains(system, model);
    ASSERT_TRUE(rs.solved) << rs.detail;
    EXPECT_GT(rs.iterations, direct.iterations - 1);
    EXPECT_NEAR(jointAngles(rs.rest).flexion_deg, jointAngles(direct.rest).flexion_deg, 1e-8);
    EXPECT_LT((rs.rest.p_mm - direct.rest.p_mm).norm(), 1e-8);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(rs.slack_mm[i], direct.slack_mm[i], 1e-8) << i;
}

TEST(RestStrainFailure, NoStepsAllowedIsNoConvergence) {
    ModelDescription model = withRestStrains(std::vector<double>(6, 0.02));
    model.solver.max_newton_iterations = 0;
    AnkleSystem system(model);
    const RestStrainSolution rs = solveRestStrains(system, model);
    EXPECT_FALSE(rs.solved);
    EXPECT_EQ(rs.failure, RestStrainFailure::NoConvergence);
    EXPECT_STREQ(restStrainFailureName(rs.failure), "no_convergence");
    EXPECT_NE(rs.detail.find("did not converge"), std::string::npos) << rs.detail;
    EXPECT_NE(rs.detail.find("after 0 steps"), std::string::npos) << rs.detail;
}

TEST(RestStrainFailure, ALigamentPullingTheSegmentOffItsContactsNeedsContactsThatPull) {
    // Convex–convex contacts (a ball in a socket holds every way) touching at the reference
    // pose, and one ligament, taut, on the line of the sphere centres below the talus,
    // pulling it off them: only contacts that pull could hold it.
    ModelDescription model = withRestStrains({0.02});
    model.ligaments.resize(1);
    for (ContactPair& c : model.contacts) {
        c.first.concave = false;
        c.first.centre_mm.head<2>() = Eigen::Vector2d(0, 31);
        c.first.radius_mm = 30;
        c.second.centre_mm.head<2>() = Eigen::Vector2d(0, -20);
        c.second.radius_mm = 21;
    }
    model.ligaments[0].origin.point_mm = {0, -80, -15};
    model.ligaments[0].insertion.point_mm = {0, -30, -15};
    AnkleSystem system(model);
    const RestStrainSolution rs = solveRestStrains(system, model);
    EXPECT_FALSE(rs.solved);
    EXPECT_EQ(rs.failure, RestStrainFailure::ContactsWouldPull) << rs.detail;
    EXPECT_STREQ(restStrainFailureName(rs.failure), "contacts_would_pull");
    EXPECT_NE(rs.detail.find("the contacts would have to pull"), std::string::npos) << rs.detail;
}

TEST(RestStrainFailure, LigamentsPressingTheSegmentIntoItsSocketWithAMomentAreUnbalanced) {
    // Two taut ligaments both in front of the socket, pulling the talus up into it: the
    // contacts push back, but their forces pass through the sphere centres and cannot
    // take the ligaments' moment about them.
    ModelDescription model = withRestStrains({0.3, 0.3}, 1.5);
    model.ligaments[0].origin.point_mm = {30, 40, -15};
    model.ligaments[0].insertion.point_mm = {30, -4, -15};
    model.ligaments[1].origin.point_mm = {35, 40, -15};
    model.ligaments[1].insertion.point_mm = {35, -4, -15};
    AnkleSystem system(model);
    const RestStrainSolution rs = solveRestStrains(system, model);
    EXPECT_FALSE(rs.solved);
    EXPECT_EQ(rs.failure, RestStrainFailure::LigamentsUnbalanced) << rs.detail;
    EXPECT_STREQ(restStrainFailureName(rs.failure), "ligaments_unbalanced");
    EXPECT_NE(rs.detail.find("the ligaments cannot be balanced"), std::string::npos) << rs.detail;
}

// The analytic Jacobian of the joint solve converges as Newton does: quadratically, in a
// few steps, on the reference ankle.
TEST(RestStrain, ConvergesInFewNewtonSteps) {
    const ModelDescription model = withRestStrains({0.02, 0.01, 0.03, 0.0, 0.02, 0.04});
    AnkleSystem system(model);
    const RestStrainSolution rs = solveRestStrains(system, model);
    ASSERT_TRUE(rs.solved) << rs.detail;
    EXPECT_LE(rs.iterations, 8);
    EXPECT_EQ(rs.failure, RestStrainFailure::None);
    EXPECT_TRUE(rs.detail.empty());
}

}  // namespace
}  // namespace ankle
