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
    LawValue at(double length_mm, double slack_mm) const;  // inline: on the statics' hot path
};

inline LawValue BlankevoortLaw::at(double l, double slack_mm) const {
    const double strain = l / slack_mm - 1;
    if (!(strain > 0)) return {};
    const double k = stiffness_N, et = transition_strain;
    LawValue v;
    // The energy is l_slack ∫ F dε; both pieces meet with equal F and dF/dε at ε_t.
    if (strain <= et) {
        v.tension_N = k * strain * strain / (2 * et);
        v.stiffness_N_mm = k * strain / (et * slack_mm);
        v.energy_Nmm = slack_mm * k * strain * strain * strain / (6 * et);
    } else {
        v.tension_N = k * (strain - et / 2);
        v.stiffness_N_mm = k / slack_mm;
        v.energy_Nmm = slack_mm * k * (et * et / 6 + (strain * strain - et * et) / 2 - et * (strain - et) / 2);
    }
    return v;
}

}  // namespace ankle
