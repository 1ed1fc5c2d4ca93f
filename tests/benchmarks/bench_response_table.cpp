// What `ankle solve` and the Python module's Model.solve() compute per model, in C++: the
// whole curve of the reference planar model and its response table (every element's values
// at every load step). python/bench_solve.py compares Model.solve() with it.
#include <benchmark/benchmark.h>

#include "app/response_table.h"
#include "model/ankle_system.h"
#include "model/load_sweep.h"
#include "xml/default_model.h"
#include "xml/model_reader.h"

namespace {

void BM_WholeCurveAndTable(benchmark::State& state) {
    const ankle::ModelDescription model = ankle::readModelString(ankle::defaultModelXml(), ankle::defaultModelName());
    ankle::AnkleSystem system(model);
    for (auto _ : state) {
        const ankle::SweepResult sweep = ankle::solveSweep(system, model.load, model.solver);
        const ankle::ResponseTable table = ankle::responseTable(system, sweep);
        benchmark::DoNotOptimize(table.points.back().back().number);
    }
}
BENCHMARK(BM_WholeCurveAndTable)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
