#include "app/study/candidate_evaluator.h"

#include <chrono>

#include "app/study/candidate_generator.h"
#include "app/study/error_metric.h"
#include "app/study/variant_sweep.h"
#include "model/pose_angles.h"

namespace ankle {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

}  // namespace

EvaluatorTimings& EvaluatorTimings::operator+=(const EvaluatorTimings& o) {
    generate_s += o.generate_s;
    setup_s += o.setup_s;
    reference_s += o.reference_s;
    approaches_s += o.approaches_s;
    systems_built += o.systems_built;
    variants_solved += o.variants_solved;
    candidates += o.candidates;
    slow_candidates += o.slow_candidates;
    slow_s += o.slow_s;
    total_s += o.total_s;
    return *this;
}

AnkleSystem& CandidateEvaluator::systemFor(const ModelDescription& model) {
    if (!system_ || !system_->reset(model)) {
        system_ = std::make_unique<AnkleSystem>(model);
        ++timings_.systems_built;
    }
    return *system_;
}

CandidateRecord CandidateEvaluator::evaluate(int run, int index) {
    const auto start = Clock::now();
    CandidateRecord rec = evaluateUntimed(run, index);
    const double s = secondsSince(start);
    ++timings_.candidates;
    timings_.total_s += s;
    if (s > EvaluatorTimings::kSlowCandidate_s) {
        ++timings_.slow_candidates;
        timings_.slow_s += s;
    }
    return rec;
}

CandidateRecord CandidateEvaluator::evaluateUntimed(int run, int index) {
    CandidateRecord rec;
    rec.run = run;
    rec.index = index;

    auto t0 = Clock::now();
    GeneratedCandidate gen = generateCandidate(study_, run, index);
    rec.model = std::move(gen.model);
    rec.slack_mm = std::move(gen.slack_mm);
    timings_.generate_s += secondsSince(t0);
    if (!gen.invalid_reason.empty()) {
        rec.reject_reason = "invalid_geometry";
        rec.failed_variant = "geometry";
        rec.reject_detail = gen.invalid_reason;
        return rec;
    }

    t0 = Clock::now();
    AnkleSystem& system = systemFor(rec.model);
    timings_.setup_s += secondsSince(t0);

    // The reference: the perturbed model with its Eq. (2) slack lengths.
    t0 = Clock::now();
    const VariantOutcome reference = solveVariant(system, rec.model);
    timings_.reference_s += secondsSince(t0);
    ++timings_.variants_solved;
    rec.reference_stats = reference.stats;
    rec.solves = reference.stats.solves;
    const int n_lig = system.forces().ligamentCount();
    if (!reference.solved) {
        rec.reject_reason = reference.reason;
        rec.failed_variant = "reference";
        rec.reject_detail = reference.detail;
        return rec;
    }
    rec.reference = reference.curve;
    const JointAngles rest_angles = jointAngles(reference.rest);
    rec.rest_theta_deg = rest_angles.flexion_deg;
    rec.rest_x_mm = reference.rest.p_mm.x();
    rec.rest_y_mm = reference.rest.p_mm.y();
    rec.rest_inversion_deg = rest_angles.inversion_deg;
    rec.rest_internal_rotation_deg = rest_angles.internal_rotation_deg;
    rec.rest_z_mm = reference.rest.p_mm.z();
    for (int i = 0; i < n_lig; ++i) {
        const double l0_mm = system.forces().ligament(i).distance(reference.rest);
        rec.rest_length_mm.push_back(l0_mm);
        rec.prestrain.push_back((l0_mm - rec.slack_mm[i]) / rec.slack_mm[i]);
    }

    // The approaches, each from the lengths at the reference rest, in order; the first
    // failure rejects the candidate and the rest are not solved.
    const std::vector<std::string> names = approachNames(study_.random_approaches);
    const std::vector<std::vector<double>> slack = approachSlackLengths(study_, run, index, rec.rest_length_mm);
    t0 = Clock::now();
    for (size_t k = 0; k < names.size(); ++k) {
        JointForces& forces = system.updForces();
        for (int i = 0; i < n_lig; ++i) forces.setSlackLength(i, slack[k][i]);
        const VariantOutcome approach = solveVariant(system, rec.model);
        ++timings_.variants_solved;
        rec.approach_slack_mm.push_back(slack[k]);
        rec.approach_stats.push_back(approach.stats);
        rec.approaches.push_back(approach.curve);
        rec.solves += approach.stats.solves;
        if (!approach.solved) {
            rec.reject_reason = approach.reason;
            rec.failed_variant = names[k];
            rec.reject_detail = approach.detail;
            break;
        }
        rec.error_deg.push_back(meanAbsoluteDifference_deg(approach.curve, rec.reference));
    }
    timings_.approaches_s += secondsSince(t0);
    rec.accepted = rec.reject_reason.empty();
    return rec;
}

}  // namespace ankle
