#include "model/tree_zone.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "model/response_derivatives.h"
#include "model/zone_barrier.h"

namespace ankle {
namespace {

// The barrier problems over Z in the free coordinates x (plus, for phase I, the bound s
// on every constraint): f = t·goal − Σ log(a_i), a_i = s − h_i (phase I) or −h_i, with
// h_i = sign_i·(m_i − limit_i) ≤ 0 in Z.
class TreeZoneBarrier {
public:
    enum class Goal { PhaseOne, Coordinate, Distance, Response };

    TreeZoneBarrier(const MultibodySystem& system, const Eigen::VectorXd& reference, const ZoneScope& scope)
        : system_(system), forces_(system.forces()), free_(scope.coordinates), elements_(scope.elements) {
        Configuration c;
        system.configure(reference, c);
        for (const int i : elements_) {
            const MultibodyElement& e = forces_.elements()[i];
            // A ligament's path is taut above its slack; a contact touches where its
            // penetration is positive, which is linear in the measure (model/force_laws.h).
            Limit l{1, e.slack_mm};
            if (e.kind == ElementKind::Contact) {
                l.limit_mm = e.hertz.gap_mm;
                l.sign = e.hertz.penetration(e.hertz.gap_mm + 1) > 0 ? 1 : -1;
            }
            limits_.push_back(l);
            for (const BodyPoint& p : e.points)
                if (!system.kinematics().path(p.body).empty())
                    moving_.push_back(MovingPoint{p, forces_.location(p, c)});
        }
    }

    int constraints() const { return static_cast<int>(limits_.size()); }
    int dofs() const { return static_cast<int>(free_.size()); }

    double maxLimit(const Eigen::VectorXd& q) const {
        Configuration c;
        system_.configure(q, c);
        double m = -INFINITY;
        for (std::size_t i = 0; i < limits_.size(); ++i) m = std::max(m, h(i, c));
        return m;
    }

    // The rest rule's sum of squared displacements at q [mm²].
    double distance(const Eigen::VectorXd& q) const {
        Configuration c;
        system_.configure(q, c);
        return goal(q, c, 0, Goal::Distance);
    }

    void setGoal(Goal goal, int coordinate = 0, double sign = 1) {
        goal_ = goal;
        coordinate_ = coordinate;
        sign_ = sign;
    }

    // Centres the barrier at weight t from (q, s); false where Newton stalls or the goal
    // runs off (an unbounded set).
    bool centre(Eigen::VectorXd& q, double& s, double t, int& steps) const {
        return centreBarrier(*this, q, s, t, steps);
    }

private:
    template <class Barrier, class Point>
    friend bool ankle::centreBarrier(const Barrier& b, Point& point, double& s, double t, int& steps);
    using Vector = Eigen::VectorXd;
    using Matrix = Eigen::MatrixXd;
    static constexpr int kCentringSteps = 200;
    static constexpr bool kCentredAtCap = false;

    struct Limit {
        double sign = 1, limit_mm = 0;
    };
    struct MovingPoint {
        BodyPoint point;
        Eigen::Vector3d reference_mm;
    };
    // A coordinate beyond this [rad, mm] has left any joint's range: the goal is unbounded.
    static constexpr double kFar = 1e4;

    double h(std::size_t i, const Configuration& c) const {
        return limits_[i].sign * (forces_.measure(forces_.elements()[elements_[i]], c) - limits_[i].limit_mm);
    }

    int unknowns() const { return dofs() + (phaseOne() ? 1 : 0); }
    bool phaseOne() const { return goal_ == Goal::PhaseOne; }
    bool farAway(const Eigen::VectorXd& q) const { return q.cwiseAbs().maxCoeff() > kFar; }
    static double dot(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return a.dot(b); }

    // step = −(H + λI)⁻¹ g by Cholesky; false where H + λI is not positive definite.
    bool newtonStep(const Eigen::MatrixXd& H, double lambda, const Eigen::VectorXd& g, Eigen::VectorXd& step) const {
        shifted_ = H;
        shifted_.diagonal().array() += lambda;
        llt_.compute(shifted_);
        if (llt_.info() != Eigen::Success) return false;
        step = -llt_.solve(g);
        return true;
    }

