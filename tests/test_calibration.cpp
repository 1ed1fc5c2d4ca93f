// Calibration (model/calibration.h): the curve's gradient by the implicit function theorem
// against central finite differences, and the reference ankle's slack lengths recovered
// from a curve made with known ones.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>

#include "model/ankle_system.h"
#include "model/calibration.h"
#include "model/load_sweep.h"
#include "model/pose_angles.h"
#include "support/reference_model.h"

namespace ankle {
namespace {

// The draw of the known slack lengths: a fixed seed, uniforms from the raw 64-bit stream
// (std::uniform_real_distribution is not the same on every standard library).
constexpr std::uint64_t kSeed = 20261213;

std::vector<double> referenceSlack(const ModelDescription& m) {
    const JointForces forces(m);
    std::vector<double> out;
    for (int i = 0; i < forces.ligamentCount(); ++i) out.push_back(forces.ligament(i).slack_mm);
    return out;
}

std::vector<double> drawnFactors(std::size_t n, double lo, double hi) {
    std::mt19937_64 rng(kSeed);
    std::vector<double> f;
    for (std::size_t i = 0; i < n; ++i) f.push_back(lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53);
    return f;
}

ModelDescription withSlack(ModelDescription m, const std::vector<double>& slack_mm) {
    for (size_t i = 0; i < m.ligaments.size(); ++i) {
        m.ligaments[i].slack_kind = SlackKind::Length;
        m.ligaments[i].slack_value = slack_mm[i];
    }
    return m;
}

// The model's curve at every load step, as `ankle solve` reports Δθ.
std::vector<CurvePoint> curveOf(const ModelDescription& m) {
    AnkleSystem system(m);
    const SweepResult sweep = solveSweep(system, m.load, m.solver);
    EXPECT_TRUE(sweep.complete());
    const double rest = jointAngles(sweep.rest.pose).flexion_deg;
    std::vector<CurvePoint> curve;
    for (const SweepPoint& p : sweep.points)
        curve.push_back({p.moment_Nm, jointAngles(p.equilibrium.pose).flexion_deg - rest});
    return curve;
}

std::vector<double> moments(const ModelDescription& m) {
    std::vector<double> out;
    for (int i = 0; i < m.load.steps; ++i) out.push_back(m.load.momentAt(i));
    return out;
}

// J by the IFT against central differences of the curve, column by column.
void expectGradientMatchesDifferences(const ModelDescription& m, const std::vector<FitParameter>& parameters,
                                      const std::vector<double>& values, bool expect_rest_by_rule) {
    const std::vector<double> M = moments(m);
    const CurveSensitivity at = curveSensitivity(m, M, parameters, values);
    ASSERT_TRUE(at.solved);
    EXPECT_EQ(at.rest_by_rule, expect_rest_by_rule);
    for (size_t k = 0; k < parameters.size(); ++k) {
        const double h = 1e-5 * std::abs(values[k]);
        std::vector<double> up = values, down = values;
        up[k] += h;
        down[k] -= h;
        const CurveSensitivity a = curveSensitivity(m, M, parameters, up);
        const CurveSensitivity b = curveSensitivity(m, M, parameters, down);
        ASSERT_TRUE(a.solved && b.solved);
        double scale = 0, worst = 0;
        for (size_t s = 0; s < M.size(); ++s) {
            const double fd = (a.dtheta_deg[s] - b.dtheta_deg[s]) / (2 * h);
            scale = std::max(scale, std::abs(fd));
            worst =
                std::max(worst, std::abs(fd - at.jacobian(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(k))));
        }
        std::printf("  %s of %s: max |dΔθ/dp| %.4e deg/unit, max |IFT − FD| %.3e\n", parameters[k].name.c_str(),
                    m.ligaments[parameters[k].ligament].name.c_str(), scale, worst);
        EXPECT_GT(scale, 0) << "the curve does not move with parameter " << k;
        EXPECT_LE(worst, 1e-5 * scale + 1e-9) << "parameter " << k;
    }
}

TEST(Calibration, IftGradientMatchesCentralDifferences_LoadedRest) {
    // Every ligament 1–3 % short: taut at the reference pose, a loaded rest.
    const ModelDescription ref = test::referenceModel();
    std::vector<double> slack = referenceSlack(ref);
    const std::vector<double> f = drawnFactors(slack.size(), 0.97, 0.99);
    for (size_t i = 0; i < slack.size(); ++i) slack[i] *= f[i];
    const ModelDescription m = withSlack(ref, slack);
    std::vector<FitParameter> p = slackParameters(m);
    std::vector<double> v = slack;
    // And two law parameters, A and B of ATF.
    const std::vector<FitParameter> law = parseFitParameters(m, "ATF.A,ATF.B");
    for (const FitParameter& q : law) {
        p.push_back(q);
        v.push_back(m.ligaments[q.ligament].parameters.at(q.name));
    }
    expectGradientMatchesDifferences(m, p, v, false);
}

TEST(Calibration, IftGradientMatchesCentralDifferences_RestInANeutralZone) {
    // Every ligament 3 % slack: the rest is a zone, placed by the rest rule.
    const ModelDescription ref = test::referenceModel();
    std::vector<double> slack = referenceSlack(ref);
    for (double& s : slack) s *= 1.03;
    const ModelDescription m = withSlack(ref, slack);
    expectGradientMatchesDifferences(m, slackParameters(m), slack, true);
}

TEST(Calibration, IftGradientMatchesCentralDifferences_RestByTheRuleOutsideTheStart) {
    // The same with the socket moved so that the reference pose is outside the zone: the
    // rest is the zone's pose nearest it, and moves with the slack lengths.
    ModelDescription ref = test::referenceModel();
    ref.contacts[0].first.centre_mm.y() = -1.2;
    std::vector<double> slack = referenceSlack(ref);
    for (double& s : slack) s *= 1.03;
    const ModelDescription m = withSlack(ref, slack);
    expectGradientMatchesDifferences(m, slackParameters(m), slack, true);
}

TEST(Calibration, RecoversKnownSlackLengthsOfTheReferenceAnkle) {
    const ModelDescription ref = test::referenceModel();
    const std::vector<double> ref_slack = referenceSlack(ref);
    const std::vector<double> f = drawnFactors(ref_slack.size(), 0.97, 1.02);
    std::vector<double> truth = ref_slack;
    for (size_t i = 0; i < truth.size(); ++i) truth[i] *= f[i];
    const std::vector<CurvePoint> curve = curveOf(withSlack(ref, truth));

    const CalibrationResult r = calibrateSlackLengths(ref, curve);
    ASSERT_TRUE(r.evaluated);
    EXPECT_TRUE(r.converged) << r.status;
    double worst = 0;
    for (size_t k = 0; k < curve.size(); ++k) worst = std::max(worst, std::abs(r.residual_deg[k]));
    std::printf(
        "seed %llu: %d Ipopt iterations, %d starts, %d sweeps, %d rest-rule Jacobians, RMS %.3e deg, max |residual| "
        "%.3e deg\n",
        static_cast<unsigned long long>(kSeed), r.iterations, r.starts_tried, r.sweeps, r.rest_rule_differences,
        r.rms_deg, worst);
    std::printf("condition number of JᵀJ: %.4e; eigenvalues:", r.condition_number);
    for (Eigen::Index k = 0; k < r.fisher_eigenvalues.size(); ++k) std::printf(" %.4e", r.fisher_eigenvalues[k]);
    std::printf("\n%-6s %10s %10s %12s %12s %12s %12s\n", "lig", "factor", "true_mm", "fitted_mm", "error_mm",
                "rel_error", "se_per_deg");
    for (size_t i = 0; i < truth.size(); ++i) {
        const CalibratedParameter& p = r.parameters[i];
        std::printf("%-6s %10.6f %10.6f %12.6f %12.3e %12.3e %12.3e%s\n", p.ligament.c_str(), f[i], truth[i], p.value,
                    p.value - truth[i], (p.value - truth[i]) / truth[i], p.standard_error_per_deg,
                    p.identifiable ? "" : " (not identifiable)");
    }
    for (size_t k = 0; k < curve.size(); ++k) EXPECT_LE(std::abs(r.residual_deg[k]), 1e-4) << "step " << k;
    // The fitted model gives back its own curve.
    const std::vector<CurvePoint> again = curveOf(r.model);
    for (size_t k = 0; k < curve.size(); ++k) EXPECT_NEAR(again[k].dtheta_deg, r.fitted_dtheta_deg[k], 1e-9);
}

TEST(Calibration, FitListNamesAndUnknownNames) {
    const ModelDescription m = test::referenceModel();
    EXPECT_EQ(parseFitParameters(m, "slack").size(), 6u);
    EXPECT_EQ(parseFitParameters(m, "slack,A").size(), 12u);
    const std::vector<FitParameter> one = parseFitParameters(m, "ATF.slack");
    ASSERT_EQ(one.size(), 1u);
    EXPECT_EQ(m.ligaments[one[0].ligament].name, "ATF");
    EXPECT_THROW(parseFitParameters(m, "C"), std::invalid_argument);
    EXPECT_THROW(parseFitParameters(m, "stiffness"), std::invalid_argument);  // no ligament's law has it
    EXPECT_THROW(parseFitParameters(m, "ACL.slack"), std::invalid_argument);
    EXPECT_THROW(parseFitParameters(m, "slack,,A"), std::invalid_argument);
}

TEST(Calibration, RefusesCurvesItCannotFit) {
    const ModelDescription m = test::referenceModel();
    EXPECT_THROW(calibrateSlackLengths(m, {{1.0, 10.0}, {2.0, 15.0}}),
                 std::invalid_argument);  // 2 points, 6 parameters
    std::vector<CurvePoint> off(6, {0.13, 1.0});
    EXPECT_THROW(calibrateSlackLengths(m, off), std::invalid_argument);  // not a load step
    EXPECT_EQ(loadStepOf(m.load, 5.0), 50);
    EXPECT_EQ(loadStepOf(m.load, -5.0 + 1e-7), 0);
    EXPECT_EQ(loadStepOf(m.load, 0.1), -1);
}

}  // namespace
}  // namespace ankle
