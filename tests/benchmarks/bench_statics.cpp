// Speed of the planar statics (Google Benchmark): one equilibrium from the previous load
// step's solution, the whole 51-step curve, and building the Simbody system.
#include <benchmark/benchmark.h>

#include "model/ankle_system.h"
#include "model/multibody_statics.h"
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

// A three-body planar ankle (tests/data/three_body_planar.xml: a planar talocrural and a
// pin subtalar joint, a via point), by the general statics: rest and the 51-step curve,
// with every point's eigenvalues (as BM_WholeCurve) and as the study solves it (as
// BM_WholeCurveStudy).
void wholeCurveThreeBodyPlanar(benchmark::State& state, ankle::EigenvalueReport eigenvalues) {
    const ankle::ModelDescription model =
        ankle::readModelFile(std::string(ANKLE_SOURCE_DIR) + "/tests/data/three_body_planar.xml");
    const ankle::MultibodySystem system(model);
    bool complete = true;
    for (auto _ : state) {
        const ankle::TreeSweep sweep =
            ankle::solveTreeSweep(system, model.load, model.solver, system.start(), eigenvalues);
        complete = complete && sweep.complete();
        benchmark::DoNotOptimize(sweep.points.back().equilibrium.residual);
    }
    if (!complete) state.SkipWithError("the curve did not solve");
}
void BM_WholeCurveThreeBodyPlanar(benchmark::State& state) {
    wholeCurveThreeBodyPlanar(state, ankle::EigenvalueReport::Always);
}
BENCHMARK(BM_WholeCurveThreeBodyPlanar)->Unit(benchmark::kMicrosecond);

void BM_WholeCurveThreeBodyPlanarStudy(benchmark::State& state) {
    wholeCurveThreeBodyPlanar(state, ankle::EigenvalueReport::WhenUndecided);
}
BENCHMARK(BM_WholeCurveThreeBodyPlanarStudy)->Unit(benchmark::kMicrosecond);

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
