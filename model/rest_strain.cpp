#include "model/rest_strain.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cstdio>

#include "model/generalized_loads.h"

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
    if (push.empty()) return RestStrainFailure::ContactsWouldPull;
    Eigen::MatrixXd N(n, static_cast<int>(push.size()));
    for (size_t c = 0; c < push.size(); ++c) N.col(static_cast<int>(c)) = push[c];
    const Eigen::VectorXd lambda = N.completeOrthogonalDecomposition().solve(-Eigen::VectorXd(w));
    const double unbalanced = (Eigen::VectorXd(w) + N * lambda).norm();
    if (unbalanced > 1e-6 * std::max(1.0, w.norm())) return RestStrainFailure::LigamentsUnbalanced;
    if (lambda.minCoeff() < -1e-9 * std::max(1.0, lambda.norm())) return RestStrainFailure::ContactsWouldPull;
    return RestStrainFailure::NoConvergence;  // pushing contacts could hold them: a rest the solve did not reach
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

RestStrainSolution solveRestStrains(AnkleSystem& system, const std::vector<int>& which,
                                    const std::vector<double>& strain, const SolverSettings& solver) {
    RestStrainResidual G(system, which, strain);
    const GeneralizedLoads& loads = G.loads();
    RestStrainSolution out;
    Pose q;
    GenVector g, gp;
    GenMatrix J, Jp;
    G.at(q, g, &J);
    double last_ratio = 1;  // |g| after the last accepted step over |g| before it
    for (;; ++out.iterations) {
        if (!g.allFinite()) break;
        if (GeneralizedLoads::residualNorm(g) < solver.tolerance) {
            out.solved = true;
            break;
        }
        if (out.iterations >= solver.max_newton_iterations) break;
        GenVector du = -J.fullPivLu().solve(g);
        // A bounded step: the root the iteration follows from the reference pose, not a far
        // one (a flipped segment, say) that a full step from a near-singular J can reach.
        const Vector6 d6 = loads.motionMap() * du;
        const double scale = std::min({1.0, kMaxRotation_rad / std::max(d6.head<3>().norm(), 1e-300),
                                       kMaxTranslation_mm / std::max(d6.tail<3>().norm(), 1e-300)});
        du *= scale;
        bool accepted = false;
        for (double t = 1; t > 1e-6 && du.allFinite(); t *= 0.5) {
            const Pose p = loads.displaced(q, t * du);
            G.at(p, gp, &Jp);  // with the Jacobian: the full step is nearly always taken
            if (gp.allFinite() && gp.squaredNorm() < (1 - 1e-4 * t) * g.squaredNorm()) {
                last_ratio = gp.norm() / g.norm();
                q = p;
                g = gp;
                J = Jp;
                accepted = true;
                break;
            }
        }
        if (!accepted) {
            last_ratio = 1;
            break;
        }
    }
    G.at(q, g, nullptr);  // the slack lengths of the last pose, left set
    out.rest = q;
    out.residual = GeneralizedLoads::residualNorm(g);
    const JointForces& forces = system.forces();
    for (int i = 0; i < forces.ligamentCount(); ++i) out.slack_mm.push_back(forces.ligament(i).slack_mm);
    if (out.solved) return out;
    char residual[32];
    std::snprintf(residual, sizeof residual, "%.3g", out.residual);
    const std::string where = std::string(" (no rest found: residual ") + residual + " after " +
                              std::to_string(out.iterations) + " Newton steps)";
    // Still converging fast when the steps ran out (or numbers went non-finite): no
    // convergence. Otherwise the iteration stalled or crawled: why, at the pose it reached.
    const bool converging = !g.allFinite() || last_ratio < 0.5;
    out.failure = converging ? RestStrainFailure::NoConvergence : physicalCause(forces, loads.motionMap(), q, g);
    switch (out.failure) {
        case RestStrainFailure::ContactsWouldPull:
            out.detail = "the contacts would have to pull to hold these rest strains" + where;
            break;
        case RestStrainFailure::LigamentsUnbalanced:
            out.detail =
                "the ligaments cannot be balanced at these rest strains: no contact force along the "
                "contacts' lines holds them" +
                where;
            break;
        default:
            out.failure = RestStrainFailure::NoConvergence;
            out.detail = "the joint solve of the rest strains did not converge" + where;
    }
    return out;
}

}  // namespace ankle
