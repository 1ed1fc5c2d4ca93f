// The models and checks the tree zone's and the tree rest's tests share.
#pragma once

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "model/tree_zone.h"

namespace ankle::test {

// A slider on a planar joint, its rotation held, with a sphere of radius 1 mm at its
// origin between four planes of the fixed body: x = 4 and 16, y = -3 and 3 (normals
// inward), and one long slack tether. The sphere touches no plane exactly where its
// centre is in [5, 15] × [-2, 2]: the neutral zone is that box, whose nearest point to
// the reference (the origin) is (5, 0).
inline const char* const kBoxModel = R"(<?xml version="1.0"?>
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

// The zone's range of the coordinate named as MultibodySystem::coordinateColumns() names it.
inline const ZoneRange& rangeOf(const TreeZone& zone, const std::string& name) {
    for (const ZoneRange& r : zone.ranges)
        if (r.name == name) return r;
    throw std::runtime_error("no range " + name);
}

// The zone is kBoxModel's box, [5, 15] × [-2, 2] mm, in the coordinates named
// `joint` + "x_mm" and + "y_mm" ("" for the box's own model, "slide." where it is carried).
inline void expectTheBox(const TreeZone& zone, const std::string& joint = "") {
    EXPECT_NEAR(rangeOf(zone, joint + "x_mm").lo, 5, 1e-6);
    EXPECT_NEAR(rangeOf(zone, joint + "x_mm").hi, 15, 1e-6);
    EXPECT_NEAR(rangeOf(zone, joint + "y_mm").lo, -2, 1e-6);
    EXPECT_NEAR(rangeOf(zone, joint + "y_mm").hi, 2, 1e-6);
}

}  // namespace ankle::test
