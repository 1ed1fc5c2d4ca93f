// The study's figures: the Fig. 2 analogue (the accepted models in the sagittal plane),
// the Figs. 3–4 analogues (the reference responses, one figure per geo_mod) and the
// distribution of each approach's error.
#pragma once

#include <vector>

#include "app/report/figure_writer.h"
#include "app/report/report_rows.h"

namespace ankle::report {

std::vector<FigurePlan> studyFigurePlans(const StudyDescription& study, const StudySummary& summary,
                                         const std::vector<RunRow>& rows,
                                         const std::vector<const CandidateRecord*>& sorted);

}  // namespace ankle::report
