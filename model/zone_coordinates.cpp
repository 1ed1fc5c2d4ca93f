#include "model/zone_coordinates.h"

#include "model/pose_angles.h"

namespace ankle {
namespace {

std::string reportedName(const CoordinateSpec& c) { return c.name + "_" + c.unit(); }

// A rotation by its angle of the z–x–y sequence, a translation along its axis of the
// fixed frame.
double valueAt(const Pose& pose, const CoordinateSpec& c) {
    if (!c.rotation) return pose.p_mm[c.axis];
    switch (c.axis) {
        case 0: return inversionDeg(pose.R);
        case 1: return internalRotationDeg(pose.R);
        default: return flexionDeg(pose.R);
    }
}

}  // namespace

std::vector<CoordinateSpec> zoneCoordinateSpecs(JointType type) {
    const JointTypeSpec& spec = jointTypeSpec(type);
    std::vector<std::string> order = {"theta_deg", "x_mm", "y_mm"};
    order.insert(order.end(), spec.extra_reported.begin(), spec.extra_reported.end());
    std::vector<CoordinateSpec> out;
    for (const std::string& name : order)
        for (const CoordinateSpec& c : spec.coordinates)
            if (reportedName(c) == name) out.push_back(c);
    return out;
}

std::vector<std::string> zoneCoordinateNames(JointType type) {
    std::vector<std::string> out;
    for (const CoordinateSpec& c : zoneCoordinateSpecs(type)) out.push_back(reportedName(c));
    return out;
}

std::vector<double> zoneCoordinates(const Pose& pose, JointType type) {
    std::vector<double> out;
    for (const CoordinateSpec& c : zoneCoordinateSpecs(type)) out.push_back(valueAt(pose, c));
    return out;
}

double zoneCoordinate(const Pose& pose, const CoordinateSpec& coordinate) { return valueAt(pose, coordinate); }

}  // namespace ankle
