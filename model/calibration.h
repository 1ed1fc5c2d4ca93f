// Calibration: the model's parameters fitted to measured response curves by weighted least
// squares (Ipopt, bounds on every parameter). A curve gives, at moments M anywhere in the
// model's load range, Δθ (flexion from the rest) and for a free joint also its inversion
// and internal rotation; each point may carry a standard deviation (its weight); each
// curve may have its own zero (an offset per column, fitted: the lab's zero is where its
// specimen sat, not the model's rest). docs/calibration.md is the user's account.
//
// The model is solved at the curve's own moments, not interpolated between its load steps:
// an interpolated curve is wrong by its curvature between steps (largest at the toe of the
// response, where the slack lengths show), and the exact gradient below holds only at a
// solved equilibrium. The load steps stay the continuation path: a moment between two
// steps is solved from the solved step beside it.
//
// The curve's gradient is exact by the implicit function theorem at each solved point:
// Q(u, p) = 0 gives du/dp = K⁻¹ ∂Q/∂p, K = −∂Q/∂u the statics' stiffness
// (model/generalized_loads.h). ∂Q/∂p is the ligament's line of action times ∂T/∂p: for a
// slack length ∂T/∂l_s = −(dT/dl)·l/l_s in closed form (every registered law is a function
// of the strain l/l_s − 1 only); for a law parameter (A, B, ...) ∂T/∂p is a central
// difference of the scalar law at the ligament's length (relative step 1e-6), everything
// else staying exact. Δθ is relative to the rest, which moves with p too: a loaded rest
// (K positive definite) follows the same IFT; an unloaded rest (a neutral zone, or the
// strain-free rest where every cable is just at slack) has a singular K and is placed by
// the rest rule of model/neutral_zone.h, so its sensitivity is a central difference of
// that rule (solveRest with p ± h, h = 1e-6 × |p|) — the one place the IFT cannot apply.
//
// Starts (deterministic): the model's own values; then, only while no start has converged
// to an RMS residual within CalibrationSettings::good_fit_rms, the best point so far
// moved by 5 % along the weakest eigen-directions of JᵀJ in relative parameters (the
// weakest first, − then +, then the second weakest, ...): where a curve with kinks (a
// ligament going slack, the rest leaving its zone) hides other minima. The best point of
// those tried is returned.
//
// Ipopt is called with the shared linear-solver mutex (model/ipopt_application.h) held,
// released while the callbacks solve the statics (which may take it themselves): no
// global state, and a calibration per thread runs in parallel with the others.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "description/description.h"

namespace ankle {

// One point of a reference curve: Δθ [deg] from the rest at sweep moment M [N·m], in the
// convention of `ankle solve`'s response.csv `dtheta_deg` column.
struct CurvePoint {
    double moment_Nm = 0;
    double dtheta_deg = 0;
};

// The angles a curve may give, each a column of `ankle solve`'s response.csv: flexion as
// Δθ from the rest (`dtheta_deg`, 0 at M = 0 by definition), inversion and internal
// rotation as the angles themselves (`inversion_deg`, `internal_rotation_deg`). A tree
// model's curve gives its sweep's response instead (description/response_quantity.h:
// `dtheta_deg`, `dinversion_deg`, `dinternal_rotation_deg` or `displacement_mm`, from the
// rest, 0 at no sweep load by definition), against its sweep (`moment_Nm` or `force_N`).
enum class CurveAngle { Flexion, Inversion, InternalRotation, Response };
constexpr int kCurveAngles = 4;
// The column of a two-body model's angle; "response" for a tree model's response, whose
// column is CalibrationData::response_column.
const char* curveColumn(CurveAngle angle);

// One measured value: `angle` at moment M of curve `curve`, with its weight in the sum of
// squares (1/sd² for a standard deviation sd, or the curve's `weight` column; 1 if none).
// For a tree model's force sweep `moment_Nm` holds the force [N] and `value` the
// displacement [mm] (CalibrationData::sweep_column, unit): the fit is the same in any unit.
struct CurveObservation {
    int curve = 0;
    CurveAngle angle = CurveAngle::Flexion;
    double moment_Nm = 0;
    double value = 0;  // [the curves' unit: deg or mm]
    double weight = 1;
    int line = 0;  // the line of the curve's file it was read from (0: not read from a file)
};

// How a curve's points are weighted.
enum class CurveWeights {
    None,               // all alike
    StandardDeviation,  // sd_deg column: weight 1/sd²; the standard errors use these variances
    Relative            // weight column: relative weights; the variance is estimated from the fit
};

// One measured curve (a specimen, or a direction) and what is assumed of it.
struct MeasuredCurve {
    std::string name;                // its file, for the records
    std::vector<CurveAngle> angles;  // the columns it gives
    CurveWeights weights = CurveWeights::None;
    std::string weight_column;  // "sd_deg", "weight" or empty
    bool free_offset = false;   // each column's zero is fitted (an offset in deg)
};

// What a calibration is fitted to: the curves, and their observations in any order.
struct CalibrationData {
    std::vector<MeasuredCurve> curves;
    std::vector<CurveObservation> observations;
    // What the values are: a two-body model's angles [deg] against moment_Nm (these
    // defaults), or a tree model's response against its sweep (description/response_quantity.h).
    std::string sweep_column = "moment_Nm";
    std::string response_column;  // a tree model's ("displacement_mm"); empty for a two-body model
    std::string unit = "deg";     // the values', the residuals' and the offsets'
};

// One curve of Δθ at the given points, unweighted, no offset: the study's reference curve.
CalibrationData flexionCurve(const std::vector<CurvePoint>& curve, const std::string& name = "curve");
// The same of the model's response: flexionCurve() for a two-body model; for a tree model
// its sweep's response (each point's moment_Nm the sweep's value, dtheta_deg the response).
CalibrationData responseCurve(const ModelDescription& model, const std::vector<CurvePoint>& curve,
                              const std::string& name = "curve");

// A parameter to fit: a ligament's slack length (`name` == "slack", in mm) or a parameter
// of its law by the law's name for it ("A", "B", "stiffness", ...).
struct FitParameter {
    std::string name;
    int ligament = 0;  // index in ModelDescription::ligaments

