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

}  // namespace ankle
