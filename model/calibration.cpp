#include "model/calibration.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "description/ligament_laws.h"
#include "model/ankle_system.h"
#include "model/ipopt_application.h"
#include "model/ipopt_dense_hessian.h"
#include "model/load_sweep.h"
#include "model/neutral_zone.h"
#include "model/pose_angles.h"
#include "model/rest_location.h"
#include "model/rest_strain.h"

namespace ankle {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The relative step of the central differences (law parameters, the rest rule).
constexpr double kRelativeStep = 1e-6;
// The eigen-directions of JᵀJ in relative parameters with λ ≤ this × λ_max are unseen by
// the curve (seen over 3000 times less than the best-seen one); a parameter with more than
// kUnseenShare of its weight in them is not identifiable.
constexpr double kNullRelative = 1e-7;
constexpr double kUnseenShare = 0.01;
// A further start's step from the best point, along a unit direction in relative parameters.
constexpr double kEscapeStep = 0.05;

// d flexion [rad] / d displacement [δω; δv] at R: flexion = atan2(−R01, R11) and
// dR = [δω]× R give dφ = δω_z − R21 (R01 δω_x + R11 δω_y)/(R01² + R11²).
Vector6 flexionGradient(const Pose& pose) {
    const Eigen::Matrix3d& R = pose.R;
    const double s = R(0, 1) * R(0, 1) + R(1, 1) * R(1, 1);
    Vector6 g = Vector6::Zero();
    g[0] = -R(2, 1) * R(0, 1) / s;
    g[1] = -R(2, 1) * R(1, 1) / s;
    g[2] = 1.0;
    return g;
}

double flexionDeg(const Pose& pose) { return jointAngles(pose).flexion_deg; }

// The description with every slack an explicit slack_length (rest strains solved first).
ModelDescription explicitSlack(const ModelDescription& model) {
    ModelDescription out = model;
    AnkleSystem system(model);
    if (hasRestStrains(model)) {
        const RestStrainSolution rs = solveRestStrains(system, model);
        if (!rs.solved) throw std::invalid_argument("the start model's rest strains do not solve: " + rs.detail);
    }
    for (size_t i = 0; i < out.ligaments.size(); ++i) {
        out.ligaments[i].slack_kind = SlackKind::Length;
        out.ligaments[i].slack_value = system.forces().ligament(static_cast<int>(i)).slack_mm;
    }
    return out;
}

// The model as a function of the fitted parameters: a Simbody system whose forces are
// changed in place, the sweep, and the curve's sensitivity.
class CurveModel {
public:
    CurveModel(const ModelDescription& base, const std::vector<FitParameter>& parameters,
               const std::vector<double>& moments_Nm)
        : base_(base), parameters_(parameters), system_(base), moments_(moments_Nm) {
        for (double M : moments_) {
            const int step = loadStepOf(base.load, M);
            if (step < 0) throw std::invalid_argument("moment " + std::to_string(M) + " N*m is not a load step");
            steps_.push_back(step);
        }
        laws_.reserve(base.ligaments.size());
        for (const Ligament& l : base.ligaments) laws_.push_back(l.parameters);
        for (const FitParameter& p : parameters_) {
            if (p.ligament < 0 || p.ligament >= static_cast<int>(base.ligaments.size()))
                throw std::invalid_argument("no ligament " + std::to_string(p.ligament));
            if (!p.isSlack() && !base.ligaments[p.ligament].parameters.has(p.name))
                throw std::invalid_argument("ligament " + base.ligaments[p.ligament].name + " has no parameter " +
                                            p.name);
        }
    }

    double startValue(const FitParameter& p) const {
        return p.isSlack() ? base_.ligaments[p.ligament].slack_value
                           : base_.ligaments[p.ligament].parameters.at(p.name);
    }

    // Sets the parameters in the system's forces.
    void apply(const std::vector<double>& values) {
        values_ = values;
        JointForces& forces = system_.updForces();
        std::vector<bool> law_changed(base_.ligaments.size(), false);
        for (size_t k = 0; k < parameters_.size(); ++k) {
            const FitParameter& p = parameters_[k];
            if (p.isSlack()) forces.setSlackLength(p.ligament, values[k]);
            else {
                laws_[p.ligament].set(p.name, values[k]);
                law_changed[p.ligament] = true;
            }
        }
        for (size_t i = 0; i < law_changed.size(); ++i)
            if (law_changed[i])
                forces.setLigamentLaw(static_cast<int>(i), makeLigamentLaw(base_.ligaments[i].law, laws_[i]));
    }

