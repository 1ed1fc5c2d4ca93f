// summary.json: Tables 1–3 of the paper for a study, computed from its records.
#pragma once

#include <string>
#include <vector>

#include "app/study/study_types.h"

namespace ankle {

// Per run, over its records (in any order; the result depends only on the set):
//   prestrain — over the accepted candidates, per ligament: mean_pct with a slack ligament
//     (l ≤ l_slack) counted as 0 %, max_pct, and slack_share, the fraction in which it is slack;
//   error_deg — over the accepted candidates, per approach: avg and max of the error;
//   rejections — "reason (variant)" → count, in name order.
// Averages over no candidates are NaN (written as null).
StudySummary summarize(const StudyDescription& study, const std::vector<CandidateRecord>& records);

// The summary as the pretty-printed JSON of summary.json, with the study's identity
// (name, file, base model, seeds, perturbed kinds) and, when the caller has filled them
// in, the base model's response and the load steps' moments.
std::string summaryJson(const StudyDescription& study, const StudySummary& summary);

}  // namespace ankle
