// The Blankevoort law against its closed form on both sides of ε = 0 and of ε = ε_t, and
// its energy and stiffness against its force by differences.
#include <gtest/gtest.h>

#include <cmath>

#include "description/ligament_laws.h"

namespace ankle {
namespace {

constexpr double kSlack_mm = 25.0;
constexpr double k_N = 400.0, kTransition = 0.06;

LawValue at(double strain) {
    const LigamentLaw law =
        makeLigamentLaw("blankevoort", ParameterValues{{"stiffness", k_N}, {"transition_strain", kTransition}});
    return lawAt(law, kSlack_mm * (1 + strain), kSlack_mm);
}

TEST(BlankevoortLaw, IsZeroWhenSlack) {
    for (double strain : {-0.2, -1e-9, 0.0}) {
        EXPECT_EQ(at(strain).tension_N, 0) << strain;
        EXPECT_EQ(at(strain).stiffness_N_mm, 0) << strain;
        EXPECT_EQ(at(strain).energy_Nmm, 0) << strain;
    }
}

TEST(BlankevoortLaw, IsQuadraticInTheToeRegionAndLinearBeyond) {
    for (double e : {1e-4, 0.02, 0.059, kTransition}) {
        EXPECT_NEAR(at(e).tension_N, k_N * e * e / (2 * kTransition), 1e-9) << e;
        EXPECT_NEAR(at(e).stiffness_N_mm, k_N * e / kTransition / kSlack_mm, 1e-9) << e;
        EXPECT_NEAR(at(e).energy_Nmm, kSlack_mm * k_N * e * e * e / (6 * kTransition), 1e-9) << e;
    }
    for (double e : {0.0601, 0.1, 0.3}) {
        EXPECT_NEAR(at(e).tension_N, k_N * (e - kTransition / 2), 1e-9) << e;
        EXPECT_NEAR(at(e).stiffness_N_mm, k_N / kSlack_mm, 1e-12) << e;
        const double toe = kTransition * kTransition / 6;
        const double linear = (e * e - kTransition * kTransition) / 2 - kTransition / 2 * (e - kTransition);
        EXPECT_NEAR(at(e).energy_Nmm, kSlack_mm * k_N * (toe + linear), 1e-9) << e;
    }
    // At ε_t both pieces give k ε_t/2 and the slope k.
    EXPECT_NEAR(at(kTransition).tension_N, k_N * kTransition / 2, 1e-12);
    EXPECT_NEAR(at(kTransition + 1e-12).tension_N, k_N * kTransition / 2, 1e-9);
}

TEST(BlankevoortLaw, EnergyAndStiffnessAreTheForcesIntegralAndDerivative) {
    const double h = 1e-6;  // [mm]
    for (double e : {-0.01, 1e-3, 0.03, 0.0599, 0.0601, 0.09, 0.2}) {
        const double l = kSlack_mm * (1 + e);
        const LigamentLaw law =
            makeLigamentLaw("blankevoort", ParameterValues{{"stiffness", k_N}, {"transition_strain", kTransition}});
        const LawValue v = lawAt(law, l, kSlack_mm), plus = lawAt(law, l + h, kSlack_mm),
                       minus = lawAt(law, l - h, kSlack_mm);
        EXPECT_NEAR((plus.energy_Nmm - minus.energy_Nmm) / (2 * h), v.tension_N, 1e-6 * (1 + v.tension_N)) << e;
        EXPECT_NEAR((plus.tension_N - minus.tension_N) / (2 * h), v.stiffness_N_mm, 1e-6 * (1 + v.stiffness_N_mm)) << e;
    }
}

TEST(BlankevoortLaw, TransitionStrainDefaultsToItsSpec) {
    const ParameterSpec* et = BlankevoortLaw::spec().find("transition_strain");
    ASSERT_NE(et, nullptr);
    EXPECT_EQ(et->default_value, 0.06);
    EXPECT_FALSE(et->perturbed);
    EXPECT_TRUE(BlankevoortLaw::spec().find("stiffness")->perturbed);
    const LigamentLaw law = makeLigamentLaw("blankevoort", ParameterValues{{"stiffness", k_N}});
    EXPECT_EQ(std::get<BlankevoortLaw>(law).transition_strain, 0.06);
}

}  // namespace
}  // namespace ankle
