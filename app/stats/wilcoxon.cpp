#include "app/stats/wilcoxon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace ankle::stats {

WilcoxonResult wilcoxonSignedRank(const std::vector<double>& differences) {
    WilcoxonResult out;
    // The magnitudes of the positive and of the negative differences, each sorted (plain
    // sorts of doubles: the test's cost on a large run), then walked together in order of
    // magnitude, a group of tied |d| at a time.
    std::vector<double> pos, neg;
    for (double x : differences)
        if (x > 0) pos.push_back(x);
        else if (x < 0) neg.push_back(-x);
    const int n = static_cast<int>(pos.size() + neg.size());
    out.n = n;
    if (n == 0) {
        out.p = std::numeric_limits<double>::quiet_NaN();
        return out;
    }
    std::sort(pos.begin(), pos.end());
    std::sort(neg.begin(), neg.end());
    // Doubled mid-ranks are integers: the exact distribution is counted over them. W+
    // doubled reaches n(n + 1), past a 32-bit int from n ≈ 46,000 on.
    std::vector<int> rank2;  // per difference, for the exact distribution only
    double tie_term = 0;     // Σ (t³ − t) over the groups of tied |d|
    long long w2 = 0;
    std::size_t i = 0, j = 0;
    for (int below = 0; below < n;) {
        const double v = std::min(i < pos.size() ? pos[i] : HUGE_VAL, j < neg.size() ? neg[j] : HUGE_VAL);
        int tp = 0, tn = 0;
        for (; i < pos.size() && pos[i] == v; ++i) ++tp;
        for (; j < neg.size() && neg[j] == v; ++j) ++tn;
        const int t = tp + tn;
        const int r2 = 2 * below + t + 1;  // 2 × the mean of ranks below+1 … below+t
        w2 += static_cast<long long>(tp) * r2;
        tie_term += static_cast<double>(t) * t * t - t;
        if (n <= kExactMaxN) rank2.insert(rank2.end(), static_cast<std::size_t>(t), r2);
        below += t;
    }
    out.w_plus = static_cast<double>(w2) / 2.0;
    const double nn = n;
    if (n <= kExactMaxN) {
        out.exact = true;
        const int total2 = n * (n + 1);
        // count[s]: sign assignments whose doubled W+ is s (≤ 2^50, exact in a double).
        std::vector<double> count(total2 + 1, 0.0);
        count[0] = 1;
        int reach = 0;
        for (int i = 0; i < n; ++i) {
            for (int s = reach; s >= 0; --s)
                if (count[s] != 0) count[s + rank2[i]] += count[s];
            reach += rank2[i];
        }
        double lower = 0, upper = 0;
        for (int s = 0; s <= total2; ++s) {
            if (s <= w2) lower += count[s];
            if (s >= w2) upper += count[s];
        }
        const double all = std::ldexp(1.0, n);
        out.p = std::min(1.0, 2.0 * std::min(lower, upper) / all);
    } else {
        const double mean = nn * (nn + 1) / 4;
        const double var = nn * (nn + 1) * (2 * nn + 1) / 24 - tie_term / 48;
        const double z = var > 0 ? (out.w_plus - mean) / std::sqrt(var) : 0.0;
        out.p = std::min(1.0, std::erfc(std::fabs(z) / std::sqrt(2.0)));
    }
    return out;
}

}  // namespace ankle::stats
