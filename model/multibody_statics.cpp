#include "model/multibody_statics.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

#include "description/response_quantity.h"
#include "model/continuation.h"
#include "model/newton_control.h"
#include "model/small_linear_algebra.h"
#include "model/stiffness_certificate.h"
#include "model/tree_rest.h"

namespace ankle {

bool TreeSweep::complete() const { return restAndPointsSolved(*this); }

namespace {

double residualNorm(const Eigen::VectorXd& Q) { return Q.cwiseAbs().sum(); }

struct Evaluation {
    Configuration c;
    Eigen::VectorXd Q;
    Eigen::MatrixXd K;
};

// Newton's method on the free coordinates at one sweep value, with the damped steps it
// falls back on; the workspaces are kept from one solve to the next.
class TreeNewton {
public:
    explicit TreeNewton(const MultibodySystem& system) : system_(system) {}

    // Begins at q0 under the sweep's value.
    void start(const Eigen::VectorXd& q0, double sweep) {
        sweep_ = sweep;
        q_ = q0;
        evaluate(q_, at_);
    }
    // Begins at an evaluation made under the sweep's value (taken from `at`).
    void start(Evaluation& at, double sweep) {
        sweep_ = sweep;
        std::swap(at_, at);
        q_ = at_.c.q;
    }
    const Eigen::VectorXd& q() const { return q_; }
    const Evaluation& at() const { return at_; }
    // Hands the current evaluation over to `out` (this one is then spent until the next start).
    void release(Evaluation& out) { std::swap(at_, out); }

    // Q and K at q under the sweep's value.
    void evaluate(const Eigen::VectorXd& q, Evaluation& out) const {
        system_.configure(q, out.c);
        system_.freeLoads(out.c, sweep_, out.Q, out.K, true);
    }

    // One step that lowers ½|Q|²: Newton's with a line search, else damped on the normal
    // equations, else the compliance step; mu carries the damping between steps.
    bool step(double& mu) {
        const double m0 = 0.5 * at_.Q.squaredNorm();
        if (mu == 0) {
            if (newtonStep(m0)) return true;
            mu = 1e-3;
        }
        if (normalEquationsStep(m0, mu)) {
            mu = mu < 1e-6 ? 0 : mu / 10;
            return true;
        }
        if (complianceStep(m0)) {
            mu = 0;
            return true;
        }
        return false;
    }

private:
    // Takes the step t·du where it brings ½|Q|² below the bound.
    bool lowers(double t, const Eigen::VectorXd& du, double bound) {
        trial_q_ = q_;
        const std::vector<int>& free = system_.freeCoordinates();
        for (std::size_t i = 0; i < free.size(); ++i) trial_q_[free[i]] += t * du[static_cast<Eigen::Index>(i)];
        evaluate(trial_q_, trial_);
        if (!trial_.Q.allFinite() || 0.5 * trial_.Q.squaredNorm() >= bound) return false;
        q_ = trial_.c.q;
        std::swap(at_, trial_);
        return true;
    }

    // K du = Q, backtracking on ½|Q|².
    bool newtonStep(double m0) {
        lu_.compute(at_.K);
        lu_.solve(at_.Q, du_);
        for (double t = 1; t > 1e-4 && du_.allFinite(); t *= 0.5)
            if (lowers(t, du_, (1 - 1e-4 * t) * m0)) return true;
        return false;
    }

    // Damped on the normal equations, (KᵀK + μD²) du = KᵀQ, which descend on ½|Q|² for μ
    // large enough.
    bool normalEquationsStep(double m0, double& mu) {
        dampingScale();
        KtK_.noalias() = at_.K.transpose() * at_.K;
        KtQ_.noalias() = at_.K.transpose() * at_.Q;
        D2_ = D_.cwiseAbs2();
        const auto solve = [&](const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
            lu_.compute(A);
            Eigen::VectorXd x;
            lu_.solve(b, x);
            return x;
        };
        return raiseDampingUntilTaken(KtK_, KtQ_, D2_, mu, solve,
                                      [&](const Eigen::VectorXd& du) { return lowers(1, du, m0); });
    }