    // The sweep at the applied values; false if the rest or a curve step did not solve.
    bool solve() {
        ++sweeps_;
        sweep_ = solveSweep(system_, base_.load, base_.solver);
        if (!sweep_.rest.solved) return false;
        dtheta_.resize(moments_.size());
        const double rest_deg = flexionDeg(sweep_.rest.pose);
        for (size_t k = 0; k < steps_.size(); ++k) {
            const Equilibrium& e = sweep_.points[steps_[k]].equilibrium;
            if (!e.solved) return false;
            dtheta_[k] = moments_[k] == 0 ? 0.0 : flexionDeg(e.pose) - rest_deg;
        }
        return true;
    }

    const std::vector<double>& dtheta() const { return dtheta_; }

    // dΔθ/dp at the last solve() (which must have succeeded); false if a rest-rule
    // difference did not solve.
    bool jacobian(Eigen::MatrixXd& J, bool& rest_by_rule) {
        const int np = static_cast<int>(parameters_.size());
        J.setZero(static_cast<Eigen::Index>(moments_.size()), np);
        Eigen::RowVectorXd rest_grad(np);
        const JointForces& forces = system_.forces();
        rest_by_rule = sweep_.zone.exists || unloadedPose(forces, sweep_.rest.pose, base_.solver.tolerance);
        if (rest_by_rule) {
            if (!restRuleGradient(rest_grad)) return false;
        } else {
            rest_grad = stepGradient(sweep_.rest.pose, 0.0);
        }
        for (size_t k = 0; k < moments_.size(); ++k) {
            if (moments_[k] == 0) continue;  // Δθ ≡ 0 at the rest
            const Equilibrium& e = sweep_.points[steps_[k]].equilibrium;
            J.row(static_cast<Eigen::Index>(k)) = stepGradient(e.pose, moments_[k]) - rest_grad;
        }
        return J.allFinite();
    }

    AnkleSystem& system() { return system_; }
    const SweepResult& sweep() const { return sweep_; }
    int sweeps() const { return sweeps_; }

private:
    // dθ/dp [deg] of the equilibrium at `pose` under sweep moment M: du/dp = K⁻¹ ∂Q/∂p.
    Eigen::RowVectorXd stepGradient(const Pose& pose, double M) {
        const GeneralizedLoads loads(system_.forces(), system_.motionMap());
        GeneralizedState at;
        loads.at(pose, M, at, true);
        const MotionMap& H = system_.motionMap();
        const int np = static_cast<int>(parameters_.size());
        GenMatrix dQ(loads.dofs(), np);
        for (int k = 0; k < np; ++k) dQ.col(k) = H.transpose() * wrenchDerivative(pose, k);
        const Eigen::FullPivLU<GenMatrix> lu(at.K);
        const Eigen::MatrixXd du = lu.solve(Eigen::MatrixXd(dQ));
        const Eigen::RowVectorXd g = (flexionGradient(pose).transpose() * H) * kDegPerRad;
        return g * du;
    }

    // ∂wrench/∂p_k at `pose`: ligament i's wrench is [r × f; f], f = −T u.
    Vector6 wrenchDerivative(const Pose& pose, int k) {
        const FitParameter& p = parameters_[k];
        const CentralElement& e = system_.forces().ligament(p.ligament);
        const Eigen::Vector3d r = pose.R * e.on_moving_mm;
        const Eigen::Vector3d d = r + pose.p_mm - e.on_fixed_mm;
        const double l = d.norm();
        double dT = 0;
        if (p.isSlack()) {
            // T = f(l/l_s − 1): ∂T/∂l_s = −f′·l/l_s² = −(dT/dl)·l/l_s.
            dT = -e.at(l).stiffness_N_mm * l / e.slack_mm;
        } else {
            const double v = values_[k];
            const double h = kRelativeStep * std::max(std::abs(v), 1e-3);
            ParameterValues up = laws_[p.ligament], down = laws_[p.ligament];
            up.set(p.name, v + h);
            down.set(p.name, v - h);
            const std::string& tag = base_.ligaments[p.ligament].law;
            dT = (lawAt(makeLigamentLaw(tag, up), l, e.slack_mm).tension_N -
                  lawAt(makeLigamentLaw(tag, down), l, e.slack_mm).tension_N) /
                 (2 * h);
        }
        Vector6 w = Vector6::Zero();
        if (dT == 0 || !(l > 0)) return w;
        const Eigen::Vector3d df = -dT * (d / l);
        w.head<3>() = r.cross(df);
        w.tail<3>() = df;
        return w;
    }

