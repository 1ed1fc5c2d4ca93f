// Steps 1–6 of the study for one candidate: generate it, solve the reference and every
// approach, and fill its record. One evaluator per worker thread: it keeps one Simbody
// system and re-parameterises it for each candidate and variant (building one costs far
// more than a sweep).
#pragma once

#include <functional>
#include <memory>

#include "app/study/candidate_generator.h"
#include "app/study/study_types.h"
#include "app/study/variant_sweep.h"
#include "model/ankle_system.h"

namespace ankle {

// Where an evaluator's time went [s], for the benchmark.
struct EvaluatorTimings {
    double generate_s = 0;    // perturbing and validating
    double setup_s = 0;       // resetting (or building) the Simbody system
    double reference_s = 0;   // the reference sweeps
    double approaches_s = 0;  // the approaches' sweeps
    double zone_s = 0;        // bounding neutral zones (inside the sweeps' times)
    int zones = 0;            // variants with a neutral zone
    int systems_built = 0;
    int variants_solved = 0;  // sweeps run, failed ones included
    int candidates = 0;
    // Candidates slower than kSlowCandidate_s: those whose solves fell back on the
    // Assembler or Ipopt, or halved load steps; they dominate a study's time.
    int slow_candidates = 0;
    double slow_s = 0;
    double total_s = 0;
    static constexpr double kSlowCandidate_s = 0.02;

    EvaluatorTimings& operator+=(const EvaluatorTimings& o);
};

class CandidateEvaluator {
public:
    explicit CandidateEvaluator(const StudyDescription& study) : study_(study) {}

    // Candidate `index` of run `run`; depends on nothing else (not on earlier calls).
    CandidateRecord evaluate(int run, int index);

    // A model of run `run` made from given uniforms (the sensitivity analysis; index −1).
    CandidateRecord evaluateInputs(int run, const CandidateInputs& inputs);

    const EvaluatorTimings& timings() const { return timings_; }

private:
    CandidateRecord timed(const std::function<CandidateRecord()>& evaluate);
    // `gen` generated; `requests(l0)` gives what the approaches ask for.
    CandidateRecord evaluateUntimed(
        int run, int index, GeneratedCandidate gen,
        const std::function<std::vector<SlackRequest>(const std::vector<double>&)>& requests);
    // Sets the slack lengths a request asks for in `system` (solving for them where it
    // must) and where the variant's rest is to be solved from: false with the reason and
    // detail of a failed solve.
    // A calibrated approach starts further fits from `other_slack_mm` and says in `outcome` how it ended.
    bool setRequestedSlack(AnkleSystem& system, const CandidateRecord& rec, const SlackRequest& request,
                           const std::vector<std::vector<double>>& other_slack_mm, Pose& start,
                           CalibratedFitOutcome& outcome, std::string& reason, std::string& detail);
    // Solves a variant, the reference's (request nullptr) or an approach's, into `out`:
    // false, with out's reason and detail, where its slack lengths could not be set.
    // `other_slack_mm`: the slack lengths of the approaches known before this one.
    using VariantSolver = std::function<bool(
        const SlackRequest* request, const std::vector<std::vector<double>>& other_slack_mm, VariantOutcome& out)>;
    bool solveTwoBody(AnkleSystem& system, CandidateRecord& rec, const SlackRequest* request,
                      const std::vector<std::vector<double>>& other_slack_mm, VariantOutcome& out);
    bool solveTree(CandidateRecord& rec, const SlackRequest* request,
                   const std::vector<std::vector<double>>& other_slack_mm, VariantOutcome& out);
    bool solveTreeCalibrated(const CandidateRecord& rec, const std::vector<std::vector<double>>& other_slack_mm,
                             VariantOutcome& out);
    // The reference variant into rec.variants[0] and `reference`; false (with the record's
    // reject fields) if it failed.
    bool solveReference(CandidateRecord& rec, const VariantSolver& solve, VariantOutcome& reference);
    // The approaches after it, until the first that fails.
    void solveApproaches(CandidateRecord& rec, const std::vector<SlackRequest>& requests, const VariantSolver& solve,
                         const VariantOutcome& reference);
    void count(const VariantOutcome& solved);  // into timings_
    AnkleSystem& systemFor(const ModelDescription& model);

    const StudyDescription& study_;
    std::vector<double> base_slack_mm_;  // the calibrated approaches' start, found when first needed
    std::unique_ptr<AnkleSystem> system_;
    EvaluatorTimings timings_;
};

}  // namespace ankle
