// The bar chart of a sensitivity analysis: per output, each input group's first-order and
// total Sobol index with its bootstrap interval.
#pragma once

#include <string>
#include <vector>

#include "app/report/figure_writer.h"
#include "app/study/sensitivity_analysis.h"

namespace ankle::report {

FigurePlan sensitivityFigure(const SensitivityPlan& plan, const std::vector<OutputSensitivity>& result,
                             const std::string& run_label);

// Draws it into dir/figures (gnuplot); returns what happened, for the command's message.
FigureOutcome drawSensitivityFigure(const SensitivityPlan& plan, const std::vector<OutputSensitivity>& result,
                                    const std::string& run_label, const std::string& dir);

}  // namespace ankle::report