    Eigen::VectorXd displaced(const Eigen::VectorXd& q, const Eigen::VectorXd& step) const {
        Eigen::VectorXd out = q;
        for (std::size_t k = 0; k < free_.size(); ++k) out[free_[k]] += step[static_cast<Eigen::Index>(k)];
        return out;
    }

    double goal(const Eigen::VectorXd& q, const Configuration& c, double s) const { return goal(q, c, s, goal_); }
    double goal(const Eigen::VectorXd& q, const Configuration& c, double s, Goal which) const {
        switch (which) {
            case Goal::PhaseOne: return s;
            case Goal::Coordinate: return sign_ * q[free_[coordinate_]];
            case Goal::Distance: {
                double sum = 0;
                for (const MovingPoint& p : moving_)
                    sum += (forces_.location(p.point, c) - p.reference_mm).squaredNorm();
                return sum;
            }
            case Goal::Response: return sign_ * system_.response(c);
        }
        return 0;
    }

    // From all coordinates' derivatives to the free ones'.
    void addFree(const Eigen::VectorXd& g_all, const Eigen::MatrixXd& H_all, double weight, Eigen::VectorXd& g,
                 Eigen::MatrixXd& H) const {
        for (int j = 0; j < dofs(); ++j) g[j] += weight * g_all[free_[j]];
        addFreeHessian(H_all, weight, H);
    }

    void addFreeHessian(const Eigen::MatrixXd& H_all, double weight, Eigen::MatrixXd& H) const {
        const int m = dofs();
        for (int j = 0; j < m; ++j)
            for (int i = 0; i < m; ++i) H(i, j) += weight * H_all(free_[i], free_[j]);
    }

    // The distance's gradient 2 Σ Jᵀd and Hessian 2 Σ (JᵀJ + d·∂²x), weighted by t.
    void addDistance(const Configuration& c, double t, Eigen::VectorXd& g, Eigen::MatrixXd& H) const {
        const int n = system_.kinematics().coordinateCount();
        Eigen::VectorXd g_all = Eigen::VectorXd::Zero(n);
        Eigen::MatrixXd H_all = Eigen::MatrixXd::Zero(n, n);
        Matrix3X J(3, n);
        for (const MovingPoint& p : moving_) {
            const Eigen::Vector3d x = forces_.location(p.point, c);
            const Eigen::Vector3d d = x - p.reference_mm;
            const std::vector<int>& path = system_.kinematics().path(p.point.body);
            J.setZero();
            system_.kinematics().jacobian(c, p.point.body, x, false, path, J);
            g_all.noalias() += 2 * J.transpose() * d;
            H_all.noalias() += 2 * J.transpose() * J;
            system_.kinematics().addCurvature(c, p.point.body, J, 2 * d, path, H_all);
        }
        addFree(g_all, H_all, t, g, H);
    }

    // The response's gradient and Hessian, weighted.
    void addResponse(const Configuration& c, double weight, Eigen::VectorXd& g, Eigen::MatrixXd& H) const {
        const int n = system_.kinematics().coordinateCount();
        Eigen::VectorXd g_all = Eigen::VectorXd::Zero(n);
        Eigen::MatrixXd H_all = Eigen::MatrixXd::Zero(n, n);
        addResponseDerivatives(system_, c, weight, g_all, H_all);
        addFree(g_all, H_all, 1, g, H);
    }

