#include "app/study/error_metric.h"

#include <cmath>
#include <limits>

namespace ankle {

double meanAbsoluteDifference(const Curve& approach, const Curve& reference) {
    const size_t n = reference.response.size();
    if (n == 0 || approach.response.size() != n) return std::numeric_limits<double>::quiet_NaN();
    double sum = 0;
    for (size_t k = 0; k < n; ++k) sum += std::abs(approach.response[k] - reference.response[k]);
    return sum / static_cast<double>(n);
}

std::vector<double> errorRangeOverZones(const Curve& approach, const RestResponse& a, const Curve& reference,
                                        const RestResponse& r, const std::vector<double>& steps) {
    const size_t n = reference.response.size();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (n == 0 || approach.response.size() != n || steps.size() != n) return {nan, nan};
    // With the rests moved to a' and r', a step's difference is d_k − c with
    // d_k = (Δθ_a + a) − (Δθ_r + r) and c = a' − r' ∈ [a_lo − r_hi, a_hi − r_lo]; the mean
    // of |d_k − c| is convex and piecewise linear in c, so its extremes over the interval
    // are at the ends or at a d_k inside.
    std::vector<double> d;
    for (size_t k = 0; k < n; ++k)
        if (steps[k] != 0) d.push_back((approach.response[k] + a.rest) - (reference.response[k] + r.rest));
    const auto error = [&](double c) {
        double sum = 0;
        for (double x : d) sum += std::abs(x - c);
        return sum / static_cast<double>(n);
    };
    const double c_lo = a.lo - r.hi, c_hi = a.hi - r.lo;
    double lo = std::min(error(c_lo), error(c_hi));
    const double hi = std::max(error(c_lo), error(c_hi));
    for (double x : d)
        if (x > c_lo && x < c_hi) lo = std::min(lo, error(x));
    return {lo, hi};
}

}  // namespace ankle