    // Where the stiffness vanishes (every ligament slack, no contact: the strain-free
    // reference is such a pose) neither Newton nor the normal equations move, since
    // KᵀQ = 0. The compliance step (K + λD) du = Q does: along the load, scaled by the
    // floored stiffness, lengthened by halving λ until the residual first drops, that is,
    // at the shortest such step, where the elements start to carry it. Newton then goes on
    // from there; the equilibrium it reaches is the loaded one, unique where the stiffness
    // is positive definite, so the path does not define it.
    bool complianceStep(double m0) {
        dampingScale();
        for (double lambda = 1e6; lambda > 1e-6; lambda *= 0.5) {
            A_ = at_.K;
            A_.diagonal() += lambda * D_;
            lu_.compute(A_);
            lu_.solve(at_.Q, du_);
            if (!du_.allFinite()) continue;
            if (lowers(1, du_, m0)) return true;
        }
        return false;
    }

    // Levenberg–Marquardt's scale: the stiffness's diagonal, floored per kind of coordinate
    // so that a configuration where nothing is loaded yet still gets a sensible step.
    void dampingScale() {
        const Eigen::MatrixXd& K = at_.K;
        D_.resize(K.rows());
        const std::vector<int>& free = system_.freeCoordinates();
        for (Eigen::Index i = 0; i < K.rows(); ++i) {
            const bool rotation = system_.kinematics().mobilities()[free[static_cast<std::size_t>(i)]].rotation;
            D_[i] = std::max(std::abs(K(i, i)), rotation ? 1e3 : 1.0);  // N·mm/rad, N/mm: a soft ligament's order
        }
    }

    const MultibodySystem& system_;
    double sweep_ = 0;
    Eigen::VectorXd q_, trial_q_;
    Evaluation at_, trial_;
    Eigen::VectorXd du_, D_, D2_, KtQ_;
    Eigen::MatrixXd A_, KtK_;
    SmallPartialPivLu lu_;  // with Eigen's bits
};

}  // namespace

void judgeStability(const Eigen::MatrixXd& K, TreeEquilibrium& e, EigenvalueReport eigenvalues) {
    if (K.size() == 0 || !K.allFinite()) return;
    // Workspaces kept from one point to the next: the same sizes, so nothing is allocated.
    thread_local Eigen::MatrixXd S;
    thread_local Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig;
    S.noalias() = 0.5 * (K + K.transpose());
    if (eigenvalues == EigenvalueReport::WhenUndecided && certainlyWellConditioned(S)) {
        e.min_eigenvalue = std::numeric_limits<double>::quiet_NaN();
        return;
    }
    eig.compute(S, Eigen::EigenvaluesOnly);
    e.min_eigenvalue = eig.eigenvalues().minCoeff();
    const double max = eig.eigenvalues().maxCoeff();
    if (e.solved && e.min_eigenvalue < -StaticsSolver::kNearSingular * std::abs(max)) {
        e.solved = false;
        e.reason = FailureReason::Unstable;
    }
}

namespace {

// Newton's iteration from where `newton` started, to the tolerance or the budget.
TreeEquilibrium iterate(TreeNewton& newton, const SolverSettings& settings, int max_iterations,
                        EigenvalueReport eigenvalues = EigenvalueReport::Always) {
    TreeEquilibrium e;
    double mu = 0;  // 0: Newton; > 0: damped
    for (int it = 0;; ++it) {
        const Evaluation& at = newton.at();
        if (iterationEnds(at.Q, at.K, residualNorm(at.Q), settings.tolerance, it, max_iterations, e)) break;
        if (!newton.step(mu)) {
            noStepLowersTheResidual(e);
            break;
        }
    }
    e.q = newton.q();
    e.residual = residualNorm(newton.at().Q);
    judgeStability(newton.at().K, e, eigenvalues);
    return e;
}

bool sameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return a.size() == b.size() &&
           std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

// The sweep's load steps, each from a solved point (q, s0) to s1, halved on failure; one
// workspace for all of them, and the last solved point's evaluation kept for the next
// step's predictor.
class TreeContinuation {
public:
    TreeContinuation(const MultibodySystem& system, const SolverSettings& settings, EigenvalueReport eigenvalues)
        : system_(system), settings_(settings), eigenvalues_(eigenvalues), newton_(system) {}

