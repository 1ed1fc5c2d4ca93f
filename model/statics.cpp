#include "model/statics.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

#include "model/energy_goal.h"
#include "model/ipopt_statics.h"
#include "model/newton_control.h"
#include "model/small_linear_algebra.h"
#include "model/stiffness_certificate.h"

namespace ankle {

const char* pathName(SolverPath path) {
    switch (path) {
        case SolverPath::Newton: return "newton";
        case SolverPath::Assembler: return "assembler";
        case SolverPath::Ipopt: return "ipopt";
        case SolverPath::None: break;
    }
    return "none";
}

const char* reasonName(FailureReason reason) {
    switch (reason) {
        case FailureReason::NoConvergence: return "no_convergence";
        case FailureReason::Dislocation: return "dislocation";
        case FailureReason::Unstable: return "unstable";
        case FailureReason::Neutral: return "neutral";
        case FailureReason::NonFinite: return "non_finite";
        case FailureReason::None: break;
    }
    return "none";
}

StaticsSolver::StaticsSolver(AnkleSystem& system, const SolverSettings& settings, EigenvalueReport eigenvalues)
    : system_(system), loads_(system.forces(), system.motionMap()), settings_(settings), eigenvalues_(eigenvalues) {}

namespace {

double merit(const GenVector& Q) { return 0.5 * Q.squaredNorm(); }

// Levenberg–Marquardt scaling: the stiffness's diagonal, floored per kind of mobility so
// that a point where nothing is loaded yet (zero stiffness) still gets a sensible step.
GenVector dampingScale(const GenMatrix& K, const MotionMap& H) {
    GenVector D(K.rows());
    for (int i = 0; i < K.rows(); ++i) {
        const bool rotation = H.col(i).head<3>().squaredNorm() > 0;
        const double floor = rotation ? 1e3 : 1.0;  // N·mm/rad, N/mm: a soft ligament's order
        D[i] = std::max(std::abs(K(i, i)), floor);
    }
    return D;
}

// The smallest and largest eigenvalue of a symmetric matrix; fixed-size for the planar
// joint's 3 × 3, which is on every point's path.
Eigen::Vector2d eigenvalueRange(const GenMatrix& S) {
    if (S.rows() == 3) {
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(Eigen::Matrix3d(S), Eigen::EigenvaluesOnly);
        return {eig.eigenvalues().minCoeff(), eig.eigenvalues().maxCoeff()};
    }
    const Eigen::SelfAdjointEigenSolver<GenMatrix> eig(S, Eigen::EigenvaluesOnly);
    return {eig.eigenvalues().minCoeff(), eig.eigenvalues().maxCoeff()};
}

// Whether the Cholesky factorisation of K's symmetric part succeeds, and K⁻¹Q by LU with
// partial pivoting: a planar joint's 3 × 3 written out (model/small_linear_algebra.h,
// the same bits as Eigen's), other joints through Eigen.
bool symmetricPartPositiveDefinite(const GenMatrix& K) {
    if (K.rows() == 3) return symmetricPartCholeskySucceeds3(K);
    return Eigen::LLT<GenMatrix>(0.5 * (K + K.transpose())).info() == Eigen::Success;
}

GenVector luSolve(const GenMatrix& A, const GenVector& b) {
    if (A.rows() == 3) return partialPivLuSolve3(A, b);
    return Eigen::PartialPivLU<GenMatrix>(A).solve(b);
}

bool sameBits(const Pose& a, const Pose& b) {
    return std::memcmp(a.R.data(), b.R.data(), sizeof(double) * 9) == 0 &&
           std::memcmp(a.p_mm.data(), b.p_mm.data(), sizeof(double) * 3) == 0;
}

}  // namespace

bool StaticsSolver::findKept(const Pose& pose, double M, GeneralizedState& out) const {
    const std::uint64_t generation = loads_.forces().generation();
    for (const KeptState& k : kept_)
        if (k.generation == generation && std::memcmp(&k.moment_Nm, &M, sizeof M) == 0 && sameBits(k.pose, pose)) {
            out = k.state;
            return true;
        }
    return false;
}

void StaticsSolver::keep(int slot, const Pose& pose, double M, const GeneralizedState& state) const {
    KeptState& k = kept_[slot];
    k.generation = loads_.forces().generation();
    k.moment_Nm = M;
    k.pose = pose;
    k.state = state;
}

void StaticsSolver::stateAt(const Pose& pose, double M, GeneralizedState& out) const {
    if (findKept(pose, M, out)) return;
    loads_.at(pose, M, out, true);
    keep(1, pose, M, out);
}

namespace {

// newton()'s iterate: the pose, its evaluation, and a trial's.
struct NewtonIterate {
    const GeneralizedLoads& loads;
    double M;
    Pose pose;
    GeneralizedState at, trial;

