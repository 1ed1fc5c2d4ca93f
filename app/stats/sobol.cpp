#include "app/stats/sobol.h"

namespace ankle::stats {
namespace {

struct Point {
    std::vector<double> first, total;
    double variance = 0, mean = 0;
};

// The estimators on the rows `rows` (a bootstrap resample, or every j).
Point estimate(const std::vector<double>& f_a, const std::vector<double>& f_b,
               const std::vector<std::vector<double>>& f_ab, const std::vector<std::size_t>& rows) {
    Point p;
    const double n = static_cast<double>(rows.size());
    double sum = 0, sum2 = 0;
    for (std::size_t j : rows) {
        sum += f_a[j] + f_b[j];
        sum2 += f_a[j] * f_a[j] + f_b[j] * f_b[j];
    }
    p.mean = sum / (2 * n);
    p.variance = sum2 / (2 * n) - p.mean * p.mean;
    for (const std::vector<double>& ab : f_ab) {
        double s1 = 0, st = 0;
        for (std::size_t j : rows) {
            s1 += (f_b[j] - ab[j]) * (f_b[j] - ab[j]);
            st += (f_a[j] - ab[j]) * (f_a[j] - ab[j]);
        }
        p.first.push_back((p.variance - s1 / (2 * n)) / p.variance);
        p.total.push_back(st / (2 * n) / p.variance);
    }
    return p;
}

}  // namespace

std::vector<SaltelliRow> saltelliRows(int n, int groups) {
    std::vector<SaltelliRow> out;
    out.reserve(static_cast<std::size_t>(n) * (groups + 2));
    for (int j = 0; j < n; ++j)
        for (int m = -2; m < groups; ++m) out.push_back({m, j});
    return out;
}

std::vector<double> saltelliInputs(const SaltelliRow& row, const std::vector<double>& a, const std::vector<double>& b,
                                   const std::vector<int>& group_of) {
    if (row.matrix == -2) return a;
    if (row.matrix == -1) return b;
    std::vector<double> x = a;
    for (std::size_t c = 0; c < x.size(); ++c)
        if (group_of.at(c) == row.matrix) x[c] = b[c];
    return x;
}

SobolIndices jansenIndices(const std::vector<double>& f_a, const std::vector<double>& f_b,
                           const std::vector<std::vector<double>>& f_ab, int resamples, std::uint64_t seed) {
    const std::size_t n = f_a.size();
    std::vector<std::size_t> all(n);
    for (std::size_t j = 0; j < n; ++j) all[j] = j;
    const Point point = estimate(f_a, f_b, f_ab, all);
    SobolIndices out;
    out.first = point.first;
    out.total = point.total;
    out.variance = point.variance;
    out.mean = point.mean;
    const std::size_t k = f_ab.size();
    std::vector<std::vector<double>> boot_first(k), boot_total(k);
    SplitMix64 rng(seed);
    std::vector<std::size_t> rows(n);
    for (int b = 0; b < resamples && n > 0; ++b) {
        for (std::size_t& r : rows) r = boundedIndex(rng(), n);
        const Point p = estimate(f_a, f_b, f_ab, rows);
        for (std::size_t g = 0; g < k; ++g) {
            boot_first[g].push_back(p.first[g]);
            boot_total[g].push_back(p.total[g]);
        }
    }
    for (std::size_t g = 0; g < k; ++g) {
        out.first_ci.push_back(percentileInterval(boot_first[g]));
        out.total_ci.push_back(percentileInterval(boot_total[g]));
    }
    return out;
}

}  // namespace ankle::stats
