// The study's report: report.md with the paper's Tables 1–3 for this study (the paper's
// own values beside ours), the rejections, and the figures (Fig. 2 and Figs. 3–4
// analogues and the distribution of each approach's error) drawn with gnuplot.
#pragma once

#include <string>
#include <vector>

#include "app/study/study_types.h"

namespace ankle {

// Writes DIR/figures/*.png (or *.svg when gnuplot has no PNG terminal) and then
// DIR/report.md, each file atomically, report.md last, so a report that exists is complete.
//
// `records` are the finished candidates (record.run indexes study.runs; summary.runs is in
// the same order). The tables come from `summary`, the figures and the rejections from
// `records`; the base model's curve in the response figures from summary.base_response.
//
// Without a usable gnuplot the report is still written, with a note that the figures were
// skipped and why; a figure gnuplot fails on is reported the same way. Only a failure to
// write report.md itself throws (std::runtime_error).
void writeStudyReport(const StudyDescription& study, const std::vector<CandidateRecord>& records,
                      const StudySummary& summary, const std::string& dir);

}  // namespace ankle
