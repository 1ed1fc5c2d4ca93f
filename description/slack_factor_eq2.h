// Eq. (2) of the paper as a factor of the rest length: (100 + m/2 − rand·m)/100 for rand in
// [0, 1), so the factor lies in (1 − m/200, 1 + m/200]. The study's reference slack lengths
// and its random approaches both use it.
#pragma once

namespace ankle {

inline double slackFactorEq2(double m, double rand01) { return (100.0 + m / 2.0 - rand01 * m) / 100.0; }

}  // namespace ankle
