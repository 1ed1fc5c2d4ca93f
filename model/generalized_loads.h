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
    }

    int dofs() const { return static_cast<int>(H_.cols()); }
    const MotionMap& motionMap() const { return H_; }
    const JointForces& forces() const { return forces_; }

    void at(const Pose& pose, double sweep_moment_Nm, GeneralizedState& out, bool with_stiffness) const {
        forces_.evaluate(pose, sweep_moment_Nm, eval_, with_stiffness);
        const int n = dofs();
        if (selects_) {
            out.Q.resize(n);
            for (int i = 0; i < n; ++i) out.Q[i] = eval_.wrench[selection_[i]];
            if (with_stiffness) {
                out.K.resize(n, n);
                for (int j = 0; j < n; ++j)
                    for (int i = 0; i < n; ++i) out.K(i, j) = -eval_.dwrench(selection_[i], selection_[j]);
            }
        } else {
            out.Q.noalias() = H_.transpose() * eval_.wrench;
            if (with_stiffness) out.K.noalias() = -(H_.transpose() * eval_.dwrench * H_);
        }
    }

    // The pose displaced by generalized displacements du.
    Pose displaced(const Pose& pose, const GenVector& du) const { return pose.displaced(H_ * du); }

    // |Q| summed over the components: the tolerance's measure (N + N·mm).
    static double residualNorm(const GenVector& Q) { return Q.cwiseAbs().sum(); }

private:
    const JointForces& forces_;
    const MotionMap& H_;
    std::vector<int> selection_;  // the displacement component of each mobility
    bool selects_ = true;
    mutable ForceEvaluation eval_;
};

}  // namespace ankle