    bool evaluate(const Eigen::VectorXd& q, double s, double t, double& f, Eigen::VectorXd* g,
                  Eigen::MatrixXd* H) const {
        const bool phase_one = goal_ == Goal::PhaseOne;
        const int m = dofs();
        Configuration& c = config_;
        system_.configure(q, c);
        f = t * goal(q, c, s);
        if (g) {
            g->setZero();
            H->setZero();
        }
        double g_s = 0, h_ss = 0;
        Eigen::VectorXd& h_xs = h_xs_;
        Eigen::VectorXd& dh = dh_;
        h_xs.setZero(m);
        dh.resize(m);
        for (std::size_t i = 0; i < limits_.size(); ++i) {
            const double a = (phase_one ? s : 0) - h(i, c);
            if (!(a > 0)) return false;
            f -= std::log(a);
            if (!g) continue;
            // ∇h = sign ∇m = −sign Q_unit; −log a has gradient ∇h/a and Hessian
            // ∇h∇hᵀ/a² + ∇²h/a.
            forces_.measureDerivatives(elements_[i], c, unit_);
            const double sign = limits_[i].sign, inv_a = 1 / a;
            for (int k = 0; k < m; ++k) dh[k] = -sign * unit_.Q[free_[k]];
            addFreeHessian(unit_.K, sign * inv_a, *H);
            g->head(m) += inv_a * dh;
            H->topLeftCorner(m, m).noalias() += (inv_a * inv_a) * dh * dh.transpose();
            if (phase_one) {
                g_s -= inv_a;
                h_xs -= (inv_a * inv_a) * dh;
                h_ss += inv_a * inv_a;
            }
        }
        if (!std::isfinite(f)) return false;
        if (!g) return true;
        switch (goal_) {
            case Goal::PhaseOne:
                (*g)[m] = g_s + t;
                H->col(m).head(m) = h_xs;
                H->row(m).head(m) = h_xs.transpose();
                (*H)(m, m) = h_ss;
                break;
            case Goal::Coordinate: (*g)[coordinate_] += t * sign_; break;
            case Goal::Distance: addDistance(c, t, *g, *H); break;
            case Goal::Response: addResponse(c, t * sign_, *g, *H); break;
        }
        return g->allFinite() && H->allFinite();
    }

