#include "model/calibration_tree_curve_model.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ankle {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;
// The relative step of the central differences of a singular rest.
constexpr double kRelativeStep = 1e-6;
// A stiffness whose reciprocal condition is below this is singular: a direction nothing holds.
constexpr double kSingularRcond = 1e-12;

}  // namespace

namespace {

// A tree model's queries are of its response.
std::vector<CurveQuery>& responseQueries(std::vector<CurveQuery>& queries, const MultibodySystem& system) {
    for (const CurveQuery& q : queries)
        if (q.angle != CurveAngle::Response)
            throw std::invalid_argument(std::string("a tree model's curve gives its response (") +
                                        system.responseColumn() + "), not " + curveColumn(q.angle));
    return queries;
}

}  // namespace

TreeCurveModel::TreeCurveModel(const ModelDescription& base, const std::vector<FitParameter>& parameters,
                               const std::vector<CurveQuery>& queries)
    : base_(base),
      parameters_(parameters),
      system_(base_),
      fitted_(base_, parameters_),
      queries_(queries),
      points_(responseQueries(queries_, system_), base_.load, base_.load.force_sweep ? "force" : "moment",
              base_.load.force_sweep ? "N" : "N*m") {
    off_step_.resize(points_.sweep.size());
}

double TreeCurveModel::startValue(const FitParameter& p) const { return fitted_.startValue(p); }

void TreeCurveModel::apply(const std::vector<double>& values) { fitted_.apply(values, system_.updForces()); }

const TreeEquilibrium& TreeCurveModel::equilibriumOf(size_t query) const {
    const size_t m = points_.of_query[query];
    return points_.steps[m] >= 0 ? sweep_.points[points_.steps[m]].equilibrium : off_step_[m];
}

// A sweep value between two load steps, by Newton from the solved step beside it: first
// the one farther from no load (loaded, where the stiffness is well defined), then the nearer.
bool TreeCurveModel::solveOffStep(size_t m) {
    const Load& load = base_.load;
    const double S = points_.sweep[m];
    int below = -1, above = -1;
    for (int i = 0; i < load.steps; ++i) {
        if (load.sweepAt(i) < S) below = i;
        if (load.sweepAt(i) > S && above < 0) above = i;
    }
    const int away = S > 0 ? above : below, toward = S > 0 ? below : above;
    for (const int i : {away, toward}) {
        if (i < 0 || !sweep_.points[i].equilibrium.solved) continue;
        off_step_[m] =
            solveTree(system_, sweep_.points[i].equilibrium.q, S, base_.solver, base_.solver.max_newton_iterations);
        if (off_step_[m].solved) return true;
    }
    return false;
}

bool TreeCurveModel::solve() {
    ++sweeps_;
    sweep_ = solveTreeSweep(system_, base_.load, base_.solver);
    if (!sweep_.rest.solved) return false;
    for (size_t m = 0; m < points_.sweep.size(); ++m)
        if (points_.sweep[m] != 0 && points_.steps[m] < 0 && !solveOffStep(m)) return false;
    Configuration rest, at;
    system_.configure(sweep_.rest.q, rest);
    const double rest_value = system_.response(rest);
    values_.resize(queries_.size());
    for (size_t k = 0; k < queries_.size(); ++k) {
        // The response is measured from the rest: 0 at no load by definition.
        if (queries_[k].sweep == 0) {
            values_[k] = 0;
            continue;
        }
        const TreeEquilibrium& e = equilibriumOf(k);
        if (!e.solved) return false;
        system_.configure(e.q, at);
        values_[k] = system_.response(at) - rest_value;
    }
    return true;
}

Eigen::RowVectorXd TreeCurveModel::responseGradient(const Configuration& c) const {
    const MultibodyForces& forces = system_.forces();
    const TreeKinematics& kin = system_.kinematics();
    const int body = forces.loadedBody();
    const std::vector<int>& path = kin.path(body);
    Eigen::VectorXd all = Eigen::VectorXd::Zero(kin.coordinateCount());
    if (forces.forceSweep()) {
        // The load point's displacement along the force: ∂x/∂q · axis.
        Matrix3X J = Matrix3X::Zero(3, kin.coordinateCount());
        kin.jacobian(c, body, c.bodies[body].toFixed(forces.loadPoint()), false, path, J);
        all = J.transpose() * forces.sweepAxis();
    } else {
        // The body's angle about the moment's axis, as MultibodySystem::response names it;
        // its rotation δω = Σ a_m δq_m over the rotations on its path.
        const Eigen::Vector3d& a = forces.sweepAxis();
        const CurveAngle angle = a.x() != 0   ? CurveAngle::Inversion
                                 : a.y() != 0 ? CurveAngle::InternalRotation
                                              : CurveAngle::Flexion;
        const Eigen::Vector3d g = angleGradient(angle, c.bodies[body]).head<3>();
        for (int m : path)
            if (kin.mobilities()[m].rotation) all[m] = kDegPerRad * g.dot(c.axis[m]);
    }
    const std::vector<int>& free = system_.freeCoordinates();
    Eigen::RowVectorXd out(static_cast<Eigen::Index>(free.size()));
    for (size_t i = 0; i < free.size(); ++i) out[static_cast<Eigen::Index>(i)] = all[free[i]];
    return out;
}

