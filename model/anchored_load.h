// The energy of a free joint for the minimising paths (Assembler, Ipopt).
//
// A constant moment M fixed in the tibia–fibula frame has no potential in 3D: its work
// M·δω is not an exact differential on the rotations (only about a fixed axis, as in a
// planar joint, is it −M·θ). So the minimising paths replace the external load by the
// conservative load anchored at the pose P0 = (R0, p0) they start from,
//
//     U(P) = −M·φ − F·(p − p0),   φ = log(R R0ᵀ), the rotation vector from P0,
//
// whose load on the moving segment is [J_l(φ)⁻ᵀ M; F]: the true load exactly at P0 and
// within about ½|φ||M| of it elsewhere. Each path minimises V = E_elastic + U with
// consistent values and gradients, and Newton steps on the true residual finish the
// point; Ipopt re-anchors and repeats when they do not.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "model/joint_forces.h"

namespace ankle {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
}

// The rotation vector of R (|φ| ≤ π).
inline Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R) {
    const Eigen::AngleAxisd aa(R);
    return aa.angle() * aa.axis();
}

// SO(3)'s left Jacobian: exp(φ + δ) = exp(J_l(φ) δ) exp(φ) to first order in δ.
inline Eigen::Matrix3d leftJacobian(const Eigen::Vector3d& phi) {
    const double t2 = phi.squaredNorm();
    double a, b;
    if (t2 < 1e-8) {
        a = 0.5 - t2 / 24;
        b = 1.0 / 6 - t2 / 120;
    } else {
        const double t = std::sqrt(t2);
        a = (1 - std::cos(t)) / t2;
        b = (t - std::sin(t)) / (t2 * t);
    }
    const Eigen::Matrix3d P = skew(phi);
    return Eigen::Matrix3d::Identity() + a * P + b * P * P;
}

// Its inverse: d log(exp(δω) R) / dδω = J_l(φ)⁻¹.
inline Eigen::Matrix3d leftJacobianInverse(const Eigen::Vector3d& phi) {
    const double t2 = phi.squaredNorm();
    double c;
    if (t2 < 1e-8) {
        c = 1.0 / 12 + t2 / 720;
    } else {
        const double t = std::sqrt(t2);
        c = (1 - t * std::sin(t) / (2 * (1 - std::cos(t)))) / t2;
    }
    const Eigen::Matrix3d P = skew(phi);
    return Eigen::Matrix3d::Identity() - 0.5 * P + c * P * P;
}

struct AnchoredEnergy {
    double value_Nmm = 0;                // V = E_elastic + U
    Vector6 gradient = Vector6::Zero();  // dV / d[δω; δv] at the pose (the negated anchored load)
};

// V and its gradient at `pose` from an evaluation there (`eval.wrench` includes the
// external load `w_ext`, as JointForces::evaluate gives it).
inline AnchoredEnergy anchoredEnergy(const ForceEvaluation& eval, const Vector6& w_ext, const Pose& pose,
                                     const Pose& anchor) {
    const Eigen::Vector3d phi = rotationVector(pose.R * anchor.R.transpose());
    const Eigen::Vector3d dp = pose.p_mm - anchor.p_mm;
    AnchoredEnergy out;
    out.value_Nmm = eval.elastic_energy_Nmm - w_ext.head<3>().dot(phi) - w_ext.tail<3>().dot(dp);
    out.gradient.head<3>() =
        -(eval.wrench.head<3>() - w_ext.head<3>()) - leftJacobianInverse(phi).transpose() * w_ext.head<3>();
    out.gradient.tail<3>() = -eval.wrench.tail<3>();  // the elastic force and F together
    return out;
}

}  // namespace ankle
