// A model of any tree of bodies: its Simbody system (one mobilizer per joint, as
// description/joint_types.h names it, its frames at the joint's centre), the kinematics
// and forces the general statics solve with (model/tree_kinematics.h,
// model/multibody_forces.h), the held coordinates, and the sweep's response.
//
// The two-body models of model/ankle_system.h take that path (its planar fast path
// included); every other model takes this one (description/validate.h's fitsTwoBodyPath).
#pragma once

#include <Simbody.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "description/description.h"
#include "description/response_quantity.h"
#include "model/multibody_forces.h"
#include "model/tree_kinematics.h"

namespace ankle {

class MultibodySystem {
public:
    explicit MultibodySystem(const ModelDescription& model);
    MultibodySystem(const MultibodySystem&) = delete;
    MultibodySystem& operator=(const MultibodySystem&) = delete;

    const ModelDescription& description() const { return model_; }
    const TreeKinematics& kinematics() const { return kinematics_; }
    const MultibodyForces& forces() const { return forces_; }
    // The forces' parameters, changed in place by a calibration and by the rest-strain solve
    // (the Simbody force element reads the same forces).
    MultibodyForces& updForces() { return forces_; }

    // The coordinates the statics solve for: all but the held ones.
    const std::vector<int>& freeCoordinates() const { return free_; }
    // The reference configuration, the held coordinates at their values.
    const Eigen::VectorXd& start() const { return start_; }
    void configure(const Eigen::VectorXd& q, Configuration& c) const { kinematics_.configure(q, c); }
    // Q and (when asked) K over the free coordinates at c under the sweep's value.
    void freeLoads(const Configuration& c, double sweep, Eigen::VectorXd& Q, Eigen::MatrixXd& K,
                   bool with_stiffness) const;
    // ∂Q/∂sweep over the free coordinates at c (model/multibody_forces.h).
    void freeSweepDerivative(const Configuration& c, Eigen::VectorXd& dQ) const;

    // The coordinates' names as the outputs give them (`JOINT.COORD_deg`, `theta_deg`) and
    // their values in those units.
    std::vector<std::string> coordinateColumns() const;
    double coordinateValue(const Eigen::VectorXd& q, int coordinate) const;

    // The response column (`dtheta_deg`, `dinversion_deg`, `dinternal_rotation_deg`,
    // `displacement_mm`) and the response at c, before the rest's is taken off.
    std::string responseColumn() const { return response_.column(); }
    double response(const Configuration& c) const;
    // The sweep's column (`moment_Nm` or `force_N`).
    std::string sweepColumn() const { return forces_.forceSweep() ? "force_N" : "moment_Nm"; }

    // The Simbody side: every body's pose from the Simbody state set to q, and the
    // generalized forces Simbody's force elements give there (mobility forces; for planar
    // and pin joints these are the coordinates' Q).
    std::vector<Pose> simbodyPoses(const Eigen::VectorXd& q);
    Eigen::VectorXd simbodyMobilityForces(const Eigen::VectorXd& q, double sweep);
    const SimTK::MultibodySystem& system() const { return system_; }

private:
    void setSimbodyState(const Eigen::VectorXd& q);

    ModelDescription model_;
    TreeKinematics kinematics_;
    MultibodyForces forces_;
    ResponseQuantity response_;  // the sweep's
    std::vector<int> free_;
    Eigen::VectorXd start_;
    SimTK::MultibodySystem system_;
    SimTK::SimbodyMatterSubsystem matter_;
    SimTK::GeneralForceSubsystem force_subsystem_;
    std::vector<SimTK::MobilizedBody> mobilized_;  // per body; the fixed one is Ground
    double sweep_ = 0;                             // what the Simbody load element applies
    SimTK::State state_;
};

}  // namespace ankle
