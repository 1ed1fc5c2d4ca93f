// Scalar force laws of the two element kinds, in mm and N.
// Each law gives the tension T(l) along the line between its two points (T > 0 pulls
// the points together), its derivative, and the stored energy.
#pragma once

namespace ankle {

struct LawValue {
    double tension_N = 0;      // T > 0 attracts the two points
    double stiffness_N_mm = 0; // dT/dl
    double energy_Nmm = 0;     // stored elastic energy [N·mm]
};

// Eq. (1): F = A(exp(B(l − l_s)/l_s) − 1) for l > l_s, else 0.
struct CableLaw {
    double A_N;
    double B;
    double slack_mm;
    LawValue at(double length_mm) const;
};

// Hertz contact of two spheres, written in the distance d between their centres.
// Ball in a socket: δ = d − (R_concave − R_convex), and the force pulls the centres together.
// Two convex spheres: δ = R1 + R2 − d, and the force pushes them apart.
// F = (4/3) E* √R* δ^{3/2} for δ > 0; energy (8/15) E* √R* δ^{5/2}.
struct HertzLaw {
    bool ball_in_socket;
    double gap_mm;             // the centre distance at which δ = 0
    double modulus_N_sqrtmm;   // k = (4/3) E* √R*

    static HertzLaw sphereSphere(bool ball_in_socket, double r_first_mm, double r_second_mm,
                                 double E1_MPa, double nu1, double E2_MPa, double nu2);
    double penetration(double distance_mm) const;
    LawValue at(double distance_mm) const;
};

}  // namespace ankle
