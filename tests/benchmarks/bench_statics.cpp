// Speed of the planar statics (Google Benchmark): one equilibrium from the previous load
// step's solution, the whole 51-step curve, and building the Simbody system.
#include <benchmark/benchmark.h>

#include "model/ankle_system.h"
#include "tests/benchmarks/statics_benchmarks.h"
#include "xml/default_model.h"
#include "xml/model_reader.h"

namespace {

const ankle::ModelDescription& referenceModel() {
    static const ankle::ModelDescription model =
        ankle::readModelString(ankle::defaultModelXml(), ankle::defaultModelName());
    return model;
}

void BM_EquilibriumFromPreviousStep(benchmark::State& state) {
    ankle::bench::equilibriumFromPreviousStep(state, referenceModel());
}
BENCHMARK(BM_EquilibriumFromPreviousStep)->Unit(benchmark::kMicrosecond);

void BM_WholeCurve(benchmark::State& state) { ankle::bench::wholeCurve(state, referenceModel()); }
BENCHMARK(BM_WholeCurve)->Unit(benchmark::kMicrosecond);

// The same as the study solves them: eigenvalues only where a Cholesky test cannot decide.
void BM_EquilibriumFromPreviousStepStudy(benchmark::State& state) {
    ankle::bench::equilibriumFromPreviousStep(state, referenceModel(), ankle::EigenvalueReport::WhenUndecided);
}
BENCHMARK(BM_EquilibriumFromPreviousStepStudy)->Unit(benchmark::kMicrosecond);

void BM_WholeCurveStudy(benchmark::State& state) {
    ankle::bench::wholeCurve(state, referenceModel(), ankle::EigenvalueReport::WhenUndecided);
}
BENCHMARK(BM_WholeCurveStudy)->Unit(benchmark::kMicrosecond);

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
