// Speed of the planar statics (Google Benchmark): one equilibrium from the previous load
// step's solution, the whole 51-step curve, and building the Simbody system.
#include <benchmark/benchmark.h>

#include "model/ankle_system.h"
#include "model/load_sweep.h"
#include "model/statics.h"
#include "xml/default_model.h"
#include "xml/model_reader.h"

namespace {

const ankle::ModelDescription& referenceModel() {
    static const ankle::ModelDescription model =
        ankle::readModelString(ankle::defaultModelXml(), ankle::defaultModelName());
    return model;
}

void BM_EquilibriumFromPreviousStep(benchmark::State& state) {
    const ankle::ModelDescription& model = referenceModel();
    ankle::AnkleSystem system(model);
    ankle::StaticsSolver solver(system, model.solver);
    const ankle::Equilibrium previous = solver.solve(ankle::Pose{}, 4.8);
    for (auto _ : state) {
        const ankle::Equilibrium e = solver.solve(previous.pose, 5.0);
        benchmark::DoNotOptimize(e.residual);
    }
}
BENCHMARK(BM_EquilibriumFromPreviousStep)->Unit(benchmark::kMicrosecond);

void BM_WholeCurve(benchmark::State& state) {
    const ankle::ModelDescription& model = referenceModel();
    ankle::AnkleSystem system(model);
    int solves = 0;
    for (auto _ : state) {
        const ankle::SweepResult sweep = ankle::solveSweep(system, model.load, model.solver);
        solves = sweep.solves();
        benchmark::DoNotOptimize(sweep.points.back().equilibrium.residual);
    }
    state.counters["solves"] = solves;
}
BENCHMARK(BM_WholeCurve)->Unit(benchmark::kMicrosecond);

void BM_BuildSystem(benchmark::State& state) {
    const ankle::ModelDescription& model = referenceModel();
    for (auto _ : state) {
        ankle::AnkleSystem system(model);
        benchmark::DoNotOptimize(system.dofs());
    }
}
BENCHMARK(BM_BuildSystem)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
