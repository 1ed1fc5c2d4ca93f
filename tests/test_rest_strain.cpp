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

}  // namespace
}  // namespace ankle
