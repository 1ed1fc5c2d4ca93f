// reference_strain: l_slack = l0 / (1 + strain), per ligament where a <strain> child says.
#include <gtest/gtest.h>

#include "description/approaches/reference_strain_approach.h"

namespace ankle {
namespace {

TEST(ReferenceStrainApproach, RestLengthOverOnePlusTheStrainPerLigament) {
    const ReferenceStrainApproach kind;
    ApproachDescription a;
    a.name = "literature";
    a.kind = "reference_strain";
    a.parameters.set("reference_strain", 0.02);
    a.ligament_values = {{"B", 1, 0.05, 7}, {"C", 2, -0.01, 8}};
    const std::vector<double> l0 = {10, 20, 30};
    const std::function<double()> uniform01 = [] { return 0.5; };
    std::vector<std::vector<double>> out;
    kind.slackLengths(a, {l0, 5, uniform01}, out);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_EQ(out[0][0], 10 / 1.02);
    EXPECT_EQ(out[0][1], 20 / 1.05);
    EXPECT_EQ(out[0][2], 30 / 0.99);  // a negative strain: the ligament is slack at rest
    // The strain the ligament has at l0 is the one asked for.
    EXPECT_NEAR((l0[1] - out[0][1]) / out[0][1], 0.05, 1e-15);
}

TEST(ReferenceStrainApproach, StrainsAboveMinusOne) {
    const ReferenceStrainApproach kind;
    for (const ParameterSpec* p : {kind.spec().find("reference_strain"), kind.ligamentValue()}) {
        ASSERT_NE(p, nullptr);
        EXPECT_FALSE(p->inRange(-1));
        EXPECT_FALSE(p->inRange(-1.5));
        EXPECT_TRUE(p->inRange(-0.999));
        EXPECT_TRUE(p->inRange(0.3));
    }
    EXPECT_EQ(kind.ligamentValue()->name, "strain");
}

}  // namespace
}  // namespace ankle
