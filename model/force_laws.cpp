#include "model/force_laws.h"

#include <cmath>

namespace ankle {

HertzLaw HertzLaw::sphereSphere(bool ball_in_socket, double r1, double r2, double E1, double nu1, double E2,
                                double nu2) {
    // For a ball in a socket r1 is the concave radius, whose curvature counts negative.
    const double inv_R = ball_in_socket ? 1 / r2 - 1 / r1 : 1 / r1 + 1 / r2;
    const double E_star = 1 / ((1 - nu1 * nu1) / E1 + (1 - nu2 * nu2) / E2);
    HertzLaw law;
    law.ball_in_socket = ball_in_socket;
    law.gap_mm = ball_in_socket ? r1 - r2 : r1 + r2;
    law.modulus_N_sqrtmm = 4.0 / 3.0 * E_star * std::sqrt(1 / inv_R);
    return law;
}

double HertzLaw::penetration(double d) const { return ball_in_socket ? d - gap_mm : gap_mm - d; }

LawValue HertzLaw::at(double d) const {
    const double delta = penetration(d);
    if (!(delta > 0)) return {};
    const double root = std::sqrt(delta);
    const double force = modulus_N_sqrtmm * delta * root;
    const double dforce_ddelta = 1.5 * modulus_N_sqrtmm * root;
    LawValue v;
    // A socket pulls the ball's centre back; two convex spheres push apart.
    v.tension_N = ball_in_socket ? force : -force;
    v.stiffness_N_mm = dforce_ddelta;  // dT/dd has the same sign in both cases
    v.energy_Nmm = 0.4 * force * delta;
    return v;
}

}  // namespace ankle
