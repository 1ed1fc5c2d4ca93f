// Step 1–2 of generating a candidate (issue 3): perturb the base model and prestrain it
// by Eq. (2). Pure functions of (study, run, candidate): nothing here is solved.
#pragma once

#include <string>
#include <vector>

#include "app/study/study_types.h"
#include "description/slack_factor_eq2.h"

namespace ankle {

// slackFactorEq2(m, rand01): Eq. (2) as a factor of the rest length.

struct GeneratedCandidate {
    // The perturbed base model with the slack lengths of Eq. (2) (SlackKind::Length).
    ModelDescription model;
    std::vector<double> rest_length_mm;  // l_rest at the reference pose of the perturbed geometry
    std::vector<double> slack_mm;        // per ligament
    // Non-empty when validateModel() refuses the perturbed model (the candidate is rejected).
    std::string invalid_reason;
};

// Every parameter consumes its random number in a fixed order whether or not its kind is
// perturbed, so switching one kind on or off leaves the others' values alone. Per ligament
// in file order: origin x, y, z, insertion x, y, z, A, B; then per contact: for each
// sphere (the concave one first), centre x, y, z, radius, E; then one Eq. (2) factor per
// ligament.
GeneratedCandidate generateCandidate(const StudyDescription& study, int run, int index);

// The slack lengths of each approach variant in approachNames() order, from the ligament
// lengths l0 at the candidate's own rest location, as each declared approach's kind sets
// them. The approaches that draw share the candidate's own Approaches stream in declaration
// order (today's three random approaches: approach k, ligament i takes draw k·ligaments + i).
std::vector<std::vector<double>> approachSlackLengths(const StudyDescription& study, int run, int index,
                                                      const std::vector<double>& l0_mm);

}  // namespace ankle
