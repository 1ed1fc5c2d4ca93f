// Each statics path alone, and the failure reasons.
#include <gtest/gtest.h>

#include "model/ankle_system.h"
#include "model/load_sweep.h"
#include "model/pose_angles.h"
#include "model/statics.h"
#include "support/reference_model.h"

namespace ankle {
namespace {

constexpr double kTheta1Nm_deg = 14.2909;  // the validation's value at +1 N·m

class StaticsPaths : public ::testing::Test {
protected:
    ModelDescription model_ = test::referenceModel();
    AnkleSystem system_{model_};
    StaticsSolver solver_{system_, model_.solver};
};

TEST_F(StaticsPaths, NewtonAloneFromTheReferencePose) {
    const Equilibrium e = solver_.newton(Pose{}, 1.0, 100);
    ASSERT_TRUE(e.solved);
    EXPECT_NEAR(jointAngles(e.pose).flexion_deg, kTheta1Nm_deg, 1e-3);
}

TEST_F(StaticsPaths, AssemblerAlone) {
    const Equilibrium e = solver_.assembler(Pose{}, 1.0);
    ASSERT_TRUE(e.solved) << e.detail;
    EXPECT_EQ(e.path, SolverPath::Assembler);
    EXPECT_NEAR(jointAngles(e.pose).flexion_deg, kTheta1Nm_deg, 1e-3);
    EXPECT_GT(e.iterations, 0);
}

TEST_F(StaticsPaths, IpoptAlone) {
    const Equilibrium e = solver_.ipopt(Pose{}, 1.0);
    ASSERT_TRUE(e.solved) << e.detail;
    EXPECT_EQ(e.path, SolverPath::Ipopt);
    EXPECT_NEAR(jointAngles(e.pose).flexion_deg, kTheta1Nm_deg, 1e-3);
}

TEST_F(StaticsPaths, SolveReportsResidualEigenvaluesAndPath) {
    const Equilibrium e = solver_.solve(Pose{}, -3.0);
    ASSERT_TRUE(e.solved);
    EXPECT_LT(e.residual, model_.solver.tolerance);
    EXPECT_GT(e.min_eigenvalue, 0);
    EXPECT_NE(e.path, SolverPath::None);
    // Simbody's Planar mobilizer realizes the solution's pose exactly.
    const Pose realized = system_.setPose(e.pose);
    EXPECT_TRUE(realized.R.isApprox(e.pose.R, 1e-14));
    EXPECT_TRUE(realized.p_mm.isApprox(e.pose.p_mm, 1e-14));
}

TEST_F(StaticsPaths, StrainFreeRestGoesToIpopt) {
    const Equilibrium e = solver_.solve(Pose{}, 0.0);
    ASSERT_TRUE(e.solved);
    EXPECT_EQ(e.path, SolverPath::Ipopt);
    EXPECT_EQ(e.residual, 0);
    EXPECT_NEAR(e.min_eigenvalue, 0, 1e-12);
}

TEST(StaticsFailures, NothingHoldsTheSegment) {
    // One pair of convex spheres and no ligament: no moment can be balanced.
    ModelDescription model = test::referenceModel();
    model.ligaments.clear();
    model.contacts.resize(1);
    ContactPair& c = model.contacts[0];
    c.first.concave = false;
    c.first.radius_mm = 10;
    c.second.radius_mm = 10;
    c.first.centre_mm = {0, 0, 0};
    c.second.centre_mm = {0, 19.9, 0};
    model.solver.max_subdivisions = 1;
    AnkleSystem system(model);
    StaticsSolver solver(system, model.solver);
    const Equilibrium e = solver.solve(Pose{}, 1.0);
    EXPECT_FALSE(e.solved);
    EXPECT_EQ(e.reason, FailureReason::Dislocation) << reasonName(e.reason);
}

TEST(StaticsFailures, SweepMarksFailedPointsWithAReason) {
    ModelDescription model = test::referenceModel();
    // Without ligaments only the contacts act, through the ball's centre: no moment balances.
    model.ligaments.clear();
    model.solver.max_subdivisions = 1;
    model.load.steps = 5;  // −5, −2.5, 0, 2.5, 5 N·m
    AnkleSystem system(model);
    const SweepResult sweep = solveSweep(system, model.load, model.solver);
    EXPECT_FALSE(sweep.complete());
    int failed = 0;
    for (const SweepPoint& p : sweep.points)
        if (!p.equilibrium.solved) {
            ++failed;
            EXPECT_NE(p.equilibrium.reason, FailureReason::None) << "M = " << p.moment_Nm;
        }
    EXPECT_EQ(failed, 4) << "every load step but M = 0";
}

}  // namespace
}  // namespace ankle
