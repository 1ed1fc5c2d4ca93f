// Calibration of tree models (model/calibration_tree_curve_model.h): the response's
// gradient by the implicit function theorem against central differences of the whole
// solve, on and off the load steps, and fits to the model's own curves from perturbed
// starts recovering the parameters the curves were made with. The knee under the Lachman
// test (a free joint with held flexion, sphere–plane contacts, a force sweep in mm) and
// the three-body planar ankle (two joints, a via point, a moment sweep in deg).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "description/validate.h"
#include "model/calibration.h"
#include "xml/model_reader.h"

namespace ankle {
namespace {

ModelDescription knee() { return readModelFile(std::string(ANKLE_SOURCE_DIR) + "/xml/knee_lachman.xml"); }
ModelDescription threeBody() {
    return readModelFile(std::string(ANKLE_SOURCE_DIR) + "/tests/data/three_body_planar.xml");
}

std::vector<double> valuesOf(const ModelDescription& m, const std::vector<FitParameter>& parameters) {
    std::vector<double> out;
    for (const FitParameter& p : parameters) {
        const Ligament& l = m.ligaments[p.ligament];
        out.push_back(p.isSlack() ? slackLength(m, l) : l.parameters.at(p.name));
    }
    return out;
}

// J by the IFT against central differences of the whole solve, column by column.
void expectGradientMatchesDifferences(const ModelDescription& m, const std::vector<FitParameter>& parameters,
                                      const std::vector<double>& sweep) {
    const std::vector<double> values = valuesOf(m, parameters);
    const CurveSensitivity at = curveSensitivity(m, sweep, parameters, values, CurveAngle::Response);
    ASSERT_TRUE(at.solved);
    for (size_t k = 0; k < parameters.size(); ++k) {
        const double h = 1e-5 * std::abs(values[k]);
        std::vector<double> up = values, down = values;
        up[k] += h;
        down[k] -= h;
        const CurveSensitivity a = curveSensitivity(m, sweep, parameters, up, CurveAngle::Response);
        const CurveSensitivity b = curveSensitivity(m, sweep, parameters, down, CurveAngle::Response);
        ASSERT_TRUE(a.solved && b.solved);
        double scale = 0, worst = 0;
        for (size_t s = 0; s < sweep.size(); ++s) {
            const double fd = (a.dtheta_deg[s] - b.dtheta_deg[s]) / (2 * h);
            scale = std::max(scale, std::abs(fd));
            worst =
                std::max(worst, std::abs(fd - at.jacobian(static_cast<Eigen::Index>(s), static_cast<Eigen::Index>(k))));
        }
        std::printf("  %s of %s: max |d response/dp| %.4e per unit, max |IFT − FD| %.3e\n", parameters[k].name.c_str(),
                    m.ligaments[parameters[k].ligament].name.c_str(), scale, worst);
        EXPECT_GT(scale, 0) << "the response does not move with parameter " << k;
        EXPECT_LE(worst, 1e-5 * scale + 1e-9) << "parameter " << k;
    }
}

TEST(CalibrationTree, KneeResponseGradientMatchesCentralDifferencesOfTheSolve) {
    const ModelDescription m = knee();
    // Taut ligaments' slack lengths (the sMCL over its via point), stiffnesses, a transition
    // strain; on the load steps (±100 N, 40 N) and off them (-37.5 N, 61.3 N).
    const std::vector<FitParameter> p =
        parseFitParameters(m, "sMCL.slack,LCL.slack,ACLpl.slack,ACLpl.stiffness,LCL.stiffness,dMCL.transition_strain");
    expectGradientMatchesDifferences(m, p, {-100, -37.5, 0, 40, 61.3, 100});
}

TEST(CalibrationTree, ThreeBodyResponseGradientMatchesCentralDifferencesOfTheSolve) {
    const ModelDescription m = threeBody();
    const std::vector<FitParameter> p = parseFitParameters(m, "ATF.slack,CF.slack,TC.slack,PTF.slack,CF.A,ATT.B");
    const double lo = m.load.moment_min_Nm, hi = m.load.moment_max_Nm;
    expectGradientMatchesDifferences(m, p, {lo, 0.37 * lo, 0, 0.41 * hi, hi});
}

// The model's own response at every load step, as a curve of the tree model's.
CalibrationData ownCurve(const ModelDescription& truth, const std::vector<FitParameter>& parameters) {
    std::vector<double> sweep;
    for (int i = 0; i < truth.load.steps; ++i) sweep.push_back(truth.load.sweepAt(i));
    const CurveSensitivity c =
        curveSensitivity(truth, sweep, parameters, valuesOf(truth, parameters), CurveAngle::Response);
    EXPECT_TRUE(c.solved);
    CalibrationData data;
    MeasuredCurve curve;
    curve.name = "own";
    curve.angles = {CurveAngle::Response};
    data.curves.push_back(curve);
    for (size_t k = 0; k < sweep.size(); ++k)
        data.observations.push_back({0, CurveAngle::Response, sweep[k], c.dtheta_deg[k], 1, 0});
    return data;
}

// Fits `list` from `start` to the curve `truth` gives; every parameter recovered within
// `tolerance` (relative).
void expectRecovered(const ModelDescription& truth, const ModelDescription& start, const std::string& list,
                     double tolerance) {
    const std::vector<FitParameter> p = parseFitParameters(truth, list);
    const std::vector<double> want = valuesOf(truth, p), from = valuesOf(start, p);
    CalibrationSettings settings;
    settings.stall_iterations = 0;  // an exact fit exists: a stall is not a minimum
    const CalibrationResult r = calibrate(start, ownCurve(truth, p), p, settings);
    EXPECT_TRUE(r.converged) << r.explanation;
    EXPECT_LT(r.rms, 1e-8);
    ASSERT_EQ(r.parameters.size(), p.size());
    for (size_t k = 0; k < p.size(); ++k) {
        std::printf("  %s.%s: start %.6f, true %.6f, fitted %.9f\n", r.parameters[k].ligament.c_str(),
                    p[k].name.c_str(), from[k], want[k], r.parameters[k].value);
        EXPECT_NE(from[k], want[k]);
        EXPECT_NEAR(r.parameters[k].value, want[k], tolerance * std::abs(want[k])) << r.parameters[k].ligament;
    }
}

ModelDescription scaled(ModelDescription m, const std::string& ligament, const std::string& name, double factor) {
    for (Ligament& l : m.ligaments) {
        if (l.name != ligament) continue;
        if (name == "slack") {
            l.slack_value = slackLength(m, l) * factor;
            l.slack_kind = SlackKind::Length;
        } else l.parameters.set(name, l.parameters.at(name) * factor);
    }
    return m;
}

TEST(CalibrationTree, KneeFitRecoversSlackAndStiffnessFromItsOwnLachmanCurve) {
    const ModelDescription start = knee();
    ModelDescription truth = scaled(start, "ACLpl", "stiffness", 1.15);
    truth = scaled(truth, "LCL", "stiffness", 0.85);
    truth = scaled(truth, "sMCL", "slack", 0.99);
    expectRecovered(truth, start, "ACLpl.stiffness,LCL.stiffness,sMCL.slack", 1e-7);
}

TEST(CalibrationTree, ThreeBodyFitRecoversSlackLengthsFromItsOwnCurve) {
    const ModelDescription start = threeBody();
    ModelDescription truth = scaled(start, "ATF", "slack", 1.01);
    truth = scaled(truth, "PTF", "slack", 0.99);
    truth = scaled(truth, "CF", "slack", 1.015);
    expectRecovered(truth, start, "ATF.slack,PTF.slack,CF.slack", 1e-7);
}

TEST(CalibrationTree, AnAngleOfATwoBodyCurveIsRefusedForATreeModel) {
    const ModelDescription m = knee();
    const std::vector<FitParameter> p = parseFitParameters(m, "LCL.stiffness");
    EXPECT_THROW(curveSensitivity(m, {50}, p, valuesOf(m, p), CurveAngle::Flexion), std::invalid_argument);
    EXPECT_THROW(curveSensitivity(m, {150}, p, valuesOf(m, p), CurveAngle::Response), std::invalid_argument);
}

}  // namespace
}  // namespace ankle
