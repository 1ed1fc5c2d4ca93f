// Calibration (model/calibration.h) end to end: the reference ankle's slack lengths
// recovered from its own curve at the load steps; two curves off them, one with an offset,
// weighted, fitted; and the curves it cannot fit refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "model/calibration.h"
#include "support/calibration_support.h"
#include "support/reference_model.h"

namespace ankle {
namespace {

constexpr std::uint64_t kSeed = 20261213;

void printFit(const CalibrationResult& r, const std::vector<double>& truth) {
    std::printf("%d Ipopt iterations, %d starts, %d sweeps, %d rest-rule Jacobians, RMS %.3e deg; %s\n", r.iterations,
                r.starts_tried, r.sweeps, r.rest_rule_differences, r.rms, r.explanation.c_str());
    std::printf("%-6s %10s %12s %12s %12s\n", "lig", "true_mm", "fitted_mm", "error_mm", "se_mm");
    for (size_t i = 0; i < truth.size(); ++i) {
        const CalibratedParameter& p = r.parameters[i];
        std::printf("%-6s %10.6f %12.6f %12.3e %12.3e %s\n", p.ligament.c_str(), truth[i], p.value, p.value - truth[i],
                    p.standard_error, p.identifiability.c_str());
    }
    std::printf("%s\n", r.identifiability.c_str());
}

TEST(Calibration, RecoversKnownSlackLengthsOfTheReferenceAnkle) {
    const ModelDescription ref = test::referenceModel();
    const std::vector<double> f = test::drawnFactors(6, 0.97, 1.02, kSeed);
    std::vector<double> truth = test::referenceSlack(ref);
    for (size_t i = 0; i < truth.size(); ++i) truth[i] *= f[i];
    const std::vector<CurvePoint> curve = test::curveOf(test::withSlack(ref, truth));

    const CalibrationResult r = calibrateSlackLengths(ref, curve);
    ASSERT_TRUE(r.evaluated);
    EXPECT_TRUE(r.converged) << r.status;
    EXPECT_EQ(r.explanation.rfind("converged: ", 0), 0u) << r.explanation;
    printFit(r, truth);
    for (size_t k = 0; k < curve.size(); ++k) EXPECT_LE(std::abs(r.residual[k]), 1e-4) << "step " << k;
    // The fitted model gives back its own curve.
    const std::vector<CurvePoint> again = test::curveOf(r.model);
    for (size_t k = 0; k < curve.size(); ++k) EXPECT_NEAR(again[k].dtheta_deg, r.fitted_response[k], 1e-9);
}

// Two curves off the steps may end in a local minimum near the truth (the further starts
// are no global search): the curves are reproduced to a hundredth of a degree, not exactly.
TEST(Calibration, FitsTwoCurvesOffTheStepsWithAnOffsetAndWeights) {
    const ModelDescription ref = test::referenceModel();
    const std::vector<double> f = test::drawnFactors(6, 0.97, 0.995, kSeed + 1);  // taut: a loaded rest
    std::vector<double> truth = test::referenceSlack(ref);
    for (size_t i = 0; i < truth.size(); ++i) truth[i] *= f[i];
    // Curve 0 at moments between the model's steps, its zero 0.7 deg off the rest; curve 1
    // at other moments, its own zero.
    ModelDescription lab = test::withSlack(ref, truth);
    CalibrationData data;
    const double offsets[2] = {0.7, 0};
    for (int c = 0; c < 2; ++c) {
        lab.load.moment_min_Nm = c == 0 ? -4.9 : -4.7;
        lab.load.moment_max_Nm = c == 0 ? 4.7 : 4.9;
        lab.load.steps = 25;
        MeasuredCurve curve;
        curve.name = "curve " + std::to_string(c);
        curve.angles = {CurveAngle::Flexion};
        curve.weights = CurveWeights::StandardDeviation;
        curve.free_offset = c == 0;
        data.curves.push_back(curve);
        for (const CurvePoint& p : test::curveOf(lab))
            data.observations.push_back(
                {c, CurveAngle::Flexion, p.moment_Nm, p.dtheta_deg + offsets[c], p.moment_Nm > 0 ? 4.0 : 1.0, 0});
    }
    const CalibrationResult r = calibrate(ref, data, slackParameters(ref));
    ASSERT_TRUE(r.evaluated);
    printFit(r, truth);
    ASSERT_EQ(r.offsets.size(), 1u);
    EXPECT_NEAR(r.offsets[0].value, 0.7, 0.01);
    EXPECT_LE(r.rms, 0.02);
    EXPECT_FALSE(std::isnan(r.offsets[0].standard_error));
    EXPECT_EQ(r.observations, 50);  // every point informs: the offset makes curve 0's zero one too
}

TEST(Calibration, RefusesCurvesItCannotFit) {
    const ModelDescription m = test::referenceModel();
    EXPECT_THROW(calibrateSlackLengths(m, {{1.0, 10.0}, {2.0, 15.0}}),
                 std::invalid_argument);  // 2 points, 6 parameters
    std::vector<CurvePoint> outside(6, {5.5, 1.0});
    EXPECT_THROW(calibrateSlackLengths(m, outside), std::invalid_argument);  // beyond the load range
    EXPECT_EQ(loadStepOf(m.load, 5.0), 50);
    EXPECT_EQ(loadStepOf(m.load, -5.0 + 1e-7), 0);
    EXPECT_EQ(loadStepOf(m.load, 0.1), -1);
}

}  // namespace
}  // namespace ankle