    TreeEquilibrium step(const Eigen::VectorXd& from, double s0, double s1, int& subdivisions) {
        const auto solve = [&](const Eigen::VectorXd& start, double a, double b) { return solveFrom(start, a, b); };
        const auto qOf = [](const TreeEquilibrium& e) { return e.q; };
        return halvingStep<TreeEquilibrium>(solve, qOf, from, s0, s1, 0, settings_.max_subdivisions, subdivisions);
    }

private:
    TreeEquilibrium solveFrom(const Eigen::VectorXd& from, double s0, double s1) {
        bool predicted = startPredicted(from, s0, s1);
        TreeEquilibrium e = iterate(newton_, settings_, settings_.max_newton_iterations, eigenvalues_);
        // Where Newton fails from the prediction, the solved point itself is the start tried
        // before the step is halved: a prediction loses no step that start reaches.
        if (!e.solved && predicted) {
            const int spent = e.iterations;
            newton_.start(from, s1);
            e = iterate(newton_, settings_, settings_.max_newton_iterations, eigenvalues_);
            e.iterations += spent;
            predicted = false;
        }
        // Newton can cycle where a law has a kink (a ligament at its slack length, whose
        // stiffness jumps from zero), and fail from both starts. Where the loads have a
        // potential its minimisation goes downhill from the solved point instead, and is
        // taken only at a stable equilibrium.
        if (!e.solved && system_.forces().loadsHavePotential()) {
            TreeEquilibrium least =
                minimiseTreeEnergy(system_, from, settings_, 10 * settings_.max_newton_iterations, s1);
            if (least.solved) {
                least.iterations += e.iterations;
                e = std::move(least);
                newton_.start(e.q, s1);  // the evaluation the next step's predictor starts from
                predicted = false;
            }
        }
        if (e.solved) {
            newton_.release(kept_.at);
            kept_.sweep = s1;
            kept_.valid = true;
            std::swap(kept_.origin_tangent, tangent_);
            kept_.origin_q = from;
            kept_.origin_sweep = s0;
            kept_.has_origin = predicted;
        }
        return e;
    }

    // Newton's start at s1, predicted from the solved point (from, s0): the Newton step
    // there with s0's stiffness, plus the step along the tangent dq/ds = K⁻¹ ∂Q/∂s, or,
    // where the point before it was reached from its prediction too, along the cubic
    // through both points with both tangents. No evaluation at s1 is needed for it: Q is
    // linear in the sweep. Taken only where it lowers the residual below Q(from, s1)'s,
    // since near a slack rest K is positive but tiny and its step shoots far off. The
    // equilibrium Newton reaches is the model's either way; from nearer it, in fewer
    // iterations. Whether the prediction was taken.
    bool startPredicted(const Eigen::VectorXd& from, double s0, double s1) {
        if (!(kept_.valid && kept_.sweep == s0 && sameBits(kept_.at.c.q, from))) {
            newton_.start(from, s0);
            newton_.release(kept_.at);
            kept_.sweep = s0;
            kept_.valid = true;
            kept_.has_origin = false;
        }
        const Evaluation& at = kept_.at;
        const double h = s1 - s0;
        system_.freeSweepDerivative(at.c, dQ_);
        Q1_ = at.Q + h * dQ_;
        if (at.K.allFinite()) {
            lu_.compute(at.K);
            lu_.solve(dQ_, tangent_);
            lu_.solve(at.Q, du_);
            du_ += h * tangent_;
            if (kept_.has_origin) {
                // The cubic through both points with both tangents (Hermite), extrapolated.
                const double d = s0 - kept_.origin_sweep, t = 1 + h / d;
                const double h00 = (2 * t - 3) * t * t + 1, h10 = ((t - 2) * t + 1) * t;
                const double h01 = (3 - 2 * t) * t * t, h11 = (t - 1) * t * t;
                const std::vector<int>& free = system_.freeCoordinates();
                for (std::size_t i = 0; i < free.size(); ++i) {
                    const Eigen::Index k = static_cast<Eigen::Index>(i);
                    const double q0 = from[free[i]], qo = kept_.origin_q[free[i]];
                    du_[k] += h00 * qo + h10 * d * kept_.origin_tangent[k] + (h01 - 1) * q0 + h11 * d * tangent_[k] -
                              h * tangent_[k];
                }
            }
            if (du_.allFinite()) {
                predicted_q_ = from;
                const std::vector<int>& free = system_.freeCoordinates();
                for (std::size_t i = 0; i < free.size(); ++i)
                    predicted_q_[free[i]] += du_[static_cast<Eigen::Index>(i)];
                newton_.start(predicted_q_, s1);
                if (newton_.at().Q.allFinite() && residualNorm(newton_.at().Q) < residualNorm(Q1_)) return true;
            }
        }
        newton_.start(from, s1);
        return false;
    }