    // The unloaded rest's flexion by the rest rule, differenced in each parameter.
    bool restRuleGradient(Eigen::RowVectorXd& g) {
        // Where the rest is the start pose with every ligament strictly slack there, the
        // start stays in the zone for every nearby p, and the rule keeps it: dq/dp = 0
        // (the contacts' limits do not depend on the parameters). The usual case, and free.
        if (restIsStartInside()) {
            g.setZero();
            return true;
        }
        ++rule_differences_;
        StaticsSolver solver(system_, base_.solver);
        const std::vector<double> x = values_;
        bool ok = true;
        for (size_t k = 0; k < parameters_.size() && ok; ++k) {
            const double h = kRelativeStep * std::max(std::abs(x[k]), 1e-3);
            double theta[2] = {0, 0};
            for (int s = 0; s < 2 && ok; ++s) {
                std::vector<double> xs = x;
                xs[k] += s == 0 ? h : -h;
                apply(xs);
                const RestLocation rest = solveRest(solver, Pose{});
                ok = rest.equilibrium.solved;
                theta[s] = flexionDeg(rest.equilibrium.pose);
            }
            g[static_cast<Eigen::Index>(k)] = (theta[0] - theta[1]) / (2 * h);
        }
        apply(x);
        return ok;
    }

    bool restIsStartInside() const {
        const Pose start{};
        const Pose& rest = sweep_.rest.pose;
        if ((rest.R - start.R).cwiseAbs().maxCoeff() > 1e-12 || (rest.p_mm - start.p_mm).cwiseAbs().maxCoeff() > 1e-12)
            return false;
        const JointForces& forces = system_.forces();
        for (int i = 0; i < forces.ligamentCount(); ++i)
            if (!(forces.ligament(i).distance(start) < forces.ligament(i).slack_mm)) return false;
        return true;
    }

    ModelDescription base_;
    std::vector<FitParameter> parameters_;
    AnkleSystem system_;
    std::vector<double> moments_;
    std::vector<int> steps_;
    std::vector<ParameterValues> laws_;  // each ligament's current law parameters
    std::vector<double> values_;
    SweepResult sweep_;
    std::vector<double> dtheta_;
    int sweeps_ = 0;
    int rule_differences_ = 0;

public:
    int ruleDifferences() const { return rule_differences_; }
};

using Ipopt::Index;
using Ipopt::Number;

// Releases the linear-solver mutex while a callback solves the statics, whose own Ipopt
// path takes it; Ipopt's state (this fit's MUMPS instance included) is idle meanwhile.
class Unlocked {
public:
    explicit Unlocked(std::unique_lock<std::mutex>& lock) : lock_(lock) { lock_.unlock(); }
    ~Unlocked() { lock_.lock(); }
    Unlocked(const Unlocked&) = delete;
    Unlocked& operator=(const Unlocked&) = delete;

private:
    std::unique_lock<std::mutex>& lock_;
};

// min ½ Σ (Δθ_k(p) − target_k)² over the box, with the Gauss–Newton Hessian JᵀJ.
class CurveFitNlp : public Ipopt::TNLP {
public:
    CurveFitNlp(CurveModel& model, const std::vector<double>& target, const std::vector<double>& start,
                const std::vector<double>& lower, const std::vector<double>& upper, std::unique_lock<std::mutex>& lock)
        : model_(model), target_(target), start_(start), lower_(lower), upper_(upper), lock_(lock) {}

    bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
        n = static_cast<Index>(start_.size());
        m = 0;
        nnz_jac_g = 0;
        nnz_h_lag = n * (n + 1) / 2;
        style = C_STYLE;
        return true;
    }
    bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index, Number*, Number*) override {
        for (Index i = 0; i < n; ++i) {
            x_l[i] = lower_[i];
            x_u[i] = upper_[i];
        }
        return true;
    }
    bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
        for (Index i = 0; i < n; ++i) x[i] = start_[i];
        return true;
    }
    bool eval_f(Index, const Number* x, bool new_x, Number& f) override {
        if (!update(x, new_x)) return false;
        f = 0.5 * r_.squaredNorm();
        return true;
    }
    bool eval_grad_f(Index n, const Number* x, bool new_x, Number* g) override {
        if (!update(x, new_x) || !withJacobian()) return false;
        const Eigen::VectorXd grad = J_.transpose() * r_;
        for (Index i = 0; i < n; ++i) g[i] = grad[i];
        return true;
    }
    bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }
    bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override { return true; }
    bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index, const Number*, bool, Index, Index* iRow,
                Index* jCol, Number* values) override {
        if (values == nullptr) {
            denseLowerTriangle(n, iRow, jCol);
            return true;
        }
        Index k = 0;
        if (!update(x, new_x) || !withJacobian()) return false;
        Eigen::MatrixXd H = J_.transpose() * J_;
        // Levenberg–Marquardt damping (Marquardt's scaling by the diagonal), adapted in
        // intermediate_callback: it shortens the steps along the directions the curve
        // barely sees, which otherwise overshoot across the kinks of the response (a
        // ligament going slack, the rest leaving its zone) and stall the line search.
        const double floor = 1e-12 * std::max(H.diagonal().maxCoeff(), 1e-300);
        for (Eigen::Index i = 0; i < H.rows(); ++i) H(i, i) += damping_ * std::max(H(i, i), floor);
        for (Index i = 0; i < n; ++i)
            for (Index j = 0; j <= i; ++j, ++k) values[k] = obj_factor * H(i, j);
        return true;
    }
    void finalize_solution(Ipopt::SolverReturn, Index, const Number*, const Number*, const Number*, Index,
                           const Number*, const Number*, Number, const Ipopt::IpoptData*,
                           Ipopt::IpoptCalculatedQuantities*) override {}
    bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number, Number, Number, Number,
                               Number alpha_pr, Index, const Ipopt::IpoptData*,
                               Ipopt::IpoptCalculatedQuantities*) override {
        // A full step: trust the Gauss–Newton model more; a shortened one: less.
        if (iter > 0) damping_ = alpha_pr >= 1.0 ? std::max(damping_ / 10, kMinDamping) : std::min(damping_ * 10, 1e6);
        return true;
    }

    // The lowest objective evaluated, and where.
    double best_ssr = std::numeric_limits<double>::infinity();
    std::vector<double> best_x;

private:
    bool update(const Number* x, bool new_x) {
        if (!new_x && have_x_) return ok_;
        // Ipopt asks again for points it has had (a rejected trial point, say): a sweep each time otherwise.
        if (have_x_ && std::equal(x_.begin(), x_.end(), x)) return ok_;
        have_x_ = true;
        has_jacobian_ = false;
        x_.assign(x, x + start_.size());
        const Unlocked unlocked(lock_);
        model_.apply(x_);
        ok_ = model_.solve();
        if (!ok_) return false;
        r_.resize(static_cast<Eigen::Index>(target_.size()));
        for (size_t k = 0; k < target_.size(); ++k) r_[static_cast<Eigen::Index>(k)] = model_.dtheta()[k] - target_[k];
        ok_ = r_.allFinite();
        if (ok_ && r_.squaredNorm() < best_ssr) {
            best_ssr = r_.squaredNorm();
            best_x = x_;
        }
        return ok_;
    }
    bool withJacobian() {
        if (has_jacobian_) return jacobian_ok_;
        const Unlocked unlocked(lock_);
        bool by_rule = false;
        jacobian_ok_ = model_.jacobian(J_, by_rule);
        has_jacobian_ = true;
        return jacobian_ok_;
    }

    CurveModel& model_;
    const std::vector<double>& target_;
    std::vector<double> start_, lower_, upper_;
    std::unique_lock<std::mutex>& lock_;
    bool have_x_ = false, ok_ = false, has_jacobian_ = false, jacobian_ok_ = false;
    static constexpr double kMinDamping = 1e-9;
    double damping_ = 1e-3;
    std::vector<double> x_;
    Eigen::VectorXd r_;
    Eigen::MatrixXd J_;
};

