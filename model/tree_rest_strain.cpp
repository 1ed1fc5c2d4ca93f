#include "model/tree_rest_strain.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "model/newton_control.h"
#include "model/rest_strain_iteration.h"

namespace ankle {
namespace {

constexpr double kRadPerDeg = M_PI / 180;

// G(q) over the free coordinates, and on request its Jacobian dG/du, with the rest-strain
// slack lengths set from q.
class TreeRestStrainResidual {
public:
    TreeRestStrainResidual(MultibodySystem& system, const std::vector<int>& which, const std::vector<double>& strain)
        : system_(system), which_(which), strain_(strain) {}

    void at(const Eigen::VectorXd& q, Eigen::VectorXd& g, Eigen::MatrixXd* J) {
        const MultibodyForces& forces = system_.forces();
        const std::vector<MultibodyElement>& elements = forces.elements();
        system_.configure(q, c_);
        for (std::size_t k = 0; k < which_.size(); ++k)
            system_.updForces().setSlackLength(which_[k], forces.measure(elements[which_[k]], c_) / (1 + strain_[k]));
        system_.freeLoads(c_, 0.0, g, K_, J != nullptr);
        if (!J) return;
        *J = -K_;
        // A ligament's generalized force is −T ∇l; with its slack length following the path
        // its tension moves by ∂T/∂l_s · ∇lᵀ/(1 + ε), and for a law of the strain l/l_s − 1,
        // ∂T/∂l_s = −(l/l_s) ∂T/∂l = −(1 + ε) E″: the term E″ ∇l ∇lᵀ, the material stiffness
        // K holds, comes back out.
        const std::vector<int>& free = system_.freeCoordinates();
        for (int i : which_) {
            const MultibodyElement& e = elements[i];
            const double stiffness_N_mm = e.at(forces.measure(e, c_)).stiffness_N_mm;
            if (stiffness_N_mm == 0) continue;
            forces.measureGradient(e, c_, grad_);
            free_grad_.resize(static_cast<Eigen::Index>(free.size()));
            for (std::size_t f = 0; f < free.size(); ++f) free_grad_[static_cast<Eigen::Index>(f)] = grad_[free[f]];
            J->noalias() += stiffness_N_mm * free_grad_ * free_grad_.transpose();
        }
    }

