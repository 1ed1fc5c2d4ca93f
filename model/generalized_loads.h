// The joint's loads in the mobilities of its Simbody joint: the residual every statics
// path drives to zero, and its stiffness.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/joint_forces.h"

namespace ankle {

// Small fixed-capacity vectors and matrices (at most 6 mobilities): no heap on the hot path.
using GenVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
using GenMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
using MotionMap = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6>;

struct GeneralizedState {
    GenVector Q;  // generalized forces [N·mm for rotations, N for translations]
    GenMatrix K;  // stiffness −dQ/du (filled on request)
};

class GeneralizedLoads {
public:
    GeneralizedLoads(const JointForces& forces, const MotionMap& H) : forces_(forces), H_(H) {
        // Both of the joint's mobilizers pick components of the displacement: then Hᵀ·w
        // and Hᵀ·dW·H are gathers, not products.
        for (int j = 0; j < H_.cols(); ++j) {
            Eigen::Index row = 0;
            const bool unit =
                H_.col(j).cwiseAbs().maxCoeff(&row) == 1.0 && H_.col(j).cwiseAbs().sum() == 1.0 && H_(row, j) == 1.0;
            selection_.push_back(unit ? static_cast<int>(row) : -1);
            if (!unit) selects_ = false;
        }
        planar_ = selects_ && H_.cols() == 3 && selection_[0] == 2 && selection_[1] == 3 && selection_[2] == 4;
    }

    int dofs() const { return static_cast<int>(H_.cols()); }
    const MotionMap& motionMap() const { return H_; }
    const JointForces& forces() const { return forces_; }

    // Q and (when asked) K at `pose` under sweep moment M [N·m]. A planar joint takes the
    // path of planarAt(); everything else JointForces::evaluate and the mobilities' gather.
    void at(const Pose& pose, double sweep_moment_Nm, GeneralizedState& out, bool with_stiffness) const {
        if (planar_) planarAt(pose, sweep_moment_Nm, out, with_stiffness);
        else generalAt(pose, sweep_moment_Nm, out, with_stiffness);
    }
    // The general path, for every joint: the whole 6-D wrench and its derivative, gathered.
    void generalAt(const Pose& pose, double sweep_moment_Nm, GeneralizedState& out, bool with_stiffness) const;
    // The planar joint's path (mobilities θz, x, y): the same operations in the same order
    // as generalAt(), so the same bits, but only for the wrench's three components and the
    // stiffness's 3 × 3 block the mobilities select, without the 6 × 6 temporaries.
    void planarAt(const Pose& pose, double sweep_moment_Nm, GeneralizedState& out, bool with_stiffness) const;
    bool planarPath() const { return planar_; }

    // The pose displaced by generalized displacements du.
    Pose displaced(const Pose& pose, const GenVector& du) const { return pose.displaced(H_ * du); }

    // |Q| summed over the components: the tolerance's measure (N + N·mm).
    static double residualNorm(const GenVector& Q) { return Q.cwiseAbs().sum(); }

private:
    const JointForces& forces_;
    const MotionMap& H_;
    std::vector<int> selection_;  // the displacement component of each mobility
    bool selects_ = true;
    bool planar_ = false;  // the mobilities are the displacement's θz, x and y
    mutable ForceEvaluation eval_;
};

}  // namespace ankle
