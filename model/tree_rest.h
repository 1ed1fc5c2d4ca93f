// The rest location of a tree of bodies: the equilibrium at no sweep load, defined by the
// model and its reference configuration alone, as the two-body path's (model/rest_location.h).
//
// With no external load at the rest (no constant moment or force), the neutral zone is
// searched first (model/tree_zone.h): where it has an interior, the rest is the rest
// rule's configuration, certified without a solver (every element unloaded: the residual
// is exactly zero and the energy at its global minimum). Where it has none, the rest is
// unique: Newton's method from the start (model/multibody_statics.h's) finds it; an end
// where nothing is loaded is certified the same way; where Newton stalls or ends at an
// unstable or singular stiffness, the total potential energy is minimised in the free
// coordinates (exact gradient −Q, Hessian K's symmetric part made positive definite),
// taken only where it ends at a stable equilibrium (Σ|Q| below the tolerance, no clearly
// negative eigenvalue). A constant moment has no potential in three dimensions: there the
// minimisation is not tried.
#pragma once

#include <Eigen/Core>

#include "model/multibody_statics.h"
#include "model/tree_zone.h"

namespace ankle {

struct TreeRest {
    TreeEquilibrium equilibrium;  // at the rest rule's configuration where there is a zone
    TreeZone zone;                // zero-width at the rest where the rest is unique
};

// The rest by the rule nearest `reference`, its solvers started from `from` (both with the
// held coordinates at their values): the same rest from any `from` wherever the problem
// has one answer.
TreeRest solveTreeRest(const MultibodySystem& system, const SolverSettings& settings, const Eigen::VectorXd& reference,
                       const Eigen::VectorXd& from);

// The minimum of the total potential energy under the sweep's value from q0, in the free
// coordinates, where the loads have a potential (MultibodyForces::loadsHavePotential):
// solved where it ends at a stable equilibrium.
TreeEquilibrium minimiseTreeEnergy(const MultibodySystem& system, const Eigen::VectorXd& q0,
                                   const SolverSettings& settings, int max_iterations, double sweep = 0);

}  // namespace ankle
