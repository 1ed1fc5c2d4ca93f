// The contact law against its closed form, and its energy against its force.
#include <gtest/gtest.h>

#include <cmath>

#include "model/force_laws.h"

namespace ankle {
namespace {

TEST(HertzLaw, BallInSocketClosedForm) {
    // R_concave = 22, R_convex = 21, E = 30 MPa, ν = 0.4 on both surfaces.
    const HertzLaw law = HertzLaw::sphereSphere(true, 22, 21, 30, 0.4, 30, 0.4);
    const double E_star = 1 / (2 * (1 - 0.16) / 30);  // 17.857 MPa
    const double R_star = 1 / (1.0 / 21 - 1.0 / 22);  // 462 mm
    EXPECT_NEAR(R_star, 462, 1e-9);
    EXPECT_NEAR(law.gap_mm, 1, 1e-15);
    EXPECT_EQ(law.at(0.99).tension_N, 0);
    EXPECT_EQ(law.at(1.0).tension_N, 0);
    const double delta = 0.05;
    const LawValue v = law.at(1 + delta);
    EXPECT_NEAR(v.tension_N, 4.0 / 3.0 * E_star * std::sqrt(R_star) * std::pow(delta, 1.5), 1e-9);
    EXPECT_NEAR(v.energy_Nmm, 8.0 / 15.0 * E_star * std::sqrt(R_star) * std::pow(delta, 2.5), 1e-10);
    EXPECT_GT(v.tension_N, 0) << "a socket pulls the ball's centre back";
}

TEST(HertzLaw, ConvexSpheresPushApart) {
    const HertzLaw law = HertzLaw::sphereSphere(false, 10, 5, 20, 0.3, 40, 0.45);
    const double E_star = 1 / ((1 - 0.09) / 20 + (1 - 0.2025) / 40);
    const double R_star = 1 / (1.0 / 10 + 1.0 / 5);
    EXPECT_NEAR(law.gap_mm, 15, 1e-15);
    EXPECT_EQ(law.at(15.0).tension_N, 0);
    const LawValue v = law.at(14.9);
    EXPECT_NEAR(v.tension_N, -4.0 / 3.0 * E_star * std::sqrt(R_star) * std::pow(0.1, 1.5), 1e-10);
    EXPECT_NEAR(law.penetration(14.9), 0.1, 1e-12);
}

TEST(HertzLaw, EnergyDerivativeIsTheForce) {
    for (bool socket : {true, false}) {
        const HertzLaw law = HertzLaw::sphereSphere(socket, 22, 21, 30, 0.4, 25, 0.3);
        const double d = socket ? 1.03 : 42.9;
        const double h = 1e-7;
        // E(d): the force on the moving point is −dE/dd along the centre line, i.e. T = dE/dd.
        const double dE = (law.at(d + h).energy_Nmm - law.at(d - h).energy_Nmm) / (2 * h);
        EXPECT_NEAR(dE, law.at(d).tension_N, 1e-6 * std::abs(law.at(d).tension_N));
        const double dT = (law.at(d + h).tension_N - law.at(d - h).tension_N) / (2 * h);
        EXPECT_NEAR(dT, law.at(d).stiffness_N_mm, 1e-5 * law.at(d).stiffness_N_mm);
    }
}

}  // namespace
}  // namespace ankle
