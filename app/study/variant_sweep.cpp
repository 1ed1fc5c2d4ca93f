#include "app/study/variant_sweep.h"

#include <algorithm>

#include "app/common/json_writer.h"
#include "description/response_quantity.h"
#include "model/load_sweep.h"
#include "model/multibody_statics.h"
#include "model/plausibility.h"
#include "model/pose_angles.h"
#include "model/zone_coordinates.h"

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

void count(SolverStats& s, const TreeEquilibrium& e) {
    s.iterations += e.iterations;
    if (!e.solved) return;
    s.max_residual = std::max(s.max_residual, e.residual);
    ++s.newton;
}

// Where a load step failed, for the record: "M = -4.8 N*m" or "F = 50 N".
std::string stepDetail(const Load& load, double sweep) {
    return load.force_sweep ? "F = " + formatNumber(sweep) + " N" : "M = " + formatNumber(sweep) + " N*m";
}

// Whether every load step solved; else the first failure's reason and where, into `out`.
template <class Point, class SweepOf>
bool everyStepSolved(const std::vector<Point>& points, const Load& load, SweepOf sweep_of, VariantOutcome& out) {
    for (const Point& p : points) {
        if (p.equilibrium.solved) continue;
        out.reason = reasonName(p.equilibrium.reason);
        out.detail = stepDetail(load, sweep_of(p));
        return false;
    }
    return true;
}

// The zone's ranges in the record's coordinates (both paths give them in that order).
template <class Zone>
void keepZone(const Zone& zone, VariantOutcome& out) {
    out.zone.exists = zone.exists;
    for (const ZoneRange& r : zone.ranges) {
        out.zone.lo.push_back(r.lo);
        out.zone.hi.push_back(r.hi);
    }
    out.zone_s = zone.seconds;
}

}  // namespace

VariantOutcome solveVariant(AnkleSystem& system, const ModelDescription& model, const Pose& start,
                            bool check_plausibility) {
    const SweepResult sweep = solveSweep(system, model.load, model.solver, start, EigenvalueReport::WhenUndecided);
    VariantOutcome out;
    out.rest_pose = sweep.rest.pose;
    keepZone(sweep.zone, out);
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
    // The recorded coordinates are the zone's, in its order (model/zone_coordinates.h).
    out.rest = zoneCoordinates(out.rest_pose, system.forces().jointType());
    for (int i = 0; i < system.forces().ligamentCount(); ++i)
        out.rest_length_mm.push_back(system.forces().ligament(i).distance(out.rest_pose));
    if (!everyStepSolved(
            sweep.points, model.load, [](const SweepPoint& p) { return p.moment_Nm; }, out))
        return out;
    out.solved = true;
    const double rest_theta_deg = jointAngles(out.rest_pose).flexion_deg;
    out.curve.response.reserve(sweep.points.size());
    for (const SweepPoint& p : sweep.points)
        out.curve.response.push_back(jointAngles(p.equilibrium.pose).flexion_deg - rest_theta_deg);
    if (check_plausibility) {
        // The rest and the two ends of the sweep, where a monotone load takes every value
        // furthest: each point checked costs an evaluation of every element.
        SweepResult ends;
        ends.rest = sweep.rest;
        ends.points = {sweep.points.front(), sweep.points.back()};
        for (const PlausibilityWarning& w : plausibilityWarnings(system, ends))
            out.warnings.push_back(w.check + ":" + w.subject);
    }
    return out;
}

VariantOutcome solveTreeVariant(const ModelDescription& model, const std::optional<Eigen::VectorXd>& start) {
    const MultibodySystem system(model);
    const TreeSweep sweep = solveTreeSweep(system, model.load, model.solver, start.value_or(system.start()),
                                           EigenvalueReport::WhenUndecided);
    VariantOutcome out;
    out.tree = true;
    keepZone(sweep.zone, out);
    out.rest_response = sweep.zone.response.rest;
    out.response_lo = sweep.zone.response.lo;
    out.response_hi = sweep.zone.response.hi;
    count(out.stats, sweep.rest);
    out.stats.solves = 1;
    for (const TreeSweepPoint& p : sweep.points) {
        count(out.stats, p.equilibrium);
        out.stats.solves += 1 + p.subdivisions;
        out.stats.max_subdivisions = std::max(out.stats.max_subdivisions, p.subdivisions);
    }
    if (!sweep.rest.solved) {
        out.reason = reasonName(sweep.rest.reason);
        out.detail = "rest location";
        return out;
    }
    Configuration c;
    system.configure(sweep.rest.q, c);
    for (int k = 0; k < sweep.rest.q.size(); ++k) out.rest.push_back(system.coordinateValue(sweep.rest.q, k));
    const std::vector<MultibodyElement>& elements = system.forces().elements();
    for (int i = 0; i < system.forces().ligamentCount(); ++i)
        out.rest_length_mm.push_back(system.forces().measure(elements[i], c));
    if (!everyStepSolved(
            sweep.points, model.load, [](const TreeSweepPoint& p) { return p.sweep; }, out))
        return out;
    out.solved = true;
    const double rest_response = system.response(c);
    out.curve.response.reserve(sweep.points.size());
    for (const TreeSweepPoint& p : sweep.points) {
        system.configure(p.equilibrium.q, c);
        out.curve.response.push_back(system.response(c) - rest_response);
    }
    return out;
}

}  // namespace ankle
