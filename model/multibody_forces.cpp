#include "model/multibody_forces.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "description/joint_types.h"
#include "description/validate.h"

namespace ankle {
namespace {

constexpr double kNmmPerNm = 1000.0;

}  // namespace

MultibodyForces::MultibodyForces(const ModelDescription& model, const TreeKinematics& kinematics)
    : kinematics_(kinematics), planar_(planarModel(model)) {
    const auto point = [&](const std::string& body, const Eigen::Vector3d& p) {
        return BodyPoint{kinematics.bodyIndex(body), projected(model, p)};
    };
    for (const Ligament& l : model.ligaments) {
        MultibodyElement e;
        e.name = l.name;
        e.points.push_back(point(l.origin.body, l.origin.point_mm));
        for (const Attachment& v : l.via) e.points.push_back(point(v.body, v.point_mm));
        e.points.push_back(point(l.insertion.body, l.insertion.point_mm));
        e.law = makeLigamentLaw(l.law, l.parameters);
        e.slack_mm = slackLength(model, l);
        elements_.push_back(e);
    }
    ligament_count_ = static_cast<int>(elements_.size());
    for (const ContactPair& p : model.contacts) {
        MultibodyElement e;
        e.name = p.name;
        e.kind = ElementKind::Contact;
        e.geometry = p.geometry;
        switch (p.geometry) {
            case ContactGeometry::SpherePair:
                e.points = {point(p.first.body, p.first.centre_mm), point(p.second.body, p.second.centre_mm)};
                e.hertz = HertzLaw::sphereSphere(p.ballInSocket(), p.first.radius_mm, p.second.radius_mm, p.first.E_MPa,
                                                 p.first.nu, p.second.E_MPa, p.second.nu);
                break;
            case ContactGeometry::SpherePlane:
                e.points = {point(p.second.body, p.second.centre_mm), point(p.plane.body, p.plane.point_mm)};
                e.normal_local = projected(model, p.plane.normal).normalized();
                e.hertz =
                    HertzLaw::spherePlane(p.second.radius_mm, p.second.E_MPa, p.second.nu, p.plane.E_MPa, p.plane.nu);
                break;
        }
        elements_.push_back(e);
    }
    const Load& ld = model.load;
    loaded_body_ = ld.body.empty() ? -1 : kinematics.bodyIndex(ld.body);
    if (loaded_body_ < 0)
        for (int b = 0; b < static_cast<int>(model.bodies.size()); ++b)
            if (!model.bodies[b].fixed) loaded_body_ = b;
    force_sweep_ = ld.force_sweep;
    sweep_axis_ = ld.sweep_axis.normalized();
    load_point_mm_ = projected(model, ld.point_mm);
    constant_moment_Nmm_ = kNmmPerNm * ld.constant_moment_Nm;
    constant_force_N_ = ld.constant_force_N;
    for (const MultibodyElement& e : elements_) work_.push_back(workFor(e));
}

MultibodyForces::ElementWork MultibodyForces::workFor(const MultibodyElement& e) const {
    ElementWork w;
    for (const BodyPoint& p : e.points)
        for (int m : kinematics_.path(p.body))
            if (std::find(w.coordinates.begin(), w.coordinates.end(), m) == w.coordinates.end())
                w.coordinates.push_back(m);
    // Ascending, so that those of one joint or one chain make a block of Q and K.
    std::sort(w.coordinates.begin(), w.coordinates.end());
    if (!w.coordinates.empty() &&
        w.coordinates.back() - w.coordinates.front() + 1 == static_cast<int>(w.coordinates.size()))
        w.first = w.coordinates.front();
    for (const BodyPoint& p : e.points) {
        std::vector<int> columns;
        for (int m : kinematics_.path(p.body))
            columns.push_back(
                static_cast<int>(std::find(w.coordinates.begin(), w.coordinates.end(), m) - w.coordinates.begin()));
        w.columns.push_back(columns);
    }
    const Eigen::Index k = static_cast<Eigen::Index>(w.coordinates.size());
    // Columns off a point's path stay zero: jacobian() writes only its own.
    w.J.assign(e.points.size(), Matrix3X::Zero(3, k));
    w.Jn = Matrix3X::Zero(3, k);
    w.D.resize(3, k);
    w.path = PathWork<3, Eigen::Dynamic>(k);
    w.grad.resize(k);
    w.K.resize(k, k);
    w.xs.resize(e.points.size());
    w.us.resize(e.points.size());
    w.ls.resize(e.points.size());
    return w;
}

double MultibodyForces::measure(const MultibodyElement& e, const Configuration& c) const {
    if (!e.isPath()) {
        const Pose& plane = c.bodies[e.points[1].body];
        return (location(e.points[0], c) - location(e.points[1], c)).dot(plane.R * e.normal_local);
    }
    double m = 0;
    for (std::size_t s = 0; s + 1 < e.points.size(); ++s)
        m += (location(e.points[s + 1], c) - location(e.points[s], c)).norm();
    return m;
}

void MultibodyForces::measureGradient(const MultibodyElement& e, const Configuration& c, Eigen::VectorXd& grad) const {
    const int n = kinematics_.coordinateCount();
    grad.setZero(n);
    const auto pointJacobian = [&](const BodyPoint& p, const Eigen::Vector3d& x, bool direction) {
        Matrix3X J = Matrix3X::Zero(3, n);
        kinematics_.jacobian(c, p.body, x, direction, kinematics_.path(p.body), J);
        return J;
    };
    if (!e.isPath()) {
        // m = (x_c − x_p)·n̂, n̂ turning with the plane's body.
        const Eigen::Vector3d xc = location(e.points[0], c), xp = location(e.points[1], c);
        const Eigen::Vector3d normal = c.bodies[e.points[1].body].R * e.normal_local;
        grad.noalias() +=
            (pointJacobian(e.points[0], xc, false) - pointJacobian(e.points[1], xp, false)).transpose() * normal;
        grad.noalias() += pointJacobian(e.points[1], normal, true).transpose() * (xc - xp);
        return;
    }
    // m = Σ |x_{s+1} − x_s|, ∂m/∂x_s = u_{s−1} − u_s.
    const std::size_t np = e.points.size();
    for (std::size_t s = 0; s + 1 < np; ++s) {
        const Eigen::Vector3d a = location(e.points[s], c), b = location(e.points[s + 1], c);
        const Eigen::Vector3d u = (b - a).normalized();
        grad.noalias() += pointJacobian(e.points[s + 1], b, false).transpose() * u;
        grad.noalias() -= pointJacobian(e.points[s], a, false).transpose() * u;
    }
}

ElementReport MultibodyForces::report(const MultibodyElement& e, const Configuration& c) const {
    const double m = measure(e, c);
    return elementReport(e.kind, m, e.at(m), e.slack_mm, e.hertz);
}

void MultibodyForces::evaluate(const Configuration& c, double sweep, MultibodyLoads& out, bool with_stiffness) const {
    const int n = kinematics_.coordinateCount();
    out.Q.setZero(n);
    if (with_stiffness) out.K.setZero(n, n);
    // Every path's geometry first, then every law, then every path's derivatives: the
    // elements' square roots, divisions and exponentials are independent of one another,
    // and apart they overlap where each element's own would wait on them.
    for (std::size_t i = 0; i < elements_.size(); ++i)
        if (elements_[i].isPath()) measurePath(elements_[i], work_[i], c);
    for (std::size_t i = 0; i < elements_.size(); ++i)
        if (elements_[i].isPath()) work_[i].v = elements_[i].at(work_[i].m);
    for (std::size_t i = 0; i < elements_.size(); ++i) {
        const MultibodyElement& e = elements_[i];
        if (e.isPath()) addPath(e, work_[i], c, work_[i].v, out, with_stiffness);
        else addSpherePlane(e, work_[i], c, out, with_stiffness);
    }

    const Eigen::Vector3d M = (force_sweep_ ? 0.0 : kNmmPerNm * sweep) * sweep_axis_ + constant_moment_Nmm_;
    addMoment(M, c, out, with_stiffness);
    const Pose& loaded = c.bodies[loaded_body_];
    if (force_sweep_)
        addForce(loaded_body_, loaded.toFixed(load_point_mm_), sweep * sweep_axis_, c, out, with_stiffness);
    if (!constant_force_N_.isZero(0.0)) addForce(loaded_body_, loaded.p_mm, constant_force_N_, c, out, with_stiffness);
}

bool MultibodyForces::loadsHavePotential() const {
    const auto hasPotential = [&](const Eigen::Vector3d& M) {
        return M.isZero(0.0) || (planar_ && M.x() == 0 && M.y() == 0);
    };
    return (force_sweep_ || hasPotential(sweep_axis_)) && hasPotential(constant_moment_Nmm_);
}

double MultibodyForces::loadPotential(const Configuration& c, double sweep) const {
    const Pose& loaded = c.bodies[loaded_body_];
    double v = -constant_force_N_.dot(loaded.p_mm);
    if (force_sweep_) v -= sweep * sweep_axis_.dot(loaded.toFixed(load_point_mm_));
    // About z in the plane: the loaded body's rotation is the sum of its path's rotations.
    const double M_z = (force_sweep_ ? 0.0 : kNmmPerNm * sweep) * sweep_axis_.z() + constant_moment_Nmm_.z();
    for (int m : kinematics_.path(loaded_body_))
        if (kinematics_.mobilities()[m].rotation) v -= M_z * c.q[m];
    return v;
}

void MultibodyForces::sweepDerivative(const Configuration& c, MultibodyLoads& out) const {
    out.Q.setZero(kinematics_.coordinateCount());
    if (force_sweep_)
        addForce(loaded_body_, c.bodies[loaded_body_].toFixed(load_point_mm_), sweep_axis_, c, out, false);
    else addMoment(kNmmPerNm * sweep_axis_, c, out, false);
}

void MultibodyForces::addMoment(const Eigen::Vector3d& M, const Configuration& c, MultibodyLoads& out,
                                bool with_stiffness) const {
    // Q_i = M·a_i over the loaded body's rotations; an outer rotation l turns an inner
    // axis a_i by a_l × a_i.
    const std::vector<int>& path = kinematics_.path(loaded_body_);
    const std::vector<Mobility>& mob = kinematics_.mobilities();
    for (std::size_t k = 0; k < path.size(); ++k) {
        const int i = path[k];
        if (!mob[i].rotation) continue;
        out.Q[i] += M.dot(c.axis[i]);
        if (!with_stiffness) continue;
        for (std::size_t o = 0; o < k; ++o) {
            const int l = path[o];
            if (mob[l].rotation) out.K(i, l) -= M.dot(c.axis[l].cross(c.axis[i]));
        }
    }
}

void MultibodyForces::measureDerivatives(std::size_t i, const Configuration& c, MultibodyLoads& out) const {
    const int n = kinematics_.coordinateCount();
    out.Q.setZero(n);
    out.K.setZero(n, n);
    LawValue unit;
    unit.tension_N = 1;
    const MultibodyElement& e = elements_[i];
    if (e.isPath()) {
        measurePath(e, work_[i], c);
        addPath(e, work_[i], c, unit, out, true);
    } else addSpherePlane(e, work_[i], c, out, true, &unit);
}

void MultibodyForces::addForce(int body, const Eigen::Vector3d& x, const Eigen::Vector3d& F, const Configuration& c,
                               MultibodyLoads& out, bool with_stiffness) const {
    const std::vector<int>& path = kinematics_.path(body);
    J_load_.setZero(3, kinematics_.coordinateCount());
    kinematics_.jacobian(c, body, x, false, path, J_load_);
    out.Q.noalias() += J_load_.transpose() * F;
    if (!with_stiffness) return;
    // K = −dQ/dq = −Σ F·∂²x/∂q∂q
    kinematics_.addCurvature(c, body, J_load_, -F, path, out.K);
}

void MultibodyForces::measurePath(const MultibodyElement& e, ElementWork& w, const Configuration& c) const {
    const std::size_t np = e.points.size();
    double m = 0;
    for (std::size_t s = 0; s < np; ++s) w.xs[s] = location(e.points[s], c);
    for (std::size_t s = 0; s + 1 < np; ++s) {
        const Eigen::Vector3d dseg = w.xs[s + 1] - w.xs[s];
        w.ls[s] = dseg.norm();
        w.us[s] = dseg / w.ls[s];
        m += w.ls[s];
    }
    w.m = m;
}

void MultibodyForces::addPath(const MultibodyElement& e, ElementWork& w, const Configuration& c, const LawValue& v,
                              MultibodyLoads& out, bool with_stiffness) const {
    if (v.tension_N == 0 && v.stiffness_N_mm == 0) return;
    if (planar_) assembleSized<2>(e, w, c, v, out, with_stiffness);
    else assembleSized<3>(e, w, c, v, out, with_stiffness);
}

template <int Dim>
void MultibodyForces::assembleSized(const MultibodyElement& e, ElementWork& w, const Configuration& c,
                                    const LawValue& v, MultibodyLoads& out, bool with_stiffness) const {
    // Fixed sizes for an element's usual few coordinates: Eigen unrolls them. More take the
    // 3D workspace (exact in the plane too).
    const Eigen::Index k = static_cast<Eigen::Index>(w.coordinates.size());
    switch (k) {
        case 1: return assemblePath<Dim>(e, w, c, v, PathWork<Dim, 1>(k), out, with_stiffness);
        case 2: return assemblePath<Dim>(e, w, c, v, PathWork<Dim, 2>(k), out, with_stiffness);
        case 3: return assemblePath<Dim>(e, w, c, v, PathWork<Dim, 3>(k), out, with_stiffness);
        case 4: return assemblePath<Dim>(e, w, c, v, PathWork<Dim, 4>(k), out, with_stiffness);
        case 5: return assemblePath<Dim>(e, w, c, v, PathWork<Dim, 5>(k), out, with_stiffness);
        case 6: return assemblePath<Dim>(e, w, c, v, PathWork<Dim, 6>(k), out, with_stiffness);
        default: return assemblePath<3>(e, w, c, v, w.path, out, with_stiffness);
    }
}

template <int Dim, class Work>
void MultibodyForces::assemblePath(const MultibodyElement& e, const ElementWork& w, const Configuration& c,
                                   const LawValue& v, Work&& b, MultibodyLoads& out, bool with_stiffness) const {
    // m = Σ |x_{s+1} − x_s|, ∂m/∂x_s = u_{s−1} − u_s.
    const std::size_t np = e.points.size();
    const std::vector<Eigen::Vector3d>& us = w.us;
    const double T = v.tension_N;
    b.grad.setZero();
    if (with_stiffness) b.K.setZero();
    // ∂x/∂q at this point and the last, alternating between the two buffers.
    auto* cur = &b.cur;
    auto* prev = &b.prev;
    bool prev_moves = false;
    for (std::size_t s = 0; s < np; ++s) {
        const int body = e.points[s].body;
        // A point on the fixed body does not move: its ∂x/∂q and curvature vanish.
        const bool moves = !kinematics_.path(body).empty();
        using VectorD = Eigen::Matrix<double, Dim, 1>;
        VectorD g = VectorD::Zero();
        if (s > 0) g += us[s - 1].head<Dim>();
        if (s + 1 < np) g -= us[s].head<Dim>();
        if (moves) {
            cur->setZero();
            kinematics_.jacobian(c, body, w.xs[s], false, w.columns[s], *cur);
            b.grad.noalias() += cur->transpose() * g;
        }
        if (with_stiffness && (moves || prev_moves)) {
            if (s > 0) {
                // The segment's curvature: (I − u uᵀ)/l on the difference of its ends'
                // motions D (a fixed end's motion is zero).
                if (!moves) b.D = -*prev;
                else if (!prev_moves) b.D = *cur;
                else b.D = *cur - *prev;
                const VectorD u = us[s - 1].head<Dim>();
                if constexpr (Dim == 2) {
                    // In the plane I − u uᵀ = n nᵀ with n ⟂ u: a rank-one term.
                    const auto nD = (b.D.transpose() * Eigen::Vector2d(-u.y(), u.x())).eval();
                    b.K.noalias() += ((T / w.ls[s - 1]) * nD) * nD.transpose();
                } else {
                    Eigen::Matrix<double, Dim, Dim> P = -u * u.transpose();
                    P.diagonal().array() += 1.0;
                    const auto PD = ((T / w.ls[s - 1]) * P * b.D).eval();
                    b.K.noalias() += b.D.transpose() * PD;
                }
            }
            if (moves) kinematics_.addCurvature(c, body, *cur, VectorD(T * g), w.columns[s], b.K);
        }
        std::swap(cur, prev);
        prev_moves = moves;
    }
    if (with_stiffness) b.K.noalias() += v.stiffness_N_mm * b.grad * b.grad.transpose();
    scatter(w, T, b.grad, b.K, out, with_stiffness);
}

template <class Grad, class Stiffness>
void MultibodyForces::scatter(const ElementWork& w, double tension_N, const Grad& grad, const Stiffness& K,
                              MultibodyLoads& out, bool with_stiffness) const {
    const Eigen::Index k = grad.size();
    constexpr int N = Stiffness::RowsAtCompileTime;
    if constexpr (N != Eigen::Dynamic) {
        // Fixed-size blocks for a fixed-size K: unrolled.
        if (w.first >= 0) {
            out.Q.template segment<N>(w.first) -= tension_N * grad;
            if (with_stiffness) out.K.template block<N, N>(w.first, w.first) += K;
            return;
        }
    }
    const std::vector<int>& q = w.coordinates;
    for (Eigen::Index i = 0; i < k; ++i) out.Q[q[i]] -= tension_N * grad[i];
    if (!with_stiffness) return;
    for (Eigen::Index j = 0; j < k; ++j)
        for (Eigen::Index i = 0; i < k; ++i) out.K(q[i], q[j]) += K(i, j);
}

void MultibodyForces::addSpherePlane(const MultibodyElement& e, ElementWork& w, const Configuration& c,
                                     MultibodyLoads& out, bool with_stiffness, const LawValue* unit) const {
    // m = (x_c − x_p)·n̂, n̂ turning with the plane's body.
    const BodyPoint& centre = e.points[0];
    const BodyPoint& on_plane = e.points[1];
    const Eigen::Vector3d xc = location(centre, c), xp = location(on_plane, c);
    const Eigen::Vector3d normal = c.bodies[on_plane.body].R * e.normal_local;
    const Eigen::Vector3d d = xc - xp;
    const LawValue v = unit ? *unit : e.at(d.dot(normal));
    if (v.tension_N == 0 && v.stiffness_N_mm == 0) return;
    Matrix3X& Jc = w.J[0];
    Matrix3X& Jp = w.J[1];
    kinematics_.jacobian(c, centre.body, xc, false, w.columns[0], Jc);
    kinematics_.jacobian(c, on_plane.body, xp, false, w.columns[1], Jp);
    kinematics_.jacobian(c, on_plane.body, normal, true, w.columns[1], w.Jn);
    w.D = Jc - Jp;
    w.grad.noalias() = w.D.transpose() * normal;
    w.grad.noalias() += w.Jn.transpose() * d;
    const double T = v.tension_N;
    if (with_stiffness) {
        w.K.noalias() = v.stiffness_N_mm * w.grad * w.grad.transpose();
        w.K.noalias() += T * w.D.transpose() * w.Jn;
        w.K.noalias() += T * w.Jn.transpose() * w.D;
        kinematics_.addCurvature(c, centre.body, Jc, T * normal, w.columns[0], w.K);
        kinematics_.addCurvature(c, on_plane.body, Jp, -T * normal, w.columns[1], w.K);
        kinematics_.addCurvature(c, on_plane.body, w.Jn, T * d, w.columns[1], w.K);
    }
    scatter(w, T, w.grad, w.K, out, with_stiffness);
}

}  // namespace ankle