    // Where the last solve ended, and the tangent at the point it started from.
    struct Kept {
        Evaluation at;
        double sweep = 0;
        bool valid = false;
        Eigen::VectorXd origin_tangent, origin_q;
        double origin_sweep = 0;
        bool has_origin = false;  // its prediction was taken
    };

    const MultibodySystem& system_;
    const SolverSettings& settings_;
    EigenvalueReport eigenvalues_;
    TreeNewton newton_;
    Kept kept_;
    Eigen::VectorXd dQ_, Q1_, tangent_, du_, predicted_q_;
    SmallPartialPivLu lu_;  // with Eigen's bits
};

}  // namespace

TreeEquilibrium solveTree(const MultibodySystem& system, const Eigen::VectorXd& q0, double sweep,
                          const SolverSettings& settings, int max_iterations) {
    TreeNewton newton(system);
    newton.start(q0, sweep);
    return iterate(newton, settings, max_iterations);
}

TreeSweep solveTreeSweep(const MultibodySystem& system, const Load& load, const SolverSettings& settings) {
    return solveTreeSweep(system, load, settings, system.start());
}

TreeSweep solveTreeSweep(const MultibodySystem& system, const Load& load, const SolverSettings& settings,
                         const Eigen::VectorXd& start, EigenvalueReport eigenvalues) {
    TreeSweep out;
    // The rest by the rest rule where nothing is loaded, else the unique equilibrium
    // (model/tree_rest.h): defined by the model and its reference, not by a solver's path;
    // Newton starts from `start` (a rest-strain solve's rest, where there is one).
    TreeRest rest = solveTreeRest(system, settings, system.start(), start);
    out.rest = std::move(rest.equilibrium);
    out.zone = std::move(rest.zone);
    out.points.resize(load.steps);
    for (int i = 0; i < load.steps; ++i) out.points[i].sweep = load.sweepAt(i);
    if (!out.rest.solved) {
        failForTheRest(out.points);
        for (TreeSweepPoint& p : out.points) p.equilibrium.q = out.rest.q;
        return out;
    }
    // A load of either sign, however small, carries the loaded body to the end of the
    // neutral zone in its direction (the rest where there is none): each chain starts there.
    const TreeResponseRange& ends = out.zone.response;
    const bool up_is_hi = generalResponse(load).risesWithLoad(load);
    TreeContinuation continuation(system, settings, eigenvalues);
    continueFromRest(
        out.points, out.rest, [](const TreeSweepPoint& p) { return p.sweep; },
        [&](int dir) { return (dir > 0) == up_is_hi ? ends.hi_q : ends.lo_q; },
        [&](const Eigen::VectorXd& from, double s0, double s1, int& subdivisions) {
            return continuation.step(from, s0, s1, subdivisions);
        },
        [](const TreeEquilibrium& e) { return e.q; });
    neutralWhereUnbounded(out.points, out.zone.bounded);
    return out;
}

}  // namespace ankle
