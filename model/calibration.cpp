#include "model/calibration.h"

#include <Eigen/Eigenvalues>
#include <IpSolveStatistics.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "description/response_quantity.h"
#include "description/validate.h"
#include "model/calibration_curve_model.h"
#include "model/calibration_nlp.h"
#include "model/calibration_parameters.h"
#include "model/calibration_statistics.h"
#include "model/ipopt_application.h"

namespace ankle {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A further start's step from the best point, along a unit direction in relative parameters.
constexpr double kEscapeStep = 0.05;

Ipopt::SmartPtr<Ipopt::IpoptApplication>& calibrationApp() {
    thread_local ThreadIpoptApplication held;
    Ipopt::SmartPtr<Ipopt::IpoptApplication>& app = held.app;
    if (Ipopt::IsNull(app)) {
        app = quietIpoptApplication();
        if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt failed to initialise");
    }
    return app;
}

// The problem as the fit sees it: the observations (moments snapped to the load steps they
// are at), which of them inform it, the residuals' weights and offsets.
struct FitProblem {
    std::vector<CurveObservation> observations;
    std::vector<bool> informative;  // not a Δθ at M = 0 without an offset (0 by definition)
    int informing = 0;
    FitResiduals residuals;
    std::vector<CalibratedOffset> offsets;
    bool weighted = false;        // some curve has weights
    bool variance_known = false;  // every curve gives standard deviations
};

FitProblem fitProblem(const ModelDescription& model, const CalibrationData& data) {
    FitProblem f;
    f.observations = data.observations;
    f.variance_known = !data.curves.empty();
    for (const MeasuredCurve& c : data.curves) {
        f.weighted = f.weighted || c.weights != CurveWeights::None;
        f.variance_known = f.variance_known && c.weights == CurveWeights::StandardDeviation;
    }
    // One offset per curve and angle, in the order of the curves, then of their angles.
    std::vector<std::vector<int>> offset_index(data.curves.size(), std::vector<int>(kCurveAngles, -1));
    for (size_t c = 0; c < data.curves.size(); ++c)
        if (data.curves[c].free_offset)
            for (CurveAngle a : data.curves[c].angles) {
                offset_index[c][static_cast<int>(a)] = static_cast<int>(f.offsets.size());
                f.offsets.push_back({static_cast<int>(c), a, 0, kNaN});
            }
    f.residuals.offsets = static_cast<int>(f.offsets.size());
    for (CurveObservation& o : f.observations) {
        if (o.curve < 0 || o.curve >= static_cast<int>(data.curves.size()))
            throw std::invalid_argument("an observation of no curve (" + std::to_string(o.curve) + ")");
        if (!(o.weight > 0) || !std::isfinite(o.weight))
            throw std::invalid_argument("a weight must be a positive number");
        const int step = loadStepOf(model.load, o.moment_Nm);
        if (step >= 0) o.moment_Nm = model.load.sweepAt(step);
        const int offset = offset_index[o.curve][static_cast<int>(o.angle)];
        const bool informs = !(measuredFromRest(o.angle) && o.moment_Nm == 0 && offset < 0);
        f.informative.push_back(informs);
        f.informing += informs;
        f.residuals.target.push_back(o.value);
        if (f.weighted) f.residuals.root_weight.push_back(std::sqrt(o.weight));
        if (!f.offsets.empty()) f.residuals.offset_of.push_back(offset);
    }
    return f;
}

// Why the fit ended as it did, in words.
std::string explain(Ipopt::ApplicationReturnStatus status, bool converged, const CalibrationSettings& s, int unsolved) {
    std::string words = ipoptOutcomeWords(status);
    if (converged) return "converged: " + words;
    if (status == Ipopt::Maximum_Iterations_Exceeded)
        words += " (" + std::to_string(s.max_iterations) + " iterations for the first start, " +
                 std::to_string(std::max(10, s.max_iterations / 2)) +
                 " for each further one; --max-iterations raises the limit)";
    if (unsolved > 0)
        words += "; the model did not solve at " + std::to_string(unsolved) +
                 " of the parameter values tried (a load step or a curve moment failed there)";
    return "did not converge: " + words;
}

}  // namespace

int loadStepOf(const Load& load, double sweep) {
    if (!std::isfinite(sweep)) return -1;
    for (int i = 0; i < load.steps; ++i)
        if (std::abs(load.sweepAt(i) - sweep) <= kMomentTolerance_Nm) return i;
    return -1;
}

