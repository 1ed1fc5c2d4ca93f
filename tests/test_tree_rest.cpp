// The rest of a tree of bodies (model/tree_rest.h, model/tree_zone.h): a neutral zone
// that is a known box gives its ranges, the response's range and the rest rule's pose in
// closed form, the sweep starts each chain from the zone's end in its load's direction
// (the closed-form contact there), a rotation's zone gives its angle's range, an
// unloaded reference is certified where it is, the rest rule on a zone that is not convex
// takes the nearest of its local minima, a subtree nothing loads takes the rest rule in its
// own coordinates, the strain-free knee solves at every load step, and the rest does
// not depend on where its solvers start.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "model/force_laws.h"
#include "model/multibody_statics.h"
#include "model/tree_rest.h"
#include "support/replaced.h"
#include "tests/support/tree_zone_models.h"
#include "xml/model_reader.h"

namespace ankle {
namespace {

using test::expectTheBox;
using test::kBoxModel;
using test::rangeOf;
using test::replaced;

// A wheel on a planar joint, its translations held, with a ligament of slack length 92 mm
// from the fixed point (100, 0) to the wheel's point (10, 0). Its length is
// √(100² + 10² − 2·100·10 cos θ): the neutral zone is |θ| ≤ acos((100² + 10² − 92²)/2000),
// and the reference (θ = 0) is in it.
const char* const kWheelModel = R"(<?xml version="1.0"?>
<ankle_model name="wheel" version="1">
  <units length="mm" force="N" moment="N*m" modulus="MPa"/>
  <bodies>
    <body name="ground" fixed="true"/>
    <body name="wheel"/>
  </bodies>
  <joint name="turn" type="planar" parent="ground" child="wheel"/>
  <ligaments>
    <ligament name="spoke" A="10" B="40" slack_length="92">
      <origin body="ground" x="100" y="0" z="0"/>
      <insertion body="wheel" x="10" y="0" z="0"/>
    </ligament>
  </ligaments>
  <load body="wheel" moment_min="-1" moment_max="1" steps="5">
    <hold coordinate="x" value="0"/>
    <hold coordinate="y" value="0"/>
  </load>
</ankle_model>
)";

std::string fileText(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The Lachman knee with every bundle's reference strain 0: slack at the reference pose,
// most of them taut once the flexion is held at 25 degrees.
ModelDescription strainFreeKnee() {
    const std::string xml = fileText(std::string(ANKLE_SOURCE_DIR) + "/xml/knee_lachman.xml");
    const std::string zero =
        std::regex_replace(xml, std::regex("reference_strain=\"[-0-9.]+\""), "reference_strain=\"0\"");
    EXPECT_NE(zero, xml);
    return readModelString(zero, "knee_lachman.xml, every reference_strain 0");
}

TEST(TreeRest, BoxZoneRangesAndTheRestRuleAreTheClosedForm) {
    const ModelDescription model = readModelString(kBoxModel, "box");
    const MultibodySystem system(model);
    const TreeRest rest = solveTreeRest(system, model.solver, system.start(), system.start());
    ASSERT_TRUE(rest.equilibrium.solved);
    ASSERT_TRUE(rest.zone.exists);
    ASSERT_TRUE(rest.zone.bounded);
    expectTheBox(rest.zone);
    // The held rotation keeps its value.
    EXPECT_EQ(rangeOf(rest.zone, "theta_deg").lo, 0);
    EXPECT_EQ(rangeOf(rest.zone, "theta_deg").hi, 0);
    // The rest rule: the box's point nearest the reference, where nothing is loaded.
    const Eigen::VectorXd& q = rest.equilibrium.q;
    EXPECT_NEAR(system.coordinateValue(q, 1), 5, 1e-6);
    EXPECT_NEAR(system.coordinateValue(q, 2), 0, 1e-6);
    EXPECT_EQ(system.coordinateValue(q, 0), 0);
    EXPECT_LT(rest.equilibrium.residual, 1e-8);
}

TEST(TreeRest, TheBoxResponseRangeIsItsYRange) {
    // The response is the slider's displacement along the force, y: over the box, [-2, 2],
    // and 0 at the rest (5, 0).
    const ModelDescription model = readModelString(kBoxModel, "box");
    const MultibodySystem system(model);
    const TreeRest rest = solveTreeRest(system, model.solver, system.start(), system.start());
    ASSERT_TRUE(rest.zone.exists);
    const TreeResponseRange& r = rest.zone.response;
    ASSERT_TRUE(r.found);
    EXPECT_NEAR(r.rest, 0, 1e-6);
    EXPECT_NEAR(r.lo, -2, 1e-6);
    EXPECT_NEAR(r.hi, 2, 1e-6);
    // Its ends are in the zone, at those y.
    EXPECT_NEAR(system.coordinateValue(r.lo_q, 2), -2, 1e-6);
    EXPECT_NEAR(system.coordinateValue(r.hi_q, 2), 2, 1e-6);
    EXPECT_LE(treeZoneMaxLimit(system, r.lo_q), 0);
    EXPECT_LE(treeZoneMaxLimit(system, r.hi_q), 0);
}

TEST(TreeRest, TheBoxSweepStartsEachChainFromTheZoneEndInItsDirection) {
    // Any force along ±y carries the slider to the box's side y = ±2, where the sphere
    // presses into the plane y = ±3 by Hertz's δ = (F/k)^{2/3}: the response from the
    // rest (y = 0) is ±(2 + δ). From the rest itself, Newton meets no stiffness before the
    // contact and its steps overshoot it.
    const ModelDescription model = readModelString(kBoxModel, "box");
    const MultibodySystem system(model);
    const TreeSweep sweep = solveTreeSweep(system, model.load, model.solver);
    ASSERT_TRUE(sweep.rest.solved);
    const double k = HertzLaw::spherePlane(1, 30, 0.4, 30, 0.4).modulus_N_sqrtmm;
    Configuration rest, at;
    system.configure(sweep.rest.q, rest);
    ASSERT_EQ(sweep.points.size(), 5u);
    for (const TreeSweepPoint& p : sweep.points) {
        ASSERT_TRUE(p.equilibrium.solved) << "F = " << p.sweep << " N: " << reasonName(p.equilibrium.reason);
        system.configure(p.equilibrium.q, at);
        const double F = std::abs(p.sweep);
        const double expected = p.sweep == 0 ? 0 : std::copysign(2 + std::pow(F / k, 2.0 / 3.0), p.sweep);
        EXPECT_NEAR(system.response(at) - system.response(rest), expected, 1e-6) << "F = " << p.sweep << " N";
    }
}

TEST(TreeRest, TheWheelResponseRangeIsItsAngleRange) {
    const ModelDescription model = readModelString(kWheelModel, "wheel");
    const MultibodySystem system(model);
    const TreeRest rest = solveTreeRest(system, model.solver, system.start(), system.start());
    ASSERT_TRUE(rest.zone.exists);
    const TreeResponseRange& r = rest.zone.response;
    ASSERT_TRUE(r.found);
    const double end_deg = 180 / M_PI * std::acos((100.0 * 100 + 10 * 10 - 92 * 92) / 2000);
    EXPECT_EQ(r.rest, 0);  // the reference is in the zone: it is the rest
    EXPECT_NEAR(r.lo, -end_deg, 1e-5);
    EXPECT_NEAR(r.hi, end_deg, 1e-5);
    EXPECT_NEAR(rangeOf(rest.zone, "theta_deg").lo, -end_deg, 1e-5);
    EXPECT_NEAR(rangeOf(rest.zone, "theta_deg").hi, end_deg, 1e-5);
}

TEST(TreeRest, AnUnloadedReferenceIsCertifiedWhereItIs) {
    // The reference inside the box: it is the rest, exactly, with nothing loaded.
    const ModelDescription model = readModelString(kBoxModel, "box");
    const MultibodySystem system(model);
    Eigen::VectorXd inside = system.start();
    inside[1] = 7;
    inside[2] = 1;
    const TreeRest rest = solveTreeRest(system, model.solver, inside, system.start());
    ASSERT_TRUE(rest.equilibrium.solved);
    EXPECT_EQ(rest.equilibrium.q, inside);
    EXPECT_EQ(rest.equilibrium.residual, 0);
    EXPECT_EQ(rest.equilibrium.min_eigenvalue, 0);
}

TEST(TreeRest, TheBoxRestIsTheSameFromAnyStart) {
    const ModelDescription model = readModelString(kBoxModel, "box");
    const MultibodySystem system(model);
    Eigen::VectorXd from = system.start();
    from[1] = 30;
    from[2] = -8;
    const TreeRest a = solveTreeRest(system, model.solver, system.start(), system.start());
    const TreeRest b = solveTreeRest(system, model.solver, system.start(), from);
    ASSERT_TRUE(a.equilibrium.solved && b.equilibrium.solved);
    EXPECT_LT((a.equilibrium.q - b.equilibrium.q).cwiseAbs().maxCoeff(), 1e-6);
}

// The box of kBoxModel carried by a body of its own: the carrier, its joint held, hangs
// from a prestrained ligament, so that no configuration leaves every element slack and
// the model as a whole has no neutral zone. Nothing loads the slider in its box, though:
// the slider's zone is the box, in the carrier's frame, which is the fixed one.
std::string carriedBox() {
    std::string xml = replaced(kBoxModel, "<body name=\"slider\"/>", "<body name=\"carrier\"/><body name=\"slider\"/>");
    xml = replaced(xml, "<joint name=\"slide\" type=\"planar\" parent=\"ground\" child=\"slider\"/>",
                   "<joint name=\"hang\" type=\"planar\" parent=\"ground\" child=\"carrier\"/>"
                   "<joint name=\"slide\" type=\"planar\" parent=\"carrier\" child=\"slider\"/>");
    xml = replaced(xml, "<ligaments>",
                   "<ligaments><ligament name=\"hanger\" A=\"10\" B=\"40\" slack_length=\"90\">"
                   "<origin body=\"ground\" x=\"0\" y=\"100\" z=\"0\"/><insertion body=\"carrier\" x=\"0\" y=\"0\" "
                   "z=\"0\"/></ligament>");
    for (int wall = 0; wall < 4; ++wall) xml = replaced(xml, "<plane body=\"ground\"", "<plane body=\"carrier\"");
    return replaced(xml, "<hold coordinate=\"theta\" value=\"0\"/>",
                    "<hold coordinate=\"hang.theta\" value=\"0\"/><hold coordinate=\"hang.x\" value=\"0\"/>"
                    "<hold coordinate=\"hang.y\" value=\"0\"/><hold coordinate=\"slide.theta\" value=\"0\"/>");
}

// The rest rule in the unloaded slider's coordinates alone: the box's point nearest the
// reference, (5, 0), from a start outside the box and from one inside it, where Newton
// alone would stay (nothing is loaded there).
TEST(TreeRest, AnUnloadedSubtreeTakesTheRestRuleInItsCoordinates) {
    const ModelDescription model = readModelString(carriedBox(), "carried box");
    const MultibodySystem system(model);
    Eigen::VectorXd inside = system.start();
    inside[4] = 9;
    inside[5] = 1;
    for (const Eigen::VectorXd& from : {system.start(), inside}) {
        const TreeRest rest = solveTreeRest(system, model.solver, system.start(), from);
        ASSERT_TRUE(rest.equilibrium.solved);
        ASSERT_TRUE(rest.zone.exists);
        expectTheBox(rest.zone, "slide.");
        EXPECT_EQ(rangeOf(rest.zone, "hang.x_mm").lo, rangeOf(rest.zone, "hang.x_mm").hi);
        const Eigen::VectorXd& q = rest.equilibrium.q;
        EXPECT_NEAR(system.coordinateValue(q, 4), 5, 1e-6) << "from " << from.transpose();
        EXPECT_NEAR(system.coordinateValue(q, 5), 0, 1e-6) << "from " << from.transpose();
        EXPECT_LT(rest.equilibrium.residual, 1e-8);
    }
}

// kBoxModel with a fixed sphere of radius 2.5 mm at (7, -1.5) that the slider's sphere
// (radius 1) must clear: the zone is the box less a disk of radius 3.5 about it, which is
// not convex. Of the box's left side (x = 5) the disk leaves y ≥ -1.5 + √(3.5² − 2²)
// free, and the configuration nearest the reference (the origin) is there, at its end;
// the distance has other local minima, along the disk's arc and the box's sides.
std::string notchedBox() {
    std::string xml = kBoxModel;
    const std::string contacts = "<contacts>";
    xml.insert(xml.find(contacts) + contacts.size(), R"(
    <contact name="notch">
      <convex body="slider" x="0" y="0" z="0" radius="1" E="30" nu="0.4"/>
      <convex body="ground" x="7" y="-1.5" z="0" radius="2.5" E="30" nu="0.4"/>
    </contact>)");
    return xml;
}

// From the interior point phase I finds, the distance's path ends elsewhere; from one of
// the coordinates' ends it ends at the rest.
TEST(TreeRest, TheRestRuleTakesTheNearestOfTheLocalMinima) {
    const ModelDescription model = readModelString(notchedBox(), "notched box");
    const MultibodySystem system(model);
    const TreeRest rest = solveTreeRest(system, model.solver, system.start(), system.start());
    ASSERT_TRUE(rest.equilibrium.solved);
    ASSERT_TRUE(rest.zone.exists);
    EXPECT_NEAR(system.coordinateValue(rest.equilibrium.q, 1), 5, 1e-5);
    EXPECT_NEAR(system.coordinateValue(rest.equilibrium.q, 2), -1.5 + std::sqrt(3.5 * 3.5 - 4), 1e-5);
}

TEST(TreeRest, TheStrainFreeKneeSolvesAtEveryStep) {
    const ModelDescription model = strainFreeKnee();
    const MultibodySystem system(model);
    const TreeSweep sweep = solveTreeSweep(system, model.load, model.solver);
    ASSERT_TRUE(sweep.rest.solved) << reasonName(sweep.rest.reason) << ": " << sweep.rest.detail;
    EXPECT_LT(sweep.rest.residual, model.solver.tolerance);
    EXPECT_GE(sweep.rest.min_eigenvalue, 0);
    for (const TreeSweepPoint& p : sweep.points)
        EXPECT_TRUE(p.equilibrium.solved) << "F = " << p.sweep << " N: " << reasonName(p.equilibrium.reason);
    // The flexion stays held.
    EXPECT_DOUBLE_EQ(system.coordinateValue(sweep.rest.q, 0), -25);
}

TEST(TreeRest, TheStrainFreeKneeRestIsTheSameFromAnyStart) {
    const ModelDescription model = strainFreeKnee();
    const MultibodySystem system(model);
    // The tibia started 2 mm anterior, 1 mm distal and turned 5 degrees internally.
    Eigen::VectorXd from = system.start();
    from[2] += 5 * M_PI / 180;
    from[3] += 2;
    from[4] -= 1;
    const TreeRest a = solveTreeRest(system, model.solver, system.start(), system.start());
    const TreeRest b = solveTreeRest(system, model.solver, system.start(), from);
    ASSERT_TRUE(a.equilibrium.solved);
    ASSERT_TRUE(b.equilibrium.solved);
    EXPECT_FALSE(a.zone.exists);
    EXPECT_LT((a.equilibrium.q - b.equilibrium.q).cwiseAbs().maxCoeff(), 1e-6);
}

}  // namespace
}  // namespace ankle
