// The neutral zone of a tree of bodies: model/neutral_zone.h's set and rest rule, in the
// free coordinates (the held ones stay at their values).
//
// With no external load, a configuration where every ligament's path is at or below its
// slack length and every contact at or short of touching is an equilibrium and a global
// minimum of the energy (every element's energy is ≥ 0 and all are 0 there). Such
// configurations form
//   Z = { q : l_i(q) ≤ l_slack,i for every ligament, δ_j(q) ≤ 0 for every contact },
// and the rest is the configuration of Z nearest the reference by the sum of squared
// displacements of the elements' points on the moving bodies [mm²], the two-body path's
// rule and metric (model/neutral_zone.h says why this rule). Each bound is a log-barrier
// Newton path on Z's smooth constraints (phase I for an interior point, one path per
// coordinate's end, one per end of the sweep's response, one for the rest), with the exact
// derivatives of the elements' measures (MultibodyForces::measureDerivatives), of the
// points' positions (model/tree_kinematics.h) and of the response
// (model/response_derivatives.h): each answer is the optimum of a problem the model and the
// reference define, converged to a duality gap of 1e-8 (ranges) or 1e-11 mm² (the rest),
// not the end of a solver's path.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/multibody_system.h"
#include "model/neutral_zone.h"

namespace ankle {

// The sweep's response (MultibodySystem::response, in its unit) over Z: at the rest, and
// its smallest and largest values with the configurations where they are (every
// coordinate), each the optimum of the barrier path on the response, to a duality gap of
// 1e-8. A load of either sign, however small, carries the loaded body to the end of Z in
// its direction: the sweep's chains start there (model/multibody_statics.h). Where there is
// no zone, or a path failed (`found` false), lo == hi == rest, at the rest.
struct TreeResponseRange {
    bool found = false;
    double rest = 0, lo = 0, hi = 0;
    Eigen::VectorXd lo_q, hi_q;
};

struct TreeZone {
    bool exists = false;  // the no-load equilibria form a set with an interior
    bool bounded = true;  // false where a bound's barrier path failed (an unbounded set)
    // Per coordinate, named and valued as MultibodySystem::coordinateColumns() (deg, mm);
    // lo == hi at the rest for a held coordinate and wherever the rest is unique. The
    // ranges' poses are the two-body path's and stay unset.
    std::vector<ZoneRange> ranges;
    Eigen::VectorXd rest;  // every coordinate: the rest rule's configuration when `exists`
    TreeResponseRange response;
    int newton_steps = 0;  // barrier Newton steps spent
    double seconds = 0;    // time spent bounding it
};

// Where a zone is sought: the coordinates that vary over it (the others stay where the
// start has them) and the elements whose limits bound it.
struct ZoneScope {
    std::vector<int> coordinates;  // ascending, free ones only
    std::vector<int> elements;     // indices into MultibodyForces::elements(), ascending
};

// The subtrees of bodies that nothing loads at q: every element with a point on one of
// their bodies carries less than the tolerance [N], and no constant load acts on them. At
// an equilibrium where the rest of the tree is loaded, each configuration of theirs that
// keeps those elements within their limits is an equilibrium too: the no-load zone of
// those bodies alone. Their free coordinates and those elements; empty where there is none.
ZoneScope unloadedSubtrees(const MultibodySystem& system, const Eigen::VectorXd& q, double tolerance_N);

// A rest that is a unique point: every range zero-width at q.
TreeZone treePointZone(const MultibodySystem& system, const Eigen::VectorXd& q);

// The largest of Z's constraints at q [mm]: ≤ 0 exactly where q is in Z.
double treeZoneMaxLimit(const MultibodySystem& system, const Eigen::VectorXd& q);

// Z searched from `from`: where it has an interior, its ranges and the rest rule's
// configuration nearest `reference` (both with the held coordinates at their values);
// else a point zone at `from` with `exists` false.
TreeZone treeNeutralZone(const MultibodySystem& system, const Eigen::VectorXd& reference, const Eigen::VectorXd& from);
// The same over the scope's coordinates and elements alone, the others where `from` has them.
TreeZone treeNeutralZone(const MultibodySystem& system, const Eigen::VectorXd& reference, const Eigen::VectorXd& from,
                         const ZoneScope& scope);

}  // namespace ankle
