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

NeutralZone bound(const GeneralizedLoads& loads, const Pose& found, const Pose& start, BarrierPath path) {
    const JointType joint = loads.forces().jointType();
    NeutralZone zone = pointZone(found, joint);
    ZoneBarrier barrier(loads, start, path);
    const int m = barrier.constraints();

    Pose interior = found;
    if (!findInterior(barrier, interior, barrier.maxLimit(found), zone.newton_steps)) return zone;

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
