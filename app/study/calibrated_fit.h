// A calibrated approach's slack lengths for one candidate: every slack length of the
// candidate's model fitted to its own reference curve at the load steps. The candidate's
// own slack lengths reproduce that curve exactly, so the fit's optimum is an RMS residual of
// 0: a fit is searched for (model/calibration_global.h) from the base model's slack lengths,
// then from each other approach's, then from kSeededStarts points drawn from the candidate's
// own stream (RandomStream::CalibrationStarts) uniformly in the first start's box, until one
// reaches kCalibratedOptimum_deg. A fit that ends above it says so in its record. A tree
// model's curve is its sweep's response (model/calibration.h's responseCurve), in its own
// unit: the optimum is then 1e-6 mm for a displacement.
#pragma once

#include <string>
#include <vector>

#include "app/study/study_types.h"

namespace ankle {

// The noise-free optimum, an RMS residual [deg]; and the seeded starts of the budget.
constexpr double kCalibratedOptimum_deg = 1e-6;
constexpr int kSeededStarts = 8;

struct CalibratedSlack {
    bool solved = false;           // some start's fit solved: slack_mm holds its slack lengths
    std::vector<double> slack_mm;  // per ligament
    CalibratedFitOutcome outcome;
    std::string detail;  // why nothing was fitted
};

// `rec` holds the candidate's model and reference curve; `base_slack_mm` the base model's
// slack lengths (the first start); `other_slack_mm` the other approaches' slack lengths, in
// the study's order. `seed`, `run` and `index` key the candidate's stream.
CalibratedSlack fitCalibratedSlack(const CandidateRecord& rec, const std::vector<double>& base_slack_mm,
                                   const std::vector<std::vector<double>>& other_slack_mm, std::uint64_t seed, int run,
                                   int index);

}  // namespace ankle
