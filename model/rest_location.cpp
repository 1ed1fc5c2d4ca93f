#include "model/rest_location.h"

namespace ankle {
namespace {

// The equilibrium at an unloaded pose with no external load: exact, and stable.
void certifyUnloaded(const StaticsSolver& solver, Equilibrium& e) {
    GeneralizedState at;
    solver.loads().at(e.pose, 0.0, at, false);
    e.Q = at.Q;
    e.residual = GeneralizedLoads::residualNorm(at.Q);
    e.solved = true;
    e.reason = FailureReason::None;
    e.detail.clear();
    e.min_eigenvalue = e.max_eigenvalue = 0;  // nothing is loaded, so nothing is stiff
}

}  // namespace

RestLocation solveRest(StaticsSolver& solver, const Pose& start) {
    const JointForces& forces = solver.loads().forces();
    const double tolerance = solver.settings().tolerance;
    const JointType joint = forces.jointType();
    RestLocation out;
    const bool load_free = loadFree(forces, 0.0);
    const int max_newton = solver.settings().max_newton_iterations;
    bool unloaded = false;
    bool found = false;  // out.equilibrium is the rest's, found without the minimising paths
    if (load_free) {
        // Newton alone finds a no-load pose when there is one nearby; no other path is
        // needed to confirm it.
        out.equilibrium = solver.newton(start, 0.0, max_newton);
        unloaded = out.equilibrium.solved && unloadedPose(forces, out.equilibrium.pose, tolerance);
        if (!unloaded && !out.equilibrium.solved) {
            // Where Newton stalls at no load, the no-load equilibria often form a zone:
            // its phase I from where Newton stopped finds one, and the rest rule gives
            // its rest, without the minimising paths (Ipopt, serialised by its lock).
            NeutralZone zone = neutralZone(solver.loads(), out.equilibrium.pose, start);
            if (zone.exists && zone.bounded) {
                const int iterations = out.equilibrium.iterations;
                out.zone = std::move(zone);
                out.equilibrium.pose = out.zone.rest;
                certifyUnloaded(solver, out.equilibrium);
                out.equilibrium.iterations = iterations;
                return out;
            }
            // No interior: the no-load equilibrium is unique, a loaded rest or a zone of
            // zero width (each element at its limit). Newton allowed Levenberg–Marquardt
            // steps on the normal equations, from where it stopped, reaches it; taken where
            // it is stable and well conditioned, or where nothing is loaded (the energy's
            // global minimum), which the minimising paths would only confirm.
            Equilibrium e =
                solver.newton(out.equilibrium.pose, 0.0, max_newton, StaticsSolver::NormalEquations::AlsoWithNoLoad);
            solver.finish(e, 0.0);
            e.iterations += out.equilibrium.iterations;
            const bool stable = e.solved && e.well_conditioned;
            const bool at_zero =
                (e.solved || e.reason == FailureReason::Unstable) && unloadedPose(forces, e.pose, tolerance);
            if (stable || at_zero) {
                out.equilibrium = std::move(e);
                unloaded = at_zero;
                found = true;
            }
        }
    }
    if (!unloaded && !found) {
        out.equilibrium = solver.solve(start, 0.0);
        const Equilibrium& e = out.equilibrium;
        // An unloaded pose that the solver called unstable (roundoff of a zero stiffness) is neutral.
        unloaded =
            load_free && (e.solved || e.reason == FailureReason::Unstable) && unloadedPose(forces, e.pose, tolerance);
        if (!unloaded && !e.solved) return out;
    }
    if (!unloaded) {
        out.zone = pointZone(out.equilibrium.pose, joint);
        return out;
    }
    const int iterations = out.equilibrium.iterations;
    out.zone = neutralZone(solver.loads(), out.equilibrium.pose, start);
    if (!out.zone.bounded) {
        // Nothing holds the segment: the found pose is an exact equilibrium, but no rule
        // can pick a rest from an unbounded set; the sweep's failures will say neutral.
        const Pose found = out.equilibrium.pose;
        out.zone = pointZone(found, joint);
        out.zone.exists = true;
        out.zone.bounded = false;
        certifyUnloaded(solver, out.equilibrium);
        out.equilibrium.iterations = iterations;
        out.equilibrium.detail = "the no-load equilibria form an unbounded set";
        return out;
    }
    out.equilibrium.pose = out.zone.rest;
    certifyUnloaded(solver, out.equilibrium);
    out.equilibrium.iterations = iterations;
    return out;
}

}  // namespace ankle
