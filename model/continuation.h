// The continuation both statics paths share (model/load_sweep.cpp, model/multibody_statics.cpp):
// a load step halved where it fails, and the sweep by continuation from the rest, up
// through the loads ≥ 0 and down through those < 0.
#pragma once

#include <algorithm>

#include "model/statics.h"

namespace ankle {

// A sweep's rest and every point solved.
template <class Sweep>
bool restAndPointsSolved(const Sweep& sweep) {
    if (!sweep.rest.solved) return false;
    for (const auto& p : sweep.points)
        if (!p.equilibrium.solved) return false;
    return true;
}

// A sweep whose rest did not solve: no point is, each for that reason.
template <class Points>
void failForTheRest(Points& points) {
    for (auto& p : points) {
        p.equilibrium.reason = FailureReason::NoConvergence;
        p.equilibrium.detail = "the rest location did not solve";
    }
}

// Where the zone is unbounded nothing resists a load: zero stiffness, not a solver failure.
template <class Points>
void neutralWhereUnbounded(Points& points, bool bounded) {
    if (bounded) return;
    for (auto& p : points)
        if (!p.equilibrium.solved && p.equilibrium.reason == FailureReason::NoConvergence) {
            p.equilibrium.reason = FailureReason::Neutral;
            p.equilibrium.detail = "nothing resists the load: the no-load equilibria form an unbounded set";
        }
}

// From a solved point `from` at load s0 to s1: solve(from, s0, s1); where that fails, two
// half steps, each halved again where it fails, to max_depth halvings in all. subdivisions
// is raised to the halvings taken. The last half step's solution, or the failed full step's.
template <class Point, class Start, class Solve, class StartOf>
Point halvingStep(const Solve& solve, const StartOf& startOf, const Start& from, double s0, double s1, int depth,
                  int max_depth, int& subdivisions) {
    Point e = solve(from, s0, s1);
    if (e.solved || depth >= max_depth) return e;
    const double mid = 0.5 * (s0 + s1);
    int sub = 0;
    const Point half = halvingStep<Point>(solve, startOf, from, s0, mid, depth + 1, max_depth, sub);
    if (!half.solved) return e;
    Point last = halvingStep<Point>(solve, startOf, startOf(half), mid, s1, depth + 1, max_depth, sub);
    subdivisions = std::max(subdivisions, sub + 1);
    return last.solved ? last : e;
}

// Every point of the sweep (ascending loads) from the rest: up from start(+1) through the
// loads ≥ 0, then down from start(−1) through those < 0, each step from the last solved
// point by step(from, s0, s1, subdivisions); a point at no load is the rest itself.
template <class Points, class Rest, class LoadOf, class StartAt, class Step, class StartOf>
void continueFromRest(Points& points, const Rest& rest, const LoadOf& loadOf, const StartAt& startAt, const Step& step,
                      const StartOf& startOf) {
    const int steps = static_cast<int>(points.size());
    const auto chain = [&](int first, int last, int dir) {
        auto from = startAt(dir);
        double s = 0;
        for (int i = first; i != last; i += dir) {
            auto& p = points[i];
            if (loadOf(p) == 0) {
                p.equilibrium = rest;
                continue;
            }
            p.equilibrium = step(from, s, loadOf(p), p.subdivisions);
            if (p.equilibrium.solved) {
                from = startOf(p.equilibrium);
                s = loadOf(p);
            }
        }
    };
    int first_nonneg = 0;
    while (first_nonneg < steps && loadOf(points[first_nonneg]) < 0) ++first_nonneg;
    chain(first_nonneg, steps, +1);
    chain(first_nonneg - 1, -1, -1);
}

}  // namespace ankle
