// The joint as a Simbody system: the fixed segment is Ground, the moving segment is
// mobilized by the description's joint (Planar or Free), and the ligaments, contacts and
// external load are Force::Custom elements.
#pragma once

#include <Simbody.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "description/description.h"
#include "model/force_elements.h"
#include "model/generalized_loads.h"
#include "model/joint_forces.h"

namespace ankle {

class AnkleSystem {
public:
    explicit AnkleSystem(const ModelDescription& model);
    AnkleSystem(const AnkleSystem&) = delete;
    AnkleSystem& operator=(const AnkleSystem&) = delete;

    // Swaps in another description with the same joint and elements (a perturbed
    // candidate, say) without rebuilding the Simbody system. Returns false if it differs
    // in structure, when a new AnkleSystem is needed.
    bool reset(const ModelDescription& model);

    const JointForces& forces() const { return forces_; }
    // For changing parameters in place (re-prestraining); invalidates the state's forces.
    JointForces& updForces();

    const SimTK::MultibodySystem& system() const { return system_; }
    const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
    const SimTK::MobilizedBody& movingBody() const { return moving_; }
    const SimTK::MobilizedBody& fixedBody() const { return matter_.getGround(); }
    JointType jointType() const { return joint_type_; }

    // The working state, realized to Position at the current pose.
    SimTK::State& state() { return state_; }
    const SimTK::State& state() const { return state_; }

    // The number of mobilities (3 planar, 6 free) and the map H from them to the
    // displacement [δω; δv] of the moving segment (6 × dofs).
    int dofs() const { return static_cast<int>(H_.cols()); }
    const MotionMap& motionMap() const { return H_; }

    // Sets the configuration to fit a pose; returns the pose the mobilizer realizes.
    Pose setPose(const Pose& pose);
    Pose pose() const { return toPose(moving_.getBodyTransform(state_)); }

    // The sweep moment [N·m] the external load element applies.
    void setSweepMoment(double moment_Nm);
    double sweepMoment() const { return sweep_moment_Nm_; }

    // What each element does at the current state, through the Simbody elements.
    std::vector<ElementReport> reports() const;

private:
    JointForces forces_;
    double sweep_moment_Nm_ = 0;
    JointType joint_type_;
    SimTK::MultibodySystem system_;
    SimTK::SimbodyMatterSubsystem matter_;
    SimTK::GeneralForceSubsystem force_subsystem_;
    SimTK::MobilizedBody moving_;
    std::vector<const CentralForceElement*> elements_;  // owned by Simbody
    SimTK::State state_;
    MotionMap H_;
};

}  // namespace ankle
