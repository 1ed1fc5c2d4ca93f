#include "model/zone_barrier.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "model/small_linear_algebra.h"
#include "model/zone_coordinates.h"

namespace ankle {
namespace {

std::vector<Limit> zoneLimits(const JointForces& forces) {
    std::vector<Limit> out;
    for (const CentralElement& e : forces.elements()) {
        Limit l{e.on_fixed_mm, e.on_moving_mm, 1, 0};
        if (e.kind == ElementKind::Ligament) {
            l.limit_mm = e.slack_mm;
        } else {
            l.limit_mm = e.hertz.gap_mm;
            if (!e.hertz.ball_in_socket) l.sign = -1;  // two convex spheres touch when d < gap
        }
        out.push_back(l);
    }
    return out;
}

}  // namespace

ZoneBarrier::ZoneBarrier(const GeneralizedLoads& loads, const Pose& start, BarrierPath path)
    : H_(loads.motionMap()),
      n_(loads.dofs()),
      limits_(zoneLimits(loads.forces())),
      coordinates_(zoneCoordinateSpecs(loads.forces().jointType())) {
    planar_ = path == BarrierPath::Fast && loads.planarPath();
    for (const CentralElement& e : loads.forces().elements()) {
        moving_points_.push_back(e.on_moving_mm);
        start_points_.push_back(start.toFixed(e.on_moving_mm));
        if (e.on_moving_mm.z() != 0 || e.on_fixed_mm.z() != 0 || start_points_.back().z() != 0) planar_ = false;
    }
}

double ZoneBarrier::maxLimit(const Pose& pose) const {
    double m = -INFINITY;
    const bool in_plane = inPlane(pose);
    for (const Limit& c : limits_) m = std::max(m, h(c, pose, in_plane));
    return m;
}

void ZoneBarrier::setGoal(Goal goal, int coordinate, double sign) {
    goal_ = goal;
    coordinate_ = coordinate;
    sign_ = sign;
}

double ZoneBarrier::h(const Limit& c, const Pose& pose, bool in_plane) {
    if (in_plane) {
        const PlanarArm arm(pose, c.on_moving_mm, c.on_fixed_mm);
        return c.sign * (std::sqrt(arm.d0 * arm.d0 + arm.d1 * arm.d1) - c.limit_mm);
    }
    return c.sign * ((pose.toFixed(c.on_moving_mm) - c.on_fixed_mm).norm() - c.limit_mm);
}

bool ZoneBarrier::newtonStep(const BigMatrix& K, double lambda, const BigVector& g, BigVector& step) const {
    if (planar_) {
        if (!shiftedCholeskySolve4(K, lambda, g.data(), step.data())) return false;
        step = -step;
        return true;
    }
    BigMatrix A = K;
    A.diagonal().array() += lambda;
    const Eigen::LLT<BigMatrix> llt(A);
    if (llt.info() != Eigen::Success) return false;
    step = -llt.solve(g);
    return true;
}

double ZoneBarrier::dot(const BigVector& a, const BigVector& b) const {
    return planar_ ? dynamicDot4(a.data(), b.data(), static_cast<int>(a.size())) : a.dot(b);
}

Pose ZoneBarrier::displaced(const Pose& pose, const BigVector& step) const {
    const Vector6 d = H_ * step.head(n_);
    return inPlane(pose) ? displacedInPlane(pose, d) : pose.displaced(d);
}

double ZoneBarrier::objective(const Pose& pose, double s) const {
    switch (goal_) {
        case Goal::PhaseOne: return s;
        case Goal::Coordinate: return sign_ * zoneCoordinate(pose, coordinates_[static_cast<std::size_t>(coordinate_)]);
        case Goal::Distance: {
            double sum = 0;
            const bool in_plane = inPlane(pose);
            for (size_t k = 0; k < moving_points_.size(); ++k) {
                if (in_plane) {
                    const PlanarArm arm(pose, moving_points_[k], start_points_[k]);
                    sum += arm.d0 * arm.d0 + arm.d1 * arm.d1;
                } else {
                    sum += (pose.toFixed(moving_points_[k]) - start_points_[k]).squaredNorm();
                }
            }
            return sum;
        }
    }
    return 0;
}

bool ZoneBarrier::evaluate(const Pose& pose, double s, double t, double& f, BigVector* g, BigMatrix* K) const {
    if (g && inPlane(pose)) {
        switch (planarBarrier(pose, s, t, f, *g, *K)) {
            case Planar::Infeasible: return false;
            case Planar::Done: return addGoal(pose, s, t, f, *g, *K, true);
            case Planar::ZeroSum: break;
        }
    }
    return generalBarrier(pose, s, t, f, g, K) && (!g || addGoal(pose, s, t, f, *g, *K, false));
}

bool ZoneBarrier::generalBarrier(const Pose& pose, double s, double t, double& f, BigVector* g, BigMatrix* K) const {
    const bool phase_one = goal_ == Goal::PhaseOne;
    f = t * objective(pose, s);
    Vector6 g6 = Vector6::Zero(), k_us = Vector6::Zero();
    Matrix6 K6 = Matrix6::Zero();
    double g_s = 0, k_ss = 0;
    const bool in_plane = !g && inPlane(pose);
    for (const Limit& c : limits_) {
        double a;
        if (!g) {
            a = (phase_one ? s : 0) - h(c, pose, in_plane);
            if (!(a > 0)) return false;
            f -= std::log(a);
            continue;
        }
        const Distance d = distanceDerivatives(pose, c.on_fixed_mm, c.on_moving_mm);
        a = (phase_one ? s : 0) - c.sign * (d.l_mm - c.limit_mm);
        if (!(a > 0)) return false;
        f -= std::log(a);
        // ∇a = (−sign ∇l, 1 for s); −log a has gradient −∇a/a, Hessian ∇a∇aᵀ/a² − ∇²a/a.
        const double inv_a = 1 / a;
        const Vector6 dh = c.sign * d.gradient;
        g6 += dh * inv_a;
        K6.noalias() += (inv_a * inv_a) * dh * dh.transpose();
        K6 += (c.sign * inv_a) * d.hessian;
        if (phase_one) {
            g_s -= inv_a;
            k_us -= (inv_a * inv_a) * dh;
            k_ss += inv_a * inv_a;
        }
    }
    if (!g) return std::isfinite(f);
    g->head(n_) = H_.transpose() * g6;
    K->topLeftCorner(n_, n_) = H_.transpose() * K6 * H_;
    if (phase_one) {
        (*g)[n_] = g_s;
        K->col(n_).head(n_) = H_.transpose() * k_us;
        K->row(n_).head(n_) = K->col(n_).head(n_).transpose();
        (*K)(n_, n_) = k_ss;
    }
    return true;
}

ZoneBarrier::Planar ZoneBarrier::planarBarrier(const Pose& pose, double s, double t, double& f, BigVector& g,
                                               BigMatrix& K) const {
    const bool phase_one = goal_ == Goal::PhaseOne;
    f = t * objective(pose, s);
    double g3[3] = {0, 0, 0}, k_us[3] = {0, 0, 0}, K3[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    double g_s = 0, k_ss = 0;
    for (const Limit& c : limits_) {
        const PlanarDistance d = planarDistanceDerivatives(pose, c.on_fixed_mm, c.on_moving_mm);
        const double a = (phase_one ? s : 0) - c.sign * (d.l_mm - c.limit_mm);
        if (!(a > 0)) return Planar::Infeasible;
        f -= std::log(a);
        const double inv_a = 1 / a;
        const double inv_a2 = inv_a * inv_a;
        const double weight = c.sign * inv_a;
        double dh[3], scaled[3];
        for (int i = 0; i < 3; ++i) {
            dh[i] = c.sign * d.gradient[i];
            scaled[i] = inv_a2 * dh[i];
            g3[i] += dh[i] * inv_a;
        }
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                K3[i][j] += scaled[i] * dh[j];
                K3[i][j] += weight * d.hessian[i][j];
            }
        if (phase_one) {
            g_s -= inv_a;
            for (int i = 0; i < 3; ++i) k_us[i] -= scaled[i];
            k_ss += inv_a2;
        }
    }
    for (int i = 0; i < 3; ++i) {
        if (g3[i] == 0 || (phase_one && k_us[i] == 0)) return Planar::ZeroSum;
        for (int j = 0; j < 3; ++j)
            if (K3[i][j] == 0) return Planar::ZeroSum;
    }
    for (int i = 0; i < 3; ++i) {
        g[i] = g3[i];
        for (int j = 0; j < 3; ++j) K(i, j) = K3[i][j];
    }
    if (phase_one) {
        g[3] = g_s;
        for (int i = 0; i < 3; ++i) K(i, 3) = K(3, i) = k_us[i];
        K(3, 3) = k_ss;
    }
    return Planar::Done;
}

bool ZoneBarrier::addGoal(const Pose& pose, double s, double t, double f, BigVector& g, BigMatrix& K,
                          bool planar) const {
    switch (goal_) {
        case Goal::PhaseOne: g[n_] += t; break;
        case Goal::Coordinate: {
            // The clinical angles are not linear in u: a central difference (exact for
            // θ of a planar joint and for every translation). In the planar path, a
            // planar coordinate's difference along another mobility is an exact zero
            // (θ and p do not move: R's entries that θ reads are then non-zero, so
            // unchanged), and adding it to a non-zero g changes nothing: skipped.
            constexpr double kStep = 1e-6;
            const bool only_own = planar && (coordinate_ != 0 || (pose.R(0, 1) != 0 && pose.R(1, 1) != 0));
            for (int j = 0; j < n_; ++j) {
                if (only_own && j != coordinate_) continue;
                BigVector e = BigVector::Zero(n_);
                e[j] = kStep;
                g[j] += t * (objective(displaced(pose, e), s) - objective(displaced(pose, -e), s)) / (2 * kStep);
            }
            break;
        }
        case Goal::Distance:
            if (planar) addPlanarDistance(pose, t, g, K);
            else addDistance(pose, t, g, K);
            break;
    }
    return std::isfinite(f) && g.allFinite() && K.allFinite();
}

void ZoneBarrier::addDistance(const Pose& pose, double t, BigVector& g, BigMatrix& K) const {
    Vector6 dg = Vector6::Zero();
    Matrix6 dK = Matrix6::Zero();
    for (size_t k = 0; k < moving_points_.size(); ++k) {
        const Eigen::Vector3d r = pose.R * moving_points_[k];
        const Eigen::Vector3d d = r + pose.p_mm - start_points_[k];
        Matrix36 G;
        G << -crossMatrix(r), Eigen::Matrix3d::Identity();
        dg.head<3>() += 2 * r.cross(d);
        dg.tail<3>() += 2 * d;
        dK += 2 * G.transpose() * G;
        dK.topLeftCorner<3, 3>() += d * r.transpose() + r * d.transpose() - 2 * d.dot(r) * Eigen::Matrix3d::Identity();
    }
    g.head(n_) += t * (H_.transpose() * dg);
    K.topLeftCorner(n_, n_) += t * (H_.transpose() * dK * H_);
}

void ZoneBarrier::addPlanarDistance(const Pose& pose, double t, BigVector& g, BigMatrix& K) const {
    double dg[3] = {0, 0, 0}, dK[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    for (size_t k = 0; k < moving_points_.size(); ++k) {
        const PlanarArm arm(pose, moving_points_[k], start_points_[k]);
        const double r0 = arm.r0, r1 = arm.r1, d0 = arm.d0, d1 = arm.d1;
        dg[0] += 2 * (r0 * d1 - r1 * d0);
        dg[1] += 2 * d0;
        dg[2] += 2 * d1;
        // 2 Gᵀ G, then the rotation's second-order term.
        dK[0][0] += (2 * -r1) * -r1 + (2 * r0) * r0;
        dK[0][1] += (2 * -r1) * 1.0;
        dK[0][2] += (2 * r0) * 1.0;
        dK[1][0] += 2 * -r1;
        dK[1][1] += 2.0;
        dK[2][0] += 2 * r0;
        dK[2][2] += 2.0;
        dK[0][0] += 0.0 - 2 * (d0 * r0 + d1 * r1);
    }
    for (int a = 0; a < 3; ++a) {
        g[a] += t * dg[a];
        for (int b = 0; b < 3; ++b) K(a, b) += t * dK[a][b];
    }
}

}  // namespace ankle
