#include "app/study/precision_study.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <sstream>

#include "app/common/directory_lock.h"
#include "app/common/interrupt_guard.h"
#include "app/common/json_writer.h"
#include "app/common/output_files.h"
#include "app/study/candidate_file.h"
#include "app/study/candidate_record_json.h"
#include "app/study/parallel_evaluation.h"
#include "app/study/study_manifest.h"
#include "app/study/study_runner.h"
#include "description/response_quantity.h"

namespace ankle {

RunPrecision precisionOf(const RunStatistics& stats, double half_width, int candidates) {
    RunPrecision p;
    p.candidates = candidates;
    const ApproachError *best = nullptr, *second = nullptr;
    bool finite = !stats.approaches.empty();
    for (const ApproachError& e : stats.approaches) {
        if (!std::isfinite(e.ci95_lo)) {
            finite = false;
            continue;
        }
        p.worst_half_width = std::max(p.worst_half_width, (e.ci95_hi - e.ci95_lo) / 2);
        if (!best || e.avg < best->avg) {
            second = best;
            best = &e;
        } else if (!second || e.avg < second->avg) {
            second = &e;
        }
    }
    if (best) p.best = best->approach;
    if (second) p.second = second->approach;
    if (best && second)
        for (const PairComparison& c : stats.comparisons)
            if ((c.a == p.best && c.b == p.second) || (c.a == p.second && c.b == p.best))
                p.separated = c.ci95_lo > 0 || c.ci95_hi < 0;
    if (!second) p.separated = best != nullptr;  // a single approach: nothing to separate
    p.converged = finite && p.worst_half_width <= half_width && p.separated;
    return p;
}

namespace {

// The rule from each run's records so far (`per_run`, contiguous from index 0): rounds of
// one batch per unfinished run, the checks at batch boundaries. `sink` sees every new record
// as it comes, in order; `cancelled` stops it after the records finished (false returned).
bool samplePerRun(StudyDescription& study, const PrecisionTarget& target, int threads, bool progress,
                  std::vector<std::vector<CandidateRecord>>& per_run, std::vector<RunPrecision>& state,
                  const std::function<void(const CandidateRecord&)>& sink, const std::function<bool()>& cancelled) {
    const std::size_t n_runs = study.runs.size();
    const std::vector<std::string> names = approachNames(study);
    state.assign(n_runs, RunPrecision{});
    std::vector<bool> done(n_runs, false);
    const std::string unit = sweepResponse(study.base).unit;
    auto check = [&](std::size_t r, int round) {
        const int count = static_cast<int>(per_run[r].size());
        std::vector<const CandidateRecord*> recs;
        for (const CandidateRecord& c : per_run[r]) recs.push_back(&c);
        const RunStatistics st = pairedStatistics(names, acceptedErrors(recs, static_cast<int>(r), names.size()),
                                                  bootstrapSeed(study.runs[r].seed));
        state[r] = precisionOf(st, target.half_width, count);
        done[r] = state[r].converged || count >= target.max_models;
        if (progress)
            std::fprintf(
                stderr, "precision: round %d, run %s: %d candidates, widest half-width %.4f %s, %s vs %s %s%s\n", round,
                study.runs[r].id.c_str(), count, state[r].worst_half_width, unit.c_str(), state[r].best.c_str(),
                state[r].second.c_str(), state[r].separated ? "separated" : "not separated",
                state[r].converged ? " -> done" : (done[r] ? " -> stopped at --max-models" : ""));
    };
    // Records read back: a run at a batch boundary had its check there (a run that had passed
    // it would have no records beyond), so it is made again; a run inside a batch finishes it.
    int round = 0;
    for (std::size_t r = 0; r < n_runs; ++r) {
        const int count = static_cast<int>(per_run[r].size());
        round = std::max(round, (count + kPrecisionBatch - 1) / kPrecisionBatch);
        if (count > 0 && (count % kPrecisionBatch == 0 || count >= target.max_models))
            check(r, count / kPrecisionBatch);
        else state[r].candidates = count;
    }
    for (++round;; ++round) {
        std::vector<CandidateId> todo;
        for (std::size_t r = 0; r < n_runs; ++r) {
            if (done[r]) continue;
            const int from = static_cast<int>(per_run[r].size());
            const int to = std::min(target.max_models, (from / kPrecisionBatch + 1) * kPrecisionBatch);
            // The ordinal only orders delivery here; records are keyed by (run, index).
            for (int j = from; j < to; ++j) todo.push_back({static_cast<int>(r), j, static_cast<int>(todo.size())});
        }
        if (todo.empty()) return true;
        ParallelCallbacks callbacks;
        callbacks.deliver = [&](size_t, CandidateRecord&& rec) {
            if (sink) sink(rec);
            per_run[rec.run].push_back(std::move(rec));
        };
        if (cancelled) callbacks.cancelled = cancelled;
        evaluateInOrder(study, todo, threads, callbacks);
        if (cancelled && cancelled()) return false;
        for (std::size_t r = 0; r < n_runs; ++r)
            if (!done[r]) check(r, round);
    }
}

PrecisionResult collect(StudyDescription& study, std::vector<std::vector<CandidateRecord>>& per_run,
                        std::vector<RunPrecision>& state) {
    PrecisionResult out;
    out.runs = state;
    for (std::size_t r = 0; r < study.runs.size(); ++r) {
        study.runs[r].candidates = out.runs[r].candidates;
        for (CandidateRecord& c : per_run[r]) out.records.push_back(std::move(c));
    }
    return out;
}

std::string precisionJson(const StudyDescription& study, const PrecisionResult& result, const PrecisionTarget& target) {
    // What the rule did, beside the summary (which has every run's final count).
    const std::string unit = sweepResponse(study.base).unit;
    JsonWriter w;
    w.beginObject()
        .field("precision_" + unit, target.half_width)
        .field("batch", kPrecisionBatch)
        .field("max_models", target.max_models);
    w.key("runs").beginArray();
    for (std::size_t r = 0; r < result.runs.size(); ++r) {
        const RunPrecision& x = result.runs[r];
        w.beginObject()
            .field("id", study.runs[r].id)
            .field("candidates", x.candidates)
            .field("widest_half_width_" + unit, x.worst_half_width)
            .field("best", x.best)
            .field("second", x.second)
            .field("separated", x.separated)
            .field("converged", x.converged)
            .endObject();
    }
    w.endArray().endObject();
    return w.str() + "\n";
}

void writeFinalOutputs(const StudyDescription& study, const PrecisionResult& result, const PrecisionTarget& target,
                       const std::string& dir, const ReportWriter& report, RecordDetail records) {
    std::ostringstream lines;
    for (const CandidateRecord& c : result.records) lines << recordJsonLine(study, c, records) << '\n';
    writeFileAtomically(dir + "/" + study_files::kCandidates, lines.str());
    writeFileAtomically(dir + "/precision.json", precisionJson(study, result, target));
    writeStudyOutputs(study, result.records, dir, report);
}

}  // namespace

PrecisionResult sampleToPrecision(StudyDescription& study, const PrecisionTarget& target, int threads, bool progress) {
    std::vector<std::vector<CandidateRecord>> per_run(study.runs.size());
    std::vector<RunPrecision> state;
    samplePerRun(study, target, threads, progress, per_run, state, {}, {});
    return collect(study, per_run, state);
}

PrecisionRun runPrecisionStudy(StudyDescription& study, const PrecisionTarget& target, int threads, bool progress,
                               const std::string& dir, bool resume, const ReportWriter& report, RecordDetail records) {
    makeDirectories(dir);
    const DirectoryLock lock(dir);
    const InterruptGuard interrupt_guard;
    StudyManifest manifest = makeManifest(study, 0, Shard{}, threads, records);
    manifest.precision_deg = target.half_width;
    manifest.precision_max_models = target.max_models;
    manifest.planned = 0;  // the rule decides
    const std::string manifest_path = dir + "/" + study_files::kManifest;
    const std::string records_path = dir + "/" + study_files::kCandidates;

    PrecisionRun out;
    std::vector<std::vector<CandidateRecord>> per_run(study.runs.size());
    long long keep_bytes = 0;
    if (resume && std::filesystem::exists(manifest_path)) {
        const StudyManifest old = readManifest(manifest_path);
        if (!sameStudy(old, manifest))
            throw std::runtime_error(dir + " holds another study or precision target (" + old.study_file +
                                     (old.precision_deg > 0
                                          ? ", --precision " + formatNumber(old.precision_deg) + " --max-models " +
                                                std::to_string(old.precision_max_models)
                                          : ", not a precision study") +
                                     "); not resuming into it");
        if (old.records != records)
            throw std::runtime_error(dir + " holds " + std::string(recordDetailName(old.records)) +
                                     " records; resume it with --records " + recordDetailName(old.records));
        // Indices up to the target's maximum are the study's, whatever the description's counts.
        StudyDescription widest = study;
        overrideCandidateCount(widest, target.max_models);
        CandidateFileContents contents = readCandidateFile(records_path, widest);
        if (contents.truncated_tail && progress)
            std::fprintf(stderr, "resume: ignoring the unfinished last line of %s\n", study_files::kCandidates);
        for (StoredRecord& s : contents.records) {
            std::vector<CandidateRecord>& run = per_run.at(s.record.run);
            // Rounds append each run's candidates in index order: anything else is not this study's file.
            if (s.record.index != static_cast<int>(run.size()))
                throw std::runtime_error(records_path + ": candidate " + std::to_string(s.record.index) + " of run '" +
                                         study.runs[s.record.run].id + "' out of order; not resuming from it");
            keep_bytes += static_cast<long long>(s.line.size()) + 1;
            run.push_back(std::move(s.record));
            ++out.reused;
        }
    }
    // The checks above may refuse: only now is the directory changed, the manifest first.
    writeFileAtomically(manifest_path, manifestJson(manifest));
    removeFinalOutputs(dir);
    std::error_code ec;
    std::filesystem::remove(dir + "/precision.json", ec);
    {
        CandidateAppender appender(records_path, keep_bytes);
        std::vector<RunPrecision> state;
        const bool complete = samplePerRun(
            study, target, threads, progress, per_run, state,
            [&](const CandidateRecord& c) { appender.append(recordJsonLine(study, c, records)); },
            [] { return InterruptGuard::signal() != 0; });
        appender.close();
        if (!complete) {
            out.interrupted_by = InterruptGuard::signal();
            return out;
        }
        out.result = collect(study, per_run, state);
    }
    writeFinalOutputs(study, out.result, target, dir, report, records);
    manifest.finished = true;
    manifest.planned = static_cast<int>(out.result.records.size());
    writeFileAtomically(manifest_path, manifestJson(manifest));
    return out;
}

void writePrecisionStudy(const StudyDescription& study, const PrecisionResult& result, const PrecisionTarget& target,
                         const std::string& dir, const ReportWriter& report, RecordDetail records) {
    makeDirectories(dir);
    const DirectoryLock lock(dir);
    removeFinalOutputs(dir);
    std::error_code ec;
    std::filesystem::remove(dir + "/" + study_files::kManifest, ec);
    writeFinalOutputs(study, result, target, dir, report, records);
}

}  // namespace ankle
