// The neutral zone: the set of the joint's no-load equilibria around a rest location.
//
// With no external load, a pose where no ligament is taut and no contact touches is an
// equilibrium, and a stable one: every element's energy is ≥ 0 and all of them are 0
// there, so it is a global minimum of the total energy. Such poses form the set
//   Z = { q : l_i(q) ≤ l_slack,i for every ligament, δ_j(q) ≤ 0 for every contact },
// the joint's neutral zone (the laxity measure of joint biomechanics). Where Z has an
// interior, the rest location is not a point and its flexion, translations (and, for a
// free joint, the other angles) each range over an interval; where it has none, the rest
// is unique and each interval has zero width.
//
// The rest rule (applied by model/rest_location.h wherever a rest is found): the rest is
// the pose of Z nearest the start pose (the model's reference pose), the distance being
// the sum of squared displacements of the elements' points on the moving segment [mm²].
// Why this one: (1) it depends on the model and the start pose only, never on a
// solver's path; (2) where the start pose is itself a no-load equilibrium it is the start
// pose, which is what the paper's method (Levenberg–Marquardt from the reference pose)
// returns, so the rule agrees with the paper wherever the paper's answer is defined;
// (3) it is the smallest motion of the measured anatomy that relieves every load, it
// moves continuously with the model's parameters (a projection), and its metric uses
// the model's own geometry rather than a chosen weight between degrees and millimetres.
//
// Every bound is found by a log-barrier Newton method on Z's smooth constraints (a
// phase-I problem for an interior point, then one barrier path per bound), in the
// joint's generalized displacements with exact first and second derivatives
// (model/zone_barrier.h). The zone's coordinates are model/zone_coordinates.h's; the
// test of an unloaded pose is model/unloaded_pose.h's.
#pragma once

#include <string>
#include <vector>

#include "model/generalized_loads.h"
#include "model/unloaded_pose.h"
#include "model/zone_barrier.h"
#include "model/zone_coordinates.h"

namespace ankle {

// One coordinate's range over the zone, and the poses where its ends are reached.
struct ZoneRange {
    std::string name;  // "theta_deg", "x_mm", "y_mm" [, "inversion_deg", "internal_rotation_deg", "z_mm"]
    double lo = 0, hi = 0;
    Pose lo_pose, hi_pose;
};

struct NeutralZone {
    bool exists = false;            // the no-load equilibria form a set with an interior
    std::vector<ZoneRange> ranges;  // per coordinate; lo == hi at the rest when !exists
    Pose rest;                      // the rest rule's pose
    int newton_steps = 0;           // barrier Newton steps spent
    double seconds = 0;             // time spent bounding it
    bool bounded = true;  // false when a barrier path failed (an unbounded set): ranges are then the found pose

    double width(const std::string& name) const;
    const ZoneRange* range(const std::string& name) const;
};

// A rest that is a unique point: every range is zero-width at `rest`.
NeutralZone pointZone(const Pose& rest, JointType joint);

// The zone about `found`, an unloaded pose, and the rest rule's pose nearest `start`.
NeutralZone neutralZone(const GeneralizedLoads& loads, const Pose& found, const Pose& start,
                        BarrierPath path = BarrierPath::Fast);

}  // namespace ankle
