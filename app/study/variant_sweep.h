// Solving one slack-length variant of a candidate (the reference or an approach): its rest
// location and load sweep, reduced to what the study keeps. Two-body models take
// model/load_sweep.h's path, every other model model/multibody_statics.h's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/study/study_types.h"
#include "model/ankle_system.h"
#include "model/multibody_system.h"

namespace ankle {

struct VariantOutcome {
    bool solved = false;  // the rest and every load step
    Curve curve;          // the response from this variant's rest; empty unless solved
    // The rest location in recordedCoordinates() (description/response_quantity.h), and
    // the ligaments' lengths there; empty unless the rest solved.
    std::vector<double> rest;
    std::vector<double> rest_length_mm;
    Pose rest_pose;  // the two-body path's rest
    // Solved on the general path: rest_pose is unset, and the zone's first range is its
    // first coordinate's, not the response's.
    bool tree = false;
    // The tree path's response (MultibodySystem::response, the curve's unit) at the rest and
    // its range over the neutral zone (model/tree_zone.h); all three the rest's where there
    // is no zone.
    double rest_response = 0, response_lo = 0, response_hi = 0;
    std::vector<double> slack_mm;  // the variant's slack lengths (the evaluator's to fill)
    ZoneBounds zone;               // the neutral zone about the rest, if the rest solved
    double zone_s = 0;             // time spent bounding it
    SolverStats stats;
    CalibratedFitOutcome fit;  // a calibrated approach's (the evaluator's to fill)
    // The plausibility checks a solved variant fails (model/plausibility.h), each as
    // "CHECK:SUBJECT" ("rotation:theta_deg"); only where asked for.
    std::vector<std::string> warnings;
    std::string reason;  // why it failed: reasonName() of the first point that did not solve
    std::string detail;  // where: "rest location" or "M = -4.8 N*m"
};

// Solves the variant whose slack lengths `system` holds now, with the model's load and
// solver settings, its rest from `start` (model/load_sweep.h); with `check_plausibility`,
// the plausibility checks it fails into `warnings`.
VariantOutcome solveVariant(AnkleSystem& system, const ModelDescription& model, const Pose& start = Pose{},
                            bool check_plausibility = false);

// The same on the general path: `model`'s slack lengths, its rest by the rest rule nearest
// the reference configuration (model/tree_rest.h), Newton starting from `start` where given
// (a rest-strain solve's rest), and its neutral zone.
VariantOutcome solveTreeVariant(const ModelDescription& model, const std::optional<Eigen::VectorXd>& start = {});

}  // namespace ankle
