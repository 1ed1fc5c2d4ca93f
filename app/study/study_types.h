// The prestrain study's data: its description, and what each candidate model yields.
// Plain data shared by the study runner, the record files and the report.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model/description.h"

namespace ankle {

// One run of Table 1: bounds of the perturbation and the heuristic m of Eq. (2).
struct StudyRun {
    std::string id;
    double geo_mod_mm = 0;   // ± bound on every attachment and sphere-centre coordinate
    double mat_mod_pct = 0;  // ± bound on every A, B and E, in percent
    double m = 5;            // Eq. (2): l_slack = l_rest (100 + m/2 − Rand·m)/100
    int candidates = 500;
    std::uint64_t seed = 1;
    int line = 0;
};

struct StudyDescription {
    std::string name;
    std::string source_file;
    std::string base_model_file;  // as written in the study file (resolved relative to it)
    ModelDescription base;
    std::vector<StudyRun> runs;
    int random_approaches = 3;
    bool perturb_geometry = true;
    bool perturb_materials = true;
    bool perturb_radii = false;
};

// The approaches' names, in the order of their curves and errors.
std::vector<std::string> approachNames(int random_approaches);  // "strain-free", "2% shortening", "random #0", ...

// A response curve: Δθ [deg] from the variant's own rest location at each load step.
struct Curve {
    std::vector<double> dtheta_deg;  // one per load step; empty if the variant failed
};

struct CandidateRecord {
    int run = 0;    // index into StudyDescription::runs
    int index = 0;  // candidate j of the run
    bool accepted = false;
    std::string reject_reason;   // empty if accepted
    std::string failed_variant;  // "reference", an approach name, or "geometry"

    ModelDescription model;            // the perturbed model with the reference slack lengths
    std::vector<double> slack_mm;      // reference slack lengths, per ligament
    double rest_theta_deg = 0, rest_x_mm = 0, rest_y_mm = 0;
    std::vector<double> prestrain;     // (l − l_slack)/l_slack at the reference rest, per ligament
    Curve reference;
    std::vector<Curve> approaches;     // in approachNames() order
    std::vector<double> error_deg;     // mean |Δθ_approach − Δθ_reference| over the load steps
    int solves = 0;                    // equilibria computed for this candidate
};

// What summary.json and the report's tables hold, per run (computed from the records).
struct LigamentPrestrain {
    std::string ligament;
    double mean_pct = 0;     // over accepted candidates; a slack ligament counts as 0 %
    double max_pct = 0;
    double slack_share = 0;  // fraction of accepted candidates in which it is slack
};

struct ApproachError {
    std::string approach;
    double avg_deg = 0;  // mean over accepted candidates of the per-candidate error
    double max_deg = 0;
};

struct RunSummary {
    std::string id;
    double geo_mod_mm = 0, mat_mod_pct = 0, m = 0;
    int candidates = 0;  // finished candidates of this run
    int accepted = 0;
    std::vector<LigamentPrestrain> prestrain;
    std::vector<ApproachError> error_deg;
    std::vector<std::pair<std::string, int>> rejections;  // "reason (variant)" → count
};

struct StudySummary {
    std::vector<RunSummary> runs;
    int candidates = 0;
    int accepted = 0;
    double success_ratio = 0;
};

}  // namespace ankle
