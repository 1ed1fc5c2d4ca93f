#include "model/force_elements.h"

namespace ankle {

Pose toPose(const SimTK::Transform& X) {
    Pose pose;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) pose.R(i, j) = X.R()[i][j];
    pose.p_mm = toEigen(X.p());
    return pose;
}

SimTK::Transform toTransform(const Pose& pose) {
    SimTK::Mat33 m;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m(i, j) = pose.R(i, j);
    // The pose comes from products of rotations, so it is orthonormal to round-off.
    return SimTK::Transform(SimTK::Rotation(m, true), toSimTK(pose.p_mm));
}

void CentralForceElement::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                    SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
    const CentralElement& e = element();
    const SimTK::Vec3 a = fixed_.findStationLocationInGround(state, toSimTK(e.on_fixed_mm));
    const SimTK::Vec3 b = moving_.findStationLocationInGround(state, toSimTK(e.on_moving_mm));
    const SimTK::Vec3 d = b - a;
    const double l = d.norm();
    const double tension = e.at(l).tension_N;
    if (tension == 0) return;
    const SimTK::Vec3 f = -tension * d / l;  // on the moving point
    moving_.applyForceToBodyPoint(state, toSimTK(e.on_moving_mm), f, body_forces);
    fixed_.applyForceToBodyPoint(state, toSimTK(e.on_fixed_mm), -f, body_forces);
}

SimTK::Real CentralForceElement::calcPotentialEnergy(const SimTK::State& state) const {
    return report(state).energy_Nmm;
}

ElementReport CentralForceElement::report(const SimTK::State& state) const {
    // The fixed segment is Ground, so the moving body's pose is the relative pose.
    return forces_.report(element(), toPose(moving_.getBodyTransform(state)));
}

void ExternalLoadElement::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                    SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
    const Vector6 w = forces_.externalWrench(sweep_moment_Nm_);
    moving_.applyBodyTorque(state, toSimTK(w.head<3>()), body_forces);
    moving_.applyForceToBodyPoint(state, SimTK::Vec3(0), toSimTK(w.tail<3>()), body_forces);
}

SimTK::Real ExternalLoadElement::calcPotentialEnergy(const SimTK::State& state) const {
    return forces_.loadPotential(toPose(moving_.getBodyTransform(state)), sweep_moment_Nm_);
}

}  // namespace ankle
