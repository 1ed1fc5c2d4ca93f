// The statics benchmarks' bodies, shared by the planar and the free-joint benchmarks.
#pragma once

#include <benchmark/benchmark.h>

#include "model/ankle_system.h"
#include "model/load_sweep.h"
#include "model/statics.h"

namespace ankle::bench {

// One equilibrium at 5 N·m from the solution at 4.8 N·m: a continuation step. With
// EigenvalueReport::WhenUndecided as the study solves (it keeps no eigenvalue); Always
// as `ankle solve` and Python's Model.solve() do.
inline void equilibriumFromPreviousStep(benchmark::State& state, const ModelDescription& model,
                                        EigenvalueReport eigenvalues = EigenvalueReport::Always) {
    AnkleSystem system(model);
    StaticsSolver solver(system, model.solver, eigenvalues);
    const Equilibrium previous = solver.solve(Pose{}, 4.8);
    for (auto _ : state) {
        const Equilibrium e = solver.solve(previous.pose, 5.0);
        benchmark::DoNotOptimize(e.residual);
    }
}

// The rest location and the whole load sweep.
inline void wholeCurve(benchmark::State& state, const ModelDescription& model,
                       EigenvalueReport eigenvalues = EigenvalueReport::Always) {
    AnkleSystem system(model);
    int solves = 0;
    bool complete = true;
    for (auto _ : state) {
        const SweepResult sweep = solveSweep(system, model.load, model.solver, Pose{}, eigenvalues);
        solves = sweep.solves();
        complete = complete && sweep.complete();
        benchmark::DoNotOptimize(sweep.points.back().equilibrium.residual);
    }
    if (!complete) state.SkipWithError("the curve did not solve");
    state.counters["solves"] = solves;
}

}  // namespace ankle::bench