bool measuredFromRest(CurveAngle angle) { return angle == CurveAngle::Flexion || angle == CurveAngle::Response; }

CalibrationData flexionCurve(const std::vector<CurvePoint>& curve, const std::string& name) {
    CalibrationData data;
    MeasuredCurve c;
    c.name = name;
    c.angles = {CurveAngle::Flexion};
    data.curves.push_back(c);
    for (const CurvePoint& p : curve)
        data.observations.push_back({0, CurveAngle::Flexion, p.moment_Nm, p.dtheta_deg, 1, 0});
    return data;
}

CurveSensitivity curveSensitivity(const ModelDescription& model, const std::vector<double>& moments_Nm,
                                  const std::vector<FitParameter>& parameters, const std::vector<double>& values,
                                  CurveAngle angle) {
    std::vector<CurveQuery> queries;
    for (double M : moments_Nm) queries.push_back({M, angle});
    const std::unique_ptr<CurveModel> curve = makeCurveModel(explicitSlack(model), parameters, queries);
    CurveSensitivity out;
    curve->apply(values);
    if (!curve->solve()) return out;
    out.dtheta_deg = curve->values();
    out.solved = curve->jacobian(out.jacobian, out.rest_by_rule);
    return out;
}

namespace {

// One calibration: the model as a function of the parameters, the box, and the best point
// the starts found; run() is the search, result() its record.
class Fit {
public:
    Fit(const ModelDescription& base, const FitProblem& problem, const std::vector<FitParameter>& parameters,
        const CalibrationSettings& settings)
        : base_(base),
          problem_(problem),
          parameters_(parameters),
          settings_(settings),
          np_(static_cast<int>(parameters.size())),
          nx_(np_ + problem.residuals.offsets),
          curve_ptr_(makeCurveModel(base, parameters, queriesOf(problem))),
          curve_(*curve_ptr_) {
        // The box: the parameters' and the offsets'.
        start_.assign(nx_, 0.0);
        lower_.resize(nx_);
        upper_.resize(nx_);
        for (int k = 0; k < np_; ++k) {
            start_[k] = curve_.startValue(parameters[k]);
            parameterBounds(base, parameters[k], start_[k], settings, lower_[k], upper_[k]);
        }
        for (int k = np_; k < nx_; ++k) {
            lower_[k] = -settings.max_offset;
            upper_[k] = settings.max_offset;
        }
    }

    void run(CalibrationResult& out);
    void result(CalibrationResult& out);

private:
    static std::vector<CurveQuery> queriesOf(const FitProblem& problem) {
        std::vector<CurveQuery> queries;
        for (const CurveObservation& o : problem.observations) queries.push_back({o.moment_Nm, o.angle});
        return queries;
    }
    std::vector<double> startNumber(int s);
    void evaluateBest(CalibrationResult& out);
    void residuals(CalibrationResult& out) const;