    const MultibodySystem& system_;
    const MultibodyForces& forces_;
    const std::vector<int> free_;      // the coordinates that vary
    const std::vector<int> elements_;  // indices into forces_.elements(); limits_ per entry
    std::vector<Limit> limits_;
    std::vector<MovingPoint> moving_;
    Goal goal_ = Goal::PhaseOne;
    int coordinate_ = 0;
    double sign_ = 1;
    mutable MultibodyLoads unit_;
    mutable Configuration config_;  // evaluate()'s workspaces
    mutable Eigen::VectorXd h_xs_, dh_;
    mutable Eigen::MatrixXd shifted_;
    mutable Eigen::LLT<Eigen::MatrixXd> llt_;
};

double responseAt(const MultibodySystem& system, const Eigen::VectorXd& q) {
    Configuration c;
    system.configure(q, c);
    return system.response(c);
}

// The response's range over Z from an interior point; a point at the rest where a path fails.
TreeResponseRange responseRange(const MultibodySystem& system, TreeZoneBarrier& barrier,
                                const Eigen::VectorXd& interior, const Eigen::VectorXd& rest, int& steps) {
    TreeResponseRange r;
    r.rest = r.lo = r.hi = responseAt(system, rest);
    r.lo_q = r.hi_q = rest;
    Eigen::VectorXd ends[2] = {interior, interior};
    for (int k = 0; k < 2; ++k) {
        barrier.setGoal(TreeZoneBarrier::Goal::Response, 0, k == 0 ? 1.0 : -1.0);
        if (!followPath(barrier, ends[k], barrier.constraints() / 1.0, 1e-8, steps)) return r;
    }
    r.found = true;
    r.lo_q = ends[0];
    r.hi_q = ends[1];
    // Each end is within the gap of its optimum: the rest's value, itself in Z, bounds it.
    r.lo = std::min(responseAt(system, r.lo_q), r.rest);
    r.hi = std::max(responseAt(system, r.hi_q), r.rest);
    return r;
}

// The whole model: every free coordinate, every element.
ZoneScope wholeModel(const MultibodySystem& system) {
    ZoneScope scope;
    scope.coordinates = system.freeCoordinates();
    for (int i = 0; i < static_cast<int>(system.forces().elements().size()); ++i) scope.elements.push_back(i);
    return scope;
}

// Two rest rule ends closer than this [mm², relative above 1 mm²] are one minimum.
constexpr double kRestGap_mm2 = 1e-8;

TreeZone bound(const MultibodySystem& system, const Eigen::VectorXd& reference, const Eigen::VectorXd& from,
               const ZoneScope& scope) {
    TreeZone zone = treePointZone(system, from);
    TreeZoneBarrier barrier(system, reference, scope);
    const int m = barrier.constraints();
    if (m == 0) return zone;

    // A start already inside Z by the interior's depth is an interior point. Else phase I's
    // first gap is the start's largest constraint's size, up to 1 mm: its centre is then a
    // few Newton steps away, where a gap of 1e-3 mm from a start millimetres outside Z
    // takes hundreds of damped ones (a knee's, for one); past 1 mm the first barrier is so
    // flat that its centring stalls on round-off. Where a centring stalls all the same,
    // phase I is tried again from the start with the narrow first gap.
    Eigen::VectorXd interior = from;
    const double limit = barrier.maxLimit(from);
    bool stalled = false;
    if (!(limit < -kInteriorDepth_mm) &&
        !findInterior(barrier, interior, limit, zone.newton_steps, std::clamp(std::abs(limit), 1e-3, 1.0), &stalled)) {
        interior = from;
        if (!stalled || !findInterior(barrier, interior, limit, zone.newton_steps)) return zone;
    }

    zone.exists = true;
    zone.rest = interior;
    const std::vector<int>& free = scope.coordinates;
    std::vector<Eigen::VectorXd> starts = {interior};  // the rest rule's, below
    for (int k = 0; k < barrier.dofs(); ++k) {
        ZoneRange& r = zone.ranges[free[k]];
        for (const double sign : {1.0, -1.0}) {
            Eigen::VectorXd q = interior;
            barrier.setGoal(TreeZoneBarrier::Goal::Coordinate, k, sign);
            if (followPath(barrier, q, m / 1.0, 1e-8, zone.newton_steps)) starts.push_back(q);
            else zone.bounded = false;
            (sign > 0 ? r.lo : r.hi) = system.coordinateValue(q, free[k]);
        }
    }
    // The rest rule: the reference if it is in Z, else the configuration of Z nearest it;
    // the coordinates outside the scope stay where `from` has them.
    Eigen::VectorXd in_scope = from;
    for (const int k : free) in_scope[k] = reference[k];
    if (barrier.maxLimit(in_scope) <= 0) {
        zone.rest = in_scope;
    } else {
        // Z need not be convex, and the distance may then have several local minima: a path
        // from the interior and one from each coordinate's end, the nearest of their ends
        // taken. Another start's end replaces the first only where it is nearer by more than
        // the paths' gap, so that ends at one minimum do not trade places by roundoff.
        barrier.setGoal(TreeZoneBarrier::Goal::Distance);
        double best = INFINITY;
        for (const Eigen::VectorXd& start : starts) {
            Eigen::VectorXd q = start;
            if (!followPath(barrier, q, m / 1.0, 1e-11, zone.newton_steps)) continue;
            const double d = barrier.distance(q);
            if (!std::isfinite(best) || d < best - kRestGap_mm2 * (1 + best)) {
                best = d;
                zone.rest = q;
            }
        }
        if (!std::isfinite(best)) zone.bounded = false;
    }
    zone.response = responseRange(system, barrier, interior, zone.rest, zone.newton_steps);
    // The held coordinates' ranges, and those outside the scope, are their values.
    for (int i = 0; i < system.kinematics().coordinateCount(); ++i)
        if (std::find(free.begin(), free.end(), i) == free.end())
            zone.ranges[i].lo = zone.ranges[i].hi = system.coordinateValue(zone.rest, i);
    return zone;
}

}  // namespace

TreeZone treePointZone(const MultibodySystem& system, const Eigen::VectorXd& q) {
    TreeZone z;
    z.rest = q;
    z.response.rest = z.response.lo = z.response.hi = responseAt(system, q);
    z.response.lo_q = z.response.hi_q = q;
    const std::vector<std::string> names = system.coordinateColumns();
    for (std::size_t i = 0; i < names.size(); ++i) {
        const double v = system.coordinateValue(q, static_cast<int>(i));
        ZoneRange r;
        r.name = names[i];
        r.lo = r.hi = v;
        z.ranges.push_back(r);
    }
    return z;
}

ZoneScope unloadedSubtrees(const MultibodySystem& system, const Eigen::VectorXd& q, double tolerance_N) {
    const TreeKinematics& kin = system.kinematics();
    const MultibodyForces& forces = system.forces();
    Configuration c;
    system.configure(q, c);
    std::vector<bool> unloaded;
    for (const MultibodyElement& e : forces.elements())
        unloaded.push_back(std::abs(e.at(forces.measure(e, c)).tension_N) < tolerance_N);
    if (std::find(unloaded.begin(), unloaded.end(), true) == unloaded.end()) return {};
    const bool constant_load = !forces.constantMoment().isZero(0.0) || !forces.constantForce().isZero(0.0);
    const auto prefix = [](const std::vector<int>& a, const std::vector<int>& b) {
        return a.size() <= b.size() && std::equal(a.begin(), a.end(), b.begin());
    };
    // Bodies outermost first: a subtree is taken whole, and none inside one taken.
    std::vector<int> order;
    for (int b = 0; b < kin.bodyCount(); ++b)
        if (!kin.path(b).empty()) order.push_back(b);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return kin.path(a).size() < kin.path(b).size(); });
    ZoneScope scope;
    std::vector<bool> taken(kin.bodyCount(), false);
    for (const int b : order) {
        if (taken[b]) continue;
        const std::vector<int>& root = kin.path(b);
        // The subtree's own coordinates: those of b's joint (the last of its path) and beyond.
        const int joint = kin.mobilities()[root.back()].joint;
        std::size_t own = root.size();
        while (own > 0 && kin.mobilities()[root[own - 1]].joint == joint) --own;
        std::vector<bool> inside(kin.bodyCount(), false);
        for (int d = 0; d < kin.bodyCount(); ++d) inside[d] = !kin.path(d).empty() && prefix(root, kin.path(d));
        if (constant_load && inside[forces.loadedBody()]) continue;
        std::vector<int> elements;
        bool free_of_load = true;
        for (std::size_t i = 0; i < forces.elements().size(); ++i) {
            bool touches = false;
            for (const BodyPoint& p : forces.elements()[i].points) touches = touches || inside[p.body];
            if (!touches) continue;
            free_of_load = free_of_load && unloaded[i];
            elements.push_back(static_cast<int>(i));
        }
        if (!free_of_load) continue;
        std::vector<int> coordinates;
        for (int d = 0; d < kin.bodyCount(); ++d) {
            if (!inside[d]) continue;
            taken[d] = true;
            const std::vector<int>& path = kin.path(d);
            for (std::size_t k = own; k < path.size(); ++k) coordinates.push_back(path[k]);
        }
        for (const int m : system.freeCoordinates())
            if (std::find(coordinates.begin(), coordinates.end(), m) != coordinates.end() &&
                std::find(scope.coordinates.begin(), scope.coordinates.end(), m) == scope.coordinates.end())
                scope.coordinates.push_back(m);
        for (const int i : elements)
            if (std::find(scope.elements.begin(), scope.elements.end(), i) == scope.elements.end())
                scope.elements.push_back(i);
    }
    std::sort(scope.coordinates.begin(), scope.coordinates.end());
    std::sort(scope.elements.begin(), scope.elements.end());
    if (scope.coordinates.empty()) scope.elements.clear();
    return scope;
}

double treeZoneMaxLimit(const MultibodySystem& system, const Eigen::VectorXd& q) {
    return TreeZoneBarrier(system, q, wholeModel(system)).maxLimit(q);
}

TreeZone treeNeutralZone(const MultibodySystem& system, const Eigen::VectorXd& reference, const Eigen::VectorXd& from) {
    return treeNeutralZone(system, reference, from, wholeModel(system));
}

TreeZone treeNeutralZone(const MultibodySystem& system, const Eigen::VectorXd& reference, const Eigen::VectorXd& from,
                         const ZoneScope& scope) {
    const auto t0 = std::chrono::steady_clock::now();
    TreeZone zone = bound(system, reference, from, scope);
    zone.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return zone;
}

}  // namespace ankle
