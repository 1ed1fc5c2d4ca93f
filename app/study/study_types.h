// The prestrain study's data: what each candidate model yields, and the summary.
// Plain data shared by the study runner, the record files and the report.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "description/description.h"
#include "description/study_description.h"

namespace ankle {

// The study's approaches' variant names, in the order of their curves and errors:
// "strain-free", "2% shortening", "random #0", ... as the study declares them.
std::vector<std::string> approachNames(const StudyDescription& study);

// How one variant's sweep (its rest location and every load step) went in the solver.
struct SolverStats {
    int solves = 0;                            // equilibria computed, halved load steps included
    int iterations = 0;                        // over every path tried
    int newton = 0, assembler = 0, ipopt = 0;  // points (rest included) solved by each path
    int max_subdivisions = 0;
    double max_residual = 0;  // over the solved points [N + N·mm]
};

// A variant's neutral zone (model/neutral_zone.h): each coordinate's range over the
// no-load equilibria, in recordedCoordinates() order (description/response_quantity.h);
// lo == hi when the rest is unique.
struct ZoneBounds {
    bool exists = false;
    std::vector<double> lo, hi;
    double width(size_t coordinate) const { return coordinate < lo.size() ? hi[coordinate] - lo[coordinate] : 0; }
    // Whether some coordinate's range has width: what the records keep as a zone and the
    // summary counts (a zone found but bounded to its rest point in every coordinate is
    // its rest, and reads back from a record as such).
    bool wide() const {
        for (size_t k = 0; k < lo.size() && k < hi.size(); ++k)
            if (hi[k] > lo[k]) return true;
        return false;
    }
};

// A response curve: the sweep's response (sweepResponse(): Δθ [deg] for a moment sweep)
// from the variant's own rest location at each load step.
struct Curve {
    // One per load step, in the response's unit (deg or mm: ResponseQuantity); empty if the
    // variant failed.
    std::vector<double> response;
};

// How a calibrated approach's fit ended: its RMS residual over the reference curve, the
// local fits it tried, and whether it reached the noise-free optimum. `fitted` is false
// for any other approach.
struct CalibratedFitOutcome {
    bool fitted = false;
    double rms = 0;  // [the response's unit: deg or mm]
    int starts = 0;
    bool optimum = false;
};

// What one slack-length variant of a candidate (the reference or an approach) gave. A
// compact record keeps of an approach only its error, its zone where it is wide, and the
// slack lengths its kind solves for (app/study/candidate_record_json.h).
struct VariantResult {
    bool solved = false;           // its rest and every load step
    Curve curve;                   // empty unless solved
    std::vector<double> slack_mm;  // per ligament
    // The rest location in recordedCoordinates() (description/response_quantity.h); empty
    // where the rest did not solve.
    std::vector<double> rest;
    ZoneBounds zone;  // the neutral zone about the rest (lo empty where there is none)
    // An approach's error, in the response's unit: the mean |Δ_approach − Δ_reference|
    // over the load steps (app/study/error_metric.h), where it solved; and its {min, max}
    // as every rest slides across its zone (empty in records from before the zones were
    // bounded).
    double error = 0;
    std::vector<double> error_range;
    SolverStats stats;
    CalibratedFitOutcome fit;  // a calibrated approach's (app/study/calibrated_fit.h)
    // The reference's: the plausibility checks it fails, "CHECK:SUBJECT" (model/plausibility.h).
    std::vector<std::string> warnings;
};

struct CandidateRecord {
    int run = 0;    // index into StudyDescription::runs
    int index = 0;  // candidate j of the run
    bool accepted = false;
    std::string reject_reason;   // empty if accepted
    std::string failed_variant;  // "reference", an approach name, or "geometry"
    std::string reject_detail;   // where it failed: the load step, or validateModel's message

    ModelDescription model;              // the perturbed model with the reference slack lengths
    std::vector<double> prestrain;       // (l − l_slack)/l_slack at the reference rest, per ligament
    std::vector<double> rest_length_mm;  // l0 per ligament at the reference rest
    // With <reference_prestrain>: the drawn target strain per ligament at the reference
    // rest (the reference's slack lengths solved to hold them); empty with Eq. (2).
    std::vector<double> rest_strain_target;
    int solves = 0;  // equilibria computed for this candidate