    const ModelDescription& base_;
    const FitProblem& problem_;
    const std::vector<FitParameter>& parameters_;
    const CalibrationSettings& settings_;
    int np_, nx_;
    std::unique_ptr<CurveModel> curve_ptr_;
    CurveModel& curve_;
    std::vector<double> start_, lower_, upper_;
    double best_ssr_ = std::numeric_limits<double>::infinity();
    std::vector<double> best_x_;
    Ipopt::ApplicationReturnStatus best_status_ = Ipopt::Internal_Error;
    int unsolved_ = 0;
};

// Start s ≥ 1 leaves the best point so far along the curve's k-th weakest direction
// (k = (s − 1)/2, first − then +), in parameters relative to their starts: the
// directions where other minima lie, behind a kink of the response, the dominant ones
// being already fitted. Without a solved point, toward the lower then the upper bound.
// The offsets stay where the best point has them.
std::vector<double> Fit::startNumber(int s) {
    std::vector<double> x = start_;
    if (s == 0) return x;
    const double sign = s % 2 == 1 ? -1.0 : 1.0;
    bool by_rule = false;
    Eigen::MatrixXd dvalue;
    if (!best_x_.empty()) {
        curve_.apply(std::vector<double>(best_x_.begin(), best_x_.begin() + np_));
        if (curve_.solve() && curve_.jacobian(dvalue, by_rule)) {
            Eigen::MatrixXd J = problem_.residuals.jacobian(dvalue).leftCols(np_);
            for (int k = 0; k < np_; ++k) J.col(k) *= start_[k];
            const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(J.transpose() * J);
            const int direction = ((s - 1) / 2) % np_;
            x = best_x_;
            for (int k = 0; k < np_; ++k) {
                x[k] = best_x_[k] * (1 + sign * kEscapeStep * eig.eigenvectors()(k, direction));
                x[k] = std::min(std::max(x[k], lower_[k] + 1e-6 * (upper_[k] - lower_[k])),
                                upper_[k] - 1e-6 * (upper_[k] - lower_[k]));
            }
            return x;
        }
    }
    for (int k = 0; k < np_; ++k) x[k] = start_[k] + 0.25 * (sign < 0 ? lower_[k] - start_[k] : upper_[k] - start_[k]);
    return x;
}

void Fit::run(CalibrationResult& out) {
    Ipopt::SmartPtr<Ipopt::IpoptApplication>& app = calibrationApp();
    app->Options()->SetNumericValue("tol", settings_.tolerance);
    // A minimum may sit on a kink of the response (a ligament just slack at some step),
    // where the gradient does not vanish and the line search stalls: settings.stall_iterations iterations in
    // which the objective changes by less than 1e-9 (relative) end the start, as Ipopt's
    // "acceptable level".
    app->Options()->SetIntegerValue("acceptable_iter", settings_.stall_iterations);  // 0: never
    app->Options()->SetNumericValue("acceptable_tol", 1e19);
    app->Options()->SetNumericValue("acceptable_obj_change_tol", 1e-9);

    const int starts = std::max(1, settings_.max_starts);
    for (int s = 0; s < starts; ++s) {
        Ipopt::ApplicationReturnStatus status;
        Ipopt::SmartPtr<CurveFitNlp> nlp;
        int iterations = 0;
        const std::vector<double> x0 = startNumber(s);  // solves the statics: before the lock
        {
            std::unique_lock<std::mutex> lock(ipoptLinearSolverMutex());
            // A further start is near a minimum or nowhere: half the iterations.
            app->Options()->SetIntegerValue(
                "max_iter", s == 0 ? settings_.max_iterations : std::max(10, settings_.max_iterations / 2));
            nlp = new CurveFitNlp(curve_, problem_.residuals, x0, lower_, upper_, lock);
            status = app->OptimizeTNLP(nlp);
            iterations = Ipopt::IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;
        }
        ++out.starts_tried;
        out.iterations += iterations;
        const bool converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
        const bool best = nlp->best_ssr < best_ssr_;
        if (best) {
            best_ssr_ = nlp->best_ssr;
            best_x_ = nlp->best_x;
            out.best_start = s;
            out.converged = converged;
        }
        if (best || out.status.empty()) {
            out.status = "Ipopt status " + std::to_string(static_cast<int>(status));
            best_status_ = status;
            unsolved_ = nlp->unsolved;
        }
        // A converged start ends the search only where it fits the curve: a local minimum
        // of a curve with kinks is no proof that nothing fits better.
        if (converged && std::sqrt(nlp->best_ssr / out.observations) <= settings_.good_fit_rms) break;
    }
    out.sweeps = curve_.sweeps();
    out.rest_rule_differences = curve_.ruleDifferences();
    out.explanation = explain(best_status_, out.converged, settings_, unsolved_);
}

// The best point's curves and Jacobian.
void Fit::evaluateBest(CalibrationResult& out) {
    if (best_x_.empty()) {
        out.status += "; no start's model solved";
        out.explanation =
            "did not converge: the model does not solve at the curves' moments for any parameter values tried, the "
            "start's included";
        best_x_ = start_;
    }
    curve_.apply(std::vector<double>(best_x_.begin(), best_x_.begin() + np_));
    out.evaluated = curve_.solve();
    bool by_rule = false;
    Eigen::MatrixXd dvalue;
    if (out.evaluated) out.evaluated = curve_.jacobian(dvalue, by_rule);
    const size_t n = problem_.observations.size();
    if (!out.evaluated) {
        if (out.converged) out.explanation = "did not converge: the fitted model does not solve at every curve moment";
        out.converged = false;
        out.jacobian = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(n), nx_, kNaN);
        out.fitted.assign(n, kNaN);
        return;
    }
    out.jacobian = problem_.residuals.jacobian(dvalue);
    out.fitted = curve_.values();
    for (size_t k = 0; k < n; ++k)
        if (!problem_.residuals.offset_of.empty() && problem_.residuals.offset_of[k] >= 0)
            out.fitted[k] += best_x_[np_ + problem_.residuals.offset_of[k]];
}

