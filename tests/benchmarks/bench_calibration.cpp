// Cost of a calibration (Google Benchmark): the reference ankle's 6 slack lengths fitted
// to a 51-step curve made with slack lengths 0.97–1.02 × the reference ones (the draw of
// tests/test_calibration.cpp), from the reference model, on one core.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>

#include "model/ankle_system.h"
#include "model/calibration.h"
#include "model/load_sweep.h"
#include "model/pose_angles.h"
#include "xml/default_model.h"
#include "xml/model_reader.h"

namespace {

ankle::ModelDescription reference() {
    return ankle::readModelString(ankle::defaultModelXml(), ankle::defaultModelName());
}

std::vector<ankle::CurvePoint> knownCurve() {
    ankle::ModelDescription m = reference();
    const ankle::JointForces forces(m);
    std::mt19937_64 rng(20261213);
    for (size_t i = 0; i < m.ligaments.size(); ++i) {
        const double f = 0.97 + 0.05 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
        m.ligaments[i].slack_kind = ankle::SlackKind::Length;
        m.ligaments[i].slack_value = f * forces.ligament(static_cast<int>(i)).slack_mm;
    }
    ankle::AnkleSystem system(m);
    const ankle::SweepResult sweep = ankle::solveSweep(system, m.load, m.solver);
    const double rest = ankle::jointAngles(sweep.rest.pose).flexion_deg;
    std::vector<ankle::CurvePoint> curve;
    for (const ankle::SweepPoint& p : sweep.points)
        curve.push_back({p.moment_Nm, ankle::jointAngles(p.equilibrium.pose).flexion_deg - rest});
    return curve;
}

void BM_CalibrateSixSlackLengths(benchmark::State& state) {
    const ankle::ModelDescription m = reference();
    const std::vector<ankle::CurvePoint> curve = knownCurve();
    ankle::CalibrationResult r;
    for (auto _ : state) {
        r = ankle::calibrateSlackLengths(m, curve);
        benchmark::DoNotOptimize(r.rms_deg);
    }
    state.counters["iterations"] = r.iterations;
    state.counters["sweeps"] = r.sweeps;
    state.counters["converged"] = r.converged;
}
BENCHMARK(BM_CalibrateSixSlackLengths)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
