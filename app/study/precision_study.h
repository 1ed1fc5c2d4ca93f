// Sample size by precision (`ankle study --precision D`): each run grows in deterministic
// batches of candidates (indices 0, 1, … as always, so a candidate still depends only on
// (seed, run, index)) until every approach's mean-error interval has half-width ≤ D and the
// approach with the lowest mean is separated from the second lowest (the interval of their
// mean difference excludes 0), or until the run reaches the maximum.
#pragma once

#include <string>
#include <vector>

#include "app/study/candidate_record_json.h"
#include "app/study/run_statistics.h"
#include "app/study/study_runner.h"
#include "app/study/study_types.h"

namespace ankle {

constexpr int kPrecisionBatch = 100;         // candidates a run grows by between checks
constexpr int kPrecisionDefaultMax = 20000;  // per run, when --max-models is not given

// The half-widths are in the response's unit (description/response_quantity.h): degrees for
// a moment sweep, mm for a force sweep.
struct PrecisionTarget {
    double half_width = 0.05;
    int max_models = kPrecisionDefaultMax;  // per run, ≥ kPrecisionBatch
};

// One run's state after a check.
struct RunPrecision {
    int candidates = 0;
    double worst_half_width = 0;  // the widest of the approaches' mean intervals, / 2
    std::string best, second;     // lowest and second-lowest mean
    bool separated = false;       // their comparison interval excludes 0
    bool converged = false;
};

// The check on one run's statistics.
RunPrecision precisionOf(const RunStatistics& stats, double half_width, int candidates);

struct PrecisionResult {
    std::vector<CandidateRecord> records;  // in (run, index) order
    std::vector<RunPrecision> runs;
};

// Samples `study` to the target on `threads` workers, in memory; on return every run's
// candidate count is the number it took. Progress (one line per batch) on stderr if asked.
PrecisionResult sampleToPrecision(StudyDescription& study, const PrecisionTarget& target, int threads, bool progress);

// Writes the records, summary.json and (by `report`) report.md into `dir` (taking its lock; a stale
// study.json is removed: the records were not kept as they came, so there is nothing to
// resume).
void writePrecisionStudy(const StudyDescription& study, const PrecisionResult& result, const PrecisionTarget& target,
                         const std::string& dir, const ReportWriter& report,
                         RecordDetail records = RecordDetail::Compact);

// The command's precision study, resumable: in `dir` (locked throughout) a study.json with
// the target, and candidates.jsonl appended and flushed as each record comes, so that an
// interrupted study (SIGINT, SIGTERM: `interrupted_by`) or a crash continues with `resume`
// from its records: each run's checks are made again at its batch boundaries, so a resumed
// study takes the same candidates, and writes the same bytes, as one never stopped. When it
// completes, candidates.jsonl is rewritten in (run, index) order and the outputs of
// writePrecisionStudy are written, with study.json marked finished.
struct PrecisionRun {
    PrecisionResult result;
    int reused = 0;          // records read back
    int interrupted_by = 0;  // the signal, when stopped early (nothing final written)
};
PrecisionRun runPrecisionStudy(StudyDescription& study, const PrecisionTarget& target, int threads, bool progress,
                               const std::string& dir, bool resume, const ReportWriter& report,
                               RecordDetail records = RecordDetail::Compact);

}  // namespace ankle