Ipopt::SmartPtr<Ipopt::IpoptApplication>& calibrationApp() {
    thread_local ThreadIpoptApplication held;
    Ipopt::SmartPtr<Ipopt::IpoptApplication>& app = held.app;
    if (Ipopt::IsNull(app)) {
        app = IpoptApplicationFactory();
        app->Options()->SetIntegerValue("print_level", 0);
        app->Options()->SetStringValue("sb", "yes");
        if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("Ipopt failed to initialise");
    }
    return app;
}

std::string unitOf(const ModelDescription& model, const FitParameter& p) {
    if (p.isSlack()) return "mm";
    const KindSpec* law = findLigamentLaw(model.ligaments[p.ligament].law);
    const ParameterSpec* spec = law ? law->find(p.name) : nullptr;
    return spec ? spec->unit : "-";
}

void bounds(const ModelDescription& model, const FitParameter& p, double start, const CalibrationSettings& s,
            double& lo, double& hi) {
    if (p.isSlack()) {
        lo = s.slack_lower_factor * start;
        hi = s.slack_upper_factor * start;
        return;
    }
    lo = std::min(s.law_lower_factor * start, s.law_upper_factor * start);
    hi = std::max(s.law_lower_factor * start, s.law_upper_factor * start);
    const KindSpec* law = findLigamentLaw(model.ligaments[p.ligament].law);
    if (const ParameterSpec* spec = law ? law->find(p.name) : nullptr) {
        // An open end of the spec's range is kept out of by a relative hair.
        if (std::isfinite(spec->min)) lo = std::max(lo, spec->min + (spec->min_open ? 1e-9 * std::abs(start) : 0));
        if (std::isfinite(spec->max)) hi = std::min(hi, spec->max - (spec->max_open ? 1e-9 * std::abs(start) : 0));
    }
}

// JᵀJ's eigen decomposition, the standard errors and the identifiability flags.
void fisherStatistics(CalibrationResult& out) {
    const Eigen::MatrixXd& J = out.jacobian;
    const int np = static_cast<int>(J.cols());
    out.fisher = J.transpose() * J;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(out.fisher);
    out.fisher_eigenvalues = eig.eigenvalues();
    out.fisher_eigenvectors = eig.eigenvectors();
    const double lmax = np > 0 ? out.fisher_eigenvalues.maxCoeff() : 0;
    const double lmin = np > 0 ? out.fisher_eigenvalues.minCoeff() : 0;
    out.condition_number = lmin > 0 ? lmax / lmin : std::numeric_limits<double>::infinity();
    // Identifiability in relative parameters (each scaled by its start), which does not
    // depend on the units when slack lengths and law parameters are fitted together.
    Eigen::VectorXd scale(np);
    for (int j = 0; j < np; ++j)
        scale[j] = std::abs(out.parameters[j].start) > 0 ? std::abs(out.parameters[j].start) : 1;
    const Eigen::MatrixXd relative = scale.asDiagonal() * out.fisher * scale.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> rel(relative);
    out.relative_fisher_eigenvalues = rel.eigenvalues();
    out.relative_fisher_eigenvectors = rel.eigenvectors();
    const double rmax = np > 0 ? rel.eigenvalues().maxCoeff() : 0;
    const double rmin = np > 0 ? rel.eigenvalues().minCoeff() : 0;
    out.relative_condition_number = rmin > 0 ? rmax / rmin : std::numeric_limits<double>::infinity();
    // The pseudo-inverse over the seen directions, back in the parameters' units.
    Eigen::MatrixXd inverse = Eigen::MatrixXd::Zero(np, np);
    std::vector<bool> unseen(np, false);
    for (int k = 0; k < np; ++k) {
        const double l = rel.eigenvalues()[k];
        if (l > kNullRelative * rmax && l > 0)
            inverse += rel.eigenvectors().col(k) * rel.eigenvectors().col(k).transpose() / l;
        else unseen[k] = true;
    }
    inverse = scale.asDiagonal() * inverse * scale.asDiagonal();
    const int dof = out.observations - np;
    const double sigma2 = dof > 0 ? out.ssr_deg2 / dof : kNaN;
    for (int j = 0; j < np; ++j) {
        double share = 0;
        for (int k = 0; k < np; ++k)
            if (unseen[k]) share += rel.eigenvectors()(j, k) * rel.eigenvectors()(j, k);
        CalibratedParameter& p = out.parameters[j];
        p.identifiable = share <= kUnseenShare && rmax > 0;
        p.standard_error_per_deg = p.identifiable ? std::sqrt(inverse(j, j)) : kNaN;
        p.standard_error = p.identifiable ? std::sqrt(sigma2 * inverse(j, j)) : kNaN;
    }
}

}  // namespace

