#include "model/rest_strain.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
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

bool anyContactTouches(const JointForces& forces, const Pose& q) {
    for (const CentralElement& e : forces.elements())
        if (e.kind == ElementKind::Contact && e.at(e.distance(q)).tension_N != 0) return true;
    return false;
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
    bool stalled = false;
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
                q = p;
                g = gp;
                J = Jp;
                accepted = true;
                break;
            }
        }
        if (!accepted) {
            stalled = du.allFinite();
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
    if (!stalled) {
        out.failure = RestStrainFailure::NoConvergence;
        out.detail = "the joint solve of the rest strains did not converge" + where;
    } else if (anyContactTouches(forces, q)) {
        out.failure = RestStrainFailure::LigamentsUnbalanced;
        out.detail = "the ligaments cannot be balanced at these rest strains" + where;
    } else {
        out.failure = RestStrainFailure::ContactsWouldPull;
        out.detail = "the contacts would have to pull to hold these rest strains" + where;
    }
    return out;
}

}  // namespace ankle
