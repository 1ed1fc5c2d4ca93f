// The calibration against measured-like curves, over 20 seeds: each curve is the true
// model's, solved at moments between the model's load steps, with Gaussian noise of known
// standard deviation and an offset of its zero. Every fit must reproduce its curve within
// the noise, and the slack lengths it calls identifiable must lie within 3 of their
// reported standard errors of the truth in at least 90 % of cases.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "model/calibration.h"
#include "support/calibration_support.h"
#include "support/reference_model.h"

namespace ankle {
namespace {

constexpr int kSeeds = 20;
constexpr double kNoiseSd_deg = 0.05;

// Standard normals by Box–Muller from the raw 64-bit stream (std::normal_distribution is
// not the same on every standard library).
double normal(std::mt19937_64& rng) {
    const double u1 = (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53;
    const double u2 = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
}

TEST(CalibrationNoise, FitsWithinTheNoiseAndIdentifiedSlackLengthsWithinThreeStandardErrors) {
    const ModelDescription ref = test::referenceModel();
    int identified = 0, within = 0, fits_within_noise = 0;
    for (int seed = 0; seed < kSeeds; ++seed) {
        std::mt19937_64 rng(20261218 + seed);
        std::vector<double> truth = test::referenceSlack(ref);
        for (double& s : truth) s *= 0.98 + 0.04 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
        const double offset_deg = 2 * (static_cast<double>(rng() >> 11) * 0x1.0p-53) - 1;
        // `ankle solve`'s curve of the true model at 24 moments, none a load step.
        ModelDescription lab = test::withSlack(ref, truth);
        lab.load.moment_min_Nm = -4.9;
        lab.load.moment_max_Nm = 4.3;
        lab.load.steps = 24;
        bool complete = false;
        const std::vector<CurvePoint> exact = test::curveOf(lab, &complete);
        ASSERT_TRUE(complete) << "seed " << seed;
        CalibrationData data;
        MeasuredCurve curve;
        curve.name = "seed " + std::to_string(seed);
        curve.angles = {CurveAngle::Flexion};
        curve.weights = CurveWeights::StandardDeviation;
        curve.free_offset = true;
        data.curves.push_back(curve);
        for (const CurvePoint& p : exact)
            data.observations.push_back({0, CurveAngle::Flexion, p.moment_Nm,
                                         p.dtheta_deg + offset_deg + kNoiseSd_deg * normal(rng),
                                         1 / (kNoiseSd_deg * kNoiseSd_deg), 0});
        const CalibrationResult r = calibrate(ref, data, slackParameters(ref));
        ASSERT_TRUE(r.evaluated) << "seed " << seed << ": " << r.explanation;
        // Within the noise: the weighted residual is about n − p (a χ² with n − p = 17 degrees of
        // freedom is below 2 × 17 with probability 0.997).
        const int dof = r.observations - static_cast<int>(r.parameters.size() + r.offsets.size());
        const bool fits = r.weighted_ssr <= 2.0 * dof;
        fits_within_noise += fits;
        EXPECT_TRUE(fits) << "seed " << seed << ": weighted SSR " << r.weighted_ssr << " for " << dof << " dof";
        std::printf("seed %2d: offset %+.3f fitted %+.3f ± %.3f deg, RMS %.4f deg, χ² %.1f/%d, %s\n", seed, offset_deg,
                    r.offsets[0].value, r.offsets[0].standard_error, r.rms, r.weighted_ssr, dof,
                    r.identifiability.c_str());
        for (size_t i = 0; i < truth.size(); ++i) {
            const CalibratedParameter& p = r.parameters[i];
            const double z = (p.value - truth[i]) / p.standard_error;
            std::printf("    %-4s true %.4f fitted %.4f se %.4f z %+.2f %s\n", p.ligament.c_str(), truth[i], p.value,
                        p.standard_error, z, p.identifiable ? "identifiable" : "not identifiable");
            EXPECT_FALSE(p.identifiable && !(p.standard_error <= p.value)) << "seed " << seed << " " << p.ligament;
            if (!p.identifiable) continue;
            ++identified;
            within += std::abs(z) <= 3;
        }
    }
    std::printf("%d of %d fits within the noise; %d identifiable slack lengths, %d within 3 SE of the truth\n",
                fits_within_noise, kSeeds, identified, within);
    EXPECT_GT(identified, 0);
    EXPECT_GE(within, 0.9 * identified);
}

}  // namespace
}  // namespace ankle
