// The error of an approach (issue 3, step 6) on hand-made curves.
#include <gtest/gtest.h>

#include <cmath>

#include "app/study/error_metric.h"

namespace ankle {
namespace {

TEST(ErrorMetric, MeanAbsoluteDifferencePerLoadStep) {
    const Curve reference{{-10, -5, 0, 5, 10}};
    EXPECT_DOUBLE_EQ(meanAbsoluteDifference_deg(reference, reference), 0);
    // Differences -2, +1, 0, +3, -4: |.| sums to 10 over 5 steps.
    const Curve approach{{-12, -4, 0, 8, 6}};
    EXPECT_DOUBLE_EQ(meanAbsoluteDifference_deg(approach, reference), 2.0);
    EXPECT_DOUBLE_EQ(meanAbsoluteDifference_deg(reference, approach), 2.0);
}

TEST(ErrorMetric, ShiftedCurveGivesTheShift) {
    Curve reference, shifted;
    for (int k = 0; k < 51; ++k) {
        reference.dtheta_deg.push_back(std::sin(0.1 * k) * 20);
        shifted.dtheta_deg.push_back(reference.dtheta_deg.back() + 1.25);
    }
    EXPECT_NEAR(meanAbsoluteDifference_deg(shifted, reference), 1.25, 1e-12);
}

TEST(ErrorMetric, UndefinedForMismatchedOrEmptyCurves) {
    EXPECT_TRUE(std::isnan(meanAbsoluteDifference_deg(Curve{{1, 2}}, Curve{{1, 2, 3}})));
    EXPECT_TRUE(std::isnan(meanAbsoluteDifference_deg(Curve{}, Curve{})));
}

}  // namespace
}  // namespace ankle