    bool isSlack() const { return name == "slack"; }
};

// Every ligament's slack length, in the model's order: `--fit slack`.
std::vector<FitParameter> slackParameters(const ModelDescription& model);

// A `--fit` list: comma-separated names, each `slack` or a law parameter's name (every
// ligament whose law has it) or `LIGAMENT.NAME` (that ligament's). Duplicates are merged,
// the order is the ligaments', then the list's. Throws std::invalid_argument with a
// one-line message naming what is unknown.
std::vector<FitParameter> parseFitParameters(const ModelDescription& model, const std::string& list);

struct CalibrationSettings {
    // Bounds: a slack length in [lower, upper] × its start; a law parameter in
    // [law_lower, law_upper] × its start, within its range in the law's spec.
    double slack_lower_factor = 0.85;
    double slack_upper_factor = 1.15;
    double law_lower_factor = 0.5;
    double law_upper_factor = 2.0;
    int max_starts = 5;  // of the deterministic starts above
    // A converged start whose RMS residual is at most this ends the search; otherwise the
    // next start is tried (a measured curve with noise tries them all).
    double good_fit_rms = 1e-6;  // [the curves' unit: deg or mm]
    int max_iterations = 60;     // Ipopt's, for the first start (half for each further one)
    double tolerance = 1e-10;    // Ipopt's tol
    // Iterations whose objective changes by less than 1e-9 (relative) that end a start as
    // converged: a minimum on a kink of the response. 0: a start ends only at Ipopt's tol
    // (for a curve the model can fit exactly, where a stall is a local minimum to escape).
    int stall_iterations = 5;
    // A parameter is identifiable only while its standard error is at most this share of
    // its value: 5 % of a slack length is a strain of 5 %, more than the prestrains studied.
    double max_relative_standard_error = 0.05;
    // The offsets' bounds, ± this [the curves' unit: deg or mm].
    double max_offset = 90;
};

struct CalibratedParameter {
    std::string name;      // "slack", "A", ...
    std::string ligament;  // the ligament's name
    std::string unit;      // "mm", "N", "-"
    double start = 0;
    double value = 0;  // fitted
    double lower = 0, upper = 0;
    // √(σ² (JᵀWJ)⁻¹_ii), the inverse over every direction with an eigenvalue > 0: σ² = 1
    // when every curve gives standard deviations, otherwise the weighted SSR/(n − p); NaN
    // when undefined (no degree of freedom left, or unseen).
    double standard_error = 0;
    // Standard error per 1° of curve noise, √((JᵀWJ)⁻¹_ii): identifiability apart from the fit's residual.
    double standard_error_per_deg = 0;
    // Whether the curves determine it: its direction is seen (at most 1 % of its weight, in
    // relative parameters, in directions of JᵀWJ with an eigenvalue below 1e-7 × the
    // largest) and its standard error is at most max_relative_standard_error × |value|.
    bool identifiable = true;
    std::string identifiability;  // why, in words
};

// A curve column's fitted zero: the curve's values are the model's plus this.
struct CalibratedOffset {
    int curve = 0;
    CurveAngle angle = CurveAngle::Flexion;
    double value = 0;           // [the curves' unit: deg or mm]
    double standard_error = 0;  // as a parameter's
};

struct CalibrationResult {
    // Ipopt reported an optimum at the best start, or its acceptable level: the objective
    // changed by less than 1e-9 (relative) over 5 iterations (a minimum on a kink).
    bool converged = false;
    bool evaluated = false;  // the best point's curves solved (the fields below are meaningful)
    int iterations = 0;      // Ipopt's, over every start tried
    int starts_tried = 0;
    int best_start = 0;              // 0-based index of the start whose end point is returned
    int sweeps = 0;                  // curve evaluations (load sweeps), finite-difference rests excluded
    int rest_rule_differences = 0;   // Jacobians whose rest took the rest rule's differences (2 rests per parameter)
    std::string status;              // Ipopt's status at the best start, or why nothing was fitted
    std::string explanation;         // the outcome in words: why a fit failed, or that it converged
    std::vector<CurvePoint> target;  // the flexion (or a tree model's response) observations, in the order given
    std::vector<double> fitted_response;  // the fitted model's Δθ (or response) at each target moment
    std::vector<double> residual;         // fitted − target [the curves' unit: deg or mm]
    // Every observation: the fitted model's value (its curve's offset included) and the residual
    // [the curves' unit: deg or mm].
    std::vector<CurveObservation> observed;
    std::vector<double> fitted;
    std::vector<double> observed_residual;
    double rms = 0;           // √(SSR/n), unweighted [the curves' unit: deg or mm]
    double ssr_deg2 = 0;      // unweighted, over the observations that inform the fit
    double weighted_ssr = 0;  // Σ w r²
    int observations = 0;     // points that inform the fit (not a Δθ at M = 0 without an offset: 0 by definition)
    std::vector<CalibratedParameter> parameters;
    std::vector<CalibratedOffset> offsets;
    std::string identifiability;          // the verdict over every parameter, in words
    Eigen::MatrixXd jacobian;             // dΔθ/dp at the fit [deg per unit], observations × parameters
    Eigen::MatrixXd fisher;               // JᵀWJ (offsets included, after the parameters)
    Eigen::VectorXd fisher_eigenvalues;   // ascending
    Eigen::MatrixXd fisher_eigenvectors;  // columns, as the eigenvalues
    double condition_number = 0;          // λ_max/λ_min of JᵀWJ (infinite when singular)
    // JᵀWJ with each parameter relative to its start, D JᵀWJ D (D = diag |start|, 1 for an
    // offset): unit-free, the basis of the identifiability flags and of the further starts.
    Eigen::VectorXd relative_fisher_eigenvalues;   // ascending
    Eigen::MatrixXd relative_fisher_eigenvectors;  // columns
    double relative_condition_number = 0;
    ModelDescription model;        // the fitted model, every slack an explicit slack_length
    std::vector<double> slack_mm;  // every ligament's slack in `model`
};

// Fits `parameters` of `model` to `data`. Every moment must lie in the model's load range
// (within kMomentTolerance_Nm); throws std::invalid_argument otherwise, or when there are
// fewer observations than parameters and offsets, or the start model does not solve.
// Reentrant: no state is shared between calls but Ipopt's per-thread application.
CalibrationResult calibrate(const ModelDescription& model, const CalibrationData& data,
                            const std::vector<FitParameter>& parameters, const CalibrationSettings& settings = {});
// One curve of the model's response: calibrate(model, responseCurve(model, curve), ...).
CalibrationResult calibrate(const ModelDescription& model, const std::vector<CurvePoint>& curve,
                            const std::vector<FitParameter>& parameters, const CalibrationSettings& settings = {});

// calibrate(model, curve, slackParameters(model), settings): every slack length.
CalibrationResult calibrateSlackLengths(const ModelDescription& model, const std::vector<CurvePoint>& curve,
                                        const CalibrationSettings& settings = {});

// A curve moment is a load step's when |M − M_step| ≤ this (the CSV's moments are written
// with round-trip digits, so an exact match is usual): that step's solution is used. A tree
// model's force sweep takes the same tolerance in N.
constexpr double kMomentTolerance_Nm = 1e-6;
// The load step a sweep value (N·m, or N for a force sweep) is at, or −1.
int loadStepOf(const Load& load, double sweep);
// Whether a curve's value is measured from the rest (Δθ, a tree model's response): 0 at no
// load by definition, so a point there informs the fit only through its curve's offset.
bool measuredFromRest(CurveAngle angle);

// The curve and its exact Jacobian at the given parameter values (in the order of
// `parameters`), for the tests and for callers with their own optimiser. `solved` is
// false when the sweep (or a finite-difference rest) did not solve.
struct CurveSensitivity {
    bool solved = false;
    std::vector<double> dtheta_deg;  // at each observation (Δθ, or the angle)
    Eigen::MatrixXd jacobian;        // deg per parameter unit
    bool rest_by_rule = false;       // the rest was unloaded: its sensitivity is by the rest rule's differences
};
CurveSensitivity curveSensitivity(const ModelDescription& model, const std::vector<double>& moments_Nm,
                                  const std::vector<FitParameter>& parameters, const std::vector<double>& values,
                                  CurveAngle angle = CurveAngle::Flexion);

}  // namespace ankle
