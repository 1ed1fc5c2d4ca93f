// Simbody force elements for the joint: each wraps one element of JointForces, so
// that Simbody's own force and energy evaluation and our statics share one law.
#pragma once

#include <Simbody.h>

#include "model/joint_forces.h"

namespace ankle {

// Converts between Simbody's and Eigen's vectors.
inline Eigen::Vector3d toEigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
inline SimTK::Vec3 toSimTK(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Pose toPose(const SimTK::Transform& X_GB);
SimTK::Transform toTransform(const Pose& pose);

// A ligament (Eq. (1) cable) or a Hertz sphere–sphere contact between the two segments.
class CentralForceElement : public SimTK::Force::Custom::Implementation {
public:
    CentralForceElement(const JointForces& forces, int element, const SimTK::MobilizedBody& fixed,
                        const SimTK::MobilizedBody& moving)
        : forces_(forces), element_(element), fixed_(fixed), moving_(moving) {}

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                   SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;
    bool dependsOnlyOnPositions() const override { return true; }

    // Length, strain, penetration and force at the state's configuration.
    ElementReport report(const SimTK::State& state) const;

private:
    const CentralElement& element() const { return forces_.elements()[element_]; }
    const JointForces& forces_;
    int element_;
    SimTK::MobilizedBody fixed_;
    SimTK::MobilizedBody moving_;
};

// The external load on the moving segment: the flexion moment of the current sweep step
// plus any constant moment and force of the description.
class ExternalLoadElement : public SimTK::Force::Custom::Implementation {
public:
    ExternalLoadElement(const JointForces& forces, const double& sweep_moment_Nm, const SimTK::MobilizedBody& moving)
        : forces_(forces), sweep_moment_Nm_(sweep_moment_Nm), moving_(moving) {}

    void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                   SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
    // Exact for a planar joint; a constant 3D moment has no potential.
    SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

private:
    const JointForces& forces_;
    const double& sweep_moment_Nm_;
    SimTK::MobilizedBody moving_;
};

}  // namespace ankle
