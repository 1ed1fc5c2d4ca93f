#include "app/study/variant_sweep.h"

#include <algorithm>

#include "app/common/json_writer.h"
#include "model/load_sweep.h"
#include "model/pose_angles.h"

namespace ankle {
namespace {

void count(SolverStats& s, const Equilibrium& e) {
    s.iterations += e.iterations;
    if (!e.solved) return;
    s.max_residual = std::max(s.max_residual, e.residual);
    switch (e.path) {
        case SolverPath::Newton: ++s.newton; break;
        case SolverPath::Assembler: ++s.assembler; break;
        case SolverPath::Ipopt: ++s.ipopt; break;
        case SolverPath::None: break;
    }
}

}  // namespace

VariantOutcome solveVariant(AnkleSystem& system, const ModelDescription& model, const Pose& start) {
    const SweepResult sweep = solveSweep(system, model.load, model.solver, start, EigenvalueReport::WhenUndecided);
    VariantOutcome out;
    out.rest = sweep.rest.pose;
    out.zone.exists = sweep.zone.exists;
    for (const ZoneRange& r : sweep.zone.ranges) {
        out.zone.lo.push_back(r.lo);
        out.zone.hi.push_back(r.hi);
    }
    out.zone_s = sweep.zone.seconds;
    out.stats.solves = sweep.solves();
    count(out.stats, sweep.rest);
    for (const SweepPoint& p : sweep.points) {
        count(out.stats, p.equilibrium);
        out.stats.max_subdivisions = std::max(out.stats.max_subdivisions, p.subdivisions);
    }
    if (!sweep.rest.solved) {
        out.reason = reasonName(sweep.rest.reason);
        out.detail = "rest location";
        return out;
    }
    for (const SweepPoint& p : sweep.points) {
        if (!p.equilibrium.solved) {
            out.reason = reasonName(p.equilibrium.reason);
            out.detail = "M = " + formatNumber(p.moment_Nm) + " N*m";
            return out;
        }
    }
    out.solved = true;
    const double rest_theta_deg = jointAngles(sweep.rest.pose).flexion_deg;
    out.curve.dtheta_deg.reserve(sweep.points.size());
    for (const SweepPoint& p : sweep.points)
        out.curve.dtheta_deg.push_back(jointAngles(p.equilibrium.pose).flexion_deg - rest_theta_deg);
    return out;
}

}  // namespace ankle
