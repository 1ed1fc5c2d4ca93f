// The coordinates a zone and a rest location are reported in (model/zone_coordinates.h):
// the joint type's own, from its description, in the reported order.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "model/zone_coordinates.h"

namespace ankle {
namespace {

TEST(ZoneCoordinates, APlanarJointHasThreeAFreeJointSix) {
    EXPECT_EQ(zoneCoordinateNames(JointType::Planar), (std::vector<std::string>{"theta_deg", "x_mm", "y_mm"}));
    EXPECT_EQ(
        zoneCoordinateNames(JointType::Free),
        (std::vector<std::string>{"theta_deg", "x_mm", "y_mm", "inversion_deg", "internal_rotation_deg", "z_mm"}));
    EXPECT_EQ(zoneCoordinates(Pose{}, JointType::Planar).size(), 3u);
    EXPECT_EQ(zoneCoordinates(Pose{}, JointType::Free).size(), 6u);
}

// They follow from the joint type's description: theta, x and y, then what it reports
// beyond them, each one of its own coordinates.
TEST(ZoneCoordinates, AreTheJointTypesReportedCoordinates) {
    for (const JointTypeSpec& type : jointTypes()) {
        std::vector<std::string> expected;
        for (const CoordinateSpec& c : type.coordinates)
            if (c.name == "theta" || c.name == "x" || c.name == "y") expected.push_back(c.name + "_" + c.unit());
        for (const std::string& e : type.extra_reported) expected.push_back(e);
        std::sort(expected.begin(), expected.end());
        std::vector<std::string> got = zoneCoordinateNames(type.type);
        EXPECT_EQ(got.size(), expected.size()) << type.name;
        std::sort(got.begin(), got.end());
        EXPECT_EQ(got, expected) << type.name;
    }
    EXPECT_TRUE(zoneCoordinateNames(JointType::Weld).empty());
    EXPECT_EQ(zoneCoordinateNames(JointType::Pin), (std::vector<std::string>{"theta_deg"}));
}

TEST(ZoneCoordinates, EachValueIsItsCoordinateAtThePose) {
    Pose p;
    p.R = (Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitZ()) *
           Eigen::AngleAxisd(4 * M_PI / 180, Eigen::Vector3d::UnitX()) *
           Eigen::AngleAxisd(-3 * M_PI / 180, Eigen::Vector3d::UnitY()))
              .toRotationMatrix();
    p.p_mm = Eigen::Vector3d(1.5, -2.0, 0.25);
    const std::vector<double> c = zoneCoordinates(p, JointType::Free);
    EXPECT_NEAR(c[0], 10, 1e-12);
    EXPECT_EQ(c[1], 1.5);
    EXPECT_EQ(c[2], -2.0);
    EXPECT_NEAR(c[3], 4, 1e-12);
    EXPECT_NEAR(c[4], -3, 1e-12);
    EXPECT_EQ(c[5], 0.25);
    const std::vector<CoordinateSpec> specs = zoneCoordinateSpecs(JointType::Free);
    for (std::size_t k = 0; k < specs.size(); ++k) EXPECT_EQ(zoneCoordinate(p, specs[k]), c[k]) << k;
    // A planar joint's are the free joint's first three.
    const std::vector<double> planar = zoneCoordinates(p, JointType::Planar);
    EXPECT_EQ(planar, std::vector<double>(c.begin(), c.begin() + 3));
}

}  // namespace
}  // namespace ankle
