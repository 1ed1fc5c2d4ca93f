// slack_factor: l_slack = factor · l0, one variant, no random numbers, factor > 0.
#include <gtest/gtest.h>

#include "description/approaches/slack_factor_approach.h"

namespace ankle {
namespace {

ApproachDescription declared(double factor) {
    ApproachDescription a;
    a.name = "short";
    a.kind = "slack_factor";
    a.parameters.set("slack_factor", factor);
    return a;
}

TEST(SlackFactorApproach, FactorTimesTheRestLengthAndNoDraws) {
    const SlackFactorApproach kind;
    const std::vector<double> l0 = {10, 20.5, 33};
    int draws = 0;
    const std::function<double()> uniform01 = [&] { return ++draws, 0.5; };
    std::vector<std::vector<double>> out;
    kind.slackLengths(declared(0.97), {l0, 5, uniform01}, out);
    kind.slackLengths(declared(1), {l0, 5, uniform01}, out);
    ASSERT_EQ(out.size(), 2u);
    for (size_t i = 0; i < l0.size(); ++i) EXPECT_EQ(out[0][i], 0.97 * l0[i]);
    EXPECT_EQ(out[1], l0);  // strain-free is exactly l0
    EXPECT_EQ(draws, 0);
    EXPECT_EQ(kind.variantNames(declared(0.97)), std::vector<std::string>{"short"});
}

TEST(SlackFactorApproach, TheFactorMustBePositive) {
    const ParameterSpec* p = SlackFactorApproach().spec().find("slack_factor");
    ASSERT_NE(p, nullptr);
    EXPECT_TRUE(p->required());
    EXPECT_FALSE(p->inRange(0));
    EXPECT_FALSE(p->inRange(-0.5));
    EXPECT_TRUE(p->inRange(1e-9));
    EXPECT_TRUE(p->inRange(1.2));
}

}  // namespace
}  // namespace ankle
