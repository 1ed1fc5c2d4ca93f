#include "app/stats/holm.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ankle::stats {

std::vector<double> holmAdjust(const std::vector<double>& p) {
    std::vector<double> out = p;
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (!std::isnan(p[i])) order.push_back(i);
    // Stable, so equal p-values keep their order and the result does not depend on the sort.
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
    const std::size_t m = order.size();
    double running = 0;
    for (std::size_t j = 0; j < m; ++j) {
        running = std::max(running, std::min(1.0, static_cast<double>(m - j) * p[order[j]]));
        out[order[j]] = running;
    }
    return out;
}

}  // namespace ankle::stats
