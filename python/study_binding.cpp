// run_study: `ankle study` from Python, its options resolved as the command resolves them
// (app/study_command.cpp), an ordinary study, a shard of one or one sampled to a precision,
// all resumable; merge: `ankle merge`.
// The study runs on the C++ threads with the GIL released; SIGINT and SIGTERM are caught by
// the runner for the run (app/common/interrupt_guard.h) and stop it after the candidates in
// progress, as for the command, and the package then raises KeyboardInterrupt or SystemExit
// (ankle_prestrain/study.py).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <thread>

#include "app/report/study_report.h"
#include "app/study/allocator_tuning.h"
#include "app/study/precision_study.h"
#include "app/study/sensitivity_analysis.h"
#include "app/study/single_approach.h"
#include "app/study/study_manifest.h"
#include "app/study/study_merge.h"
#include "app/study/study_runner.h"
#include "description/input_error.h"
#include "description/response_quantity.h"
#include "python/bindings.h"
#include "xml/study_reader.h"

namespace py = pybind11;

namespace ankle::python {
namespace {

// threads ≤ 0: every core, as the commands' default.
int workerCount(int threads) {
    return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// run_study's arguments resolved as `ankle study` resolves its options (app/study_command.cpp).
struct ResolvedStudy {
    StudyDescription study;
    StudyRunOptions options;
    bool precision = false;
    PrecisionTarget target;
};

// The command's checks as ValueError; a resume with another record detail than the
// directory's is refused as bad input (InputError) before anything is written. Resuming
// takes the study, --models, share and record detail the directory holds unless told, and
// a precision study resumes as one, to the target in its study.json unless told.
ResolvedStudy resolveStudy(const std::string& path, const std::string& out, int models, int threads, bool resume,
                           const std::optional<std::string>& records, const std::optional<double>& precision_deg,
                           const std::optional<int>& max_models, const std::optional<std::string>& shard) {
    const RecordDetail detail = records ? parseRecordDetail(*records) : RecordDetail::Compact;
    if (precision_deg) {
        if (!(*precision_deg > 0)) throw std::invalid_argument("precision must be > 0 (in the response's unit)");
        if (models > 0) throw std::invalid_argument("precision excludes models (the precision decides the count)");
        if (shard) throw std::invalid_argument("precision excludes shard (a precision study is not sharded)");
    }
    if (max_models) {
        if (!precision_deg) throw std::invalid_argument("max_models needs precision");
        if (*max_models < kPrecisionBatch)
            throw std::invalid_argument("max_models must be at least a batch (" + std::to_string(kPrecisionBatch) +
                                        " candidates)");
    }
    ResolvedStudy r;
    r.options.out_dir = out;
    r.options.models = models;
    r.options.threads = workerCount(threads);
    r.options.resume = resume;
    if (shard) r.options.shard = parseShard(*shard);
    r.options.report = writeStudyReport;
    const std::string manifest_path = out + "/" + study_files::kManifest;
    const bool resuming = resume && std::filesystem::exists(manifest_path);
    StudyManifest old;
    if (resuming) {
        old = readManifest(manifest_path);
        if (models == 0) r.options.models = old.models;
        if (!shard) r.options.shard = old.shard;
        r.options.records = old.records;
        if (records && detail != old.records)
            throw InputError(manifest_path, 0,
                             std::string("the directory holds ") + recordDetailName(old.records) +
                                 " records; resume it with records=\"" + recordDetailName(old.records) +
                                 "\" (or records=None)");
    }
    if (records) r.options.records = detail;
    r.study = !path.empty() ? readStudyFile(path) : resuming ? studyFromManifest(old) : readDefaultStudy();
    r.precision = precision_deg || (resuming && old.precision_deg > 0);
    if (precision_deg) r.target = {*precision_deg, max_models.value_or(kPrecisionDefaultMax)};
    else if (r.precision) r.target = {old.precision_deg, old.precision_max_models};
    return r;
}

py::dict runPlain(ResolvedStudy& s) {
    StudyRunResult r;
    {
        py::gil_scoped_release release;
        keepHeapBetweenSolves();
        r = runStudy(s.study, s.options);
    }
    py::dict d;
    d["planned"] = r.planned;
    d["reused"] = r.reused;
    d["computed"] = r.computed;
    d["accepted"] = r.accepted;
    d["recorded"] = r.recorded;
    d["summarized"] = r.summarized;
    d["wall_s"] = r.wall_s;
    d["interrupted_by"] = r.interrupted_by;
    d["single_approach"] = r.interrupted_by ? std::string() : singleApproachMessage(s.study, s.options.out_dir);
    return d;
}

py::dict runToPrecision(ResolvedStudy& s) {
    PrecisionRun run;
    {
        py::gil_scoped_release release;
        keepHeapBetweenSolves();
        run = runPrecisionStudy(s.study, s.target, s.options.threads, s.options.progress, s.options.out_dir,
                                s.options.resume, s.options.report, s.options.records);
    }
    const std::string unit = sweepResponse(s.study.base).unit;
    py::list runs;
    for (const RunPrecision& r : run.result.runs) {
        py::dict d;
        d["candidates"] = r.candidates;
        d["converged"] = r.converged;
        d[("widest_half_width_" + unit).c_str()] = r.worst_half_width;  // precision.json's key
        d["best"] = r.best;
        d["second"] = r.second;
        d["separated"] = r.separated;
        runs.append(d);
    }
    py::dict d;
    d["precision"] = runs;  // empty when interrupted
    d[("precision_" + unit).c_str()] = s.target.half_width;
    d["max_models"] = s.target.max_models;
    d["reused"] = run.reused;
    d["interrupted_by"] = run.interrupted_by;
    d["single_approach"] = run.interrupted_by ? std::string() : singleApproachMessage(s.study, s.options.out_dir);
    return d;
}

}  // namespace

void bindStudy(py::module_& m) {
    m.def(
        "run_study",
        [](const std::string& path, const std::string& out, int models, int threads, bool progress, bool resume,
           const std::optional<std::string>& records, const std::optional<double>& precision_deg,
           const std::optional<int>& max_models, const std::optional<std::string>& shard) {
            ResolvedStudy s =
                resolveStudy(path, out, models, threads, resume, records, precision_deg, max_models, shard);
            s.options.progress = progress;
            return s.precision ? runToPrecision(s) : runPlain(s);
        },
        py::arg("path"), py::arg("out"), py::arg("models"), py::arg("threads"), py::arg("progress"), py::arg("resume"),
        py::arg("records"), py::arg("precision_deg"), py::arg("max_models"), py::arg("shard"),
        "`ankle study` (with precision_deg, `--precision`) on the study at path (the embedded Table 1 study for an "
        "empty path, or with resume the study in out) into out; models, threads: 0 for the description's (or the "
        "directory's) count and every core; records, precision_deg, max_models, shard ('K/N'): None when not given");
    m.def(
        "merge",
        [](const std::vector<std::string>& dirs, const std::string& out) {
            MergeResult r;
            {
                py::gil_scoped_release release;
                r = mergeShards(dirs, out, writeStudyReport);
            }
            py::dict d;
            d["shards"] = r.shards;
            d["planned"] = r.candidates;  // run_study's keys: the merged directory holds every candidate
            d["accepted"] = r.accepted;
            d["summarized"] = true;
            d["single_approach"] =
                singleApproachMessage(studyFromManifest(readManifest(out + "/" + study_files::kManifest)), out);
            return d;
        },
        py::arg("dirs"), py::arg("out"), "`ankle merge DIR... --out OUT`");
    m.def(
        "sensitivity",
        [](const std::string& path, const std::string& run, int samples, int threads, bool progress) {
            const StudyDescription study = path.empty() ? readDefaultStudy() : readStudyFile(path);
            const SensitivityPlan plan = planSensitivity(study, run, samples);
            std::vector<SampleOutputs> outputs;
            {
                py::gil_scoped_release release;
                keepHeapBetweenSolves();
                const int workers = workerCount(threads);
                evaluateSensitivity(study, plan, Shard{}, workers, progress,
                                    [&](SampleOutputs&& s) { outputs.push_back(std::move(s)); });
            }
            return sensitivityJson(study, plan, sobolIndicesOf(plan, outputs));
        },
        py::arg("path"), py::arg("run"), py::arg("samples"), py::arg("threads"), py::arg("progress"),
        "sensitivity.json of `ankle sensitivity` for run id `run` of the study at path (the embedded Table 1 study "
        "for an empty path), as text");
}

}  // namespace ankle::python
