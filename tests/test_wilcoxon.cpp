// The Wilcoxon signed-rank test against values of independent implementations. The expected
// p-values were made once with SciPy 1.10.1 (Debian's python3-scipy), e.g.
//   scipy.stats.wilcoxon(d, method="exact")  and  wilcoxon(d, method="approx", correction=False),
// and, for the exact test with ties (which SciPy does not do), by enumerating all 2^n sign
// assignments of the mid-ranks in Python (itertools.product).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "app/stats/wilcoxon.h"

using ankle::stats::wilcoxonSignedRank;

TEST(Wilcoxon, HollanderWolfeExample) {
    // R's ?wilcox.test example (Hollander & Wolfe, depression scale x − y): V = 40, p = 0.03906.
    const std::vector<double> d = {0.952, -0.147, 1.022, 0.43, 0.62, 0.59, 0.49, -0.08, 0.01};
    const auto r = wilcoxonSignedRank(d);
    EXPECT_TRUE(r.exact);
    EXPECT_EQ(r.n, 9);
    EXPECT_DOUBLE_EQ(r.w_plus, 40);
    EXPECT_NEAR(r.p, 0.0390625, 1e-12);
    // The sign of every difference flipped: the same two-sided p.
    std::vector<double> neg;
    for (double x : d) neg.push_back(-x);
    EXPECT_NEAR(wilcoxonSignedRank(neg).p, 0.0390625, 1e-12);
}

TEST(Wilcoxon, ExactTwentyNoTies) {
    const std::vector<double> d = {0.798, 0.365, -1.253, 3.227,  0.722,  -0.655, 2.034,  -0.326, 2.25,   -0.67,
                                   0.704, 0.597, 1.637,  -0.193, -0.792, 1.283,  -0.441, 0.898,  -0.876, 0.971};
    const auto r = wilcoxonSignedRank(d);
    EXPECT_TRUE(r.exact);
    EXPECT_DOUBLE_EQ(std::min(r.w_plus, 210 - r.w_plus), 57);  // SciPy's statistic
    EXPECT_NEAR(r.p, 0.0758514404296875, 1e-12);
}

TEST(Wilcoxon, ExactWithTiesAndZeroByEnumeration) {
    const std::vector<double> d = {0.5, -0.5, 1.0, 1.0, 0.0, 2.0, -1.0, 0.5, 1.5, 2.0, -0.25, 0.5};
    const auto r = wilcoxonSignedRank(d);
    EXPECT_EQ(r.n, 11);  // the zero dropped
    EXPECT_DOUBLE_EQ(r.w_plus, 54.5);
    EXPECT_NEAR(r.p, 0.064453125, 1e-12);
}

TEST(Wilcoxon, NormalApproximationWithTiesAndZeros) {
    const std::vector<double> d = {0.4,  -0.8, 0.6,  0.4, 1.0,  1.0,  -0.6, 1.4,  1.2,  0.8,  1.5,  -1.8, 0.8, -0.3,
                                   1.1,  2.6,  -0.6, 1.2, 0.5,  -0.7, 0.5,  -0.4, 0.8,  1.5,  -0.9, -1.0, 0.2, 0.9,
                                   -0.6, 0.7,  1.8,  0.3, 0.2,  0.0,  -0.3, 0.8,  0.2,  2.7,  0.6,  2.0,  0.2, 2.6,
                                   -0.5, 0.4,  -0.3, 1.8, -0.6, -0.3, -1.0, -2.1, -0.3, -0.8, 0.5,  2.0,  1.0, 0.3,
                                   0.6,  1.8,  0.8,  0.7, -0.8, -1.3, 0.6,  -0.3, 0.5,  0.1,  0.3,  -0.3, 0.0, 0.7,
                                   1.8,  0.2,  1.8,  0.5, -1.0, 2.0,  0.6,  -0.5, 0.9,  0.8};
    const auto r = wilcoxonSignedRank(d);
    EXPECT_FALSE(r.exact);
    EXPECT_EQ(r.n, 78);
    EXPECT_DOUBLE_EQ(r.w_plus, 2209.5);
    EXPECT_NEAR(r.p, 0.0008525822568617022, 1e-12);
}

TEST(Wilcoxon, NoNonZeroDifference) {
    const auto r = wilcoxonSignedRank({0.0, 0.0});
    EXPECT_EQ(r.n, 0);
    EXPECT_TRUE(std::isnan(r.p));
}

TEST(Wilcoxon, RunsOfAHundredThousand) {
    // W+ doubled reaches n(n + 1) ≈ 1e10, past a 32-bit int: a run of 100,000 accepted
    // candidates. Every other difference negative, the magnitudes 1 … n: W+ is the sum of
    // the even ranks, n/2 (n/2 + 1), and z is small.
    const int n = 100000;
    std::vector<double> d(n);
    for (int i = 0; i < n; ++i) d[i] = (i % 2 ? 1.0 : -1.0) * (i + 1);
    const auto r = wilcoxonSignedRank(d);
    EXPECT_EQ(r.n, n);
    EXPECT_EQ(r.w_plus, 0.5 * n * (0.5 * n + 1));
    const double mean = n * (n + 1.0) / 4, sd = std::sqrt(n * (n + 1.0) * (2.0 * n + 1) / 24);
    EXPECT_NEAR(r.p, std::erfc(std::fabs(r.w_plus - mean) / sd / std::sqrt(2.0)), 1e-12);
    EXPECT_GT(r.p, 0.5);
    // All positive: W+ = n(n + 1)/2.
    for (double& x : d) x = std::fabs(x);
    EXPECT_EQ(wilcoxonSignedRank(d).w_plus, 0.5 * n * (n + 1.0));
}
