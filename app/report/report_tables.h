// The report's tables, each a Markdown section: the paper's Tables 1–3 with its values
// beside ours, the paper's findings checked on ours, and the rejections.
#pragma once

#include <string>
#include <vector>

#include "app/report/report_rows.h"

namespace ankle::report {

// Table 1: the runs, their candidates and acceptance.
std::string runsTable(const StudySummary& summary, const std::vector<RunRow>& rows);
// Table 2: each ligament's prestrain at the rest location.
std::string prestrainTable(const StudyDescription& study, const StudySummary& summary, const std::vector<RunRow>& rows);
// Table 3: each approach's error.
std::string errorTable(const StudyDescription& study, const StudySummary& summary, const std::vector<RunRow>& rows);
// Which approach comes closest and which is worst, ours beside the paper's.
// The neutral zones: per run and approach, how many variants have one, and the error's
// range as the rests slide across them.
std::string neutralZoneTable(const StudyDescription& study, const StudySummary& summary,
                             const std::vector<RunRow>& rows);

std::string paperFindings(const StudyDescription& study, const StudySummary& summary, const std::vector<RunRow>& rows);
// The rejected candidates by reason and variant.
std::string rejectionsSection(const std::vector<const CandidateRecord*>& sorted, const std::vector<RunRow>& rows);

}  // namespace ankle::report
