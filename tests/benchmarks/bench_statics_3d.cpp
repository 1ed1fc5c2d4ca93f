// Speed of the free-joint (6-DOF) statics on xml/ankle_3d.xml (Google Benchmark): the
// whole 51-step curve (target ≤ 1 ms), one equilibrium from the previous load step's
// solution, and the first step off the strain-free rest (where the stiffness is
// indefinite and Newton's damping falls back to the normal equations).
#include <benchmark/benchmark.h>

#include "model/ankle_system.h"
#include "model/load_sweep.h"
#include "model/statics.h"
#include "tests/benchmarks/statics_benchmarks.h"
#include "xml/model_reader.h"

namespace {

const ankle::ModelDescription& ankle3d() {
    static const ankle::ModelDescription model = ankle::readModelFile(ANKLE_SOURCE_DIR "/xml/ankle_3d.xml");
    return model;
}

void BM_WholeCurve3D(benchmark::State& state) { ankle::bench::wholeCurve(state, ankle3d()); }
BENCHMARK(BM_WholeCurve3D)->Unit(benchmark::kMicrosecond);

// As the study solves (eigenvalues only where a Cholesky test cannot decide).
void BM_WholeCurve3DStudy(benchmark::State& state) {
    ankle::bench::wholeCurve(state, ankle3d(), ankle::EigenvalueReport::WhenUndecided);
}
BENCHMARK(BM_WholeCurve3DStudy)->Unit(benchmark::kMicrosecond);

void BM_EquilibriumFromPreviousStep3D(benchmark::State& state) {
    ankle::bench::equilibriumFromPreviousStep(state, ankle3d());
}
BENCHMARK(BM_EquilibriumFromPreviousStep3D)->Unit(benchmark::kMicrosecond);

void BM_FirstStepOffTheRest3D(benchmark::State& state) {
    const ankle::ModelDescription& model = ankle3d();
    ankle::AnkleSystem system(model);
    ankle::StaticsSolver solver(system, model.solver);
    for (auto _ : state) {
        const ankle::Equilibrium e = solver.solve(ankle::Pose{}, 0.2);
        benchmark::DoNotOptimize(e.residual);
    }
}
BENCHMARK(BM_FirstStepOffTheRest3D)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