// The residuals at the best point, and their sums over the observations that inform the fit.
void Fit::residuals(CalibrationResult& out) const {
    const size_t n = problem_.observations.size();
    out.observed_residual.resize(n);
    out.ssr_deg2 = 0;
    out.weighted_ssr = 0;
    for (size_t k = 0; k < n; ++k) {
        const CurveObservation& o = problem_.observations[k];
        const double r = out.fitted[k] - o.value;
        out.observed_residual[k] = r;
        if (measuredFromRest(o.angle)) {
            out.target.push_back({o.moment_Nm, o.value});
            out.fitted_response.push_back(out.fitted[k]);
            out.residual.push_back(r);
        }
        if (!problem_.informative[k]) continue;
        out.ssr_deg2 += r * r;
        out.weighted_ssr += o.weight * r * r;
    }
    out.rms = std::sqrt(out.ssr_deg2 / out.observations);
}

void Fit::result(CalibrationResult& out) {
    evaluateBest(out);
    residuals(out);
    for (int k = 0; k < np_; ++k) {
        CalibratedParameter p;
        p.name = parameters_[k].name;
        p.ligament = base_.ligaments[parameters_[k].ligament].name;
        p.unit = unitOf(base_, parameters_[k]);
        p.start = start_[k];
        p.value = best_x_[k];
        p.lower = lower_[k];
        p.upper = upper_[k];
        out.parameters.push_back(p);
    }
    for (int k = 0; k < nx_ - np_; ++k) out.offsets[k].value = best_x_[np_ + k];
    if (out.evaluated) fitStatistics(out, problem_.weighted, problem_.variance_known, settings_);
    else {
        out.condition_number = kNaN;
        for (CalibratedParameter& p : out.parameters) {
            p.standard_error = p.standard_error_per_deg = kNaN;
            p.identifiable = false;
            p.identifiability = "not identifiable: the fitted model does not solve at every curve moment";
        }
        out.identifiability = identifiabilityVerdict(out);
    }
    out.model = base_;
    for (int k = 0; k < np_; ++k) {
        Ligament& l = out.model.ligaments[parameters_[k].ligament];
        if (parameters_[k].isSlack()) l.slack_value = best_x_[k];
        else l.parameters.set(parameters_[k].name, best_x_[k]);
    }
    for (const Ligament& l : out.model.ligaments) out.slack_mm.push_back(l.slack_value);
}

}  // namespace

CalibrationResult calibrate(const ModelDescription& model, const CalibrationData& data,
                            const std::vector<FitParameter>& parameters, const CalibrationSettings& settings) {
    CalibrationResult out;
    const int np = static_cast<int>(parameters.size());
    if (np == 0) throw std::invalid_argument("no parameter to fit");
    const FitProblem problem = fitProblem(model, data);
    const int no = problem.residuals.offsets;
    out.observed = problem.observations;
    out.observations = problem.informing;
    out.offsets = problem.offsets;
    if (out.observations < np + no)
        throw std::invalid_argument(
            "the curve has " + std::to_string(out.observations) + " points with a non-zero moment, fewer than the " +
            std::to_string(np) + " parameters" + (no > 0 ? " and " + std::to_string(no) + " offsets" : "") + " fitted");
    const ModelDescription base = explicitSlack(model);
    Fit fit(base, problem, parameters, settings);
    fit.run(out);
    fit.result(out);
    return out;
}

CalibrationData responseCurve(const ModelDescription& model, const std::vector<CurvePoint>& curve,
                              const std::string& name) {
    if (fitsTwoBodyPath(model)) return flexionCurve(curve, name);
    CalibrationData data = flexionCurve(curve, name);
    data.curves[0].angles = {CurveAngle::Response};
    for (CurveObservation& o : data.observations) o.angle = CurveAngle::Response;
    const ResponseQuantity response = sweepResponse(model);
    data.sweep_column = model.load.force_sweep ? "force_N" : "moment_Nm";
    data.response_column = response.column();
    data.unit = response.unit;
    return data;
}

CalibrationResult calibrate(const ModelDescription& model, const std::vector<CurvePoint>& curve,
                            const std::vector<FitParameter>& parameters, const CalibrationSettings& settings) {
    return calibrate(model, responseCurve(model, curve), parameters, settings);
}

CalibrationResult calibrateSlackLengths(const ModelDescription& model, const std::vector<CurvePoint>& curve,
                                        const CalibrationSettings& settings) {
    return calibrate(model, curve, slackParameters(model), settings);
}

}  // namespace ankle