    const MultibodySystem& system() const { return system_; }

private:
    MultibodySystem& system_;
    const std::vector<int>& which_;
    const std::vector<double>& strain_;
    Configuration c_;
    Eigen::MatrixXd K_;
    Eigen::VectorXd grad_, free_grad_;
};

constexpr double kMaxRotationStep_rad = 0.05;  // ≈ 2.9° per step
constexpr double kMaxTranslationStep_mm = 0.5;
// Levenberg–Marquardt steps allowed per Newton step allowed: each makes less progress.
constexpr int kLevenbergStepsPerNewtonStep = 10;
constexpr double kMaxRestRotation_rad = M_PI / 2;
constexpr double kMaxRestTranslation_mm = 10;

bool isRotation(const MultibodySystem& system, int coordinate) {
    return system.kinematics().mobilities()[coordinate].rotation;
}

bool withinRestRange(const MultibodySystem& system, const Eigen::VectorXd& q) {
    for (int i : system.freeCoordinates())
        if (std::abs(q[i] - system.start()[i]) >
            (isRotation(system, i) ? kMaxRestRotation_rad : kMaxRestTranslation_mm))
            return false;
    return true;
}

// The factor (≤ 1) that bounds a step: the root the iteration follows from the reference,
// not a far one that a full step from a near-singular J can reach.
double stepScale(const MultibodySystem& system, const Eigen::VectorXd& du) {
    double scale = 1;
    const std::vector<int>& free = system.freeCoordinates();
    for (std::size_t f = 0; f < free.size(); ++f) {
        const double bound = isRotation(system, free[f]) ? kMaxRotationStep_rad : kMaxTranslationStep_mm;
        scale = std::min(scale, bound / std::max(std::abs(du[static_cast<Eigen::Index>(f)]), 1e-300));
    }
    return scale;
}

Eigen::VectorXd displaced(const MultibodySystem& system, const Eigen::VectorXd& q, const Eigen::VectorXd& du) {
    Eigen::VectorXd out = q;
    const std::vector<int>& free = system.freeCoordinates();
    for (std::size_t f = 0; f < free.size(); ++f) out[free[f]] += du[static_cast<Eigen::Index>(f)];
    return out;
}

double residualNorm(const Eigen::VectorXd& g) { return g.cwiseAbs().sum(); }

using Iterate = RestStrainIterate<Eigen::VectorXd, Eigen::VectorXd, Eigen::MatrixXd>;

template <class Step>
Iterate iterateFrom(TreeRestStrainResidual& G, const Eigen::VectorXd& start, int max_steps, double tolerance,
                    Step&& step) {
    return iterateRestStrainFrom<Iterate>(G, start, max_steps, tolerance, std::forward<Step>(step));
}

// Moves `it` to p if p is within the rest range and |G(p)|² < below.
bool moveIfBelow(TreeRestStrainResidual& G, Iterate& it, const Eigen::VectorXd& p, double below) {
    if (!withinRestRange(G.system(), p)) return false;
    Eigen::VectorXd g;
    Eigen::MatrixXd J;
    G.at(p, g, &J);
    if (!g.allFinite() || !(g.squaredNorm() < below)) return false;
    it.q = p;
    it.g = std::move(g);
    it.J = std::move(J);
    return true;
}

// Newton on G, bounded steps with a backtracking line search on |G|².
Iterate newtonFrom(TreeRestStrainResidual& G, const Eigen::VectorXd& start, int max_steps, double tolerance) {
    const MultibodySystem& system = G.system();
    return iterateFrom(G, start, max_steps, tolerance, [&](Iterate& it) {
        Eigen::VectorXd du = -it.J.fullPivLu().solve(it.g);
        du *= stepScale(system, du);
        const double g2 = it.g.squaredNorm();
        for (double t = 1; t > 1e-6 && du.allFinite(); t *= 0.5)
            if (moveIfBelow(G, it, displaced(system, it.q, t * du), (1 - 1e-4 * t) * g2)) return true;
        return false;
    });
}

// Levenberg–Marquardt on G: (JᵀJ + λ·diag(JᵀJ)) du = −JᵀG, bounded steps, λ raised until
// |G| drops; it descends where Newton's step does not (J near singular, or a local minimum
// of |G|² between the start and the root).
Iterate levenbergFrom(TreeRestStrainResidual& G, const Eigen::VectorXd& start, int max_steps, double tolerance) {
    const MultibodySystem& system = G.system();
    double lambda = 1e-3;
    return iterateFrom(G, start, max_steps, tolerance, [&](Iterate& it) {
        const Eigen::MatrixXd N = it.J.transpose() * it.J;
        const Eigen::VectorXd rhs = -(it.J.transpose() * it.g);
        const Eigen::VectorXd scale = N.diagonal().cwiseMax(1e-12 * N.diagonal().maxCoeff());
        const double g2 = it.g.squaredNorm();
        const auto solve = [](const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
            return Eigen::VectorXd(A.ldlt().solve(b));
        };
        const auto take = [&](const Eigen::VectorXd& du) {
            return moveIfBelow(G, it, displaced(system, it.q, stepScale(system, du) * du), g2);
        };
        if (!raiseDampingUntilTaken(N, rhs, scale, lambda, solve, take)) return false;
        lambda = std::max(lambda / 10, 1e-12);
        return true;
    });
}

// The rest rule's distance from the reference: the sum of squared displacements of the
// elements' points [mm²] (those on the fixed body add nothing).
double distanceFromReference(const MultibodySystem& system, const Configuration& reference, const Eigen::VectorXd& q) {
    Configuration c;
    system.configure(q, c);
    const MultibodyForces& forces = system.forces();
    double d = 0;
    for (const MultibodyElement& e : forces.elements())
        for (const BodyPoint& p : e.points) d += (forces.location(p, c) - forces.location(p, reference)).squaredNorm();
    return d;
}

// Why nothing holds the ligaments at q, residual g: model/rest_strain.h's contactCause,
// from each contact's generalized force per unit push, ±∇m (a socket's contact draws its
// centres together, a convex pair or a sphere on a plane pushes them apart).
RestStrainFailure physicalCause(const MultibodySystem& system, const Eigen::VectorXd& q, const Eigen::VectorXd& g) {
    Configuration c;
    system.configure(q, c);
    const MultibodyForces& forces = system.forces();
    const std::vector<int>& free = system.freeCoordinates();
    Eigen::VectorXd w = g;  // everything but the contacts
    std::vector<Eigen::VectorXd> push;
    Eigen::VectorXd grad;
    for (const MultibodyElement& e : forces.elements()) {
        if (e.kind != ElementKind::Contact) continue;
        forces.measureGradient(e, c, grad);
        Eigen::VectorXd free_grad(static_cast<Eigen::Index>(free.size()));
        for (std::size_t f = 0; f < free.size(); ++f) free_grad[static_cast<Eigen::Index>(f)] = grad[free[f]];
        w += e.at(forces.measure(e, c)).tension_N * free_grad;  // the contact's share, −T ∇m, taken off
        push.push_back(e.hertz.ball_in_socket ? Eigen::VectorXd(-free_grad) : free_grad);
    }
    Eigen::MatrixXd N(w.size(), static_cast<Eigen::Index>(push.size()));
    for (std::size_t k = 0; k < push.size(); ++k) N.col(static_cast<Eigen::Index>(k)) = push[k];
    return contactCause(w, N);
}

// The search's starts: the reference with one free coordinate moved, by these.
constexpr double kSearchRotations_deg[] = {-30, -20, -10, 10, 20, 30};
constexpr double kSearchTranslations_mm[] = {-3, -2, -1, 1, 2, 3};
constexpr std::size_t kSearchStarts = 8;

std::vector<Eigen::VectorXd> searchStarts(TreeRestStrainResidual& G) {
    const MultibodySystem& system = G.system();
    std::vector<std::pair<double, Eigen::VectorXd>> grid;
    Eigen::VectorXd g;
    for (int i : system.freeCoordinates())
        for (int k = 0; k < 6; ++k) {
            Eigen::VectorXd q = system.start();
            q[i] += isRotation(system, i) ? kRadPerDeg * kSearchRotations_deg[k] : kSearchTranslations_mm[k];
            G.at(q, g, nullptr);
            if (g.allFinite()) grid.emplace_back(g.squaredNorm(), std::move(q));
        }
    const std::size_t n = std::min(kSearchStarts, grid.size());
    std::partial_sort(grid.begin(), grid.begin() + static_cast<std::ptrdiff_t>(n), grid.end(),
                      [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Eigen::VectorXd> out;
    for (std::size_t k = 0; k < n; ++k) out.push_back(std::move(grid[k].second));
    return out;
}

}  // namespace

TreeRestStrainSolution solveTreeRestStrains(MultibodySystem& system) {
    const ModelDescription& model = system.description();
    std::vector<int> which;
    std::vector<double> strain;
    for (std::size_t i = 0; i < model.ligaments.size(); ++i) {
        if (model.ligaments[i].slack_kind != SlackKind::RestStrain) continue;
        which.push_back(static_cast<int>(i));
        strain.push_back(model.ligaments[i].slack_value);
    }
    return solveTreeRestStrains(system, which, strain, model.solver);
}

TreeRestStrainSolution solveTreeRestStrains(MultibodySystem& system, const std::vector<int>& which,
                                            const std::vector<double>& strain, const SolverSettings& solver) {
    TreeRestStrainResidual G(system, which, strain);
    TreeRestStrainSolution out;
    Iterate best = newtonFrom(G, system.start(), solver.max_newton_iterations, solver.tolerance);
    out.iterations = best.steps;
    if (!best.solved) {
        Configuration reference;
        system.configure(system.start(), reference);
        std::vector<Eigen::VectorXd> starts = searchStarts(G);
        starts.insert(starts.begin(), best.q);
        const int lm_steps = kLevenbergStepsPerNewtonStep * solver.max_newton_iterations;
        double nearest = std::numeric_limits<double>::infinity();
        for (const Eigen::VectorXd& start : starts) {
            Iterate it = levenbergFrom(G, start, lm_steps, solver.tolerance);
            out.iterations += it.steps;
            if (it.solved) {
                const double d = distanceFromReference(system, reference, it.q);
                if (!best.solved || d < nearest) nearest = d, best = std::move(it);
            } else if (!best.solved && it.g.allFinite() &&
                       (!best.g.allFinite() || it.g.squaredNorm() < best.g.squaredNorm())) {
                best = std::move(it);
            }
        }
    }
    out.solved = best.solved;
    out.q = best.q;
    Eigen::VectorXd g;
    G.at(out.q, g, nullptr);  // the slack lengths of the last configuration, left set
    out.residual = residualNorm(g);
    for (int i = 0; i < system.forces().ligamentCount(); ++i)
        out.slack_mm.push_back(system.forces().elements()[i].slack_mm);
    if (out.solved) return out;
    // The steps ran out (or numbers went non-finite): no convergence. Otherwise every
    // iteration stalled: why, where it came nearest a root.
    const bool converging = !g.allFinite() || best.out_of_steps;
    out.failure = converging ? RestStrainFailure::NoConvergence : physicalCause(system, out.q, g);
    out.detail = restStrainFailureDetail(out.failure, out.residual, out.iterations);
    return out;
}

}  // namespace ankle
