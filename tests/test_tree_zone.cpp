// The neutral zone of a tree of bodies (model/tree_zone.h): phase I's answer from starts
// near and far outside Z.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "model/tree_zone.h"
#include "xml/model_reader.h"

namespace ankle {
namespace {

// A slider on a planar joint, its rotation held, whose sphere (radius 1 mm, at its origin)
// touches none of four planes of the fixed body (x = 4 and 16, y = -3 and 3) exactly where
// its centre is in [5, 15] × [-2, 2], and one long slack tether: that box is the zone.
const char* const kBoxModel = R"(<?xml version="1.0"?>
<ankle_model name="box" version="1">
  <units length="mm" force="N" moment="N*m" modulus="MPa"/>
  <bodies>
    <body name="ground" fixed="true"/>
    <body name="slider"/>
  </bodies>
  <joint name="slide" type="planar" parent="ground" child="slider"/>
  <ligaments>
    <ligament name="tether" A="10" B="40" slack_length="200">
      <origin body="ground" x="0" y="100" z="0"/>
      <insertion body="slider" x="0" y="0" z="0"/>
    </ligament>
  </ligaments>
  <contacts>
    <contact name="left">
      <convex body="slider" x="0" y="0" z="0" radius="1" E="30" nu="0.4"/>
      <plane body="ground" x="4" y="0" z="0" normal_x="1" normal_y="0" normal_z="0" E="30" nu="0.4"/>
    </contact>
    <contact name="right">
      <convex body="slider" x="0" y="0" z="0" radius="1" E="30" nu="0.4"/>
      <plane body="ground" x="16" y="0" z="0" normal_x="-1" normal_y="0" normal_z="0" E="30" nu="0.4"/>
    </contact>
    <contact name="bottom">
      <convex body="slider" x="0" y="0" z="0" radius="1" E="30" nu="0.4"/>
      <plane body="ground" x="0" y="-3" z="0" normal_x="0" normal_y="1" normal_z="0" E="30" nu="0.4"/>
    </contact>
    <contact name="top">
      <convex body="slider" x="0" y="0" z="0" radius="1" E="30" nu="0.4"/>
      <plane body="ground" x="0" y="3" z="0" normal_x="0" normal_y="-1" normal_z="0" E="30" nu="0.4"/>
    </contact>
  </contacts>
  <load body="slider" force_min="-10" force_max="10" steps="5" axis_x="0" axis_y="1" axis_z="0">
    <hold coordinate="theta" value="0"/>
  </load>
</ankle_model>
)";

const ZoneRange& rangeOf(const TreeZone& z, const std::string& name) {
    for (const ZoneRange& r : z.ranges)
        if (r.name == name) return r;
    throw std::runtime_error("no range " + name);
}

TEST(TreeZone, PhaseOneFindsTheBoxFromNearAndFarOutsideIt) {
    const ModelDescription model = readModelString(kBoxModel, "box");
    const MultibodySystem system(model);
    // (x, y) [mm]: on the box's edge, millimetres off, and a metre off.
    for (const auto& [x, y] : {std::pair{0.0, 0.0}, {30.0, -8.0}, {1000.0, 0.0}, {10.0, -500.0}}) {
        Eigen::VectorXd from = system.start();
        from[1] = x;
        from[2] = y;
        const TreeZone z = treeNeutralZone(system, system.start(), from);
        ASSERT_TRUE(z.exists) << "from (" << x << ", " << y << ")";
        EXPECT_NEAR(rangeOf(z, "x_mm").lo, 5, 1e-6);
        EXPECT_NEAR(rangeOf(z, "x_mm").hi, 15, 1e-6);
        EXPECT_NEAR(rangeOf(z, "y_mm").lo, -2, 1e-6);
        EXPECT_NEAR(rangeOf(z, "y_mm").hi, 2, 1e-6);
    }
}

TEST(TreeZone, AStartInsideTheBoxNeedsNoPhaseOne) {
    const ModelDescription model = readModelString(kBoxModel, "box");
    const MultibodySystem system(model);
    Eigen::VectorXd inside = system.start();
    inside[1] = 7;
    inside[2] = 1;
    const TreeZone z = treeNeutralZone(system, inside, inside);
    ASSERT_TRUE(z.exists);
    EXPECT_EQ(z.rest, inside);  // the rest rule's reference, in Z
    EXPECT_NEAR(rangeOf(z, "x_mm").lo, 5, 1e-6);
    EXPECT_NEAR(rangeOf(z, "y_mm").hi, 2, 1e-6);
}

std::string fileText(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The Lachman knee's Z has no interior: its collaterals are taut at the reference and
// shortening them presses the condyles into the plateau. Phase I tells so by its duality
// bound (the minimax of the constraints is above zero) within a few centrings, not by
// running a centring into its 200-step cap.
TEST(TreeZone, TheKneesPhaseOneDecidesByItsBound) {
    const std::string path = std::string(ANKLE_SOURCE_DIR) + "/xml/knee_lachman.xml";
    const ModelDescription model = readModelString(fileText(path), path);
    const MultibodySystem system(model);
    const TreeZone z = treeNeutralZone(system, system.start(), system.start());
    EXPECT_FALSE(z.exists);
    EXPECT_LT(z.newton_steps, 50);
}

}  // namespace
}  // namespace ankle
