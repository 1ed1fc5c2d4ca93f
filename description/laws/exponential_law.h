// Eq. (1) of the paper: F = A(exp(B(l − l_s)/l_s) − 1) for l > l_s, else 0.
#pragma once

#include "description/laws/law_value.h"
#include "description/parameter_spec.h"
#include "description/parameter_values.h"

namespace ankle {

struct ExponentialLaw {
    double A_N = 0;
    double B = 0;

    static const KindSpec& spec();
    ExponentialLaw() = default;
    explicit ExponentialLaw(const ParameterValues& p) : A_N(p.at("A")), B(p.at("B")) {}
    LawValue at(double length_mm, double slack_mm) const;
};

}  // namespace ankle
