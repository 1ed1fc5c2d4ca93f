// Cost of the neutral-zone check (Google Benchmark), beside the sweep it belongs to: the
// reference ankle with every ligament 3 % slack (a zone of 11.5° flexion) and the
// reference ankle itself (a unique rest, where the check is one pass over the elements).
#include <benchmark/benchmark.h>

#include "model/ankle_system.h"
#include "model/load_sweep.h"
#include "model/neutral_zone.h"
#include "model/rest_location.h"
#include "xml/default_model.h"
#include "xml/model_reader.h"

namespace {

ankle::ModelDescription model(double slack_factor, double socket_y_mm) {
    ankle::ModelDescription m = ankle::readModelString(ankle::defaultModelXml(), ankle::defaultModelName());
    for (ankle::Ligament& l : m.ligaments) l.slack_value = slack_factor;
    m.contacts[0].first.centre_mm.y() = socket_y_mm;
    return m;
}

// The zone's bounds and the rest rule, from the unloaded pose Newton finds.
void zoneCheck(benchmark::State& state, const ankle::ModelDescription& m) {
    ankle::AnkleSystem system(m);
    ankle::StaticsSolver solver(system, m.solver);
    const ankle::RestLocation rest = ankle::solveRest(solver, ankle::Pose{});
    int steps = 0;
    for (auto _ : state) {
        const ankle::NeutralZone z = ankle::neutralZone(solver.loads(), rest.equilibrium.pose, ankle::Pose{});
        steps = z.newton_steps;
        benchmark::DoNotOptimize(z.rest);
    }
    state.counters["newton_steps"] = steps;
}

void sweep(benchmark::State& state, const ankle::ModelDescription& m) {
    ankle::AnkleSystem system(m);
    for (auto _ : state) benchmark::DoNotOptimize(ankle::solveSweep(system, m.load, m.solver).points.size());
}

void BM_ZoneCheck_StartInZone(benchmark::State& s) { zoneCheck(s, model(1.03, -1)); }
void BM_ZoneCheck_StartOutside(benchmark::State& s) { zoneCheck(s, model(1.03, -1.2)); }
void BM_Sweep_WithZone(benchmark::State& s) { sweep(s, model(1.03, -1)); }
void BM_Sweep_UniqueRest(benchmark::State& s) { sweep(s, model(1.0, -1)); }
BENCHMARK(BM_ZoneCheck_StartInZone)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ZoneCheck_StartOutside)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Sweep_WithZone)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Sweep_UniqueRest)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
