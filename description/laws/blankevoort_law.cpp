#include "description/laws/blankevoort_law.h"

namespace ankle {

const KindSpec& BlankevoortLaw::spec() {
    static const KindSpec s{
        "blankevoort",
        "Blankevoort et al. (1991), OpenSim's Blankevoort1991Ligament without damping: F = k ε²/(2 ε_t) for "
        "0 < ε ≤ ε_t, k (ε − ε_t/2) beyond, else 0",
        {
            {"stiffness", "N", kRequired, 0, kUnbounded, true, false, true,
             "k: force per unit strain in the linear region"},
            {"transition_strain", "-", 0.06, 0, kUnbounded, true, false, false,
             "ε_t: the strain where the quadratic toe region ends"},
        }};
    return s;
}

LawValue BlankevoortLaw::at(double l, double slack_mm) const {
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
