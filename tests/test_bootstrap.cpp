#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "app/stats/bootstrap.h"

using namespace ankle::stats;

TEST(Bootstrap, PercentileIntervalInterpolates) {
    // R: quantile(0:100, c(0.025, 0.975)) = 2.5 97.5 (type 7)
    std::vector<double> v;
    for (int i = 100; i >= 0; --i) v.push_back(i);
    const Interval ci = percentileInterval(v);
    EXPECT_NEAR(ci.lo, 2.5, 1e-12);
    EXPECT_NEAR(ci.hi, 97.5, 1e-12);
    EXPECT_TRUE(std::isnan(percentileInterval({}).lo));
}

TEST(Bootstrap, IntervalOfAMeanMatchesTheNormalTheory) {
    std::mt19937_64 rng(7);
    std::normal_distribution<double> normal(2.0, 1.5);
    std::vector<double> x(400);
    for (double& v : x) v = normal(rng);
    double mean = 0, var = 0;
    for (double v : x) mean += v / x.size();
    for (double v : x) var += (v - mean) * (v - mean) / (x.size() - 1);
    const double half = 1.96 * std::sqrt(var / x.size());
    const Interval ci = percentileInterval(bootstrapMeans({x}, 10000, 42)[0]);
    EXPECT_NEAR(ci.lo, mean - half, 0.1 * half);
    EXPECT_NEAR(ci.hi, mean + half, 0.1 * half);
}

TEST(Bootstrap, PairedResamplesAndReproducibleBytes) {
    const std::vector<double> a = {1, 2, 3, 4, 5, 6}, b = {1.5, 2, 2.5, 4.5, 5, 7};
    const auto m1 = bootstrapMeans({a, b}, 500, 99), m2 = bootstrapMeans({a, b}, 500, 99);
    EXPECT_EQ(m1, m2);
    EXPECT_NE(m1, bootstrapMeans({a, b}, 500, 100));
    // The same rows serve both columns: the resampled mean difference is the resampled
    // mean of the paired differences a − b ∈ {−0.5, 0, 0.5, −0.5, 0, −1}.
    for (int k = 0; k < 500; ++k) {
        const double d = m1[0][k] - m1[1][k];
        EXPECT_GE(d, -1.0 - 1e-12);
        EXPECT_LE(d, 0.5 + 1e-12);
    }
}

TEST(Bootstrap, UpToMaxRowsNothingChanges) {
    std::vector<double> a(300), b(300);
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = std::sin(0.37 * i) + 1, b[i] = std::cos(0.11 * i);
    EXPECT_EQ(bootstrapMeans({a, b}, 200, 5), bootstrapMeans({a, b}, 200, 5, 300));
    EXPECT_EQ(bootstrapMeans({a, b}, 200, 5), bootstrapMeans({a, b}, 200, 5, 1000));
    EXPECT_NE(bootstrapMeans({a, b}, 200, 5), bootstrapMeans({a, b}, 200, 5, 299));
}

TEST(Bootstrap, RescaledResamplesKeepTheIntervalOfTheMean) {
    // 20,000 skewed values resampled 500 rows at a time: the rescaled interval is the n-row
    // one (normal theory at this n), not the 500-row one, which is sqrt(40) times wider.
    std::mt19937_64 rng(11);
    std::exponential_distribution<double> expo(0.5);
    std::vector<double> x(20000);
    for (double& v : x) v = expo(rng);
    double mean = 0, var = 0;
    for (double v : x) mean += v / x.size();
    for (double v : x) var += (v - mean) * (v - mean) / (x.size() - 1);
    const double half = 1.96 * std::sqrt(var / x.size());
    const Interval ci = percentileInterval(bootstrapMeans({x}, 10000, 3, 500)[0]);
    EXPECT_NEAR(ci.lo, mean - half, 0.06 * half);
    EXPECT_NEAR(ci.hi, mean + half, 0.06 * half);
    // Row sets of 5 columns share the draws, as without rescaling.
    const auto m = bootstrapMeans({x, x, x, x, x}, 100, 3, 500);
    for (std::size_t c = 1; c < 5; ++c) EXPECT_EQ(m[c], m[0]);
}
