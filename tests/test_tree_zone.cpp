// The neutral zone of a tree of bodies (model/tree_zone.h): phase I's answer from starts
// near and far outside Z.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "model/tree_zone.h"
#include "tests/support/tree_zone_models.h"
#include "xml/model_reader.h"

namespace ankle {
namespace {

using test::expectTheBox;
using test::kBoxModel;
using test::rangeOf;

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
        expectTheBox(z);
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

// The Lachman knee's Z has no interior: its collaterals are taut at the reference and
// shortening them presses the condyles into the plateau. Phase I tells so by its duality
// bound (the minimax of the constraints is above zero) within a few centrings, not by
// running a centring into its 200-step cap.
TEST(TreeZone, TheKneesPhaseOneDecidesByItsBound) {
    const std::string path = std::string(ANKLE_SOURCE_DIR) + "/xml/knee_lachman.xml";
    const ModelDescription model = readModelFile(path);
    const MultibodySystem system(model);
    const TreeZone z = treeNeutralZone(system, system.start(), system.start());
    EXPECT_FALSE(z.exists);
    EXPECT_LT(z.newton_steps, 50);
}

}  // namespace
}  // namespace ankle
