// The error of an approach (step 6 of the study) on hand-made curves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/study/error_metric.h"

namespace ankle {
namespace {

TEST(ErrorMetric, MeanAbsoluteDifferencePerLoadStep) {
    const Curve reference{{-10, -5, 0, 5, 10}};
    EXPECT_DOUBLE_EQ(meanAbsoluteDifference(reference, reference), 0);
    // Differences -2, +1, 0, +3, -4: |.| sums to 10 over 5 steps.
    const Curve approach{{-12, -4, 0, 8, 6}};
    EXPECT_DOUBLE_EQ(meanAbsoluteDifference(approach, reference), 2.0);
    EXPECT_DOUBLE_EQ(meanAbsoluteDifference(reference, approach), 2.0);
}

TEST(ErrorMetric, ShiftedCurveGivesTheShift) {
    Curve reference, shifted;
    for (int k = 0; k < 51; ++k) {
        reference.response.push_back(std::sin(0.1 * k) * 20);
        shifted.response.push_back(reference.response.back() + 1.25);
    }
    EXPECT_NEAR(meanAbsoluteDifference(shifted, reference), 1.25, 1e-12);
}

TEST(ErrorMetric, UndefinedForMismatchedOrEmptyCurves) {
    EXPECT_TRUE(std::isnan(meanAbsoluteDifference(Curve{{1, 2}}, Curve{{1, 2, 3}})));
    EXPECT_TRUE(std::isnan(meanAbsoluteDifference(Curve{}, Curve{})));
}

TEST(ErrorMetric, RangeOverTheZonesIsTheExtremesOfEveryRestChoice) {
    // Both variants' rests slide over their zones; brute force over a grid of both.
    const std::vector<double> moments{-2, -1, 0, 1, 2};
    const Curve reference{{-10, -5, 0, 5, 10}};
    const Curve approach{{-12, -4, 0, 8, 6}};
    const RestResponse a{0.5, -1.5, 2.0}, r{0.2, -0.3, 0.6};
    const std::vector<double> range = errorRangeOverZones(approach, a, reference, r, moments);
    double lo = INFINITY, hi = -INFINITY;
    for (int i = 0; i <= 400; ++i) {
        for (int j = 0; j <= 400; ++j) {
            const double a_rest = a.lo + (a.hi - a.lo) * i / 400;
            const double r_rest = r.lo + (r.hi - r.lo) * j / 400;
            Curve ap = approach, re = reference;
            for (size_t k = 0; k < moments.size(); ++k) {
                if (moments[k] == 0) continue;  // the step at zero load is the rest: Δθ = 0
                ap.response[k] += a.rest - a_rest;
                re.response[k] += r.rest - r_rest;
            }
            const double e = meanAbsoluteDifference(ap, re);
            lo = std::min(lo, e);
            hi = std::max(hi, e);
        }
    }
    ASSERT_EQ(range.size(), 2u);
    EXPECT_NEAR(range[0], lo, 1e-9);
    EXPECT_NEAR(range[1], hi, 1e-9);
    EXPECT_LE(range[0], meanAbsoluteDifference(approach, reference));
    EXPECT_GE(range[1], meanAbsoluteDifference(approach, reference));
    // Unique rests: the range is the error itself.
    const std::vector<double> point = errorRangeOverZones(approach, {0, 0, 0}, reference, {0, 0, 0}, moments);
    EXPECT_DOUBLE_EQ(point[0], 2.0);
    EXPECT_DOUBLE_EQ(point[1], 2.0);
}

}  // namespace
}  // namespace ankle
