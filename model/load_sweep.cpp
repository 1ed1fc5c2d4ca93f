#include "model/load_sweep.h"

#include <Eigen/Cholesky>

#include "model/continuation.h"
#include "model/rest_location.h"

namespace ankle {

bool SweepResult::complete() const { return restAndPointsSolved(*this); }

int SweepResult::solves() const { return solves_; }

namespace {

class Continuation {
public:
    Continuation(AnkleSystem& system, const SolverSettings& settings, EigenvalueReport eigenvalues)
        : solver_(system, settings, eigenvalues), settings_(settings) {}

    RestLocation rest(const Pose& start, int& solves) {
        ++solves;
        return solveRest(solver_, start);
    }

    Equilibrium solveFrom(const Pose& start, double M, int& solves) {
        ++solves;
        return solver_.solve(start, M);
    }

    // From a solved point (pose, M0) to M1: predictor, then the solver; halving on failure.
    Equilibrium step(const Pose& from, double M0, double M1, int& subdivisions, int& solves) {
        const auto solve = [&](const Pose& start, double s0, double s1) {
            return solveFrom(predict(start, s0, s1), s1, solves);
        };
        const auto poseOf = [](const Equilibrium& e) { return e.pose; };
        return halvingStep<Equilibrium>(solve, poseOf, from, M0, M1, 0, settings_.max_subdivisions, subdivisions);
    }

private:
    // The tangent: K du = Hᵀ Δw_ext. Kept only where it lowers the residual at the new
    // load: near a slack rest K is positive but tiny, and its tangent shoots far off.
    Pose predict(const Pose& from, double M0, double M1) const {
        const GeneralizedLoads& loads = solver_.loads();
        GeneralizedState at;
        solver_.stateAt(from, M0, at);  // where the last step's Newton ended: kept
        const Eigen::LLT<GenMatrix> llt(0.5 * (at.K + at.K.transpose()));
        if (llt.info() != Eigen::Success) return from;
        const Vector6 dw = loads.forces().externalWrench(M1) - loads.forces().externalWrench(M0);
        const GenVector du = llt.solve(loads.motionMap().transpose() * dw);
        if (!du.allFinite()) return from;
        const Pose predicted = loads.displaced(from, du);
        GeneralizedState at_predicted;
        solver_.stateAt(predicted, M1, at_predicted);  // with K, kept for Newton's start there
        const double r_from = GeneralizedLoads::residualNorm(at.Q + loads.motionMap().transpose() * dw);
        const double r_predicted = GeneralizedLoads::residualNorm(at_predicted.Q);
        return r_predicted < r_from ? predicted : from;
    }

    StaticsSolver solver_;
    const SolverSettings& settings_;
};

}  // namespace

SweepResult solveSweep(AnkleSystem& system, const Load& load, const SolverSettings& settings, const Pose& start,
                       EigenvalueReport eigenvalues) {
    Continuation c(system, settings, eigenvalues);
    SweepResult out;
    RestLocation rest = c.rest(start, out.solves_);
    out.rest = std::move(rest.equilibrium);
    out.zone = std::move(rest.zone);
    out.points.resize(load.steps);
    for (int i = 0; i < load.steps; ++i) out.points[i].moment_Nm = load.momentAt(i);
    if (!out.rest.solved) {
        failForTheRest(out.points);
        return out;
    }
    // Up from the rest through the moments ≥ 0, then down through those < 0. A moment of
    // either sign, however small, carries the segment to that end of the neutral zone, so
    // each chain starts there; the step at M = 0 is the rest itself.
    const ZoneRange* flexion = out.zone.range("theta_deg");
    const bool up_is_hi = load.sweep_axis.z() >= 0;
    continueFromRest(
        out.points, out.rest, [](const SweepPoint& p) { return p.moment_Nm; },
        [&](int dir) { return (dir > 0) == up_is_hi ? flexion->hi_pose : flexion->lo_pose; },
        [&](const Pose& from, double M0, double M1, int& subdivisions) {
            return c.step(from, M0, M1, subdivisions, out.solves_);
        },
        [](const Equilibrium& e) { return e.pose; });
    neutralWhereUnbounded(out.points, out.zone.bounded);
    return out;
}

}  // namespace ankle