    // variants[0] is the reference (slack lengths of Eq. (2) or of the target strains),
    // then the approaches evaluated, in approachNames() order. The approaches are
    // evaluated in order and a rejected candidate stops at its failed variant, so there
    // may be fewer than approachNames(); only the solved ones have an error.
    std::vector<VariantResult> variants = std::vector<VariantResult>(1);

    VariantResult& reference() { return variants.front(); }
    const VariantResult& reference() const { return variants.front(); }
    size_t approachCount() const { return variants.size() - 1; }
    VariantResult& approach(size_t k) { return variants.at(k + 1); }
    const VariantResult& approach(size_t k) const { return variants.at(k + 1); }
    // The solved approaches' errors, in order (the first failure ends them).
    std::vector<double> errors() const;
};

// What summary.json and the report's tables hold, per run (computed from the records).
struct LigamentPrestrain {
    std::string ligament;
    double mean_pct = 0;  // over accepted candidates; a slack ligament counts as 0 %
    double max_pct = 0;
    double slack_share = 0;  // fraction of accepted candidates in which it is slack
};

struct ApproachError {
    std::string approach;
    // Every error here is in the response's unit: deg or mm.
    double avg = 0;  // mean over accepted candidates of the per-candidate error
    double max = 0;
    // How much of it the rest rule decides: the same statistics with every variant's rest
    // at the end of its neutral zone that makes the error smallest, and largest.
    double avg_lo = 0, avg_hi = 0;
    double max_lo = 0, max_hi = 0;
    int zones = 0;  // accepted candidates whose variant of this approach has a neutral zone
    // Filled in by app/study/run_statistics.h: the bootstrap interval of avg and the share
    // of accepted candidates on which this approach is the closest of all (ties split evenly).
    double ci95_lo = 0, ci95_hi = 0;
    double best_share = 0;
};

// One pair of approaches compared on the same accepted candidates (app/study/run_statistics.h).
struct PairComparison {
    std::string a, b;
    int n = 0;             // accepted candidates
    double mean_diff = 0;  // mean of err_a − err_b [the response's unit: deg or mm]
    double ci95_lo = 0, ci95_hi = 0;
    double wilcoxon_p = 0;      // two-sided signed-rank test of err_a − err_b
    double holm_p = 0;          // Holm-adjusted over the run's pairs
    double a_better_share = 0;  // share with err_a < err_b
    double b_better_share = 0;  // share with err_b < err_a (for the report; not in summary.json)
};

struct RunSummary {
    std::string id;
    double geo_mod_mm = 0, mat_mod_pct = 0, m = 0;
    int candidates = 0;  // finished candidates of this run
    int accepted = 0;
    std::vector<LigamentPrestrain> prestrain;
    std::vector<ApproachError> errors;                    // per approach [the response's unit: deg or mm]
    std::vector<PairComparison> comparisons;              // every pair (a before b in errors' order)
    int reference_zones = 0;                              // accepted candidates whose reference rest has a neutral zone
    std::vector<std::pair<std::string, int>> rejections;  // "reason (variant)" → count
    int implausible = 0;  // accepted candidates whose reference fails a plausibility check
    // accepted_errors[k][i]: approach k's error on the run's i-th accepted candidate (in
    // candidate order), what the paired statistics and the report's error figures need of
    // each candidate (not in summary.json).
    std::vector<std::vector<double>> accepted_errors;
};

struct StudySummary {
    std::vector<RunSummary> runs;
    int candidates = 0;
    int accepted = 0;
    double success_ratio = 0;
    // For the report's Figs. 3–4 analogues: the base model's own response (in the response's
    // unit, deg or mm, at each load step from its rest location; empty if it was not solved)
    // and the sweep moments [N·m] of the load steps (empty: taken from
    // StudyDescription::base.load.momentAt(k)).
    Curve base_response;
    std::vector<double> moments_Nm;
};

}  // namespace ankle
