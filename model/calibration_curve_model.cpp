#include "model/calibration_curve_model.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "description/ligament_laws.h"
#include "description/validate.h"
#include "model/calibration_tree_curve_model.h"
#include "model/neutral_zone.h"
#include "model/pose_angles.h"
#include "model/rest_location.h"
#include "model/rest_strain.h"
#include "model/statics.h"

namespace ankle {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;
// The relative step of the central differences (law parameters, the rest rule).
constexpr double kRelativeStep = 1e-6;
constexpr int kAngles = 3;

int indexOf(CurveAngle a) { return static_cast<int>(a); }

double angleDeg(CurveAngle a, const Pose& pose) {
    switch (a) {
        case CurveAngle::Flexion: return flexionDeg(pose.R);
        case CurveAngle::Inversion: return inversionDeg(pose.R);
        case CurveAngle::InternalRotation: return internalRotationDeg(pose.R);
        case CurveAngle::Response: break;  // a tree model's, not a pose's angle
    }
    return 0;
}

}  // namespace

// d angle [rad] / d displacement [δω; δv] at R, with dR = [δω]× R:
// flexion = atan2(−R01, R11) gives dφ = δω_z − R21 (R01 δω_x + R11 δω_y)/(R01² + R11²);
// inversion = asin(R21) gives dα = (R11 δω_x − R01 δω_y)/cos α;
// internal rotation = atan2(−R20, R22) gives dψ = (−R22 dR20 + R20 dR22)/(R20² + R22²),
// dR2j = R1j δω_x − R0j δω_y.
Vector6 angleGradient(CurveAngle a, const Pose& pose) {
    const Eigen::Matrix3d& R = pose.R;
    Vector6 g = Vector6::Zero();
    switch (a) {
        case CurveAngle::Flexion: {
            const double s = R(0, 1) * R(0, 1) + R(1, 1) * R(1, 1);
            g[0] = -R(2, 1) * R(0, 1) / s;
            g[1] = -R(2, 1) * R(1, 1) / s;
            g[2] = 1.0;
            break;
        }
        case CurveAngle::Inversion: {
            const double c = std::sqrt(std::max(0.0, 1 - R(2, 1) * R(2, 1)));
            g[0] = R(1, 1) / c;
            g[1] = -R(0, 1) / c;
            break;
        }
        case CurveAngle::InternalRotation: {
            const double s = R(2, 0) * R(2, 0) + R(2, 2) * R(2, 2);
            g[0] = (-R(2, 2) * R(1, 0) + R(2, 0) * R(1, 2)) / s;
            g[1] = (R(2, 2) * R(0, 0) - R(2, 0) * R(0, 2)) / s;
            break;
        }
        case CurveAngle::Response: break;  // a tree model's response: its own gradient
    }
    return g;
}

const char* curveColumn(CurveAngle angle) {
    switch (angle) {
        case CurveAngle::Flexion: return "dtheta_deg";
        case CurveAngle::Inversion: return "inversion_deg";
        case CurveAngle::InternalRotation: return "internal_rotation_deg";
        case CurveAngle::Response: return "response";
    }
    return "";
}

