// Holm's step-down adjustment of p-values for multiple comparisons (Holm 1979).
#pragma once

#include <vector>

namespace ankle::stats {

// The adjusted p-values, in the order given: sorted ascending, p_(i) becomes
// max over j ≤ i of min(1, (m − j + 1) p_(j)), m the number of finite p-values. NaN stays NaN
// and does not count in m.
std::vector<double> holmAdjust(const std::vector<double>& p);

}  // namespace ankle::stats
