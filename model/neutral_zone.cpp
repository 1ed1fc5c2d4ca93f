#include "model/neutral_zone.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <chrono>
#include <cmath>

#include "model/pose_angles.h"
#include "model/small_linear_algebra.h"

namespace ankle {

double NeutralZone::width(const std::string& name) const {
    const ZoneRange* r = range(name);
    return r ? r->hi - r->lo : 0;
}

const ZoneRange* NeutralZone::range(const std::string& name) const {
    for (const ZoneRange& r : ranges)
        if (r.name == name) return &r;
    return nullptr;
}

std::vector<std::string> zoneCoordinateNames(bool free_joint) {
    if (!free_joint) return {"theta_deg", "x_mm", "y_mm"};
    return {"theta_deg", "x_mm", "y_mm", "inversion_deg", "internal_rotation_deg", "z_mm"};
}

double zoneCoordinate(const Pose& pose, int k) {
    switch (k) {
        case 0: return flexionDeg(pose.R);
        case 1: return pose.p_mm.x();
        case 2: return pose.p_mm.y();
        case 3: return inversionDeg(pose.R);
        case 4: return internalRotationDeg(pose.R);
        default: return pose.p_mm.z();
    }
}

std::vector<double> zoneCoordinates(const Pose& pose, bool free_joint) {
    std::vector<double> out;
    for (int k = 0; k < (free_joint ? 6 : 3); ++k) out.push_back(zoneCoordinate(pose, k));
    return out;
}

bool loadFree(const JointForces& forces, double M) { return forces.externalWrench(M).isZero(0.0); }

bool unloadedPose(const JointForces& forces, const Pose& pose, double tolerance_N) {
    double sum_N = 0;
    for (const CentralElement& e : forces.elements()) sum_N += std::abs(e.at(e.distance(pose)).tension_N);
    return sum_N < tolerance_N;
}

NeutralZone pointZone(const Pose& rest, bool free_joint) {
    NeutralZone z;
    z.rest = rest;
    const std::vector<std::string> names = zoneCoordinateNames(free_joint);
    const std::vector<double> c = zoneCoordinates(rest, free_joint);
    for (size_t k = 0; k < names.size(); ++k) z.ranges.push_back(ZoneRange{names[k], c[k], c[k], rest, rest});
    return z;
}

namespace {

using Matrix36 = Eigen::Matrix<double, 3, 6>;
using BigVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 7, 1>;
using BigMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 7, 7>;

Eigen::Matrix3d cross(const Eigen::Vector3d& v) {
    Eigen::Matrix3d m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
}

// A smooth constraint of Z: h = sign·(|R r0 + p − a| − limit) ≤ 0.
struct Limit {
    Eigen::Vector3d on_fixed_mm, on_moving_mm;
    double sign = 1, limit_mm = 0;
};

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

// A point-to-point distance and its first and second derivatives in the displacement
// [δω; δv] of Pose::displaced (rotation about the moving origin, then translation).
struct Distance {
    double l_mm = 0;
    Vector6 gradient;
    Matrix6 hessian;
};

Distance distanceDerivatives(const Pose& pose, const Eigen::Vector3d& on_fixed, const Eigen::Vector3d& on_moving) {
    Distance out;
    const Eigen::Vector3d r = pose.R * on_moving;
    const Eigen::Vector3d d = r + pose.p_mm - on_fixed;
    out.l_mm = d.norm();
    const Eigen::Vector3d u = d / out.l_mm;
    out.gradient << r.cross(u), u;
    // δx = G δ + ½ δω × (δω × r) to second order, with G = [−[r]×, I].
    Matrix36 G;
    G << -cross(r), Eigen::Matrix3d::Identity();
    out.hessian = G.transpose() * (Eigen::Matrix3d::Identity() - u * u.transpose()) * G / out.l_mm;
    out.hessian.topLeftCorner<3, 3>() +=
        0.5 * (u * r.transpose() + r * u.transpose()) - u.dot(r) * Eigen::Matrix3d::Identity();
    return out;
}

// The planar joint's fast path. Its mobilities are the displacement's components 2, 3
// and 4 (θz, x, y), and with every point in the plane and the pose a rotation about z,
// every z component below is an exact zero. Then each of the general path's sums has at
// most two non-zero terms, so its order cannot round otherwise; leaving out its zero
// terms leaves every non-zero result as it is (only a zero's sign could differ); and
// the mobilities' map Hᵀ picks an entry exactly wherever the entry is not zero. So the
// fast path does the general path's operations, less the zero terms, for the picked
// entries only, and hands a sum that came out zero (whose sign Hᵀ's zero terms decide)
// back to the general path. tests/test_neutral_zone.cpp checks whole zones bit for bit.
bool planarPose(const Pose& pose) {
    const Eigen::Matrix3d& R = pose.R;
    return R(0, 2) == 0 && R(1, 2) == 0 && R(2, 0) == 0 && R(2, 1) == 0 && pose.p_mm.z() == 0;
}

// Pose::displaced() for a planar pose, written out: AngleAxis::toRotationMatrix() and the
// 3 × 3 product as Eigen does them. A rotation about z has at most two non-zero terms in
// each of the product's sums, so their order cannot round otherwise; every term is kept,
// so that even a zero entry's sign is the same.
Pose displacedInPlane(const Pose& pose, const Vector6& d) {
    if (d[0] != 0 || d[1] != 0 || d[5] != 0) return pose.displaced(d);
    double dR[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const double angle = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (angle > 0) {
        const double axis[3] = {d[0] / angle, d[1] / angle, d[2] / angle};
        const double sine = std::sin(angle), c = std::cos(angle);
        const double sin_axis[3] = {sine * axis[0], sine * axis[1], sine * axis[2]};
        const double cos1_axis[3] = {(1 - c) * axis[0], (1 - c) * axis[1], (1 - c) * axis[2]};
        double tmp = cos1_axis[0] * axis[1];
        dR[0][1] = tmp - sin_axis[2];
        dR[1][0] = tmp + sin_axis[2];
        tmp = cos1_axis[0] * axis[2];
        dR[0][2] = tmp + sin_axis[1];
        dR[2][0] = tmp - sin_axis[1];
        tmp = cos1_axis[1] * axis[2];
        dR[1][2] = tmp - sin_axis[0];
        dR[2][1] = tmp + sin_axis[0];
        for (int i = 0; i < 3; ++i) dR[i][i] = cos1_axis[i] * axis[i] + c;
    }
    Pose out;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            out.R(i, j) = dR[i][0] * pose.R(0, j) + dR[i][1] * pose.R(1, j) + dR[i][2] * pose.R(2, j);
    for (int i = 0; i < 3; ++i) out.p_mm[i] = pose.p_mm[i] + d[3 + i];
    return out;
}

// The in-plane components of r = R m, and d = r + p − c.
struct PlanarArm {
    double r0, r1, d0, d1;
    PlanarArm(const Pose& pose, const Eigen::Vector3d& m, const Eigen::Vector3d& c) {
        const Eigen::Matrix3d& R = pose.R;
        r0 = R(0, 0) * m[0] + R(0, 1) * m[1];
        r1 = R(1, 0) * m[0] + R(1, 1) * m[1];
        d0 = r0 + pose.p_mm[0] - c[0];
        d1 = r1 + pose.p_mm[1] - c[1];
    }
};

// distanceDerivatives() in θz, x, y: the gradient's and the Hessian's picked entries.
// There G's columns are (−r1, r0, −0), e_x and e_y, and P = I − u uᵀ.
struct PlanarDistance {
    double l_mm = 0;
    double gradient[3];
    double hessian[3][3];
};

PlanarDistance planarDistanceDerivatives(const Pose& pose, const Eigen::Vector3d& on_fixed,
                                         const Eigen::Vector3d& on_moving) {
    PlanarDistance out;
    const PlanarArm arm(pose, on_moving, on_fixed);
    const double r0 = arm.r0, r1 = arm.r1;
    out.l_mm = std::sqrt(arm.d0 * arm.d0 + arm.d1 * arm.d1);
    const double l = out.l_mm;
    const double u0 = arm.d0 / l, u1 = arm.d1 / l;
    out.gradient[0] = r0 * u1 - r1 * u0;
    out.gradient[1] = u0;
    out.gradient[2] = u1;
    const double p00 = 1.0 - u0 * u0, p01 = 0.0 - u0 * u1, p10 = 0.0 - u1 * u0, p11 = 1.0 - u1 * u1;
    const double t0 = -r1 * p00 + r0 * p10, t1 = -r1 * p01 + r0 * p11;  // (Gᵀ P)'s θ row
    double(&H)[3][3] = out.hessian;
    H[0][0] = (t0 * -r1 + t1 * r0) / l - (u0 * r0 + u1 * r1);
    H[0][1] = H[1][0] = t0 / l;
    H[0][2] = H[2][0] = t1 / l;
    H[1][1] = p00 / l;
    H[1][2] = p01 / l;
    H[2][1] = p10 / l;
    H[2][2] = p11 / l;
    return out;
}

// The barrier problems over Z, in the joint's generalized displacements u (plus, for the
// phase-I problem, the bound s on every constraint).
class ZoneBarrier {
public:
    enum class Goal { PhaseOne, Coordinate, Distance };

    ZoneBarrier(const GeneralizedLoads& loads, const Pose& start, BarrierPath path)
        : H_(loads.motionMap()),
          n_(loads.dofs()),
          free_(!loads.forces().planar()),
          limits_(zoneLimits(loads.forces())) {
        planar_ = path == BarrierPath::Fast && loads.planarPath();
        for (const CentralElement& e : loads.forces().elements()) {
            moving_points_.push_back(e.on_moving_mm);
            start_points_.push_back(start.toFixed(e.on_moving_mm));
            if (e.on_moving_mm.z() != 0 || e.on_fixed_mm.z() != 0 || start_points_.back().z() != 0) planar_ = false;
        }
    }

    double maxLimit(const Pose& pose) const {
        double m = -INFINITY;
        const bool in_plane = inPlane(pose);
        for (const Limit& c : limits_) m = std::max(m, h(c, pose, in_plane));
        return m;
    }
    int constraints() const { return static_cast<int>(limits_.size()); }

    void setGoal(Goal goal, int coordinate = 0, double sign = 1) {
        goal_ = goal;
        coordinate_ = coordinate;
        sign_ = sign;
    }

    // Centres the barrier at weight t from (pose, s); false if Newton stalled.
    bool centre(Pose& pose, double& s, double t, int& steps) const {
        const int m = n_ + (goal_ == Goal::PhaseOne ? 1 : 0);
        BigVector g(m), step(m);
        BigMatrix K(m, m);
        for (int it = 0; it < 100; ++it) {
            double f = 0;
            if (!evaluate(pose, s, t, f, &g, &K)) return false;
            ++steps;
            double lambda = 0;
            bool found = false;
            for (int tries = 0; tries < 30 && !found; ++tries) {
                if (newtonStep(K, lambda, g, step)) found = step.allFinite() && dot(g, step) < 0;
                if (!found)
                    lambda = lambda == 0 ? 1e-12 * std::max(1.0, K.diagonal().cwiseAbs().maxCoeff()) : 10 * lambda;
            }
            if (!found) return false;
            const double decrement = -dot(g, step);
            // Centred: the Newton decrement (scale-free for a barrier) is small, or below
            // what f, which grows with t, can resolve.
            if (decrement < 1e-9 || decrement < 1e-13 * std::abs(f)) return true;
            bool accepted = false;
            for (double a = 1; a > 1e-14; a *= 0.5) {
                const Pose p = displaced(pose, a * step);
                const double trial_s = goal_ == Goal::PhaseOne ? s + a * step[n_] : s;
                double trial_f = 0;
                if (evaluate(p, trial_s, t, trial_f, nullptr, nullptr) && trial_f <= f - 1e-4 * a * decrement) {
                    pose = p;
                    s = trial_s;
                    accepted = true;
                    break;
                }
            }
            if (!accepted) return decrement < 1e-8;  // at roundoff: as centred as it gets
        }
        return true;
    }

private:
    // The constraint's value; `in_plane`: by the planar fast path's arithmetic (same bits).
    static double h(const Limit& c, const Pose& pose, bool in_plane = false) {
        if (in_plane) {
            const PlanarArm arm(pose, c.on_moving_mm, c.on_fixed_mm);
            return c.sign * (std::sqrt(arm.d0 * arm.d0 + arm.d1 * arm.d1) - c.limit_mm);
        }
        return c.sign * ((pose.toFixed(c.on_moving_mm) - c.on_fixed_mm).norm() - c.limit_mm);
    }
    bool inPlane(const Pose& pose) const { return planar_ && planarPose(pose); }

    // step = −(K + λI)⁻¹ g by Cholesky; false where K + λI is not positive definite. The
    // planar fast path's systems (3 × 3, 4 × 4 in phase I) are written out, Eigen's bits.
    bool newtonStep(const BigMatrix& K, double lambda, const BigVector& g, BigVector& step) const {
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
    double dot(const BigVector& a, const BigVector& b) const {
        return planar_ ? dynamicDot4(a.data(), b.data(), static_cast<int>(a.size())) : a.dot(b);
    }

    Pose displaced(const Pose& pose, const BigVector& step) const {
        const Vector6 d = H_ * step.head(n_);
        return inPlane(pose) ? displacedInPlane(pose, d) : pose.displaced(d);
    }

    double objective(const Pose& pose, double s) const {
        switch (goal_) {
            case Goal::PhaseOne: return s;
            case Goal::Coordinate: return sign_ * zoneCoordinate(pose, coordinate_);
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

    // f = t·objective − Σ log(a_i), a_i = s − h_i (phase I) or −h_i; false if infeasible.
    bool evaluate(const Pose& pose, double s, double t, double& f, BigVector* g, BigMatrix* K) const {
        if (g && inPlane(pose)) {
            switch (planarBarrier(pose, s, t, f, *g, *K)) {
                case Planar::Infeasible: return false;
                case Planar::Done: return addGoal(pose, s, t, f, *g, *K, true);
                case Planar::ZeroSum: break;
            }
        }
        return generalBarrier(pose, s, t, f, g, K) && (!g || addGoal(pose, s, t, f, *g, *K, false));
    }

    // The barrier's sums run in the fixed 6-D displacement and are mapped to the
    // mobilities once.
    bool generalBarrier(const Pose& pose, double s, double t, double& f, BigVector* g, BigMatrix* K) const {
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

    enum class Planar { Infeasible, Done, ZeroSum };

    // generalBarrier() with derivatives, in the planar mobilities (see planarPose()).
    Planar planarBarrier(const Pose& pose, double s, double t, double& f, BigVector& g, BigMatrix& K) const {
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

    // The goal's terms, added to the barrier's gradient and Hessian; false if not finite.
    // `planar`: the barrier's terms came from planarBarrier(), so none of them is zero.
    bool addGoal(const Pose& pose, double s, double t, double f, BigVector& g, BigMatrix& K, bool planar) const {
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

    void addDistance(const Pose& pose, double t, BigVector& g, BigMatrix& K) const {
        Vector6 dg = Vector6::Zero();
        Matrix6 dK = Matrix6::Zero();
        for (size_t k = 0; k < moving_points_.size(); ++k) {
            const Eigen::Vector3d r = pose.R * moving_points_[k];
            const Eigen::Vector3d d = r + pose.p_mm - start_points_[k];
            Matrix36 G;
            G << -cross(r), Eigen::Matrix3d::Identity();
            dg.head<3>() += 2 * r.cross(d);
            dg.tail<3>() += 2 * d;
            dK += 2 * G.transpose() * G;
            dK.topLeftCorner<3, 3>() +=
                d * r.transpose() + r * d.transpose() - 2 * d.dot(r) * Eigen::Matrix3d::Identity();
        }
        g.head(n_) += t * (H_.transpose() * dg);
        K.topLeftCorner(n_, n_) += t * (H_.transpose() * dK * H_);
    }

    // addDistance() in the planar mobilities: a term that comes out zero leaves the
    // non-zero barrier's entry it is added to as it is, whatever its sign.
    void addPlanarDistance(const Pose& pose, double t, BigVector& g, BigMatrix& K) const {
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

    const MotionMap& H_;
    int n_;
    bool free_;
    bool planar_ = false;  // the planar fast path applies (planarBarrier())
    std::vector<Limit> limits_;
    std::vector<Eigen::Vector3d> moving_points_, start_points_;
    Goal goal_ = Goal::PhaseOne;
    int coordinate_ = 0;
    double sign_ = 1;
};

// Barrier weights grow by this factor; the path ends when m/t, the bound on the
// objective's distance from its optimum, is below the gap.
constexpr double kGrowth = 100;
// Z has an interior when some pose keeps every constraint this far inside [mm].
constexpr double kInteriorDepth_mm = 1e-9;

bool followPath(const ZoneBarrier& b, Pose& pose, double t0, double gap, int& steps) {
    double s = 0;
    for (double t = t0;; t *= kGrowth) {
        if (!b.centre(pose, s, t, steps)) return false;
        if (b.constraints() / t < gap) return true;
    }
}

NeutralZone bound(const GeneralizedLoads& loads, const Pose& found, const Pose& start, BarrierPath path);

}  // namespace

NeutralZone neutralZone(const GeneralizedLoads& loads, const Pose& found, const Pose& start, BarrierPath path) {
    const auto t0 = std::chrono::steady_clock::now();
    NeutralZone zone = bound(loads, found, start, path);
    zone.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return zone;
}

namespace {

NeutralZone bound(const GeneralizedLoads& loads, const Pose& found, const Pose& start, BarrierPath path) {
    const bool free_joint = !loads.forces().planar();
    NeutralZone zone = pointZone(found, free_joint);
    ZoneBarrier barrier(loads, start, path);
    const int m = barrier.constraints();

    // Phase I: the smallest s with every h_i ≤ s, far enough to tell an interior from none.
    Pose interior = found;
    constexpr double kMargin_mm = 1e-3;
    double s = std::max(0.0, barrier.maxLimit(found)) + kMargin_mm;
    barrier.setGoal(ZoneBarrier::Goal::PhaseOne);
    bool has_interior = false;
    for (double t = m / kMargin_mm; t < 1e16; t *= kGrowth) {
        if (!barrier.centre(interior, s, t, zone.newton_steps)) break;
        if (s < 0) {
            has_interior = true;
            break;
        }
        if (s - m / t > -kInteriorDepth_mm) break;  // the minimax of the h_i is ≥ −depth
    }
    if (!has_interior) return zone;

    zone.exists = true;
    const std::vector<std::string> names = zoneCoordinateNames(free_joint);
    for (size_t k = 0; k < names.size(); ++k) {
        ZoneRange& r = zone.ranges[k];
        for (const double sign : {1.0, -1.0}) {
            Pose p = interior;
            barrier.setGoal(ZoneBarrier::Goal::Coordinate, static_cast<int>(k), sign);
            if (!followPath(barrier, p, m / 1.0, 1e-8, zone.newton_steps)) zone.bounded = false;
            const double value = zoneCoordinates(p, free_joint)[k];
            if (sign > 0) {
                r.lo = value;
                r.lo_pose = p;
            } else {
                r.hi = value;
                r.hi_pose = p;
            }
        }
    }
    // The rest rule: the start pose if it is in Z, else the nearest pose of Z to it.
    if (barrier.maxLimit(start) <= 0) {
        zone.rest = start;
    } else {
        Pose p = interior;
        barrier.setGoal(ZoneBarrier::Goal::Distance);
        if (!followPath(barrier, p, m / 1.0, 1e-11, zone.newton_steps)) zone.bounded = false;
        zone.rest = p;
    }
    return zone;
}

}  // namespace

}  // namespace ankle
