// The coordinates a neutral zone's ranges (and a two-body study's rest locations) are
// reported in: the joint type's own (description/joint_types.h), in the order the outputs
// give them: theta, x and y, then those the type reports beyond them (a free joint's
// inversion, internal rotation and z).
#pragma once

#include <string>
#include <vector>

#include "description/joint_types.h"
#include "model/joint_forces.h"

namespace ankle {

// The coordinates, in order, their names (`theta_deg`) and their values at a pose.
std::vector<CoordinateSpec> zoneCoordinateSpecs(JointType type);
std::vector<std::string> zoneCoordinateNames(JointType type);
std::vector<double> zoneCoordinates(const Pose& pose, JointType type);
double zoneCoordinate(const Pose& pose, const CoordinateSpec& coordinate);  // one of them

}  // namespace ankle
