#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "app/stats/holm.h"

using ankle::stats::holmAdjust;

TEST(Holm, StepDownInTheGivenOrder) {
    // R: p.adjust(c(0.03, 0.04, 0.005, 0.01), "holm") = 0.06 0.06 0.02 0.03
    const auto p = holmAdjust({0.03, 0.04, 0.005, 0.01});
    ASSERT_EQ(p.size(), 4u);
    EXPECT_NEAR(p[0], 0.06, 1e-15);
    EXPECT_NEAR(p[1], 0.06, 1e-15);  // 1 × 0.04 raised to the running maximum
    EXPECT_NEAR(p[2], 0.02, 1e-15);
    EXPECT_NEAR(p[3], 0.03, 1e-15);
}

TEST(Holm, CapsAtOneAndSkipsNaN) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto p = holmAdjust({0.5, nan, 0.2});
    EXPECT_NEAR(p[0], 0.5, 1e-15);
    EXPECT_TRUE(std::isnan(p[1]));
    EXPECT_NEAR(p[2], 0.4, 1e-15);  // m = 2: the NaN does not count
    EXPECT_DOUBLE_EQ(holmAdjust({0.9, 0.8})[0], 1.0);
}
