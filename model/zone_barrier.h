// The log-barrier problems over the neutral zone Z (model/neutral_zone.h), in the joint's
// generalized displacements u, with exact first and second derivatives
// (model/distance_derivatives.h): phase I (an interior point: the smallest bound s on every
// constraint), one coordinate's bound, and the pose of Z nearest the start pose.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

#include "description/joint_types.h"
#include "model/distance_derivatives.h"
#include "model/generalized_loads.h"

namespace ankle {

// How the barrier's derivatives are computed. Fast: a planar joint's directly in its
// three mobilities, with fixed-size arithmetic (the same bits as General); any other
// joint as General. General: in the 6-D displacement, mapped by the motion map (the
// reference the tests compare the fast path with).
enum class BarrierPath { Fast, General };

// A smooth constraint of Z: h = sign·(|R r0 + p − a| − limit) ≤ 0.
struct Limit {
    Eigen::Vector3d on_fixed_mm, on_moving_mm;
    double sign = 1, limit_mm = 0;
};

using BigVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 7, 1>;
using BigMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 7, 7>;

template <class Barrier, class Point>
bool centreBarrier(const Barrier& b, Point& point, double& s, double t, int& steps);

// The barrier problems over Z, in the joint's generalized displacements u (plus, for the
// phase-I problem, the bound s on every constraint).
class ZoneBarrier {
public:
    enum class Goal { PhaseOne, Coordinate, Distance };

    ZoneBarrier(const GeneralizedLoads& loads, const Pose& start, BarrierPath path);

    double maxLimit(const Pose& pose) const;
    int constraints() const { return static_cast<int>(limits_.size()); }

    void setGoal(Goal goal, int coordinate = 0, double sign = 1);

    // Centres the barrier at weight t from (pose, s); false if Newton stalled.
    bool centre(Pose& pose, double& s, double t, int& steps) const { return centreBarrier(*this, pose, s, t, steps); }

private:
    template <class Barrier, class Point>
    friend bool centreBarrier(const Barrier& b, Point& point, double& s, double t, int& steps);
    using Vector = BigVector;
    using Matrix = BigMatrix;
    static constexpr int kCentringSteps = 100;
    static constexpr bool kCentredAtCap = true;
    int unknowns() const { return n_ + (phaseOne() ? 1 : 0); }
    bool phaseOne() const { return goal_ == Goal::PhaseOne; }
    bool farAway(const Pose&) const { return false; }  // an unbounded goal stalls the centring instead
    // The constraint's value; `in_plane`: by the planar fast path's arithmetic (same bits).
    static double h(const Limit& c, const Pose& pose, bool in_plane = false);
    bool inPlane(const Pose& pose) const { return planar_ && planarPose(pose); }

    // step = −(K + λI)⁻¹ g by Cholesky; false where K + λI is not positive definite. The
    // planar fast path's systems (3 × 3, 4 × 4 in phase I) are written out, Eigen's bits.
    bool newtonStep(const BigMatrix& K, double lambda, const BigVector& g, BigVector& step) const;
    double dot(const BigVector& a, const BigVector& b) const;

    Pose displaced(const Pose& pose, const BigVector& step) const;

    double objective(const Pose& pose, double s) const;

    // f = t·objective − Σ log(a_i), a_i = s − h_i (phase I) or −h_i; false if infeasible.
    bool evaluate(const Pose& pose, double s, double t, double& f, BigVector* g, BigMatrix* K) const;

    // The barrier's sums run in the fixed 6-D displacement and are mapped to the
    // mobilities once.
    bool generalBarrier(const Pose& pose, double s, double t, double& f, BigVector* g, BigMatrix* K) const;

    enum class Planar { Infeasible, Done, ZeroSum };

    // generalBarrier() with derivatives, in the planar mobilities (see planarPose()).
    Planar planarBarrier(const Pose& pose, double s, double t, double& f, BigVector& g, BigMatrix& K) const;

    // The goal's terms, added to the barrier's gradient and Hessian; false if not finite.
    // `planar`: the barrier's terms came from planarBarrier(), so none of them is zero.
    bool addGoal(const Pose& pose, double s, double t, double f, BigVector& g, BigMatrix& K, bool planar) const;

    void addDistance(const Pose& pose, double t, BigVector& g, BigMatrix& K) const;

    // addDistance() in the planar mobilities: a term that comes out zero leaves the
    // non-zero barrier's entry it is added to as it is, whatever its sign.
    void addPlanarDistance(const Pose& pose, double t, BigVector& g, BigMatrix& K) const;