int loadStepOf(const Load& load, double moment_Nm) {
    if (!std::isfinite(moment_Nm)) return -1;
    for (int i = 0; i < load.steps; ++i)
        if (std::abs(load.momentAt(i) - moment_Nm) <= kMomentTolerance_Nm) return i;
    return -1;
}

std::vector<FitParameter> slackParameters(const ModelDescription& model) {
    std::vector<FitParameter> out;
    for (size_t i = 0; i < model.ligaments.size(); ++i) out.push_back({"slack", static_cast<int>(i)});
    return out;
}

std::vector<FitParameter> parseFitParameters(const ModelDescription& model, const std::string& list) {
    // Per ligament, the names chosen for it.
    std::vector<std::vector<std::string>> chosen(model.ligaments.size());
    const auto choose = [&](size_t i, const std::string& name) {
        if (std::find(chosen[i].begin(), chosen[i].end(), name) == chosen[i].end()) chosen[i].push_back(name);
    };
    const auto lawHas = [&](size_t i, const std::string& name) {
        const KindSpec* law = findLigamentLaw(model.ligaments[i].law);
        return law && law->find(name) != nullptr;
    };
    size_t begin = 0;
    bool any = false;
    while (begin <= list.size()) {
        size_t end = list.find(',', begin);
        if (end == std::string::npos) end = list.size();
        std::string item = list.substr(begin, end - begin);
        item.erase(0, item.find_first_not_of(" \t"));
        item.erase(item.find_last_not_of(" \t") + 1);
        begin = end + 1;
        if (item.empty()) throw std::invalid_argument("--fit: an empty parameter name in '" + list + "'");
        any = true;
        const size_t dot = item.find('.');
        const std::string ligament = dot == std::string::npos ? std::string() : item.substr(0, dot);
        const std::string name = dot == std::string::npos ? item : item.substr(dot + 1);
        bool matched = false;
        for (size_t i = 0; i < model.ligaments.size(); ++i) {
            if (!ligament.empty() && model.ligaments[i].name != ligament) continue;
            if (name == "slack" || lawHas(i, name)) {
                choose(i, name);
                matched = true;
            }
        }
        if (!matched) {
            bool ligament_known = ligament.empty();
            for (const Ligament& l : model.ligaments) ligament_known = ligament_known || l.name == ligament;
            if (!ligament_known)
                throw std::invalid_argument("--fit: unknown ligament '" + ligament + "' in '" + item + "'");
            // The names the model's laws have, for the message.
            std::vector<std::string> names = {"slack"};
            for (size_t i = 0; i < model.ligaments.size(); ++i)
                if (const KindSpec* law = findLigamentLaw(model.ligaments[i].law))
                    for (const ParameterSpec& p : law->parameters)
                        if (std::find(names.begin(), names.end(), p.name) == names.end()) names.push_back(p.name);
            std::string known;
            for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
            const std::string where = ligament.empty() ? "no ligament's law has it"
                                                       : "ligament '" + ligament + "''s law has no such parameter";
            throw std::invalid_argument("--fit: unknown parameter '" + name + "': " + where + " (known: " + known +
                                        ", each also as LIGAMENT.NAME)");
        }
    }
    if (!any) throw std::invalid_argument("--fit: no parameter named");
    std::vector<FitParameter> out;
    for (size_t i = 0; i < chosen.size(); ++i)
        for (const std::string& name : chosen[i]) out.push_back({name, static_cast<int>(i)});
    return out;
}

