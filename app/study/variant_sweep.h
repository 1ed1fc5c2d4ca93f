// Solving one slack-length variant of a candidate (the reference or an approach): its rest
// location and load sweep, reduced to what the study keeps.
#pragma once

#include <string>

#include "app/study/study_types.h"
#include "model/ankle_system.h"

namespace ankle {

struct VariantOutcome {
    bool solved = false;  // the rest and every load step
    Curve curve;          // Δθ from this variant's rest; empty unless solved
    Pose rest;
    ZoneBounds zone;    // the neutral zone about the rest, if the rest solved
    double zone_s = 0;  // time spent bounding it
    SolverStats stats;
    std::string reason;  // why it failed: reasonName() of the first point that did not solve
    std::string detail;  // where: "rest location" or "M = -4.8 N*m"
};

// Solves the variant whose slack lengths `system` holds now, with the model's load and
// solver settings, its rest from `start` (model/load_sweep.h).
VariantOutcome solveVariant(AnkleSystem& system, const ModelDescription& model, const Pose& start = Pose{});

}  // namespace ankle
