#include "model/tree_rest.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <utility>

namespace ankle {
namespace {

double residualNorm(const Eigen::VectorXd& Q) { return Q.cwiseAbs().sum(); }

// Whether the rest has no external load: the sweep is zero there, so only the constant
// loads could load it.
bool loadFreeAtRest(const MultibodyForces& forces) {
    return forces.constantMoment().isZero(0.0) && forces.constantForce().isZero(0.0);
}

// Whether the elements' forces at q sum to less than the tolerance [N]: nothing is loaded.
bool unloaded(const MultibodySystem& system, const Eigen::VectorXd& q, double tolerance_N) {
    Configuration c;
    system.configure(q, c);
    double sum_N = 0;
    for (const MultibodyElement& e : system.forces().elements())
        sum_N += std::abs(e.at(system.forces().measure(e, c)).tension_N);
    return sum_N < tolerance_N;
}

// The residual at q under no sweep load [N + N·mm], and the stiffness there into K if given.
double residualAt(const MultibodySystem& system, const Eigen::VectorXd& q, Eigen::MatrixXd* K = nullptr) {
    Configuration c;
    system.configure(q, c);
    Eigen::VectorXd Q;
    Eigen::MatrixXd unused;
    system.freeLoads(c, 0.0, Q, K ? *K : unused, K != nullptr);
    return residualNorm(Q);
}

// The equilibrium at a configuration where nothing is loaded and no external load acts:
// exact, and a global minimum of the energy whatever the stiffness's eigenvalues say (zero,
// roundoff, or one-sided limits at a kink).
void certifyUnloaded(const MultibodySystem& system, const Eigen::VectorXd& q, TreeEquilibrium& e) {
    e.q = q;
    e.residual = residualAt(system, q);
    e.solved = true;
    e.reason = FailureReason::None;
    e.detail.clear();
    e.min_eigenvalue = 0;  // nothing is loaded, so nothing is stiff
}

// The total potential energy under the sweep's value [N·mm]: the elements' and the loads'.
double potentialEnergy(const MultibodySystem& system, const Configuration& c, double sweep) {
    const MultibodyForces& forces = system.forces();
    double v = 0;
    for (const MultibodyElement& e : forces.elements()) v += e.at(forces.measure(e, c)).energy_Nmm;
    return v + forces.loadPotential(c, sweep);
}

// A descent direction's floor per kind of coordinate, so that a direction where nothing
// is stiff yet still gets a sensible step: N·mm/rad, N/mm, a soft ligament's order (the
// damping scale of model/multibody_statics.cpp's Newton).
Eigen::VectorXd stiffnessFloor(const MultibodySystem& system) {
    const std::vector<int>& free = system.freeCoordinates();
    Eigen::VectorXd D(static_cast<Eigen::Index>(free.size()));
    for (std::size_t i = 0; i < free.size(); ++i)
        D[static_cast<Eigen::Index>(i)] = system.kinematics().mobilities()[free[i]].rotation ? 1e3 : 1.0;
    return D;
}

}  // namespace

TreeEquilibrium minimiseTreeEnergy(const MultibodySystem& system, const Eigen::VectorXd& q0,
                                   const SolverSettings& settings, int max_iterations, double sweep) {
    TreeEquilibrium e;
    const std::vector<int>& free = system.freeCoordinates();
    const Eigen::VectorXd floor = stiffnessFloor(system);
    Eigen::VectorXd q = q0, trial_q, Q, trial_Q, d;
    Eigen::MatrixXd K, trial_K;
    Configuration c, trial_c;
    system.configure(q, c);
    system.freeLoads(c, sweep, Q, K, true);
    for (int it = 0;; ++it) {
        e.iterations = it;
        if (!Q.allFinite() || !K.allFinite()) {
            e.reason = FailureReason::NonFinite;
            break;
        }
        if (residualNorm(Q) < settings.tolerance) {
            e.solved = true;
            break;
        }
        if (it >= max_iterations) {
            e.reason = FailureReason::NoConvergence;
            e.detail = "the energy's minimisation reached its iteration limit";
            break;
        }
        // Newton on the energy with its Hessian made positive definite (each eigenvalue by
        // its magnitude, floored), damped toward the floor until a step lowers the energy;
        // near the minimum, where the energy's changes are below its roundoff, a step that
        // lowers the residual without raising the energy beyond roundoff is taken too.
        const Eigen::MatrixXd S = 0.5 * (K + K.transpose());
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S);
        const double scale = std::max(1.0, eig.eigenvalues().cwiseAbs().maxCoeff());
        const Eigen::VectorXd magnitude = eig.eigenvalues().cwiseAbs().cwiseMax(1e-12 * scale);
        const Eigen::MatrixXd positive = eig.eigenvectors() * magnitude.asDiagonal() * eig.eigenvectors().transpose();
        const double v0 = potentialEnergy(system, c, sweep);
        const double q2 = Q.squaredNorm();
        bool taken = false;
        for (double mu = 0; mu <= 1e6 && !taken; mu = mu == 0 ? 1e-6 : 100 * mu) {
            Eigen::MatrixXd A = positive;
            A.diagonal() += mu * floor;
            d = A.ldlt().solve(Q);  // Q = −∇V
            if (!d.allFinite()) continue;
            const double slope = -Q.dot(d);
            for (double a = 1; a > 1e-6 && !taken; a *= 0.5) {
                trial_q = q;
                for (std::size_t i = 0; i < free.size(); ++i) trial_q[free[i]] += a * d[static_cast<Eigen::Index>(i)];
                system.configure(trial_q, trial_c);
                const double v = potentialEnergy(system, trial_c, sweep);
                if (!std::isfinite(v)) continue;
                const bool lower = v <= v0 + 1e-4 * a * slope;
                const bool at_roundoff = v <= v0 + 1e-12 * std::abs(v0);
                if (!lower && !at_roundoff) continue;
                system.freeLoads(trial_c, sweep, trial_Q, trial_K, true);
                if (!lower && !(trial_Q.squaredNorm() < q2)) continue;
                q.swap(trial_q);
                std::swap(c, trial_c);
                Q.swap(trial_Q);
                K.swap(trial_K);
                taken = true;
            }
        }
        if (!taken) {
            e.reason = FailureReason::NoConvergence;
            e.detail = "no step lowers the energy";
            break;
        }
    }
    e.q = q;
    e.residual = residualNorm(Q);
    e.minimised = true;
    judgeStability(K, e);
    return e;
}

