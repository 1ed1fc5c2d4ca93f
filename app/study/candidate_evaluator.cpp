#include "app/study/candidate_evaluator.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>

#include "app/study/base_response.h"
#include "app/study/calibrated_fit.h"
#include "app/study/candidate_generator.h"
#include "app/study/error_metric.h"
#include "app/study/variant_sweep.h"
#include "description/validate.h"
#include "model/neutral_zone.h"
#include "model/pose_angles.h"
#include "model/rest_strain.h"
#include "model/tree_rest_strain.h"

namespace ankle {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

RestResponse restResponse(const VariantOutcome& v) {
    // The tree's from its rest, as its curve is: exactly {0, 0, 0} where there is no zone.
    if (v.tree) return {0, v.response_lo - v.rest_response, v.response_hi - v.rest_response};
    const double rest = jointAngles(v.rest_pose).flexion_deg;
    if (v.zone.lo.empty()) return {rest, rest, rest};
    return {rest, v.zone.lo[0], v.zone.hi[0]};  // theta_deg comes first
}

// Every ligament's index, for a rest-strain solve that sets them all.
std::vector<int> allLigaments(int n) {
    std::vector<int> which(n);
    for (int i = 0; i < n; ++i) which[i] = i;
    return which;
}

std::vector<double> loadSteps(const Load& load) {
    std::vector<double> m;
    for (int k = 0; k < load.steps; ++k) m.push_back(load.sweepAt(k));
    return m;
}

// The slack lengths of every approach but k that are known before approach k: those given
// outright, and those solved for by an approach before it.
std::vector<std::vector<double>> otherSlack(const std::vector<SlackRequest>& requests, const CandidateRecord& rec,
                                            size_t k) {
    std::vector<std::vector<double>> other;
    if (requests[k].rule != SlackRule::Calibrated) return other;
    for (size_t j = 0; j < requests.size(); ++j) {
        if (j == k) continue;
        if (requests[j].rule == SlackRule::Given) other.push_back(requests[j].slack_mm);
        else if (j < rec.approachCount()) other.push_back(rec.approach(j).slack_mm);
    }
    return other;
}

}  // namespace

