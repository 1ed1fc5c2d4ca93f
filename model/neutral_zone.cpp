#include "model/neutral_zone.h"

#include <algorithm>
#include <chrono>

namespace ankle {

double NeutralZone::width(const std::string& name) const {
    const ZoneRange* r = range(name);
    return r ? r->hi - r->lo : 0;
}

const ZoneRange* NeutralZone::range(const std::string& name) const {
    for (const ZoneRange& r : ranges)
        if (r.name == name) return &r;
    return nullptr;
}

NeutralZone pointZone(const Pose& rest, JointType joint) {
    NeutralZone z;
    z.rest = rest;
    const std::vector<std::string> names = zoneCoordinateNames(joint);
    const std::vector<double> c = zoneCoordinates(rest, joint);
    for (size_t k = 0; k < names.size(); ++k) z.ranges.push_back(ZoneRange{names[k], c[k], c[k], rest, rest});
    return z;
}

namespace {

// Z has an interior when some pose keeps every constraint this far inside [mm].
constexpr double kInteriorDepth_mm = 1e-9;

NeutralZone bound(const GeneralizedLoads& loads, const Pose& found, const Pose& start, BarrierPath path) {
    const JointType joint = loads.forces().jointType();
    NeutralZone zone = pointZone(found, joint);
    ZoneBarrier barrier(loads, start, path);
    const int m = barrier.constraints();

    // Phase I: the smallest s with every h_i ≤ s, far enough to tell an interior from none.
    Pose interior = found;
    constexpr double kMargin_mm = 1e-3;
    double s = std::max(0.0, barrier.maxLimit(found)) + kMargin_mm;
    barrier.setGoal(ZoneBarrier::Goal::PhaseOne);
    bool has_interior = false;
    for (double t = m / kMargin_mm; t < 1e16; t *= kGrowth) {
        if (!barrier.centre(interior, s, t, zone.newton_steps)) break;
        if (s < 0) {
            has_interior = true;
            break;
        }
        if (s - m / t > -kInteriorDepth_mm) break;  // the minimax of the h_i is ≥ −depth
    }
    if (!has_interior) return zone;

    zone.exists = true;
    const std::vector<std::string> names = zoneCoordinateNames(joint);
    for (size_t k = 0; k < names.size(); ++k) {
        ZoneRange& r = zone.ranges[k];
        for (const double sign : {1.0, -1.0}) {
            Pose p = interior;
            barrier.setGoal(ZoneBarrier::Goal::Coordinate, static_cast<int>(k), sign);
            if (!followPath(barrier, p, m / 1.0, 1e-8, zone.newton_steps)) zone.bounded = false;
            const double value = zoneCoordinates(p, joint)[k];
            if (sign > 0) {
                r.lo = value;
                r.lo_pose = p;
            } else {
                r.hi = value;
                r.hi_pose = p;
            }
        }
    }
    // The rest rule: the start pose if it is in Z, else the nearest pose of Z to it.
    if (barrier.maxLimit(start) <= 0) {
        zone.rest = start;
    } else {
        Pose p = interior;
        barrier.setGoal(ZoneBarrier::Goal::Distance);
        if (!followPath(barrier, p, m / 1.0, 1e-11, zone.newton_steps)) zone.bounded = false;
        zone.rest = p;
    }
    return zone;
}

}  // namespace

NeutralZone neutralZone(const GeneralizedLoads& loads, const Pose& found, const Pose& start, BarrierPath path) {
    const auto t0 = std::chrono::steady_clock::now();
    NeutralZone zone = bound(loads, found, start, path);
    zone.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return zone;
}

}  // namespace ankle
