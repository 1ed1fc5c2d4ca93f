// Cost of a calibration (Google Benchmark): the reference ankle's 6 slack lengths fitted
// to a 51-step curve made with slack lengths 0.97–1.02 × the reference ones (the draw of
// tests/test_calibration.cpp), from the reference model, on one core.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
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

std::vector<ankle::CurvePoint> knownCurve(std::uint64_t seed = 20261213) {
    ankle::ModelDescription m = reference();
    const ankle::JointForces forces(m);
    std::mt19937_64 rng(seed);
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
        benchmark::DoNotOptimize(r.rms);
    }
    state.counters["iterations"] = r.iterations;
    state.counters["sweeps"] = r.sweeps;
    state.counters["converged"] = r.converged;
}
BENCHMARK(BM_CalibrateSixSlackLengths)->Unit(benchmark::kMillisecond);

// The same for the draws of seeds 1–20: how often the fit reproduces the curve to 1e-4°
// per step, and the time of the whole set (the hard draws need further starts).
void BM_CalibrateTwentyDraws(benchmark::State& state) {
    const ankle::ModelDescription m = reference();
    std::vector<std::vector<ankle::CurvePoint>> curves;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) curves.push_back(knownCurve(seed));
    int fitted = 0, one_start = 0;
    for (auto _ : state) {
        fitted = one_start = 0;
        for (const auto& curve : curves) {
            const ankle::CalibrationResult r = ankle::calibrateSlackLengths(m, curve);
            double worst = 0;
            for (double x : r.residual) worst = std::max(worst, std::abs(x));
            fitted += worst <= 1e-4;
            one_start += r.starts_tried == 1;
        }
    }
    state.counters["fitted_to_1e-4_deg"] = fitted;
    state.counters["one_start"] = one_start;
}
BENCHMARK(BM_CalibrateTwentyDraws)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
