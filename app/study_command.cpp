// `ankle study` and `ankle merge`: the prestrain study (the paper's method),
// its shards and their merge.
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <thread>

#include "app/commands.h"
#include "app/report/study_report.h"
#include "app/study/allocator_tuning.h"
#include "app/study/precision_study.h"
#include "app/study/single_approach.h"
#include "app/study/study_manifest.h"
#include "app/study/study_merge.h"
#include "app/study/study_runner.h"
#include "description/response_quantity.h"
#include "xml/study_reader.h"

namespace ankle {
namespace {

struct StudyArgs {
    std::string study;  // empty: the embedded default, or with --resume the study in DIR
    std::string out = "results/study";
    int models = 0;
    int threads = 0;    // 0: all cores
    std::string shard;  // empty: the whole study, or with --resume the share in DIR
    bool resume = false;
    std::string records;  // empty: compact, or with --resume what DIR holds
    bool quiet = false;
    bool check = false;        // --check: refuse what the run would refuse, then stop, writing nothing
    double precision_deg = 0;  // > 0: sample to this precision (--precision)
    int max_models = kPrecisionDefaultMax;
};

// The exit code of a study whose outputs were written: 2 (with its one message) for a study
// with a single approach, else 0.
int finished(const StudyDescription& study, const std::string& out) {
    const std::string single = singleApproachMessage(study, out);
    if (single.empty()) return 0;
    std::fprintf(stderr, "%s\n", single.c_str());
    return 2;
}

int defaultThreads() { return std::max(1u, std::thread::hardware_concurrency()); }

// What a study writes into `dir` that could be an input given by mistake.
std::vector<std::string> studyOutputs(const std::string& dir) {
    std::vector<std::string> out;
    for (const char* f : {study_files::kCandidates, study_files::kManifest, study_files::kSummary, study_files::kReport,
                          "precision.json"})
        out.push_back(dir + "/" + f);
    return out;
}

// The command line's faults, found before any work: exit 2 with one message.
void checkStudyCommandLine(const StudyDescription& study, int models, const std::string& out) {
    if (models > 0) {
        StudyDescription counted = study;
        try {
            overrideCandidateCount(counted, models);
        } catch (const std::invalid_argument& e) {
            throw CLI::ValidationError(e.what());
        }
    }
    refuseReplacingInput(studyOutputs(out), study.source_file, "input study", "--out");
    refuseReplacingInput(studyOutputs(out), study.base.source_file, "base model", "--out");
}

// --check: the run's own refusals (the study, --models, --shard, and with --resume a
// directory holding another study or share), made before anything is written, so that a
// batch system can be given the command only once it would start.
int checkStudyCommand(StudyDescription study, const StudyRunOptions& options, const StudyManifest* old) {
    if (options.models > 0) overrideCandidateCount(study, options.models);
    const StudyManifest now = makeManifest(study, options.models, options.shard, options.threads, options.records);
    if (old) checkResumable(*old, now, options.out_dir);
    std::printf("check: %s: %zu candidates in shard %s -> %s (%s)\n", study.source_file.c_str(),
                PlanView(study, options.shard).size(), options.shard.str().c_str(), options.out_dir.c_str(),
                old ? "resumes the records there" : "starts afresh");
    return 0;
}

// A study grown until its runs' errors are known to the target (app/study/precision_study.h).
int runPrecisionStudyCommand(const StudyArgs& a, const StudyDescription& study, const StudyRunOptions& options,
                             const StudyManifest* old) {
    StudyDescription grown = study;
    const PrecisionTarget target{a.precision_deg > 0 ? a.precision_deg : old->precision_deg,
                                 a.precision_deg > 0 ? a.max_models : old->precision_max_models};
    const PrecisionRun run =
        runPrecisionStudy(grown, target, options.threads, !a.quiet, a.out, a.resume, options.report, options.records);
    if (run.interrupted_by != 0) {
        std::fprintf(stderr,
                     "study interrupted: %s holds the records so far; continue with: ankle study %s%s--out %s "
                     "--resume\n",
                     a.out.c_str(), a.study.c_str(), a.study.empty() ? "" : " ", a.out.c_str());
        return 128 + run.interrupted_by;
    }
    const PrecisionResult& p = run.result;
    for (std::size_t r = 0; r < p.runs.size(); ++r)
        std::printf("run %s: %d candidates, %s (widest half-width %.4f %s; %s vs %s %s)\n", grown.runs[r].id.c_str(),
                    p.runs[r].candidates, p.runs[r].converged ? "converged" : "stopped at --max-models",
                    p.runs[r].worst_half_width, sweepResponse(grown.base).unit.c_str(), p.runs[r].best.c_str(),
                    p.runs[r].second.c_str(), p.runs[r].separated ? "separated" : "not separated");
    std::printf("wrote %s: candidates.jsonl, summary.json, report.md, precision.json, study.json\n", a.out.c_str());
    return finished(grown, a.out);
}

// A study of the candidates its runs (or --models) ask for, or one shard of them.
int runFixedStudyCommand(const StudyArgs& a, const StudyDescription& study, const StudyRunOptions& options) {
    if (!a.quiet)
        std::fprintf(stderr, "study: %s (%s), %zu runs, shard %s, %d threads -> %s\n", study.name.c_str(),
                     study.source_file.c_str(), study.runs.size(), options.shard.str().c_str(), options.threads,
                     a.out.c_str());
    const StudyRunResult r = runStudy(study, options);
    if (r.interrupted_by != 0) {
        std::fprintf(
            stderr,
            "study interrupted: %d of %d candidates recorded; continue with: ankle study %s%s--out %s --resume\n",
            r.recorded, r.planned, a.study.c_str(), a.study.empty() ? "" : " ", a.out.c_str());
        return 128 + r.interrupted_by;
    }
    std::printf("%d candidates (%d computed, %d from earlier records), %d accepted, in %.1f s\n", r.planned, r.computed,
                r.reused, r.accepted, r.wall_s);
    if (!a.quiet)
        std::fprintf(stderr,
                     "time [wall s / cpu s]: records read %.2f / %.2f, computed %.2f / %.2f, summary + report + "
                     "figures %.2f / %.2f\n",
                     r.read_time.wall_s, r.read_time.cpu_s, r.compute_time.wall_s, r.compute_time.cpu_s,
                     r.outputs_time.wall_s, r.outputs_time.cpu_s);
    if (r.summarized) std::printf("wrote %s: candidates.jsonl, summary.json, report.md, study.json\n", a.out.c_str());
    else
        std::printf("wrote shard %s to %s; when every shard is done: ankle merge SHARD_DIR... --out OUT\n",
                    options.shard.str().c_str(), a.out.c_str());
    return finished(study, a.out);
}

int runStudyCommand(const StudyArgs& a) {
    checkOutOption(a.out);
    StudyRunOptions options;
    options.out_dir = a.out;
    options.threads = a.threads > 0 ? a.threads : defaultThreads();
    options.resume = a.resume;
    options.progress = !a.quiet;
    options.models = a.models;
    options.report = writeStudyReport;
    if (!a.shard.empty()) options.shard = parseShard(a.shard);

    // Resuming continues the study, --models and share the directory holds unless told otherwise.
    const std::string manifest_path = a.out + "/" + study_files::kManifest;
    const bool resuming = a.resume && std::filesystem::exists(manifest_path);
    StudyManifest old;
    if (resuming) {
        old = readManifest(manifest_path);
        if (a.models == 0) options.models = old.models;
        if (a.shard.empty()) options.shard = old.shard;
        options.records = old.records;
    }
    if (!a.records.empty()) options.records = parseRecordDetail(a.records);
    StudyDescription study = !a.study.empty() ? readStudyFile(a.study)
                             : resuming       ? studyFromManifest(old)
                                              : readDefaultStudy();
    // The same study given by another path (or a copy) continues under the names it was
    // started with, so that its outputs are those of an uninterrupted run.
    if (resuming && !a.study.empty() && study.study_xml == old.study_xml &&
        study.base_model_xml == old.base_model_xml) {
        StudyManifest names = old;
        names.models = 0;  // --models is the run's to apply
        study = studyFromManifest(names);
    }
    checkStudyCommandLine(study, options.models, a.out);
    if (a.check) return checkStudyCommand(study, options, resuming ? &old : nullptr);

    keepHeapBetweenSolves();
    // A precision study resumes as one, to the target it was started with unless told.
    if (a.precision_deg > 0 || (resuming && old.precision_deg > 0))
        return runPrecisionStudyCommand(a, study, options, resuming ? &old : nullptr);
    return runFixedStudyCommand(a, study, options);
}

}  // namespace

void addStudyCommand(CLI::App& app, CommandResult& result) {
    auto* cmd = app.add_subcommand("study", "Run a prestrain study: random prestrained models and the approaches");
    auto a = std::make_shared<StudyArgs>();
    cmd->add_option("STUDY", a->study, "Study description (XML); the embedded Table 1 study if omitted");
    cmd->add_option("--out", a->out, "Output directory")->capture_default_str();
    cmd->add_option("--models", a->models, "Candidates per run (overrides the description)")
        ->check(CLI::Range(1, std::numeric_limits<int>::max()));
    cmd->add_option("--threads", a->threads, "Worker threads (default: all cores)")
        ->check(CLI::Range(1, std::numeric_limits<int>::max()));
    // Checked while parsing, so that a bad share is a usage error like any other.
    const CLI::Validator shard_format(
        [](std::string& text) {
            try {
                parseShard(text);
                return std::string();
            } catch (const std::invalid_argument& e) {
                return std::string(e.what());
            }
        },
        "K/N");
    cmd->add_option("--shard", a->shard, "Run only share K of N (candidates whose ordinal % N == K), as K/N")
        ->check(shard_format);
    cmd->add_flag("--resume", a->resume, "Continue the study in --out from its records");
    cmd->add_option("--records", a->records,
                    "What candidates.jsonl keeps of each candidate: compact (the default: what the summary, report "
                    "and --resume need) or full (every approach's curve, slack lengths, rest and solver statistics)")
        ->check(CLI::IsMember({"compact", "full"}));
    cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
    auto* check = cmd->add_flag("--check", a->check,
                                "Check the study, the options and (with --resume) the directory's records as the run "
                                "would, then stop: nothing is written");
    const CLI::Validator positive(
        [](std::string& text) { return std::stod(text) > 0 ? std::string() : "must be > 0, not " + text; }, "D > 0");
    auto* precision = cmd->add_option("--precision", a->precision_deg,
                                      "Sample each run in batches of " + std::to_string(kPrecisionBatch) +
                                          " until every approach's mean-error 95 % interval has this half-width (in "
                                          "the response's unit: deg, or "
                                          "mm for a force sweep) and the best "
                                          "approach is separated from the second")
                          ->check(CLI::Number & positive)
                          ->excludes("--models")
                          ->excludes("--shard")
                          ->excludes(check);
    cmd->add_option("--max-models", a->max_models, "With --precision: at most this many candidates per run")
        ->check(CLI::Validator(
            [](std::string& text) {
                return std::stoll(text) >= kPrecisionBatch
                           ? std::string()
                           : text + " is below one batch (" + std::to_string(kPrecisionBatch) + " candidates a run)";
            },
            "N >= " + std::to_string(kPrecisionBatch)))
        ->needs(precision)
        ->capture_default_str();
    cmd->callback([a, &result] { result.exit_code = runStudyCommand(*a); });
}

void addMergeCommand(CLI::App& app, CommandResult& result) {
    auto* cmd = app.add_subcommand("merge", "Combine the shard directories of a study into its full outputs");
    auto dirs = std::make_shared<std::vector<std::string>>();
    auto out = std::make_shared<std::string>("results/study");
    cmd->add_option("DIR", *dirs, "The shard directories (one per K of --shard K/N)")->required();
    cmd->add_option("--out", *out, "Output directory")->capture_default_str();
    cmd->callback([dirs, out, &result] {
        checkOutOption(*out);
        const MergeResult r = mergeShards(*dirs, *out, writeStudyReport);
        std::printf("merged %d shards: %d candidates, %d accepted -> %s\n", r.shards, r.candidates, r.accepted,
                    out->c_str());
        result.exit_code = finished(studyFromManifest(readManifest(*out + "/" + study_files::kManifest)), *out);
    });
}

}  // namespace ankle