ModelDescription explicitSlack(const ModelDescription& model) {
    ModelDescription out = model;
    if (!fitsTwoBodyPath(model)) {
        // The general path's slack lengths are the description's own (slackLength): a
        // reference strain is at the reference configuration, no rest strain is solved.
        if (hasRestStrains(model))
            throw std::invalid_argument(
                "a tree model's rest_strain slack lengths are not solved here: give them as slack_length, "
                "slack_factor or reference_strain");
        for (Ligament& l : out.ligaments) {
            l.slack_value = slackLength(model, l);
            l.slack_kind = SlackKind::Length;
        }
        return out;
    }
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

std::unique_ptr<CurveModel> makeCurveModel(const ModelDescription& base, const std::vector<FitParameter>& parameters,
                                           const std::vector<CurveQuery>& queries) {
    if (fitsTwoBodyPath(base)) return std::make_unique<TwoBodyCurveModel>(base, parameters, queries);
    return std::make_unique<TreeCurveModel>(base, parameters, queries);
}

FittedParameters::FittedParameters(const ModelDescription& base, const std::vector<FitParameter>& parameters)
    : base_(base), parameters_(parameters) {
    laws_.reserve(base.ligaments.size());
    for (const Ligament& l : base.ligaments) laws_.push_back(l.parameters);
    for (const FitParameter& p : parameters_) {
        if (p.ligament < 0 || p.ligament >= static_cast<int>(base.ligaments.size()))
            throw std::invalid_argument("no ligament " + std::to_string(p.ligament));
        if (!p.isSlack() && !base.ligaments[p.ligament].parameters.has(p.name))
            throw std::invalid_argument("ligament " + base.ligaments[p.ligament].name + " has no parameter " + p.name);
    }
}

double FittedParameters::startValue(const FitParameter& p) const {
    return p.isSlack() ? base_.ligaments[p.ligament].slack_value : base_.ligaments[p.ligament].parameters.at(p.name);
}

double FittedParameters::tensionDerivative(size_t k, double l, double slack_mm, double stiffness_N_mm) const {
    const FitParameter& p = parameters_[k];
    // T = f(l/l_s − 1): ∂T/∂l_s = −f′·l/l_s² = −(dT/dl)·l/l_s.
    if (p.isSlack()) return -stiffness_N_mm * l / slack_mm;
    const double v = values_[k];
    const double h = kRelativeStep * std::max(std::abs(v), 1e-3);
    ParameterValues up = laws_[p.ligament], down = laws_[p.ligament];
    up.set(p.name, v + h);
    down.set(p.name, v - h);
    const std::string& tag = base_.ligaments[p.ligament].law;
    return (lawAt(makeLigamentLaw(tag, up), l, slack_mm).tension_N -
            lawAt(makeLigamentLaw(tag, down), l, slack_mm).tension_N) /
           (2 * h);
}

QueryPoints::QueryPoints(std::vector<CurveQuery>& queries, const Load& load, const std::string& name,
                         const std::string& unit) {
    const double first = load.force_sweep ? load.force_min_N : load.moment_min_Nm;
    const double last = load.force_sweep ? load.force_max_N : load.moment_max_Nm;
    const double lo = std::min(first, last) - kMomentTolerance_Nm, hi = std::max(first, last) + kMomentTolerance_Nm;
    for (CurveQuery& q : queries) {
        if (!(q.sweep >= lo && q.sweep <= hi))
            throw std::invalid_argument(name + " " + std::to_string(q.sweep) + " " + unit +
                                        " is outside the model's load range");
        const int step = loadStepOf(load, q.sweep);
        if (step >= 0) q.sweep = load.sweepAt(step);  // the step's own value, within the tolerance
        const auto at = std::find(sweep.begin(), sweep.end(), q.sweep);
        of_query.push_back(static_cast<size_t>(at - sweep.begin()));
        if (at == sweep.end()) {
            sweep.push_back(q.sweep);
            steps.push_back(step);
        }
    }
}

namespace {

// A two-body model's queries are of its angles.
std::vector<CurveQuery>& angleQueries(std::vector<CurveQuery>& queries) {
    for (const CurveQuery& q : queries)
        if (q.angle == CurveAngle::Response)
            throw std::invalid_argument("a two-body model's curve gives angles (dtheta_deg, ...), not a response");
    return queries;
}

}  // namespace

TwoBodyCurveModel::TwoBodyCurveModel(const ModelDescription& base, const std::vector<FitParameter>& parameters,
                                     const std::vector<CurveQuery>& queries)
    : base_(base),
      parameters_(parameters),
      system_(base),
      fitted_(base_, parameters_),
      queries_(queries),
      points_(angleQueries(queries_), base_.load, "moment", "N*m") {
    off_step_.resize(points_.sweep.size());
}

double TwoBodyCurveModel::startValue(const FitParameter& p) const { return fitted_.startValue(p); }

void TwoBodyCurveModel::apply(const std::vector<double>& values) { fitted_.apply(values, system_.updForces()); }

const Equilibrium& TwoBodyCurveModel::equilibriumOf(size_t query) const {
    const size_t m = points_.of_query[query];
    return points_.steps[m] >= 0 ? sweep_.points[points_.steps[m]].equilibrium : off_step_[m];
}

// A moment between two load steps, by Newton from the solved step beside it: first the one
// farther from M = 0 (loaded, where the stiffness is well defined), then the nearer one
// (at M = 0 the neutral zone's end toward the moment, where the sweep's chain starts).
bool TwoBodyCurveModel::solveOffStep(size_t m) {
    const Load& load = base_.load;
    const double M = points_.sweep[m];
    int below = -1, above = -1;
    for (int i = 0; i < load.steps; ++i) {
        if (load.momentAt(i) < M) below = i;
        if (load.momentAt(i) > M && above < 0) above = i;
    }
    const int away = M > 0 ? above : below, toward = M > 0 ? below : above;
    StaticsSolver solver(system_, base_.solver);
    for (const int i : {away, toward}) {
        if (i < 0 || !sweep_.points[i].equilibrium.solved) continue;
        Pose start = sweep_.points[i].equilibrium.pose;
        if (sweep_.points[i].moment_Nm == 0)
            if (const ZoneRange* flexion = sweep_.zone.range("theta_deg"))
                start = (M > 0) == (load.sweep_axis.z() >= 0) ? flexion->hi_pose : flexion->lo_pose;
        off_step_[m] = solver.solve(start, M);
        if (off_step_[m].solved) return true;
    }
    return false;
}

bool TwoBodyCurveModel::solve() {
    ++sweeps_;
    sweep_ = solveSweep(system_, base_.load, base_.solver);
    if (!sweep_.rest.solved) return false;
    for (size_t m = 0; m < points_.sweep.size(); ++m)
        if (points_.steps[m] < 0 && !solveOffStep(m)) return false;
    values_deg_.resize(queries_.size());
    const double rest_deg = flexionDeg(sweep_.rest.pose.R);
    for (size_t k = 0; k < queries_.size(); ++k) {
        const Equilibrium& e = equilibriumOf(k);
        if (!e.solved) return false;
        const CurveQuery& q = queries_[k];
        if (q.angle == CurveAngle::Flexion) values_deg_[k] = q.sweep == 0 ? 0.0 : flexionDeg(e.pose.R) - rest_deg;
        else values_deg_[k] = angleDeg(q.angle, e.pose);
    }
    return true;
}

bool TwoBodyCurveModel::jacobian(Eigen::MatrixXd& J, bool& rest_by_rule) {
    const int np = static_cast<int>(parameters_.size());
    J.setZero(static_cast<Eigen::Index>(queries_.size()), np);
    const MotionMap& H = system_.motionMap();
    // Each angle's sensitivity at the rest, a row per angle.
    Eigen::MatrixXd rest_grad(kAngles, np);
    const JointForces& forces = system_.forces();
    rest_by_rule = sweep_.zone.exists || unloadedPose(forces, sweep_.rest.pose, base_.solver.tolerance);
    if (rest_by_rule) {
        if (!restRuleGradient(rest_grad)) return false;
    } else {
        const Eigen::MatrixXd du = poseSensitivity(sweep_.rest.pose, 0.0);
        for (int a = 0; a < kAngles; ++a) {
            const Eigen::RowVectorXd g =
                (angleGradient(static_cast<CurveAngle>(a), sweep_.rest.pose).transpose() * H) * kDegPerRad;
            const Eigen::RowVectorXd at_rest = g * du;
            rest_grad.row(a) = at_rest;
        }
    }
    std::vector<Eigen::MatrixXd> du(points_.sweep.size());  // per moment, when first needed
    for (size_t k = 0; k < queries_.size(); ++k) {
        const CurveQuery& q = queries_[k];
        const auto row = static_cast<Eigen::Index>(k);
        if (q.sweep == 0) {
            // Δθ ≡ 0 at the rest; another angle is the rest's own.
            if (q.angle != CurveAngle::Flexion) J.row(row) = rest_grad.row(indexOf(q.angle));
            continue;
        }
        const Equilibrium& e = equilibriumOf(k);
        Eigen::MatrixXd& d = du[points_.of_query[k]];
        if (d.size() == 0) d = poseSensitivity(e.pose, q.sweep);
        const Eigen::RowVectorXd g = (angleGradient(q.angle, e.pose).transpose() * H) * kDegPerRad;
        const Eigen::RowVectorXd at_pose = g * d;
        if (q.angle == CurveAngle::Flexion) J.row(row) = at_pose - rest_grad.row(indexOf(q.angle));
        else J.row(row) = at_pose;
    }
    return J.allFinite();
}

// du/dp of the equilibrium at `pose` under sweep moment M: K⁻¹ ∂Q/∂p.
Eigen::MatrixXd TwoBodyCurveModel::poseSensitivity(const Pose& pose, double M) {
    const GeneralizedLoads loads(system_.forces(), system_.motionMap());
    GeneralizedState at;
    loads.at(pose, M, at, true);
    const MotionMap& H = system_.motionMap();
    const int np = static_cast<int>(parameters_.size());
    GenMatrix dQ(loads.dofs(), np);
    for (int k = 0; k < np; ++k) dQ.col(k) = H.transpose() * wrenchDerivative(pose, k);
    const Eigen::FullPivLU<GenMatrix> lu(at.K);
    return lu.solve(Eigen::MatrixXd(dQ));
}

// ∂wrench/∂p_k at `pose`: ligament i's wrench is [r × f; f], f = −T u.
Vector6 TwoBodyCurveModel::wrenchDerivative(const Pose& pose, int k) {
    const FitParameter& p = parameters_[k];
    const CentralElement& e = system_.forces().ligament(p.ligament);
    const Eigen::Vector3d r = pose.R * e.on_moving_mm;
    const Eigen::Vector3d d = r + pose.p_mm - e.on_fixed_mm;
    const double l = d.norm();
    // Slack lengths need the law's stiffness; the law parameters difference the law.
    const double dT =
        fitted_.tensionDerivative(static_cast<size_t>(k), l, e.slack_mm, p.isSlack() ? e.at(l).stiffness_N_mm : 0.0);
    Vector6 w = Vector6::Zero();
    if (dT == 0 || !(l > 0)) return w;
    const Eigen::Vector3d df = -dT * (d / l);
    w.head<3>() = r.cross(df);
    w.tail<3>() = df;
    return w;
}

// The unloaded rest's angles by the rest rule, differenced in each parameter.
bool TwoBodyCurveModel::restRuleGradient(Eigen::MatrixXd& g) {
    // Where the rest is the start pose with every ligament strictly slack there, the
    // start stays in the zone for every nearby p, and the rule keeps it: dq/dp = 0
    // (the contacts' limits do not depend on the parameters). The usual case, and free.
    if (restIsStartInside()) {
        g.setZero();
        return true;
    }
    ++rule_differences_;
    StaticsSolver solver(system_, base_.solver);
    const std::vector<double> x = fitted_.values();
    bool ok = true;
    for (size_t k = 0; k < parameters_.size() && ok; ++k) {
        const double h = kRelativeStep * std::max(std::abs(x[k]), 1e-3);
        double angle[2][kAngles] = {};
        for (int s = 0; s < 2 && ok; ++s) {
            std::vector<double> xs = x;
            xs[k] += s == 0 ? h : -h;
            apply(xs);
            const RestLocation rest = solveRest(solver, Pose{});
            ok = rest.equilibrium.solved;
            for (int a = 0; a < kAngles; ++a) angle[s][a] = angleDeg(static_cast<CurveAngle>(a), rest.equilibrium.pose);
        }
        for (int a = 0; a < kAngles; ++a) g(a, static_cast<Eigen::Index>(k)) = (angle[0][a] - angle[1][a]) / (2 * h);
    }
    apply(x);
    return ok;
}

bool TwoBodyCurveModel::restIsStartInside() const {
    const Pose start{};
    const Pose& rest = sweep_.rest.pose;
    if ((rest.R - start.R).cwiseAbs().maxCoeff() > 1e-12 || (rest.p_mm - start.p_mm).cwiseAbs().maxCoeff() > 1e-12)
        return false;
    const JointForces& forces = system_.forces();
    for (int i = 0; i < forces.ligamentCount(); ++i)
        if (!(forces.ligament(i).distance(start) < forces.ligament(i).slack_mm)) return false;
    return true;
}

}  // namespace ankle
