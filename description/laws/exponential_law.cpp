#include "description/laws/exponential_law.h"

#include <cmath>

namespace ankle {

const KindSpec& ExponentialLaw::spec() {
    static const KindSpec s{"exponential",
                            "Eq. (1) of the paper: F = A (exp(B ε) − 1) for ε > 0, else 0 (the default law)",
                            {
                                {"A", "N", kRequired, 0, kUnbounded, true, false, true, "force scale"},
                                {"B", "-", kRequired, 0, kUnbounded, true, false, true, "exponent"},
                            }};
    return s;
}

LawValue ExponentialLaw::at(double l, double slack_mm) const {
    if (!(l > slack_mm)) return {};
    const double e = std::exp(B * (l - slack_mm) / slack_mm);
    LawValue v;
    v.tension_N = A_N * (e - 1);
    v.stiffness_N_mm = A_N * B / slack_mm * e;
    v.energy_Nmm = A_N * (slack_mm / B * (e - 1) - (l - slack_mm));
    return v;
}

}  // namespace ankle
