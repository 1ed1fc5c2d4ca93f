#include "app/stats/wilcoxon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace ankle::stats {

WilcoxonResult wilcoxonSignedRank(const std::vector<double>& differences) {
    WilcoxonResult out;
    std::vector<double> d;
    for (double x : differences)
        if (x != 0 && !std::isnan(x)) d.push_back(x);
    const int n = static_cast<int>(d.size());
    out.n = n;
    if (n == 0) {
        out.p = std::numeric_limits<double>::quiet_NaN();
        return out;
    }
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return std::fabs(d[a]) < std::fabs(d[b]); });
    // Doubled mid-ranks are integers: the exact distribution is counted over them.
    std::vector<int> rank2(n);
    double tie_term = 0;  // Σ (t³ − t) over the groups of tied |d|
    for (int i = 0; i < n;) {
        int j = i;
        while (j + 1 < n && std::fabs(d[order[j + 1]]) == std::fabs(d[order[i]])) ++j;
        const int t = j - i + 1;
        for (int q = i; q <= j; ++q) rank2[order[q]] = i + j + 2;  // 2 × the mean of ranks i+1 … j+1
        tie_term += static_cast<double>(t) * t * t - t;
        i = j + 1;
    }
    int w2 = 0;
    for (int i = 0; i < n; ++i)
        if (d[i] > 0) w2 += rank2[i];
    out.w_plus = w2 / 2.0;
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
