// The sensitivity analyses in the study's report: every sensitivity.json (`ankle
// sensitivity --out D`) in the study's directory or one level below it, e.g.
// results/sensitivity_run1/, becomes a section of report.md, a table of the Sobol indices
// with a sentence per output on what drives it, and the bar chart redrawn among the report's
// figures. An analysis of another study is named and left out.
#pragma once

#include <string>
#include <vector>

#include "app/report/figure_writer.h"
#include "app/study/sensitivity_analysis.h"

namespace ankle::report {

struct SensitivityFound {
    std::string path;  // relative to the study's directory
    std::string study, study_file, run;
    SensitivityPlan plan;  // samples and groups, as sensitivity.json has them
    std::vector<OutputSensitivity> result;
    std::string why_not;  // not empty: unreadable, or of another study; not shown
};

// The analyses under `dir`, in path order. `study_name` and `study_file` identify the study.
std::vector<SensitivityFound> findSensitivityAnalyses(const std::string& dir, const std::string& study_name,
                                                      const std::string& study_file);

// One parsed sensitivity.json (throws std::runtime_error naming `path` on a bad file).
SensitivityFound parseSensitivityJson(const std::string& text, const std::string& path);

// The "Global sensitivity" section (empty when there is nothing found at all).
std::string sensitivitySection(const std::vector<SensitivityFound>& found);

// One bar chart per usable analysis, figures/sensitivity_run_ID.*.
std::vector<FigurePlan> sensitivityFigurePlans(const std::vector<SensitivityFound>& found);

}  // namespace ankle::report