bool TreeCurveModel::freeSensitivity(const Configuration& c, double sweep, Eigen::MatrixXd& dq) const {
    Eigen::VectorXd Q;
    Eigen::MatrixXd K;
    system_.freeLoads(c, sweep, Q, K, true);
    const std::vector<int>& free = system_.freeCoordinates();
    const auto nf = static_cast<Eigen::Index>(free.size());
    const auto np = static_cast<Eigen::Index>(parameters_.size());
    // ∂Q/∂p: a ligament's Q is −T ∂l/∂q.
    Eigen::MatrixXd dQ = Eigen::MatrixXd::Zero(nf, np);
    const MultibodyForces& forces = system_.forces();
    Eigen::VectorXd grad;
    for (Eigen::Index k = 0; k < np; ++k) {
        const MultibodyElement& e = forces.elements()[parameters_[k].ligament];
        const double l = forces.measure(e, c);
        const double dT = fitted_.tensionDerivative(static_cast<size_t>(k), l, e.slack_mm, e.at(l).stiffness_N_mm);
        if (dT == 0) continue;
        forces.measureGradient(e, c, grad);
        for (Eigen::Index i = 0; i < nf; ++i) dQ(i, k) = -dT * grad[free[i]];
    }
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(K);
    if (!(lu.rcond() > kSingularRcond)) return false;
    dq = lu.solve(dQ);
    return dq.allFinite();
}

bool TreeCurveModel::restIsStartSlack() const {
    const Eigen::VectorXd& start = system_.start();
    if ((sweep_.rest.q - start).cwiseAbs().maxCoeff() > 1e-12) return false;
    Configuration c;
    system_.configure(start, c);
    const MultibodyForces& forces = system_.forces();
    for (int i = 0; i < forces.ligamentCount(); ++i) {
        const MultibodyElement& e = forces.elements()[i];
        if (!(forces.measure(e, c) < e.slack_mm)) return false;
    }
    return true;
}

// d rest response/dp: zero where the reference is the rest with every ligament strictly
// slack (it stays so for nearby p, and the contacts do not depend on p); by the IFT where
// K is regular; otherwise central differences of the rest solve.
bool TreeCurveModel::restGradient(Eigen::RowVectorXd& g, bool& by_rule) {
    const auto np = static_cast<Eigen::Index>(parameters_.size());
    g.setZero(np);
    by_rule = false;
    if (restIsStartSlack()) return true;
    Configuration rest;
    system_.configure(sweep_.rest.q, rest);
    Eigen::MatrixXd dq;
    if (freeSensitivity(rest, 0.0, dq)) {
        g = responseGradient(rest) * dq;
        return true;
    }
    by_rule = true;
    ++rule_differences_;
    // The rest as solveTreeSweep finds it, alone: the load without its steps.
    Load rest_only = base_.load;
    rest_only.steps = 0;
    const std::vector<double> x = fitted_.values();
    bool ok = true;
    for (Eigen::Index k = 0; k < np && ok; ++k) {
        const double h = kRelativeStep * std::max(std::abs(x[k]), 1e-3);
        double response[2] = {};
        for (int s = 0; s < 2 && ok; ++s) {
            std::vector<double> xs = x;
            xs[k] += s == 0 ? h : -h;
            apply(xs);
            const TreeSweep r = solveTreeSweep(system_, rest_only, base_.solver);
            ok = r.rest.solved;
            system_.configure(r.rest.q, rest);
            response[s] = system_.response(rest);
        }
        g[k] = (response[0] - response[1]) / (2 * h);
    }
    apply(x);
    return ok;
}

bool TreeCurveModel::jacobian(Eigen::MatrixXd& J, bool& rest_by_rule) {
    const auto np = static_cast<Eigen::Index>(parameters_.size());
    J.setZero(static_cast<Eigen::Index>(queries_.size()), np);
    Eigen::RowVectorXd rest_grad;
    if (!restGradient(rest_grad, rest_by_rule)) return false;
    std::vector<Eigen::RowVectorXd> rows(points_.sweep.size());  // per point, when first needed
    Configuration c;
    for (size_t k = 0; k < queries_.size(); ++k) {
        if (queries_[k].sweep == 0) continue;  // 0 by definition
        Eigen::RowVectorXd& row = rows[points_.of_query[k]];
        if (row.size() == 0) {
            system_.configure(equilibriumOf(k).q, c);
            Eigen::MatrixXd dq;
            if (!freeSensitivity(c, queries_[k].sweep, dq)) return false;
            row = responseGradient(c) * dq - rest_grad;
        }
        J.row(static_cast<Eigen::Index>(k)) = row;
    }
    return J.allFinite();
}

}  // namespace ankle