    const MotionMap& H_;
    int n_;
    bool planar_ = false;  // the planar fast path applies (planarBarrier())
    std::vector<Limit> limits_;
    std::vector<CoordinateSpec> coordinates_;  // what a Goal::Coordinate's index names (model/zone_coordinates.h)
    std::vector<Eigen::Vector3d> moving_points_, start_points_;
    Goal goal_ = Goal::PhaseOne;
    int coordinate_ = 0;
    double sign_ = 1;
};

// Centres barrier b at weight t from (point, s) by damped Newton on its f, the step's
// Hessian shifted until it is positive definite; true when centred (the Newton decrement,
// scale-free for a barrier, is small, or below what f, which grows with t, can resolve),
// false where Newton stalls or b.farAway(point). Any barrier with evaluate(), newtonStep(),
// dot(), displaced(), farAway(), phaseOne(), unknowns(), its step cap kCentringSteps and
// kCentredAtCap, the answer at that cap: ZoneBarrier's and the tree zone's
// (model/tree_zone.cpp).
template <class Barrier, class Point>
bool centreBarrier(const Barrier& b, Point& point, double& s, double t, int& steps) {
    const int n = b.unknowns();
    typename Barrier::Vector g(n), step(n);
    typename Barrier::Matrix K(n, n);
    for (int it = 0; it < Barrier::kCentringSteps; ++it) {
        double f = 0;
        if (!b.evaluate(point, s, t, f, &g, &K)) return false;
        ++steps;
        double lambda = 0;
        bool found = false;
        for (int tries = 0; tries < 30 && !found; ++tries) {
            if (b.newtonStep(K, lambda, g, step)) found = step.allFinite() && b.dot(g, step) < 0;
            if (!found) lambda = lambda == 0 ? 1e-12 * std::max(1.0, K.diagonal().cwiseAbs().maxCoeff()) : 10 * lambda;
        }
        if (!found) return false;
        const double decrement = -b.dot(g, step);
        if (decrement < 1e-9 || decrement < 1e-13 * std::abs(f)) return true;
        bool accepted = false;
        for (double a = 1; a > 1e-14; a *= 0.5) {
            const Point p = b.displaced(point, a * step);
            const double trial_s = b.phaseOne() ? s + a * step[n - 1] : s;
            double trial_f = 0;
            if (b.evaluate(p, trial_s, t, trial_f, nullptr, nullptr) && trial_f <= f - 1e-4 * a * decrement) {
                point = p;
                s = trial_s;
                accepted = true;
                break;
            }
        }
        if (!accepted) return decrement < 1e-8;  // at roundoff: as centred as it gets
        if (b.farAway(point)) return false;
    }
    return Barrier::kCentredAtCap;
}

// Barrier weights grow by this factor; the path ends when m/t, the bound on the
// objective's distance from its optimum, is below the gap.
constexpr double kGrowth = 100;

// Follows the barrier's central path from weight t0 until m/t < gap; false if a centring
// stalled (an unbounded goal). Any barrier with centre(point, s, t, steps) and
// constraints(): ZoneBarrier's and the tree zone's (model/tree_zone.cpp).
template <class Barrier, class Point>
bool followPath(const Barrier& b, Point& point, double t0, double gap, int& steps) {
    double s = 0;
    for (double t = t0;; t *= kGrowth) {
        if (!b.centre(point, s, t, steps)) return false;
        if (b.constraints() / t < gap) return true;
    }
}

// Z has an interior when some point keeps every constraint this far inside [mm].
constexpr double kInteriorDepth_mm = 1e-9;

// Phase I from `interior`, where the largest constraint is `limit`: the smallest s with
// every h_i ≤ s, far enough to tell an interior from none. True where it finds one, and
// `interior` is then inside Z. The path starts at s = max(0, limit) + margin with the gap
// m/t = margin [mm]. `stalled`, where given, says whether a centring stalled (the answer
// is then no proof that Z has no interior).
template <class Barrier, class Point>
bool findInterior(Barrier& b, Point& interior, double limit, int& steps, double margin_mm = 1e-3,
                  bool* stalled = nullptr) {
    const int m = b.constraints();
    double s = std::max(0.0, limit) + margin_mm;
    b.setGoal(Barrier::Goal::PhaseOne);
    if (stalled) *stalled = false;
    for (double t = m / margin_mm; t < 1e16; t *= kGrowth) {
        if (!b.centre(interior, s, t, steps)) {
            if (stalled) *stalled = true;
            return false;
        }
        if (s < 0) return true;
        if (s - m / t > -kInteriorDepth_mm) return false;  // the minimax of the h_i is ≥ −depth
    }
    return false;
}

}  // namespace ankle