EvaluatorTimings& EvaluatorTimings::operator+=(const EvaluatorTimings& o) {
    generate_s += o.generate_s;
    setup_s += o.setup_s;
    reference_s += o.reference_s;
    approaches_s += o.approaches_s;
    zone_s += o.zone_s;
    zones += o.zones;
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

CandidateRecord CandidateEvaluator::timed(const std::function<CandidateRecord()>& evaluate) {
    const auto start = Clock::now();
    CandidateRecord rec = evaluate();
    const double s = secondsSince(start);
    ++timings_.candidates;
    timings_.total_s += s;
    if (s > EvaluatorTimings::kSlowCandidate_s) {
        ++timings_.slow_candidates;
        timings_.slow_s += s;
    }
    return rec;
}

CandidateRecord CandidateEvaluator::evaluate(int run, int index) {
    return timed([&] {
        const auto t0 = Clock::now();
        GeneratedCandidate gen = generateCandidate(study_, run, index);
        timings_.generate_s += secondsSince(t0);
        return evaluateUntimed(run, index, std::move(gen), [&](const std::vector<double>& l0_mm) {
            return approachRequests(study_, run, index, l0_mm);
        });
    });
}

CandidateRecord CandidateEvaluator::evaluateInputs(int run, const CandidateInputs& inputs) {
    return timed([&] {
        const auto t0 = Clock::now();
        GeneratedCandidate gen = generateCandidateFrom(study_, run, inputs.model_u);
        timings_.generate_s += secondsSince(t0);
        return evaluateUntimed(run, -1, std::move(gen), [&](const std::vector<double>& l0_mm) {
            return approachRequestsFrom(study_, run, inputs.approach_u, l0_mm);
        });
    });
}

bool CandidateEvaluator::setRequestedSlack(AnkleSystem& system, const CandidateRecord& rec, const SlackRequest& request,
                                           const std::vector<std::vector<double>>& other_slack_mm, Pose& start,
                                           CalibratedFitOutcome& outcome, std::string& reason, std::string& detail) {
    JointForces& forces = system.updForces();
    const int n_lig = forces.ligamentCount();
    switch (request.rule) {
        case SlackRule::Given:
            for (int i = 0; i < n_lig; ++i) forces.setSlackLength(i, request.slack_mm.at(i));
            return true;
        case SlackRule::RestStrain: {
            const RestStrainSolution rs =
                solveRestStrains(system, allLigaments(n_lig), request.rest_strain, rec.model.solver);
            start = rs.rest;  // the equilibrium the slack lengths were solved for
            if (rs.solved) return true;
            reason = restStrainFailureName(rs.failure);
            detail = "rest strains: " + rs.detail;
            return false;
        }
        case SlackRule::Calibrated: {
            // The candidate's geometry and materials, fitted to its reference curve from the
            // nominal slack lengths, then from the other approaches' and seeded points.
            if (base_slack_mm_.empty()) base_slack_mm_ = baseSlackLengths_mm(study_);
            if (base_slack_mm_.empty()) {
                reason = "no_convergence";
                detail = "calibration: the base model's rest strains have no rest to start from";
                return false;
            }
            const CalibratedSlack fit = fitCalibratedSlack(rec, base_slack_mm_, other_slack_mm,
                                                           study_.runs.at(rec.run).seed, rec.run, rec.index);
            outcome = fit.outcome;
            if (fit.solved) {
                for (int i = 0; i < n_lig; ++i) forces.setSlackLength(i, fit.slack_mm.at(i));
                return true;
            }
            reason = "no_convergence";
            detail = fit.detail;
            return false;
        }
    }
    return false;
}

CandidateRecord CandidateEvaluator::evaluateUntimed(
    int run, int index, GeneratedCandidate gen,
    const std::function<std::vector<SlackRequest>(const std::vector<double>&)>& requests_of) {
    CandidateRecord rec;
    rec.run = run;
    rec.index = index;

    rec.model = std::move(gen.model);
    rec.reference().slack_mm = std::move(gen.slack_mm);
    rec.rest_strain_target = std::move(gen.rest_strain_target);
    if (!gen.invalid_reason.empty()) {
        rec.reject_reason = "invalid_geometry";
        rec.failed_variant = "geometry";
        rec.reject_detail = gen.invalid_reason;
        return rec;
    }

    AnkleSystem* system = nullptr;
    if (fitsTwoBodyPath(rec.model)) {
        const auto t0 = Clock::now();
        system = &systemFor(rec.model);
        timings_.setup_s += secondsSince(t0);
    }
    const VariantSolver solve = [&](const SlackRequest* request, const std::vector<std::vector<double>>& other_slack_mm,
                                    VariantOutcome& out) {
        return system ? solveTwoBody(*system, rec, request, other_slack_mm, out)
                      : solveTree(rec, request, other_slack_mm, out);
    };
    VariantOutcome reference;
    if (solveReference(rec, solve, reference)) solveApproaches(rec, requests_of(rec.rest_length_mm), solve, reference);
    rec.accepted = rec.reject_reason.empty();
    return rec;
}

bool CandidateEvaluator::solveTwoBody(AnkleSystem& system, CandidateRecord& rec, const SlackRequest* request,
                                      const std::vector<std::vector<double>>& other_slack_mm, VariantOutcome& out) {
    const int n_lig = system.forces().ligamentCount();
    Pose start;
    if (request) {
        const bool slack_set =
            setRequestedSlack(system, rec, *request, other_slack_mm, start, out.fit, out.reason, out.detail);
        for (int i = 0; i < n_lig; ++i) out.slack_mm.push_back(system.forces().ligament(i).slack_mm);
        if (!slack_set) return false;
    } else if (!rec.rest_strain_target.empty()) {
        // The reference's slack lengths hold the drawn target strains at its own rest,
        // solved with it.
        const RestStrainSolution rs =
            solveRestStrains(system, allLigaments(n_lig), rec.rest_strain_target, rec.model.solver);
        std::vector<double>& slack_mm = rec.reference().slack_mm;
        for (int i = 0; i < n_lig; ++i) rec.model.ligaments[i].slack_value = slack_mm[i] = rs.slack_mm[i];
        if (!rs.solved) {
            out.reason = restStrainFailureName(rs.failure);
            out.detail = "rest strains: " + rs.detail;
            return false;
        }
        start = rs.rest;
    }
    std::vector<double> slack_mm = std::move(out.slack_mm);
    const CalibratedFitOutcome fit = out.fit;
    // The reference is the candidate as the study made it: whether an ankle would take it.
    out = solveVariant(system, rec.model, start, request == nullptr);
    out.slack_mm = std::move(slack_mm);
    out.fit = fit;
    return true;
}

// Fitted to the candidate's own response curve, as on the two-body path.
bool CandidateEvaluator::solveTreeCalibrated(const CandidateRecord& rec,
                                             const std::vector<std::vector<double>>& other_slack_mm,
                                             VariantOutcome& out) {
    if (base_slack_mm_.empty()) base_slack_mm_ = baseSlackLengths_mm(study_);
    const CalibratedSlack fit =
        fitCalibratedSlack(rec, base_slack_mm_, other_slack_mm, study_.runs.at(rec.run).seed, rec.run, rec.index);
    if (!fit.solved) {
        out.slack_mm = base_slack_mm_;  // where the fit started: the record has a slack per ligament
        out.fit = fit.outcome;
        out.reason = "no_convergence";
        out.detail = fit.detail;
        return false;
    }
    ModelDescription model = rec.model;
    for (size_t i = 0; i < model.ligaments.size(); ++i) model.ligaments[i].slack_value = fit.slack_mm.at(i);
    out = solveTreeVariant(model);
    out.slack_mm = fit.slack_mm;
    out.fit = fit.outcome;
    return true;
}

bool CandidateEvaluator::solveTree(CandidateRecord& rec, const SlackRequest* request,
                                   const std::vector<std::vector<double>>& other_slack_mm, VariantOutcome& out) {
    if (request && request->rule == SlackRule::Calibrated) return solveTreeCalibrated(rec, other_slack_mm, out);
    ModelDescription model = rec.model;
    const int n_lig = static_cast<int>(model.ligaments.size());
    // The targets of a rest-strain solve: an approach's, or the reference's drawn ones.
    const std::vector<double>* rest_strain = request ? nullptr : &rec.rest_strain_target;
    if (request) {
        if (request->rule == SlackRule::RestStrain) rest_strain = &request->rest_strain;
        else
            for (int i = 0; i < n_lig; ++i) model.ligaments[i].slack_value = request->slack_mm.at(i);
    }
    std::optional<Eigen::VectorXd> start;  // a rest-strain solve's rest
    if (rest_strain && !rest_strain->empty()) {
        // As on the two-body path: the slack lengths that hold the strains at the variant's
        // own rest, solved with it; the reference's are the candidate's.
        MultibodySystem system(model);
        const TreeRestStrainSolution rs = solveTreeRestStrains(system, allLigaments(n_lig), *rest_strain, model.solver);
        for (int i = 0; i < n_lig; ++i) model.ligaments[i].slack_value = rs.slack_mm[i];
        if (!request)
            for (int i = 0; i < n_lig; ++i)
                rec.model.ligaments[i].slack_value = rec.reference().slack_mm[i] = rs.slack_mm[i];
        if (!rs.solved) {
            out.slack_mm = rs.slack_mm;
            out.reason = restStrainFailureName(rs.failure);
            out.detail = "rest strains: " + rs.detail;
            return false;
        }
        start = rs.q;
    }
    std::vector<double> slack_mm;
    for (const Ligament& l : model.ligaments) slack_mm.push_back(l.slack_value);
    out = solveTreeVariant(model, start);
    out.slack_mm = std::move(slack_mm);
    return true;
}

bool CandidateEvaluator::solveReference(CandidateRecord& rec, const VariantSolver& solve, VariantOutcome& reference) {
    const auto t0 = Clock::now();
    const bool attempted = solve(nullptr, {}, reference);
    timings_.reference_s += secondsSince(t0);
    VariantResult& result = rec.reference();
    if (attempted) {
        count(reference);
        result.zone = reference.zone;
        result.stats = reference.stats;
        rec.solves = reference.stats.solves;
    }
    if (!reference.solved) {
        rec.reject_reason = reference.reason;
        rec.failed_variant = "reference";
        rec.reject_detail = reference.detail;
        return false;
    }
    result.solved = true;
    result.curve = reference.curve;
    result.rest = reference.rest;
    result.warnings = reference.warnings;
    rec.rest_length_mm = reference.rest_length_mm;
    for (size_t i = 0; i < rec.rest_length_mm.size(); ++i)
        rec.prestrain.push_back((rec.rest_length_mm[i] - result.slack_mm[i]) / result.slack_mm[i]);
    return true;
}

void CandidateEvaluator::solveApproaches(CandidateRecord& rec, const std::vector<SlackRequest>& requests,
                                         const VariantSolver& solve, const VariantOutcome& reference) {
    // Each from the lengths at the reference rest, in order; the first failure rejects the
    // candidate and the rest are not solved.
    const std::vector<std::string> names = approachNames(study_);
    const RestResponse reference_rest = restResponse(reference);
    const std::vector<double> steps = loadSteps(rec.model.load);
    const auto t0 = Clock::now();
    for (size_t k = 0; k < names.size(); ++k) {
        VariantOutcome approach;
        const bool attempted = solve(&requests[k], otherSlack(requests, rec, k), approach);
        VariantResult& result = rec.variants.emplace_back();
        result.slack_mm = std::move(approach.slack_mm);
        result.fit = approach.fit;
        if (attempted) {
            count(approach);
            result.zone = approach.zone;
            if (!approach.zone.lo.empty()) result.rest = approach.rest;
            result.stats = approach.stats;
            result.curve = approach.curve;
            rec.solves += approach.stats.solves;
        }
        if (!approach.solved) {
            rec.reject_reason = approach.reason;
            rec.failed_variant = names[k];
            rec.reject_detail = approach.detail;
            break;
        }
        result.solved = true;
        result.error = meanAbsoluteDifference(approach.curve, rec.reference().curve);
        result.error_range =
            errorRangeOverZones(approach.curve, restResponse(approach), rec.reference().curve, reference_rest, steps);
        // The two sums differ in their last bits: the range holds the error by construction.
        result.error_range[0] = std::min(result.error_range[0], result.error);
        result.error_range[1] = std::max(result.error_range[1], result.error);
    }
    timings_.approaches_s += secondsSince(t0);
}

void CandidateEvaluator::count(const VariantOutcome& v) {
    ++timings_.variants_solved;
    timings_.zone_s += v.zone_s;
    timings_.zones += v.zone.exists;
}

}  // namespace ankle