    // Takes the step du where it brings ½|Q|² below the bound.
    bool take(const GenVector& du, double bound) {
        const Pose p = loads.displaced(pose, du);
        loads.at(p, M, trial, true);
        if (!trial.Q.allFinite() || !(merit(trial.Q) < bound)) return false;
        pose = p;
        std::swap(at, trial);
        return true;
    }
};

// Newton: K du = Q where K's symmetric part is positive definite, with a backtracking
// line search on ½|Q|².
bool newtonStep(NewtonIterate& x, double m0) {
    if (!symmetricPartPositiveDefinite(x.at.K)) return false;
    const GenVector du = luSolve(x.at.K, x.at.Q);
    for (double t = 1; t > 1e-4 && du.allFinite(); t *= 0.5)
        if (x.take(t * du, (1 - 1e-4 * t) * m0)) return true;
    return false;
}

// The damping of newton()'s steps: μ for (K + μD) du = Q (0: plain Newton), and ν for
// Levenberg–Marquardt on the normal equations once those are taken.
struct Damping {
    double mu = 0;
    bool normal = false;
    double nu = 0;
};

// One step of newton() that lowers ½|Q|², as the damping says, which it updates.
// normal_equations_allowed: whether it may turn to the normal equations.
bool newtonIteration(NewtonIterate& x, Damping& d, bool normal_equations_allowed) {
    const double m0 = merit(x.at.Q);
    const auto take = [&](const GenVector& du) { return x.take(du, m0); };
    const auto solve = [](const GenMatrix& A, const GenVector& b) { return luSolve(A, b); };
    bool accepted = false;
    if (d.mu == 0) {
        accepted = newtonStep(x, m0);
        if (!accepted) d.mu = 1e-3;
    }
    if (!accepted && !d.normal) {
        // Damped: (K + μ D) du = Q.
        accepted = raiseDampingUntilTaken(x.at.K, x.at.Q, dampingScale(x.at.K, x.loads.motionMap()), d.mu, solve, take);
        if (accepted) d.mu = d.mu < 1e-6 ? 0 : d.mu / 10;
        // Where K's symmetric part is indefinite, (K + μD)⁻¹Q need not descend on ½|Q|²
        // for any μ (the free joint's first step off a strain-free rest). Then
        // Levenberg–Marquardt on the normal equations, which descends for ν large enough;
        // only where the step above found none, so every point it solves keeps its bits.
        if (!accepted && normal_equations_allowed) d.normal = true, d.nu = 1e-3;
    }
    if (!accepted && d.normal) {
        // (KᵀK + ν D²) du = KᵀQ; back to Newton once ν is small.
        const GenVector D = dampingScale(x.at.K, x.loads.motionMap());
        accepted =
            raiseDampingUntilTaken(GenMatrix(x.at.K.transpose() * x.at.K), GenVector(x.at.K.transpose() * x.at.Q),
                                   GenVector(D.cwiseAbs2()), d.nu, solve, take);
        if (accepted) {
            d.nu /= 10;
            if (d.nu < 1e-6) d.normal = false, d.mu = 0;
        }
    }
    return accepted;
}

}  // namespace

Equilibrium StaticsSolver::newton(const Pose& start, double M, int max_iterations,
                                  NormalEquations normal_equations) const {
    Equilibrium e;
    e.path = SolverPath::Newton;
    NewtonIterate x{loads_, M, start, {}, {}};
    if (!findKept(x.pose, M, x.at)) loads_.at(x.pose, M, x.at, true);
    // The normal equations only under a load unless told: with none, the rest is the
    // energy's minimum by the rest rule (model/rest_location.h), and a root of Q that the
    // tolerance accepts on the edge of a neutral zone, or in a valley nearly as flat, is not it.
    const bool normal_equations_allowed =
        normal_equations == NormalEquations::AlsoWithNoLoad || !loads_.forces().externalWrench(M).isZero(0.0);
    Damping damping;
    for (int it = 0;; ++it) {
        const double residual = GeneralizedLoads::residualNorm(x.at.Q);
        if (iterationEnds(x.at.Q, x.at.K, residual, settings_.tolerance, it, max_iterations, e)) break;
        if (!newtonIteration(x, damping, normal_equations_allowed)) {
            noStepLowersTheResidual(e);
            break;
        }
    }
    e.pose = x.pose;
    keep(0, x.pose, M, x.at);
    return e;
}

Equilibrium StaticsSolver::assembler(const Pose& start, double M) {
    Equilibrium e;
    int iterations = 0;
    try {
        system_.setPose(start);
        SimTK::Assembler asmb(system_.system());
        asmb.setAccuracy(1e-12);
        asmb.adoptAssemblyGoal(
            new EnergyGoal(loads_, system_.movingBody(), M, system_.pose(), settings_.max_assembler_iterations), 1.0);
        asmb.assemble(system_.state());
        iterations = asmb.getNumGoalEvals();
        system_.system().realize(system_.state(), SimTK::Stage::Position);
        e = newton(system_.pose(), M, settings_.max_newton_iterations);
    } catch (const std::exception& ex) {
        e = newton(start, M, 0);
        e.solved = false;
        e.reason = FailureReason::NoConvergence;
        e.detail = std::string("Assembler: ") + ex.what();
    }
    e.iterations += iterations;
    e.path = SolverPath::Assembler;
    return e;
}

Equilibrium StaticsSolver::ipopt(const Pose& start, double M) {
    return ipopt(start, M, settings_.max_ipopt_iterations);
}

Equilibrium StaticsSolver::ipopt(const Pose& start, double M, int max_iterations) {
    // The energy is that of the load anchored at the start: when Newton steps do not
    // finish from its minimum, it is re-anchored there and minimised again.
    const int rounds = kIpoptRounds;
    Pose anchor = start;
    Equilibrium e;
    int iterations = 0;
    for (int round = 0; round < rounds; ++round) {
        const IpoptOutcome o = minimiseWithIpopt(loads_, anchor, M, max_iterations, 1e-12);
        e = newton(o.pose, M, settings_.max_newton_iterations);
        iterations += e.iterations + o.iterations;
        if (!e.solved && e.detail.empty()) e.detail = o.status;
        if (e.solved || !o.pose.p_mm.allFinite() || !o.pose.R.allFinite()) break;
        anchor = o.pose;
    }
    e.iterations = iterations;
    e.path = SolverPath::Ipopt;
    return e;
}

void StaticsSolver::finish(Equilibrium& e, double M) const {
    GeneralizedState at;
    if (!findKept(e.pose, M, at)) loads_.at(e.pose, M, at, true);
    e.Q = at.Q;
    e.residual = GeneralizedLoads::residualNorm(at.Q);
    if (!at.Q.allFinite() || !at.K.allFinite() || !e.pose.p_mm.allFinite()) {
        e.solved = false;
        e.reason = FailureReason::NonFinite;
        e.min_eigenvalue = e.max_eigenvalue = 0;
        e.well_conditioned = false;
        return;
    }
    const GenMatrix S = 0.5 * (at.K + at.K.transpose());
    if (eigenvalues_ == EigenvalueReport::WhenUndecided && certainlyWellConditioned(S)) {
        e.min_eigenvalue = e.max_eigenvalue = std::numeric_limits<double>::quiet_NaN();
        e.well_conditioned = true;
    } else {
        const Eigen::Vector2d range = eigenvalueRange(S);
        e.min_eigenvalue = range[0];
        e.max_eigenvalue = range[1];
        e.well_conditioned = e.min_eigenvalue > kNearSingular * std::abs(e.max_eigenvalue);
    }
    if (e.solved && e.residual >= settings_.tolerance) {
        e.solved = false;
        e.reason = FailureReason::NoConvergence;
    }
    if (e.solved && !e.well_conditioned && e.min_eigenvalue < -kNearSingular * std::abs(e.max_eigenvalue)) {
        e.solved = false;
        e.reason = FailureReason::Unstable;
    }
    if (!e.solved && e.reason == FailureReason::NoConvergence) {
        bool any_contact = false;
        for (const CentralElement& c : loads_.forces().elements())
            if (c.kind == ElementKind::Contact && c.at(c.distance(e.pose)).tension_N != 0) any_contact = true;
        if (!any_contact && system_.forces().elements().size() > static_cast<size_t>(system_.forces().ligamentCount()))
            e.reason = FailureReason::Dislocation;
    }
}

Equilibrium StaticsSolver::solve(const Pose& start, double M) {
    Equilibrium e = newton(start, M, settings_.max_newton_iterations);
    finish(e, M);
    int iterations = e.iterations;
    // A path that pushed the segment out of every contact shows why none can hold it.
    bool dislocated = e.reason == FailureReason::Dislocation;
    if (!e.solved) {
        e = assembler(start, M);
        finish(e, M);
        iterations += e.iterations;
        dislocated = dislocated || e.reason == FailureReason::Dislocation;
    }
    if (!e.solved || !e.well_conditioned) {
        // Confirming a solved but near-singular point needs few iterations; where Ipopt
        // cannot improve on it, its full budget would only be spent to land on it again.
        Equilibrium i =
            e.solved ? ipopt(e.pose, M, kConfirmIterations) : ipopt(start, M, settings_.max_ipopt_iterations);
        finish(i, M);
        iterations += i.iterations;
        dislocated = dislocated || i.reason == FailureReason::Dislocation;
        if (i.solved || !e.solved) e = i;
    }
    if (!e.solved && dislocated && e.reason == FailureReason::NoConvergence) e.reason = FailureReason::Dislocation;
    e.iterations = iterations;
    return e;
}

}  // namespace ankle
