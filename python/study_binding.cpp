// run_study: `ankle study` from Python. The study runs on the C++ threads with the GIL
// released; SIGINT and SIGTERM are caught by the runner for the run (app/common/interrupt_guard.h)
// and stop it after the candidates in progress, as for the command, and the package then
// raises KeyboardInterrupt (ankle_prestrain/study.py).
#include <pybind11/pybind11.h>

#include <algorithm>
#include <thread>

#include "app/study/allocator_tuning.h"
#include "app/study/precision_study.h"
#include "app/study/sensitivity_analysis.h"
#include "app/study/study_runner.h"
#include "python/bindings.h"
#include "xml/study_reader.h"

namespace py = pybind11;

namespace ankle::python {
namespace {

// threads ≤ 0: every core, as the commands' default.
int workerCount(int threads) {
    return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace

void bindStudy(py::module_& m) {
    m.def(
        "run_study",
        [](const std::string& path, const std::string& out, int models, int threads, bool progress, bool resume) {
            const StudyDescription study = path.empty() ? readDefaultStudy() : readStudyFile(path);
            StudyRunOptions options;
            options.out_dir = out;
            options.models = models;
            options.threads = workerCount(threads);
            options.progress = progress;
            options.resume = resume;
            StudyRunResult r;
            {
                py::gil_scoped_release release;
                keepHeapBetweenSolves();
                r = runStudy(study, options);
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
            return d;
        },
        py::arg("path"), py::arg("out"), py::arg("models"), py::arg("threads"), py::arg("progress"), py::arg("resume"),
        "Runs the study at path (the embedded Table 1 study for an empty path) into out; models, threads: 0 for "
        "the description's count and every core");
    m.def(
        "run_study_to_precision",
        [](const std::string& path, const std::string& out, double precision_deg, int max_models, int threads,
           bool progress) {
            // The command's checks (app/study_command.cpp), as ValueError.
            if (!(precision_deg > 0)) throw std::invalid_argument("precision must be > 0 deg");
            if (max_models < kPrecisionBatch)
                throw std::invalid_argument("max_models must be at least a batch (" + std::to_string(kPrecisionBatch) +
                                            " candidates)");
            StudyDescription study = path.empty() ? readDefaultStudy() : readStudyFile(path);
            const PrecisionTarget target{precision_deg, max_models};
            py::list runs;
            {
                py::gil_scoped_release release;
                keepHeapBetweenSolves();
                const int workers = workerCount(threads);
                const PrecisionResult p = sampleToPrecision(study, target, workers, progress);
                writePrecisionStudy(study, p, target, out);
                py::gil_scoped_acquire acquire;
                for (const RunPrecision& r : p.runs) {
                    py::dict d;
                    d["candidates"] = r.candidates;
                    d["converged"] = r.converged;
                    d["widest_half_width_deg"] = r.worst_half_width_deg;  // precision.json's key
                    d["best"] = r.best;
                    d["second"] = r.second;
                    d["separated"] = r.separated;
                    runs.append(d);
                }
            }
            return runs;
        },
        py::arg("path"), py::arg("out"), py::arg("precision_deg"), py::arg("max_models"), py::arg("threads"),
        py::arg("progress"), "`ankle study --precision D --max-models N`: per run, the candidates it took");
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
