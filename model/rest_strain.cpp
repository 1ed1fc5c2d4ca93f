#include "model/rest_strain.h"

#include <Eigen/LU>
#include <cstdio>

#include "model/generalized_loads.h"

namespace ankle {

bool hasRestStrains(const ModelDescription& model) {
    for (const Ligament& l : model.ligaments)
        if (l.slack_kind == SlackKind::RestStrain) return true;
    return false;
}

RestStrainSolution solveRestStrains(AnkleSystem& system, const ModelDescription& model) {
    JointForces& forces = system.updForces();
    const GeneralizedLoads loads(forces, system.motionMap());
    std::vector<int> which;
    std::vector<double> strain;
    for (size_t i = 0; i < model.ligaments.size(); ++i) {
        if (model.ligaments[i].slack_kind != SlackKind::RestStrain) continue;
        which.push_back(static_cast<int>(i));
        strain.push_back(model.ligaments[i].slack_value);
    }
    // G(q): the residual with the rest-strain slack lengths set from q.
    GeneralizedState state;
    const auto G = [&](const Pose& q, GenVector& out) {
        for (size_t k = 0; k < which.size(); ++k)
            forces.setSlackLength(which[k], forces.ligament(which[k]).distance(q) / (1 + strain[k]));
        loads.at(q, 0.0, state, false);
        out = state.Q;
    };
    const int n = loads.dofs();
    const double tolerance = model.solver.tolerance;
    RestStrainSolution out;
    Pose q;
    GenVector g, gp, gm;
    G(q, g);
    constexpr double kStep = 1e-7;  // rad or mm
    for (;; ++out.iterations) {
        if (!g.allFinite()) break;
        if (GeneralizedLoads::residualNorm(g) < tolerance) {
            out.solved = true;
            break;
        }
        if (out.iterations >= 100) break;
        GenMatrix J(n, n);
        for (int j = 0; j < n; ++j) {
            GenVector e = GenVector::Zero(n);
            e[j] = kStep;
            G(loads.displaced(q, e), gp);
            G(loads.displaced(q, -e), gm);
            J.col(j) = (gp - gm) / (2 * kStep);
        }
        const GenVector du = -J.fullPivLu().solve(g);
        bool accepted = false;
        for (double t = 1; t > 1e-6 && du.allFinite(); t *= 0.5) {
            const Pose p = loads.displaced(q, t * du);
            G(p, gp);
            if (gp.allFinite() && gp.squaredNorm() < (1 - 1e-4 * t) * g.squaredNorm()) {
                q = p;
                g = gp;
                accepted = true;
                break;
            }
        }
        if (!accepted) break;
    }
    G(q, g);  // the slack lengths of the last pose, left set
    out.rest = q;
    out.residual = GeneralizedLoads::residualNorm(g);
    for (int i = 0; i < forces.ligamentCount(); ++i) out.slack_mm.push_back(forces.ligament(i).slack_mm);
    if (!out.solved) {
        bool contact_loaded = false;
        for (const CentralElement& e : forces.elements())
            if (e.kind == ElementKind::Contact && e.at(e.distance(q)).tension_N != 0) contact_loaded = true;
        char residual[32];
        std::snprintf(residual, sizeof residual, "%.3g", out.residual);
        out.detail = std::string(contact_loaded ? "the ligaments cannot be balanced at these rest strains"
                                                : "the contacts would have to pull to hold these rest strains") +
                     " (no rest found: residual " + residual + " after " + std::to_string(out.iterations) +
                     " Newton steps)";
    }
    return out;
}

}  // namespace ankle
