// The load sweep by continuation: the rest location (M = 0) from the reference pose
// (model/rest_location.h), then from the rest up to the largest and down to the smallest
// moment — from the neutral zone's upper or lower flexion end, where the response to a
// vanishing moment of either sign lies — each step
// starting from the last solution with a tangent predictor; a failed step is retried
// with the load step halved (up to the settings' subdivisions) before it is declared failed.
#pragma once

#include <vector>

#include "description/description.h"
#include "model/neutral_zone.h"
#include "model/statics.h"

namespace ankle {

struct SweepPoint {
    double moment_Nm = 0;
    Equilibrium equilibrium;
    int subdivisions = 0;  // halvings it took (0 = the step as given)
};

struct SweepResult {
    Equilibrium rest;                // M = 0, from the reference pose, by the rest rule
    NeutralZone zone;                // the no-load equilibria about the rest (zero-width if unique)
    std::vector<SweepPoint> points;  // in the order of the load steps (ascending moment)
    bool complete() const;           // the rest and every point solved
    int solves() const;              // equilibria computed, subdivisions included
    int solves_ = 0;
};

// Solves the rest and the sweep of `load` on `system` with `settings`. The rest is solved
// from `start`: the reference pose, or a rest already found (model/rest_strain.h's, whose
// slack lengths are set for it, so that the sweep leaves from that equilibrium and not
// from another one the same slack lengths may have). `eigenvalues` as for StaticsSolver
// (the study asks for WhenUndecided: it keeps no eigenvalue).
SweepResult solveSweep(AnkleSystem& system, const Load& load, const SolverSettings& settings,
                       const Pose& start = Pose{}, EigenvalueReport eigenvalues = EigenvalueReport::Always);

}  // namespace ankle
