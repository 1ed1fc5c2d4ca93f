#include "model/rest_strain.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "model/generalized_loads.h"
#include "model/rest_strain_iteration.h"

namespace ankle {
namespace {

// G(q), and on request its Jacobian dG/du, with the rest-strain slack lengths set from q.
class RestStrainResidual {
public:
    RestStrainResidual(AnkleSystem& system, const std::vector<int>& which, const std::vector<double>& strain)
        : forces_(system.updForces()), loads_(forces_, system.motionMap()), which_(which), strain_(strain) {}

    const GeneralizedLoads& loads() const { return loads_; }

    void at(const Pose& q, GenVector& g, GenMatrix* J) {
        for (size_t k = 0; k < which_.size(); ++k)
            forces_.setSlackLength(which_[k], forces_.ligament(which_[k]).distance(q) / (1 + strain_[k]));
        loads_.at(q, 0.0, state_, J != nullptr);
        g = state_.Q;
        if (!J) return;
        *J = -state_.K;
        // Each ligament's wrench is −T [r × u; u], T its tension; with its slack length
        // following q its tension moves by ∂T/∂l_s · (dl/du)/(1 + ε), dl/du = Hᵀ[r × u; u].
        // For a law of the strain l/l_s − 1, ∂T/∂l_s = −(l/l_s) ∂T/∂l.
        const MotionMap& H = loads_.motionMap();
        for (size_t k = 0; k < which_.size(); ++k) {
            const CentralElement& e = forces_.ligament(which_[k]);
            const Eigen::Vector3d r = q.R * e.on_moving_mm;
            const Eigen::Vector3d d = r + q.p_mm - e.on_fixed_mm;
            const double l = d.norm();
            const LawValue v = e.at(l);
            if (v.stiffness_N_mm == 0) continue;
            const Eigen::Vector3d u = d / l;
            Vector6 g6;
            g6 << r.cross(u), u;
            const GenVector dl_du = H.transpose() * g6;
            const double dT_dslack = -(l / e.slack_mm) * v.stiffness_N_mm;
            J->noalias() -= (dT_dslack / (1 + strain_[k])) * dl_du * dl_du.transpose();
        }
    }

private:
    JointForces& forces_;
    const GeneralizedLoads loads_;
    const std::vector<int>& which_;
    const std::vector<double>& strain_;
    GeneralizedState state_;
};

constexpr double kMaxRotation_rad = 0.05;  // ≈ 2.9° per Newton step
constexpr double kMaxTranslation_mm = 0.5;
// Levenberg–Marquardt steps allowed per Newton step allowed: each makes less progress.
constexpr int kLevenbergStepsPerNewtonStep = 10;

// A rest is sought within this rotation and translation of the reference pose: beyond
// them the segment has turned or slid past any joint's range of motion (roots exist there,
// flipped or dislocated, with tensions of meganewtons).
constexpr double kMaxRestRotation_rad = M_PI / 2;
constexpr double kMaxRestTranslation_mm = 10;

bool withinRestRange(const Pose& q) {
    return q.R.trace() >= 1 + 2 * std::cos(kMaxRestRotation_rad) &&  // trace R = 1 + 2 cos(angle)
           q.p_mm.norm() <= kMaxRestTranslation_mm;
}

// The factor (≤ 1) that bounds a step: the root the iteration follows from the reference
// pose, not a far one (a flipped segment, say) that a full step from a near-singular J
// can reach.
double stepScale(const MotionMap& H, const GenVector& du) {
    const Vector6 d6 = H * du;
    return std::min({1.0, kMaxRotation_rad / std::max(d6.head<3>().norm(), 1e-300),
                     kMaxTranslation_mm / std::max(d6.tail<3>().norm(), 1e-300)});
}

// Why the ligaments (and any external load) at pose q, residual g, are not held: can
// contact forces along the contacts' lines balance them (least squares, minimum norm), and
// do they then push, as contacts can, or pull?
RestStrainFailure physicalCause(const JointForces& forces, const MotionMap& H, const Pose& q, const GenVector& g) {
    const int n = static_cast<int>(H.cols());
    GenVector w = g;  // everything but the contacts
    std::vector<GenVector> push;
    for (const CentralElement& e : forces.elements()) {
        if (e.kind != ElementKind::Contact) continue;
        const Eigen::Vector3d r = q.R * e.on_moving_mm;
        const Eigen::Vector3d d = r + q.p_mm - e.on_fixed_mm;
        const Eigen::Vector3d u = d / d.norm();
        Vector6
            unit;  // the wrench of a unit tension: a socket's contact draws the centres together, a convex pair's pushes them apart
        unit << -r.cross(u), -u;
        if (!e.hertz.ball_in_socket) unit = -unit;
        push.push_back(H.transpose() * unit);
        w -= -e.at(d.norm()).tension_N * (e.hertz.ball_in_socket ? -1.0 : 1.0) * push.back();
    }
    Eigen::MatrixXd N(n, static_cast<int>(push.size()));
    for (size_t c = 0; c < push.size(); ++c) N.col(static_cast<int>(c)) = push[c];
    return contactCause(Eigen::VectorXd(w), N);
}

}  // namespace

const char* restStrainFailureName(RestStrainFailure failure) {
    switch (failure) {
        case RestStrainFailure::None: return "";
        case RestStrainFailure::ContactsWouldPull: return "contacts_would_pull";
        case RestStrainFailure::LigamentsUnbalanced: return "ligaments_unbalanced";
        case RestStrainFailure::NoConvergence: return "no_convergence";
    }
    return "";
}

RestStrainFailure contactCause(const Eigen::VectorXd& w, const Eigen::MatrixXd& push) {
    if (push.cols() == 0) return RestStrainFailure::ContactsWouldPull;
    const Eigen::VectorXd lambda = push.completeOrthogonalDecomposition().solve(-w);
    const double unbalanced = (w + push * lambda).norm();
    if (unbalanced > 1e-6 * std::max(1.0, w.norm())) return RestStrainFailure::LigamentsUnbalanced;
    if (lambda.minCoeff() < -1e-9 * std::max(1.0, lambda.norm())) return RestStrainFailure::ContactsWouldPull;
    return RestStrainFailure::NoConvergence;  // pushing contacts could hold them: a rest the solve did not reach
}

std::string restStrainFailureDetail(RestStrainFailure& failure, double residual_norm, int iterations) {
    char residual[32];
    std::snprintf(residual, sizeof residual, "%.3g", residual_norm);
    const std::string where = std::string(" (no rest found within 90° and 10 mm of the reference pose: residual ") +
                              residual + " after " + std::to_string(iterations) + " steps)";
    switch (failure) {
        case RestStrainFailure::ContactsWouldPull:
            return "the contacts would have to pull to hold these rest strains" + where;
        case RestStrainFailure::LigamentsUnbalanced:
            return "the ligaments cannot be balanced at these rest strains: where the search came nearest a rest, no "
                   "contact force along the contacts' lines holds them" +
                   where;
        default:
            failure = RestStrainFailure::NoConvergence;
            return "the joint solve of the rest strains did not converge" + where;
    }
}

bool hasRestStrains(const ModelDescription& model) {
    for (const Ligament& l : model.ligaments)
        if (l.slack_kind == SlackKind::RestStrain) return true;
    return false;
}

RestStrainSolution solveRestStrains(AnkleSystem& system, const ModelDescription& model) {
    std::vector<int> which;
    std::vector<double> strain;
    for (size_t i = 0; i < model.ligaments.size(); ++i) {
        if (model.ligaments[i].slack_kind != SlackKind::RestStrain) continue;
        which.push_back(static_cast<int>(i));
        strain.push_back(model.ligaments[i].slack_value);
    }
    return solveRestStrains(system, which, strain, model.solver);
}

namespace {

using Iterate = RestStrainIterate<Pose, GenVector, GenMatrix>;

template <class Step>
Iterate iterateFrom(RestStrainResidual& G, const Pose& start, int max_steps, double tolerance, Step&& step) {
    return iterateRestStrainFrom<Iterate>(G, start, max_steps, tolerance, std::forward<Step>(step));
}

// Moves `it` to `p` if p is within the rest range and |G(p)|² < below (with G's Jacobian
// there: the step is nearly always taken).
bool moveIfBelow(RestStrainResidual& G, Iterate& it, const Pose& p, double below) {
    if (!withinRestRange(p)) return false;
    GenVector g;
    GenMatrix J;
    G.at(p, g, &J);
    if (!g.allFinite() || !(g.squaredNorm() < below)) return false;
    it.q = p;
    it.g = g;
    it.J = J;
    return true;
}

// Newton on G from `start`, bounded steps with a backtracking line search on |G|².
Iterate newtonFrom(RestStrainResidual& G, const Pose& start, int max_steps, double tolerance) {
    const GeneralizedLoads& loads = G.loads();
    return iterateFrom(G, start, max_steps, tolerance, [&](Iterate& it) {
        GenVector du = -it.J.fullPivLu().solve(it.g);
        du *= stepScale(loads.motionMap(), du);
        const double g2 = it.g.squaredNorm();
        for (double t = 1; t > 1e-6 && du.allFinite(); t *= 0.5)
            if (moveIfBelow(G, it, loads.displaced(it.q, t * du), (1 - 1e-4 * t) * g2)) return true;
        return false;
    });
}

// Levenberg–Marquardt on G from `start`: (JᵀJ + λ·diag(JᵀJ)) du = −JᵀG, bounded steps,
// λ raised until |G| drops. It descends where Newton's step does not (J near singular,
// or a local minimum of |G|² between the start and the root).
Iterate levenbergFrom(RestStrainResidual& G, const Pose& start, int max_steps, double tolerance) {
    const GeneralizedLoads& loads = G.loads();
    double lambda = 1e-3;
    return iterateFrom(G, start, max_steps, tolerance, [&](Iterate& it) {
        const GenMatrix N = it.J.transpose() * it.J;
        const GenVector rhs = -(it.J.transpose() * it.g);
        const double g2 = it.g.squaredNorm();
        for (; lambda < 1e12; lambda *= 10) {
            GenMatrix A = N;
            A.diagonal() += lambda * N.diagonal().cwiseMax(1e-12 * N.diagonal().maxCoeff());
            GenVector du = A.ldlt().solve(rhs);
            if (!du.allFinite()) continue;
            du *= stepScale(loads.motionMap(), du);
            if (moveIfBelow(G, it, loads.displaced(it.q, du), g2)) {
                lambda = std::max(lambda / 10, 1e-12);
                return true;
            }
        }
        return false;
    });
}

// The rest rule's distance from the reference pose: the sum of squared displacements of
// the elements' points on the moving segment [mm²] (model/neutral_zone.h).
double distanceFromReference(const JointForces& forces, const Pose& q) {
    double d = 0;
    for (const CentralElement& e : forces.elements()) d += (q.toFixed(e.on_moving_mm) - e.on_moving_mm).squaredNorm();
    return d;
}

// The search's starts: flexion every 5° within the rest range, the sagittal translations
// every 1 mm within ±5 mm; from the lowest |G|, Levenberg–Marquardt.
constexpr double kSearchStep_deg = 5, kSearchStep_mm = 1, kSearchReach_mm = 5;
constexpr int kSearchStarts = 8;

}  // namespace

RestStrainSolution solveRestStrains(AnkleSystem& system, const std::vector<int>& which,
                                    const std::vector<double>& strain, const SolverSettings& solver) {
    RestStrainResidual G(system, which, strain);
    const GeneralizedLoads& loads = G.loads();
    const JointForces& forces = system.forces();
    RestStrainSolution out;
    // Newton from the reference pose; where it does not get there, a search: Levenberg–
    // Marquardt from where Newton stopped and from the best of a grid of starts, keeping
    // the root nearest the reference pose. Under ±1.5 mm of geometry perturbation rests
    // 10–60° off the reference pose are common, and Newton from it stalls short of most.
    Iterate best = newtonFrom(G, Pose{}, solver.max_newton_iterations, solver.tolerance);
    out.iterations = best.steps;
    if (!best.solved) {
        std::vector<Pose> starts = {best.q};
        std::vector<std::pair<double, Pose>> grid;
        GenVector g;
        const double reach_deg = kMaxRestRotation_rad * 180 / M_PI;
        for (double th = -reach_deg; th <= reach_deg + 1e-9; th += kSearchStep_deg)
            for (double x = -kSearchReach_mm; x <= kSearchReach_mm + 1e-9; x += kSearchStep_mm)
                for (double y = -kSearchReach_mm; y <= kSearchReach_mm + 1e-9; y += kSearchStep_mm) {
                    Pose p;
                    p.R = Eigen::AngleAxisd(th * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
                    p.p_mm = {x, y, 0};
                    G.at(p, g, nullptr);
                    if (g.allFinite()) grid.push_back({g.squaredNorm(), p});
                }
        const std::size_t n = std::min<std::size_t>(kSearchStarts, grid.size());
        std::partial_sort(grid.begin(), grid.begin() + static_cast<std::ptrdiff_t>(n), grid.end(),
                          [](const auto& a, const auto& b) { return a.first < b.first; });
        for (std::size_t k = 0; k < n; ++k) starts.push_back(grid[k].second);
        const int lm_steps = kLevenbergStepsPerNewtonStep * solver.max_newton_iterations;
        double nearest = std::numeric_limits<double>::infinity();
        for (const Pose& start : starts) {
            Iterate it = levenbergFrom(G, start, lm_steps, solver.tolerance);
            out.iterations += it.steps;
            if (it.solved) {
                const double d = distanceFromReference(forces, it.q);
                if (!best.solved || d < nearest) nearest = d, best = std::move(it);
            } else if (!best.solved && it.g.allFinite() &&
                       (!best.g.allFinite() || it.g.squaredNorm() < best.g.squaredNorm())) {
                best = std::move(it);
            }
        }
    }
    out.solved = best.solved;
    Pose q = best.q;
    GenVector g;
    G.at(q, g, nullptr);  // the slack lengths of the last pose, left set
    out.rest = q;
    out.residual = GeneralizedLoads::residualNorm(g);
    for (int i = 0; i < forces.ligamentCount(); ++i) out.slack_mm.push_back(forces.ligament(i).slack_mm);
    if (out.solved) return out;
    // The steps ran out (or numbers went non-finite): no convergence. Otherwise every
    // iteration stalled: why, at the pose nearest a root.
    const bool converging = !g.allFinite() || best.out_of_steps;
    out.failure = converging ? RestStrainFailure::NoConvergence : physicalCause(forces, loads.motionMap(), q, g);
    out.detail = restStrainFailureDetail(out.failure, out.residual, out.iterations);
    return out;
}

}  // namespace ankle
