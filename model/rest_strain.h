// Prestrain set at the rest: a ligament with `rest_strain` ε has the slack length that
// makes its strain ε at the model's own equilibrium rest, not at the reference pose.
//
// With l_slack,i = l_i(q)/(1 + ε_i) for those ligaments (the others keep theirs), the
// rest q is a root of the joint's equilibrium equations G(q) = Q(q, l_slack(q)) at zero
// sweep moment: 3 (planar) or 6 (free) equations in q, the slack lengths following q.
// Newton on G, from the reference pose, with G's analytic Jacobian: the statics' stiffness
// plus, for each such ligament, the change of its force with its slack length carried
// along dl_slack/dq = (dl/dq)/(1 + ε) (the laws are functions of the strain, so that term
// cancels the ligament's material stiffness and leaves its geometric one). With only
// geometric stiffness left the rest moves far with the geometry: where Newton does not
// reach it, a search does (Levenberg–Marquardt from where Newton stopped and from the 8
// lowest |G| of a grid of flexions every 5° and sagittal translations every 1 mm), and
// the root nearest the reference pose (the rest rule's distance, model/neutral_zone.h) is
// the rest. Every iterate stays within 90° and 10 mm of the reference pose: beyond, the
// segment is flipped or dislocated.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "model/ankle_system.h"

namespace ankle {

// Why no rest holds the strains. When every iteration stalled (no step reduced |G|), the
// pose nearest a root says: no force along the contacts' lines can balance the ligaments
// there (LigamentsUnbalanced: a moment about the sphere centres, say), or it can, but only
// with a contact pulling (ContactsWouldPull). NoConvergence: the nearest one's steps ran
// out, the numbers went non-finite, or pushing contacts could hold the ligaments at that
// pose and the solve did not get there.
enum class RestStrainFailure { None, ContactsWouldPull, LigamentsUnbalanced, NoConvergence };

// "contacts_would_pull", "ligaments_unbalanced", "no_convergence" (the study's reject
// reasons); "" for None.
const char* restStrainFailureName(RestStrainFailure failure);

// The cause where every iteration stalled, from w, the residual of everything but the
// contacts, and the columns of `push`, each contact's generalized force per unit of its
// push: no pushing forces balance w (LigamentsUnbalanced), or only with one pulling
// (ContactsWouldPull), else NoConvergence. Both the two-body and the tree solves ask it.
RestStrainFailure contactCause(const Eigen::VectorXd& w, const Eigen::MatrixXd& push);

// The failure in words, with the residual and the steps taken; any failure but the two
// physical causes is reported (and left) as NoConvergence.
std::string restStrainFailureDetail(RestStrainFailure& failure, double residual, int iterations);

struct RestStrainSolution {
    bool solved = false;
    Pose rest;
    std::vector<double> slack_mm;  // every ligament's, those of the other kinds unchanged
    double residual = 0;           // Σ|G_i| at `rest`
    int iterations = 0;
    RestStrainFailure failure = RestStrainFailure::None;
    std::string detail;  // why no such rest exists, if none was found: the cause in words
};

bool hasRestStrains(const ModelDescription& model);

// Solves the rest and the rest-strain slack lengths of `model` on `system` (whose forces
// must have been built from `model`), and leaves those slack lengths set in `system`.
RestStrainSolution solveRestStrains(AnkleSystem& system, const ModelDescription& model);

// The same for targets given apart from a description: ligament `ligaments[k]` (an index
// into the system's ligaments) at strain `strains[k]`; the others keep the slack lengths
// `system` holds. Newton steps up to solver.max_newton_iterations, the search's
// Levenberg–Marquardt up to 10 × that from each start, to solver.tolerance.
RestStrainSolution solveRestStrains(AnkleSystem& system, const std::vector<int>& ligaments,
                                    const std::vector<double>& strains, const SolverSettings& solver);

}  // namespace ankle
