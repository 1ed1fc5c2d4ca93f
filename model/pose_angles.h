// The moving segment's orientation as clinical angles: a body-fixed z–x–y sequence,
// R = Rz(flexion) · Rx(inversion) · Ry(internal rotation), in degrees. For a planar joint
// only flexion is non-zero.
#pragma once

#include <cmath>

#include "model/joint_forces.h"

namespace ankle {

struct JointAngles {
    double flexion_deg = 0;            // about z (the planar model's θ)
    double inversion_deg = 0;          // about the rotated x
    double internal_rotation_deg = 0;  // about the twice-rotated y
};

// Each angle alone, for a caller that needs one (the neutral zone's barrier objective).
inline double flexionDeg(const Eigen::Matrix3d& R) { return 180.0 / M_PI * std::atan2(-R(0, 1), R(1, 1)); }
inline double inversionDeg(const Eigen::Matrix3d& R) {
    return 180.0 / M_PI * std::asin(std::max(-1.0, std::min(1.0, R(2, 1))));
}
inline double internalRotationDeg(const Eigen::Matrix3d& R) { return 180.0 / M_PI * std::atan2(-R(2, 0), R(2, 2)); }

inline JointAngles jointAngles(const Pose& pose) {
    JointAngles a;
    a.flexion_deg = flexionDeg(pose.R);
    a.inversion_deg = inversionDeg(pose.R);
    a.internal_rotation_deg = internalRotationDeg(pose.R);
    return a;
}

}  // namespace ankle
