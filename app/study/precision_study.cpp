#include "app/study/precision_study.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/common/directory_lock.h"
#include "app/common/json_writer.h"
#include "app/common/output_files.h"
#include "app/study/candidate_record_json.h"
#include "app/study/parallel_evaluation.h"
#include "app/study/study_runner.h"

namespace ankle {

RunPrecision precisionOf(const RunStatistics& stats, double half_width_deg, int candidates) {
    RunPrecision p;
    p.candidates = candidates;
    const ApproachError *best = nullptr, *second = nullptr;
    bool finite = !stats.approaches.empty();
    for (const ApproachError& e : stats.approaches) {
        if (!std::isfinite(e.ci95_lo_deg)) {
            finite = false;
            continue;
        }
        p.worst_half_width_deg = std::max(p.worst_half_width_deg, (e.ci95_hi_deg - e.ci95_lo_deg) / 2);
        if (!best || e.avg_deg < best->avg_deg) {
            second = best;
            best = &e;
        } else if (!second || e.avg_deg < second->avg_deg) {
            second = &e;
        }
    }
    if (best) p.best = best->approach;
    if (second) p.second = second->approach;
    if (best && second)
        for (const PairComparison& c : stats.comparisons)
            if ((c.a == p.best && c.b == p.second) || (c.a == p.second && c.b == p.best))
                p.separated = c.ci95_lo_deg > 0 || c.ci95_hi_deg < 0;
    if (!second) p.separated = best != nullptr;  // a single approach: nothing to separate
    p.converged = finite && p.worst_half_width_deg <= half_width_deg && p.separated;
    return p;
}

PrecisionResult sampleToPrecision(StudyDescription& study, const PrecisionTarget& target, int threads, bool progress) {
    const std::size_t n_runs = study.runs.size();
    const std::vector<std::string> names = approachNames(study);
    PrecisionResult out;
    out.runs.resize(n_runs);
    std::vector<std::vector<CandidateRecord>> per_run(n_runs);
    std::vector<bool> done(n_runs, false);
    for (int round = 1;; ++round) {
        std::vector<CandidateId> todo;
        for (std::size_t r = 0; r < n_runs; ++r) {
            if (done[r]) continue;
            const int from = out.runs[r].candidates;
            const int to = std::min(target.max_models, from + kPrecisionBatch);
            // The ordinal only orders delivery here; records are keyed by (run, index).
            for (int j = from; j < to; ++j) todo.push_back({static_cast<int>(r), j, static_cast<int>(todo.size())});
        }
        if (todo.empty()) break;
        ParallelCallbacks callbacks;
        callbacks.deliver = [&](size_t, CandidateRecord&& rec) { per_run[rec.run].push_back(std::move(rec)); };
        evaluateInOrder(study, todo, threads, callbacks);
        for (std::size_t r = 0; r < n_runs; ++r) {
            if (done[r]) continue;
            const int count = static_cast<int>(per_run[r].size());
            std::vector<const CandidateRecord*> recs;
            for (const CandidateRecord& c : per_run[r]) recs.push_back(&c);
            const RunStatistics st = pairedStatistics(names, acceptedErrors(recs, static_cast<int>(r), names.size()),
                                                      bootstrapSeed(study.runs[r].seed));
            out.runs[r] = precisionOf(st, target.half_width_deg, count);
            done[r] = out.runs[r].converged || count >= target.max_models;
            if (progress)
                std::fprintf(
                    stderr, "precision: round %d, run %s: %d candidates, widest half-width %.4f deg, %s vs %s %s%s\n",
                    round, study.runs[r].id.c_str(), count, out.runs[r].worst_half_width_deg, out.runs[r].best.c_str(),
                    out.runs[r].second.c_str(), out.runs[r].separated ? "separated" : "not separated",
                    out.runs[r].converged ? " -> done" : (done[r] ? " -> stopped at --max-models" : ""));
        }
    }
    for (std::size_t r = 0; r < n_runs; ++r) {
        study.runs[r].candidates = out.runs[r].candidates;
        for (CandidateRecord& c : per_run[r]) out.records.push_back(std::move(c));
    }
    return out;
}

void writePrecisionStudy(const StudyDescription& study, const PrecisionResult& result, const PrecisionTarget& target,
                         const std::string& dir, RecordDetail records) {
    makeDirectories(dir);
    const DirectoryLock lock(dir);
    removeFinalOutputs(dir);
    std::error_code ec;
    std::filesystem::remove(dir + "/" + study_files::kManifest, ec);
    std::ostringstream lines;
    for (const CandidateRecord& c : result.records) lines << recordJsonLine(study, c, records) << '\n';
    writeFileAtomically(dir + "/" + study_files::kCandidates, lines.str());
    // What the rule did, beside the summary (which has every run's final count).
    JsonWriter w;
    w.beginObject()
        .field("precision_deg", target.half_width_deg)
        .field("batch", kPrecisionBatch)
        .field("max_models", target.max_models);
    w.key("runs").beginArray();
    for (std::size_t r = 0; r < result.runs.size(); ++r) {
        const RunPrecision& x = result.runs[r];
        w.beginObject()
            .field("id", study.runs[r].id)
            .field("candidates", x.candidates)
            .field("widest_half_width_deg", x.worst_half_width_deg)
            .field("best", x.best)
            .field("second", x.second)
            .field("separated", x.separated)
            .field("converged", x.converged)
            .endObject();
    }
    w.endArray().endObject();
    writeFileAtomically(dir + "/precision.json", w.str() + "\n");
    writeStudyOutputs(study, result.records, dir, true);
}

}  // namespace ankle
