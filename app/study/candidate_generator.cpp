#include "app/study/candidate_generator.h"

#include "app/study/candidate_random.h"
#include "description/approach_kinds.h"
#include "description/input_error.h"
#include "description/ligament_laws.h"
#include "description/validate.h"

namespace ankle {
namespace {

// Applies a draw only where that kind of parameter is perturbed; the draw is taken anyway.
struct Perturber {
    CandidateRandom& rng;
    const StudyRun& run;
    const StudyDescription& study;

    void coordinates(Eigen::Vector3d& point_mm) {
        for (int k = 0; k < 3; ++k) {
            const double d = run.geo_mod_mm * rng.uniformSymmetric();
            if (study.perturb_geometry) point_mm[k] += d;
        }
    }
    void material(double& value) {
        const double f = 1.0 + run.mat_mod_pct / 100.0 * rng.uniformSymmetric();
        if (study.perturb_materials) value *= f;
    }
    void radius(double& radius_mm) {
        const double d = run.geo_mod_mm * rng.uniformSymmetric();
        if (study.perturb_radii) radius_mm += d;
    }
    // Every parameter the ligament's law declares perturbable, in the law's order.
    void lawParameters(Ligament& l) {
        const KindSpec* law = findLigamentLaw(l.law);
        if (!law) return;  // validateModel refuses the base model first
        for (const ParameterSpec& spec : law->parameters)
            if (spec.perturbed)
                if (double* v = l.parameters.find(spec.name)) material(*v);
    }
    void sphere(Sphere& s) {
        coordinates(s.centre_mm);
        radius(s.radius_mm);
        material(s.E_MPa);
    }
};

}  // namespace

GeneratedCandidate generateCandidate(const StudyDescription& study, int run_index, int index) {
    const StudyRun& run = study.runs.at(run_index);
    CandidateRandom rng(run.seed, run_index, index, RandomStream::Model);
    GeneratedCandidate c;
    c.model = study.base;
    Perturber p{rng, run, study};
    for (Ligament& l : c.model.ligaments) {
        p.coordinates(l.origin.point_mm);
        p.coordinates(l.insertion.point_mm);
        p.lawParameters(l);
    }
    for (ContactPair& pair : c.model.contacts) {
        p.sphere(pair.first);
        p.sphere(pair.second);
    }
    for (Ligament& l : c.model.ligaments) {
        const double rest_mm = referenceLength(c.model, l);
        const double slack_mm = rest_mm * slackFactorEq2(run.m, rng.uniform01());
        l.slack_kind = SlackKind::Length;
        l.slack_value = slack_mm;
        c.rest_length_mm.push_back(rest_mm);
        c.slack_mm.push_back(slack_mm);
    }
    try {
        validateModel(c.model);
    } catch (const InputError& e) {
        c.invalid_reason = e.message();
    }
    return c;
}

std::vector<std::vector<double>> approachSlackLengths(const StudyDescription& study, int run_index, int index,
                                                      const std::vector<double>& l0_mm) {
    const StudyRun& run = study.runs.at(run_index);
    CandidateRandom rng(run.seed, run_index, index, RandomStream::Approaches);
    const std::function<double()> uniform01 = [&rng] { return rng.uniform01(); };
    const ApproachInput in{l0_mm, run.m, uniform01};
    std::vector<std::vector<double>> out;
    for (const ApproachDescription& a : study.approaches) approachKind(a).slackLengths(a, in, out);
    return out;
}

}  // namespace ankle
