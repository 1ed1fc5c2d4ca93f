// The figures of the paired statistics: each approach's mean error with its bootstrap
// interval per run, the win-rate matrix of every pair, and the running means with their
// intervals against the number of models (the convergence of the study).
#pragma once

#include <vector>

#include "app/report/figure_writer.h"
#include "app/report/report_rows.h"

namespace ankle::report {

std::vector<FigurePlan> statisticsFigurePlans(const std::vector<RunRow>& rows,
                                              const std::vector<const CandidateRecord*>& sorted);

}  // namespace ankle::report
