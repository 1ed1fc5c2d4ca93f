// The barrier problems over the neutral zone (model/zone_barrier.h), on the reference ankle
// with lax ligaments: phase I finds a strictly interior pose, and a coordinate's barrier
// path ends on the zone's boundary, beyond the interior in the direction asked.
#include <gtest/gtest.h>

#include "model/ankle_system.h"
#include "model/statics.h"
#include "model/zone_barrier.h"
#include "model/zone_coordinates.h"
#include "support/reference_model.h"

namespace ankle {
namespace {

// Phase I from `pose`: the smallest bound s on every constraint, until s < 0.
bool interiorPoint(ZoneBarrier& barrier, Pose& pose, int& steps) {
    double s = std::max(0.0, barrier.maxLimit(pose)) + 1e-3;
    barrier.setGoal(ZoneBarrier::Goal::PhaseOne);
    for (double t = barrier.constraints() / 1e-3; t < 1e16; t *= kGrowth) {
        if (!barrier.centre(pose, s, t, steps)) return false;
        if (s < 0) return true;
    }
    return false;
}

class ZoneBarrierTest : public ::testing::TestWithParam<BarrierPath> {
protected:
    ModelDescription model = test::laxModel(1.03);
    AnkleSystem system{model};
    StaticsSolver solver{system, model.solver};
};

TEST_P(ZoneBarrierTest, PhaseOneFindsAStrictlyInteriorPose) {
    ZoneBarrier barrier(solver.loads(), Pose{}, GetParam());
    EXPECT_EQ(barrier.constraints(), static_cast<int>(system.forces().elements().size()));
    EXPECT_GE(barrier.maxLimit(Pose{}), -1e-9);  // the contacts just touch at the reference pose
    Pose interior;
    int steps = 0;
    ASSERT_TRUE(interiorPoint(barrier, interior, steps));
    EXPECT_LT(barrier.maxLimit(interior), 0);
    EXPECT_GT(steps, 0);
}

TEST_P(ZoneBarrierTest, ACoordinatesPathEndsOnTheBoundary) {
    ZoneBarrier barrier(solver.loads(), Pose{}, GetParam());
    Pose interior;
    int steps = 0;
    ASSERT_TRUE(interiorPoint(barrier, interior, steps));
    const CoordinateSpec theta = zoneCoordinateSpecs(JointType::Planar)[0];
    for (const double sign : {1.0, -1.0}) {
        Pose p = interior;
        barrier.setGoal(ZoneBarrier::Goal::Coordinate, 0, sign);  // flexion: lowest, then highest
        ASSERT_TRUE(followPath(barrier, p, barrier.constraints(), 1e-8, steps));
        EXPECT_LE(barrier.maxLimit(p), 0);
        EXPECT_GT(barrier.maxLimit(p), -1e-6);  // within the path's gap of a constraint
        EXPECT_LT(sign * zoneCoordinate(p, theta), sign * zoneCoordinate(interior, theta) - 1.0);
    }
}

INSTANTIATE_TEST_SUITE_P(Paths, ZoneBarrierTest, ::testing::Values(BarrierPath::Fast, BarrierPath::General));

}  // namespace
}  // namespace ankle
