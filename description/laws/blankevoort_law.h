// Blankevoort et al. (1991), as OpenSim's Blankevoort1991Ligament without its damping:
// with ε = l/l_slack − 1, F = 0 for ε ≤ 0, k ε²/(2 ε_t) in the toe region 0 < ε ≤ ε_t,
// and k (ε − ε_t/2) beyond, where it is linear with slope k per unit strain.
#pragma once

#include "description/laws/law_value.h"
#include "description/parameter_spec.h"
#include "description/parameter_values.h"

namespace ankle {

struct BlankevoortLaw {
    double stiffness_N = 0;        // k
    double transition_strain = 0;  // ε_t

    static const KindSpec& spec();
    BlankevoortLaw() = default;
    explicit BlankevoortLaw(const ParameterValues& p)
        : stiffness_N(p.at("stiffness")), transition_strain(p.at("transition_strain")) {}
    LawValue at(double length_mm, double slack_mm) const;
};

}  // namespace ankle
