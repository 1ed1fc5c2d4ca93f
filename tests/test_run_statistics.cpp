// The paired statistics of a run (app/study/run_statistics.h) on small hand-made errors.
#include <gtest/gtest.h>

#include <cmath>

#include "app/stats/wilcoxon.h"
#include "app/study/run_statistics.h"

using namespace ankle;

TEST(RunStatistics, PairsSharesAndTests) {
    const std::vector<std::string> names = {"x", "y", "z"};
    // y is worse than x on every model but one; z equals x on two models.
    const std::vector<std::vector<double>> e = {
        {1.0, 2.0, 1.5, 0.5, 1.2, 0.9, 1.1, 2.2, 0.7, 1.3},
        {1.4, 2.5, 1.6, 0.4, 1.9, 1.5, 1.3, 2.9, 1.0, 1.8},
        {1.0, 2.0, 1.2, 0.8, 1.0, 1.3, 0.9, 2.6, 0.6, 1.6},
    };
    const RunStatistics s = pairedStatistics(names, e, 123, 2000);
    ASSERT_EQ(s.comparisons.size(), 3u);
    const PairComparison& xy = s.comparisons[0];
    EXPECT_EQ(xy.a, "x");
    EXPECT_EQ(xy.b, "y");
    EXPECT_EQ(xy.n, 10);
    double sum = 0;
    std::vector<double> d;
    for (int i = 0; i < 10; ++i) {
        d.push_back(e[0][i] - e[1][i]);
        sum += d.back();
    }
    EXPECT_NEAR(xy.mean_diff, sum / 10, 1e-12);
    EXPECT_LT(xy.ci95_hi, 0);  // every resample's mean difference is negative but for a few
    EXPECT_LT(xy.ci95_lo, xy.mean_diff);
    EXPECT_DOUBLE_EQ(xy.wilcoxon_p, stats::wilcoxonSignedRank(d).p);
    EXPECT_DOUBLE_EQ(xy.a_better_share, 0.9);
    EXPECT_DOUBLE_EQ(xy.b_better_share, 0.1);
    const PairComparison& xz = s.comparisons[1];
    EXPECT_DOUBLE_EQ(xz.a_better_share + xz.b_better_share, 0.8);  // two ties
    // Holm over the three pairs: the smallest p times 3, and never below the raw p.
    double smallest = 1;
    for (const PairComparison& c : s.comparisons) {
        EXPECT_GE(c.holm_p, c.wilcoxon_p);
        smallest = std::min(smallest, c.wilcoxon_p);
    }
    double smallest_holm = 1;
    for (const PairComparison& c : s.comparisons) smallest_holm = std::min(smallest_holm, c.holm_p);
    EXPECT_NEAR(smallest_holm, std::min(1.0, 3 * smallest), 1e-15);
    // Best shares: ties split, so they add up to 1.
    double total = 0;
    for (const ApproachError& a : s.approaches) {
        total += a.best_share;
        EXPECT_LE(a.ci95_lo, a.avg);
        EXPECT_GE(a.ci95_hi, a.avg);
    }
    EXPECT_NEAR(total, 1.0, 1e-12);
    EXPECT_NEAR(s.approaches[1].best_share, 0.1, 1e-12);  // y is closest only on model 3
}

TEST(RunStatistics, SameSeedSameBytesAndNoCandidates) {
    const std::vector<std::vector<double>> e = {{1, 2, 3, 4}, {2, 2, 5, 1}};
    const RunStatistics a = pairedStatistics({"p", "q"}, e, 9, 1000), b = pairedStatistics({"p", "q"}, e, 9, 1000);
    EXPECT_EQ(a.comparisons[0].ci95_lo, b.comparisons[0].ci95_lo);
    EXPECT_EQ(a.approaches[1].ci95_hi, b.approaches[1].ci95_hi);
    const RunStatistics none = pairedStatistics({"p", "q"}, {{}, {}}, 9, 1000);
    EXPECT_TRUE(std::isnan(none.comparisons[0].mean_diff));
    EXPECT_TRUE(std::isnan(none.approaches[0].avg));
    // One approach: nothing to compare.
    EXPECT_TRUE(pairedStatistics({"p"}, {{1, 2}}, 9, 100).comparisons.empty());
}
