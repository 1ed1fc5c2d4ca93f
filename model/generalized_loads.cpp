#include "model/generalized_loads.h"

#include <cmath>

namespace ankle {

void GeneralizedLoads::generalAt(const Pose& pose, double M, GeneralizedState& out, bool with_stiffness) const {
    forces_.evaluate(pose, M, eval_, with_stiffness);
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

// JointForces::evaluate written out for the wrench components 2, 3, 4 (moment about z,
// force along x and y) and the derivative's block in those rows and columns. Each term is
// the one Eigen computes there, in Eigen's order: r = R m sums over the columns in turn,
// a dot product or squared norm over the components in turn, an outer product's entry is
// (s·x_i)·y_j, and an expression's terms are added left to right. The z components are
// kept (exact zeros in a planar model) so that even a zero's sign is the same.
// tests/test_joint_forces.cpp checks the bits against generalAt().
void GeneralizedLoads::planarAt(const Pose& pose, double M, GeneralizedState& out, bool with_stiffness) const {
    const Vector6 external = forces_.externalWrench(M);
    double q_z = external[2], q_x = external[3], q_y = external[4];
    // dwrench(i, j) for i, j in {2, 3, 4}, accumulated from zero as evaluate() does.
    double k22 = 0, k23 = 0, k24 = 0, k32 = 0, k33 = 0, k34 = 0, k42 = 0, k43 = 0, k44 = 0;
    const Eigen::Matrix3d& R = pose.R;
    const Eigen::Vector3d& p = pose.p_mm;
    for (const CentralElement& e : forces_.elements()) {
        const Eigen::Vector3d& m = e.on_moving_mm;
        const Eigen::Vector3d& c = e.on_fixed_mm;
        const double r0 = R(0, 0) * m[0] + R(0, 1) * m[1] + R(0, 2) * m[2];
        const double r1 = R(1, 0) * m[0] + R(1, 1) * m[1] + R(1, 2) * m[2];
        const double r2 = R(2, 0) * m[0] + R(2, 1) * m[1] + R(2, 2) * m[2];
        const double d0 = r0 + p[0] - c[0];
        const double d1 = r1 + p[1] - c[1];
        const double d2 = r2 + p[2] - c[2];
        const double l = std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
        const LawValue v = e.at(l);
        if (v.tension_N == 0 && v.stiffness_N_mm == 0) continue;
        const double u0 = d0 / l, u1 = d1 / l, u2 = d2 / l;
        const double minus_T = -v.tension_N;
        const double f0 = minus_T * u0, f1 = minus_T * u1, f2 = minus_T * u2;
        q_z += r0 * f1 - r1 * f0;
        q_x += f0;
        q_y += f1;
        if (!with_stiffness) continue;
        const double a = minus_T / l;
        const double b = -a - v.stiffness_N_mm;
        const double w2 = r0 * u1 - r1 * u0;
        const double diagonal = a * (r0 * r0 + r1 * r1 + r2 * r2) - (f0 * r0 + f1 * r1 + f2 * r2);
        const double bw2 = b * w2, bu0 = b * u0, bu1 = b * u1;
        k22 += r2 * f2 - (a * r2) * r2 + bw2 * w2 + diagonal;
        k23 += a * -r1 + bw2 * u0;
        k24 += a * r0 + bw2 * u1;
        k32 += -a * r1 + bu0 * w2;
        k42 += -a * -r0 + bu1 * w2;
        k33 += bu0 * u0 + a;
        k34 += bu0 * u1;
        k43 += bu1 * u0;
        k44 += bu1 * u1 + a;
    }
    out.Q.resize(3);
    out.Q << q_z, q_x, q_y;
    if (!with_stiffness) return;
    out.K.resize(3, 3);
    out.K << -k22, -k23, -k24, -k32, -k33, -k34, -k42, -k43, -k44;
}

}  // namespace ankle
