#include "model/multibody_statics.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <utility>

#include "model/continuation.h"
#include "model/newton_control.h"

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
    TreeNewton(const MultibodySystem& system, double sweep) : system_(system), sweep_(sweep) {}

    void start(const Eigen::VectorXd& q0) {
        q_ = q0;
        evaluate(q_, at_);
    }
    const Eigen::VectorXd& q() const { return q_; }
    const Evaluation& at() const { return at_; }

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
    void evaluate(const Eigen::VectorXd& q, Evaluation& out) const {
        system_.configure(q, out.c);
        system_.freeLoads(out.c, sweep_, out.Q, out.K, true);
    }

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
        du_ = lu_.solve(at_.Q);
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
            return Eigen::VectorXd(lu_.solve(b));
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
            du_ = lu_.solve(at_.Q);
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
    double sweep_;
    Eigen::VectorXd q_, trial_q_;
    Evaluation at_, trial_;
    Eigen::VectorXd du_, D_, D2_, KtQ_;
    Eigen::MatrixXd A_, KtK_;
    Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

// Unstable where the stiffness's symmetric part has a clearly negative eigenvalue.
void judgeStability(const Eigen::MatrixXd& K, TreeEquilibrium& e) {
    if (K.size() == 0 || !K.allFinite()) return;
    const Eigen::MatrixXd S = 0.5 * (K + K.transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S, Eigen::EigenvaluesOnly);
    e.min_eigenvalue = eig.eigenvalues().minCoeff();
    const double max = eig.eigenvalues().maxCoeff();
    if (e.solved && e.min_eigenvalue < -StaticsSolver::kNearSingular * std::abs(max)) {
        e.solved = false;
        e.reason = FailureReason::Unstable;
    }
}

}  // namespace

TreeEquilibrium solveTree(const MultibodySystem& system, const Eigen::VectorXd& q0, double sweep,
                          const SolverSettings& settings, int max_iterations) {
    TreeEquilibrium e;
    TreeNewton newton(system, sweep);
    newton.start(q0);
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
    judgeStability(newton.at().K, e);
    return e;
}

namespace {

// From a solved point (q, s0) to s1, halving the step on failure.
TreeEquilibrium step(const MultibodySystem& system, const SolverSettings& settings, const Eigen::VectorXd& from,
                     double s0, double s1, int& subdivisions) {
    const auto solve = [&](const Eigen::VectorXd& start, double, double to) {
        return solveTree(system, start, to, settings, settings.max_newton_iterations);
    };
    const auto qOf = [](const TreeEquilibrium& e) { return e.q; };
    return halvingStep<TreeEquilibrium>(solve, qOf, from, s0, s1, 0, settings.max_subdivisions, subdivisions);
}

}  // namespace

TreeSweep solveTreeSweep(const MultibodySystem& system, const Load& load, const SolverSettings& settings) {
    return solveTreeSweep(system, load, settings, system.start());
}

TreeSweep solveTreeSweep(const MultibodySystem& system, const Load& load, const SolverSettings& settings,
                         const Eigen::VectorXd& start) {
    TreeSweep out;
    // The rest may start where nothing is loaded yet: a larger budget than a load step's.
    // Where the reference itself is an equilibrium (strain-free, nothing loaded) it is the
    // rest, taken before any step: defined by the model, not by the solver's path, and the
    // two-body path's rest wherever its neutral zone is a point (the planar ankle's is).
    out.rest = solveTree(system, start, 0.0, settings, 10 * settings.max_newton_iterations);
    out.points.resize(load.steps);
    for (int i = 0; i < load.steps; ++i) out.points[i].sweep = load.sweepAt(i);
    if (!out.rest.solved) {
        failForTheRest(out.points);
        for (TreeSweepPoint& p : out.points) p.equilibrium.q = out.rest.q;
        return out;
    }
    continueFromRest(
        out.points, out.rest, [](const TreeSweepPoint& p) { return p.sweep; }, [&](int) { return out.rest.q; },
        [&](const Eigen::VectorXd& from, double s0, double s1, int& subdivisions) {
            return step(system, settings, from, s0, s1, subdivisions);
        },
        [](const TreeEquilibrium& e) { return e.q; });
    return out;
}

}  // namespace ankle
