// Statics of any tree of bodies (model/multibody_system.h): the rest at no sweep load
// (model/tree_rest.h), and the sweep by continuation, up through the load steps ≥ 0 and
// down through those < 0, each chain from the end of the neutral zone in its load's
// direction (the response's end, model/tree_zone.h's TreeResponseRange; the rest where
// there is no zone), each step from the last solution, halved on
// failure up to the settings' subdivisions. Each point is Newton's method on the free
// coordinates' residual with the exact stiffness, damped (Levenberg–Marquardt) where a
// full step does not lower it, and a compliance step along the load where the stiffness
// vanishes (a strain-free reference); solved when Σ|Q_i| < tolerance and the stiffness's
// symmetric part has no negative eigenvalue.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "model/multibody_system.h"
#include "model/statics.h"
#include "model/tree_zone.h"

namespace ankle {

struct TreeEquilibrium {
    bool solved = false;
    Eigen::VectorXd q;  // every coordinate, the held ones at their values
    double residual = 0;
    int iterations = 0;
    bool minimised = false;  // found by minimising the energy (model/tree_rest.h), not by Newton
    // Of the stiffness's symmetric part; NaN where EigenvalueReport::WhenUndecided left it out.
    double min_eigenvalue = 0;
    FailureReason reason = FailureReason::None;
    std::string detail;
};

struct TreeSweepPoint {
    double sweep = 0;  // N·m or N
    TreeEquilibrium equilibrium;
    int subdivisions = 0;
};

struct TreeSweep {
    TreeEquilibrium rest;  // model/tree_rest.h's
    TreeZone zone;         // about the rest
    std::vector<TreeSweepPoint> points;
    bool complete() const;
};

// The equilibrium nearest q0 (the held coordinates as in q0) under the sweep's value.
TreeEquilibrium solveTree(const MultibodySystem& system, const Eigen::VectorXd& q0, double sweep,
                          const SolverSettings& settings, int max_iterations);

// Unstable where the stiffness's symmetric part has a clearly negative eigenvalue: e's
// min_eigenvalue from K, and its verdict where it solved. With WhenUndecided, a Cholesky
// factorisation that certifies the verdict leaves the eigenvalue out.
void judgeStability(const Eigen::MatrixXd& K, TreeEquilibrium& e,
                    EigenvalueReport eigenvalues = EigenvalueReport::Always);

TreeSweep solveTreeSweep(const MultibodySystem& system, const Load& load, const SolverSettings& settings);
// The same with the rest sought from `start`: a rest already found (model/tree_rest_strain.h's,
// whose slack lengths hold their strains there); the load points' eigenvalues as asked.
TreeSweep solveTreeSweep(const MultibodySystem& system, const Load& load, const SolverSettings& settings,
                         const Eigen::VectorXd& start, EigenvalueReport eigenvalues = EigenvalueReport::Always);

}  // namespace ankle
