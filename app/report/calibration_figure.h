// The figure of a calibrated approach (description/approaches/calibrated_approach.h): per
// run, the distribution over the accepted models of each ligament's slack-length recovery
// error, the fitted slack length against the candidate's true one.
#pragma once

#include <vector>

#include "app/report/figure_writer.h"
#include "app/report/report_rows.h"

namespace ankle::report {

// One plan per calibrated approach the study declares; none without one.
std::vector<FigurePlan> calibrationFigurePlans(const StudyDescription& study, const std::vector<RunRow>& rows,
                                               const std::vector<const CandidateRecord*>& sorted);

}  // namespace ankle::report
