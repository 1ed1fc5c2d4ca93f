// Prestrain set at the rest: a ligament with `rest_strain` ε has the slack length that
// makes its strain ε at the model's own equilibrium rest, not at the reference pose.
//
// With l_slack,i = l_i(q)/(1 + ε_i) for those ligaments (the others keep theirs), the
// rest q is a root of the joint's equilibrium equations G(q) = Q(q, l_slack(q)) at zero
// sweep moment: 3 (planar) or 6 (free) equations in q, the slack lengths following q.
// Newton on G, from the reference pose, with G's Jacobian by central differences (the
// slack lengths move with q, so the statics' stiffness alone is not G's Jacobian).
#pragma once

#include <string>
#include <vector>

#include "model/ankle_system.h"

namespace ankle {

struct RestStrainSolution {
    bool solved = false;
    Pose rest;
    std::vector<double> slack_mm;  // every ligament's, those of the other kinds unchanged
    double residual = 0;           // Σ|G_i| at `rest`
    int iterations = 0;
    std::string detail;  // why no such rest exists, if none was found
};

bool hasRestStrains(const ModelDescription& model);

// Solves the rest and the rest-strain slack lengths of `model` on `system` (whose forces
// must have been built from `model`), and leaves those slack lengths set in `system`.
RestStrainSolution solveRestStrains(AnkleSystem& system, const ModelDescription& model);

}  // namespace ankle