TreeRest solveTreeRest(const MultibodySystem& system, const SolverSettings& settings, const Eigen::VectorXd& reference,
                       const Eigen::VectorXd& from) {
    TreeRest out;
    const bool load_free = loadFreeAtRest(system.forces());
    // The rest may start where nothing is loaded yet: a larger budget than a load step's.
    const int budget = 10 * settings.max_newton_iterations;
    if (load_free) {
        out.zone = treeNeutralZone(system, reference, from);
        if (out.zone.exists) {
            certifyUnloaded(system, out.zone.rest, out.equilibrium);
            // Nothing holds some coordinate: an exact equilibrium, but no rule picks a rest
            // from an unbounded set.
            if (!out.zone.bounded) out.equilibrium.detail = "the no-load equilibria form an unbounded set";
            return out;
        }
    }
    // No zone: the rest is unique.
    TreeEquilibrium newton = solveTree(system, from, 0.0, settings, budget);
    if (newton.solved) {
        out.equilibrium = std::move(newton);
    } else if (load_free && unloaded(system, newton.q, settings.tolerance)) {
        const int iterations = newton.iterations;
        certifyUnloaded(system, newton.q, out.equilibrium);
        out.equilibrium.iterations = iterations;
    } else if (system.forces().constantMoment().isZero(0.0)) {
        TreeEquilibrium least = minimiseTreeEnergy(system, from, settings, budget);
        least.iterations += newton.iterations;
        out.equilibrium = least.solved ? std::move(least) : std::move(newton);
    } else {
        out.equilibrium = std::move(newton);
    }
    // Where a subtree is loaded by nothing at the rest (its ligaments slack, its contacts
    // open) while the rest of the tree is, it may take any configuration that keeps them
    // so: the rest rule picks one in those bodies' coordinates alone.
    if (out.equilibrium.solved && load_free) {
        const ZoneScope scope = unloadedSubtrees(system, out.equilibrium.q, settings.tolerance);
        if (!scope.coordinates.empty()) {
            TreeZone sub = treeNeutralZone(system, reference, out.equilibrium.q, scope);
            if (sub.exists) {
                out.equilibrium.q = sub.rest;
                Eigen::MatrixXd K;
                out.equilibrium.residual = residualAt(system, sub.rest, &K);
                judgeStability(K, out.equilibrium);
                out.zone = std::move(sub);
                return out;
            }
        }
    }
    const TreeZone zone = treePointZone(system, out.equilibrium.q);
    out.zone.ranges = zone.ranges;
    out.zone.rest = zone.rest;
    out.zone.response = zone.response;
    out.zone.exists = false;
    return out;
}

}  // namespace ankle
