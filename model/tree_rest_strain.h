// Prestrain set at the rest on any tree of bodies (model/multibody_system.h): what
// model/rest_strain.h does for two-body models. A ligament with `rest_strain` ε has the
// slack length that makes its strain ε at the model's own equilibrium rest.
//
// With l_slack,i = l_i(q)/(1 + ε_i) along each such ligament's path (via points included),
// the rest q is a root of the free coordinates' equilibrium equations G(q) = Q(q,
// l_slack(q)) at no sweep load, the held coordinates at their values. Newton from the
// reference configuration with G's exact Jacobian −K + Σ_i E_i″ ∇l_i ∇l_iᵀ: the laws are
// functions of the strain, so a slack length that follows the path cancels the ligament's
// material stiffness and leaves its geometric one (the path's curvature terms,
// model/multibody_forces.h). Where Newton stalls, Levenberg–Marquardt from where it stopped
// and from the 8 lowest |G| among the reference configurations with one free coordinate
// moved (by 10°, 20°, 30° or 1, 2, 3 mm either way), and the root nearest the reference by
// the rest rule's distance (the sum of squared displacements of the elements' points, mm²)
// is the rest. Every iterate stays within 90° of each rotation's and 10 mm of each
// translation's reference value: beyond, a body is flipped or dislocated.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "model/multibody_system.h"
#include "model/rest_strain.h"

namespace ankle {

struct TreeRestStrainSolution {
    bool solved = false;
    Eigen::VectorXd q;             // the rest: every coordinate, the held ones at their values
    std::vector<double> slack_mm;  // every ligament's, those of the other kinds unchanged
    double residual = 0;           // Σ|G_i| at q
    int iterations = 0;
    RestStrainFailure failure = RestStrainFailure::None;
    std::string detail;  // why no such rest exists, if none was found: the cause in words
};

// Solves the rest and the rest-strain slack lengths of the system's own description, and
// leaves those slack lengths set in `system`.
TreeRestStrainSolution solveTreeRestStrains(MultibodySystem& system);

// The same for targets given apart from the description: ligament `ligaments[k]` at strain
// `strains[k]`, the others keeping the slack lengths `system` holds. Newton steps up to
// solver.max_newton_iterations, Levenberg–Marquardt up to 10 × that from each start, to
// solver.tolerance.
TreeRestStrainSolution solveTreeRestStrains(MultibodySystem& system, const std::vector<int>& ligaments,
                                            const std::vector<double>& strains, const SolverSettings& solver);

}  // namespace ankle
