#include "app/study/error_metric.h"

#include <cmath>
#include <limits>

namespace ankle {

double meanAbsoluteDifference_deg(const Curve& approach, const Curve& reference) {
    const size_t n = reference.dtheta_deg.size();
    if (n == 0 || approach.dtheta_deg.size() != n) return std::numeric_limits<double>::quiet_NaN();
    double sum = 0;
    for (size_t k = 0; k < n; ++k) sum += std::abs(approach.dtheta_deg[k] - reference.dtheta_deg[k]);
    return sum / static_cast<double>(n);
}

}  // namespace ankle