CurveSensitivity curveSensitivity(const ModelDescription& model, const std::vector<double>& moments_Nm,
                                  const std::vector<FitParameter>& parameters, const std::vector<double>& values) {
    CurveModel curve(explicitSlack(model), parameters, moments_Nm);
    CurveSensitivity out;
    curve.apply(values);
    if (!curve.solve()) return out;
    out.dtheta_deg = curve.dtheta();
    out.solved = curve.jacobian(out.jacobian, out.rest_by_rule);
    return out;
}

CalibrationResult calibrate(const ModelDescription& model, const std::vector<CurvePoint>& curve,
                            const std::vector<FitParameter>& parameters, const CalibrationSettings& settings) {
    CalibrationResult out;
    out.target = curve;
    const int np = static_cast<int>(parameters.size());
    for (const CurvePoint& c : curve) out.observations += c.moment_Nm != 0;
    if (np == 0) throw std::invalid_argument("no parameter to fit");
    if (out.observations < np)
        throw std::invalid_argument("the curve has " + std::to_string(out.observations) +
                                    " points with a non-zero moment, fewer than the " + std::to_string(np) +
                                    " parameters fitted");
    std::vector<double> moments, target;
    for (const CurvePoint& c : curve) {
        moments.push_back(c.moment_Nm);
        target.push_back(c.dtheta_deg);
    }
    const ModelDescription base = explicitSlack(model);
    CurveModel fit(base, parameters, moments);

    std::vector<double> start(np), lower(np), upper(np);
    for (int k = 0; k < np; ++k) {
        start[k] = fit.startValue(parameters[k]);
        bounds(base, parameters[k], start[k], settings, lower[k], upper[k]);
    }
    double best_ssr = std::numeric_limits<double>::infinity();
    std::vector<double> best_x;
    // Start s ≥ 1 leaves the best point so far along the curve's k-th weakest direction
    // (k = (s − 1)/2, first − then +), in parameters relative to their starts: the
    // directions where other minima lie, behind a kink of the response, the dominant ones
    // being already fitted. Without a solved point, toward the lower then the upper bound.
    const auto startNumber = [&](int s) {
        std::vector<double> x = start;
        if (s == 0) return x;
        const double sign = s % 2 == 1 ? -1.0 : 1.0;
        bool by_rule = false;
        Eigen::MatrixXd J;
        if (!best_x.empty()) {
            fit.apply(best_x);
            if (fit.solve() && fit.jacobian(J, by_rule)) {
                for (int k = 0; k < np; ++k) J.col(k) *= start[k];
                const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(J.transpose() * J);
                const int direction = ((s - 1) / 2) % np;
                for (int k = 0; k < np; ++k) {
                    x[k] = best_x[k] * (1 + sign * kEscapeStep * eig.eigenvectors()(k, direction));
                    x[k] = std::min(std::max(x[k], lower[k] + 1e-6 * (upper[k] - lower[k])),
                                    upper[k] - 1e-6 * (upper[k] - lower[k]));
                }
                return x;
            }
        }
        for (int k = 0; k < np; ++k) x[k] = start[k] + 0.25 * (sign < 0 ? lower[k] - start[k] : upper[k] - start[k]);
        return x;
    };

    Ipopt::SmartPtr<Ipopt::IpoptApplication>& app = calibrationApp();
    app->Options()->SetNumericValue("tol", settings.tolerance);
    // A minimum may sit on a kink of the response (a ligament just slack at some step),
    // where the gradient does not vanish and the line search stalls: settings.stall_iterations iterations in
    // which the objective changes by less than 1e-9 (relative) end the start, as Ipopt's
    // "acceptable level".
    app->Options()->SetIntegerValue("acceptable_iter", settings.stall_iterations);  // 0: never
    app->Options()->SetNumericValue("acceptable_tol", 1e19);
    app->Options()->SetNumericValue("acceptable_obj_change_tol", 1e-9);

    const int starts = std::max(1, settings.max_starts);
    for (int s = 0; s < starts; ++s) {
        Ipopt::ApplicationReturnStatus status;
        Ipopt::SmartPtr<CurveFitNlp> nlp;
        int iterations = 0;
        const std::vector<double> x0 = startNumber(s);  // solves the statics: before the lock
        {
            std::unique_lock<std::mutex> lock(ipoptLinearSolverMutex());
            // A further start is near a minimum or nowhere: half the iterations.
            app->Options()->SetIntegerValue(
                "max_iter", s == 0 ? settings.max_iterations : std::max(10, settings.max_iterations / 2));
            nlp = new CurveFitNlp(fit, target, x0, lower, upper, lock);
            status = app->OptimizeTNLP(nlp);
            iterations = Ipopt::IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;
        }
        ++out.starts_tried;
        out.iterations += iterations;
        const bool converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
        if (nlp->best_ssr < best_ssr) {
            best_ssr = nlp->best_ssr;
            best_x = nlp->best_x;
            out.best_start = s;
            out.converged = converged;
            out.status = "Ipopt status " + std::to_string(static_cast<int>(status));
        } else if (out.status.empty()) {
            out.status = "Ipopt status " + std::to_string(static_cast<int>(status));
        }
        // A converged start ends the search only where it fits the curve: a local minimum
        // of a curve with kinks is no proof that nothing fits better.
        if (converged && std::sqrt(nlp->best_ssr / out.observations) <= settings.good_fit_rms_deg) break;
    }
    out.sweeps = fit.sweeps();
    out.rest_rule_differences = fit.ruleDifferences();

    // The best point: its curve, Jacobian and statistics.
    if (best_x.empty()) {
        out.status += "; no start's model solved";
        best_x = start;
    }
    fit.apply(best_x);
    out.evaluated = fit.solve();
    bool by_rule = false;
    if (out.evaluated) out.evaluated = fit.jacobian(out.jacobian, by_rule);
    if (!out.evaluated) {
        out.converged = false;
        out.jacobian = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(curve.size()), np, kNaN);
        out.fitted_dtheta_deg.assign(curve.size(), kNaN);
    } else {
        out.fitted_dtheta_deg = fit.dtheta();
    }
    out.residual_deg.resize(curve.size());
    out.ssr_deg2 = 0;
    for (size_t k = 0; k < curve.size(); ++k) {
        out.residual_deg[k] = out.fitted_dtheta_deg[k] - target[k];
        if (curve[k].moment_Nm != 0) out.ssr_deg2 += out.residual_deg[k] * out.residual_deg[k];
    }
    out.rms_deg = std::sqrt(out.ssr_deg2 / out.observations);
    for (int k = 0; k < np; ++k) {
        CalibratedParameter p;
        p.name = parameters[k].name;
        p.ligament = base.ligaments[parameters[k].ligament].name;
        p.unit = unitOf(base, parameters[k]);
        p.start = start[k];
        p.value = best_x[k];
        p.lower = lower[k];
        p.upper = upper[k];
        out.parameters.push_back(p);
    }
    if (out.evaluated) fisherStatistics(out);
    else {
        out.condition_number = kNaN;
        for (CalibratedParameter& p : out.parameters) {
            p.standard_error = p.standard_error_per_deg = kNaN;
            p.identifiable = false;
        }
    }

    out.model = base;
    for (int k = 0; k < np; ++k) {
        Ligament& l = out.model.ligaments[parameters[k].ligament];
        if (parameters[k].isSlack()) l.slack_value = best_x[k];
        else l.parameters.set(parameters[k].name, best_x[k]);
    }
    for (const Ligament& l : out.model.ligaments) out.slack_mm.push_back(l.slack_value);
    return out;
}

CalibrationResult calibrateSlackLengths(const ModelDescription& model, const std::vector<CurvePoint>& curve,
                                        const CalibrationSettings& settings) {
    return calibrate(model, curve, slackParameters(model), settings);
}

}  // namespace ankle
