// The two-sided Wilcoxon signed-rank test of paired differences against a zero median.
#pragma once

#include <vector>

namespace ankle::stats {

struct WilcoxonResult {
    int n = 0;           // non-zero differences (zeros are dropped, Wilcoxon's convention)
    double w_plus = 0;   // the sum of the ranks of the positive differences (mid-ranks for ties)
    double p = 1;        // two-sided p-value; NaN when n == 0
    bool exact = false;  // from the exact permutation distribution (n ≤ kExactMaxN)
};

// n ≤ kExactMaxN: the exact distribution of W+ over the 2^n sign assignments given the
// (mid-)ranks, so ties are handled exactly; above it the normal approximation with the tie
// correction of the variance and no continuity correction (SciPy's `wilcoxon` with
// correction=False, zero_method="wilcox").
constexpr int kExactMaxN = 50;

WilcoxonResult wilcoxonSignedRank(const std::vector<double>& differences);

}  // namespace ankle::stats
