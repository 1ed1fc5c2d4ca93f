#include "app/stats/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ankle::stats {

Interval percentileInterval(std::vector<double> values, double level) {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    if (values.empty()) return {kNaN, kNaN};
    // Two order statistics per quantile by selection (linear time), not a full sort.
    auto quantile = [&](double q) {
        const double h = q * static_cast<double>(values.size() - 1);
        const std::size_t i = static_cast<std::size_t>(std::floor(h));
        std::nth_element(values.begin(), values.begin() + i, values.end());
        const double low = values[i];
        if (i + 1 >= values.size()) return low;
        const double high = *std::min_element(values.begin() + i + 1, values.end());
        return low + (h - static_cast<double>(i)) * (high - low);
    };
    const double tail = (1.0 - level) / 2.0;
    return {quantile(tail), quantile(1.0 - tail)};
}

std::vector<std::vector<double>> bootstrapMeans(const std::vector<std::vector<double>>& columns, int resamples,
                                                std::uint64_t seed) {
    const std::size_t k = columns.size();
    std::vector<std::vector<double>> out(k, std::vector<double>(static_cast<std::size_t>(std::max(resamples, 0))));
    if (k == 0 || columns[0].empty()) return out;
    const std::size_t n = columns[0].size();
    // The columns as they are, no copy: a study's summary then holds each candidate's errors
    // once, whatever its size (the runs' statistics run side by side).
    for (const std::vector<double>& column : columns)
        if (column.size() < n) throw std::out_of_range("bootstrapMeans: a column shorter than the first");
    SplitMix64 rng(seed);
    std::vector<double> sum(k);
    for (int b = 0; b < resamples; ++b) {
        std::fill(sum.begin(), sum.end(), 0.0);
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t drawn = boundedIndex(rng(), n);
            for (std::size_t c = 0; c < k; ++c) sum[c] += columns[c][drawn];
        }
        for (std::size_t c = 0; c < k; ++c) out[c][b] = sum[c] / static_cast<double>(n);
    }
    return out;
}

}  // namespace ankle::stats
