// The sensitivity analysis' inputs: a candidate made from given uniforms is the candidate
// its own streams make, and every draw belongs to the group it perturbs.
#include <gtest/gtest.h>

#include <set>

#include "app/study/candidate_generator.h"
#include "app/study/candidate_random.h"
#include "app/study/sensitivity_analysis.h"
#include "xml/study_reader.h"

using namespace ankle;

TEST(SensitivityInputs, GivenUniformsReproduceTheCandidate) {
    const StudyDescription study = readDefaultStudy();
    const InputGroups groups = candidateInputGroups(study);
    for (int run = 0; run < 2; ++run)
        for (int j = 0; j < 5; ++j) {
            CandidateRandom model(study.runs[run].seed, run, j, RandomStream::Model);
            CandidateRandom approach(study.runs[run].seed, run, j, RandomStream::Approaches);
            CandidateInputs u;
            for (std::size_t i = 0; i < groups.model.size(); ++i) u.model_u.push_back(model.uniform01());
            for (std::size_t i = 0; i < groups.approach.size(); ++i) u.approach_u.push_back(approach.uniform01());
            const GeneratedCandidate a = generateCandidate(study, run, j);
            const GeneratedCandidate b = generateCandidateFrom(study, run, u.model_u);
            EXPECT_EQ(a.slack_mm, b.slack_mm);
            EXPECT_EQ(a.rest_length_mm, b.rest_length_mm);
            EXPECT_EQ(a.model.contacts[0].first.centre_mm, b.model.contacts[0].first.centre_mm);
            EXPECT_EQ(approachSlackLengths(study, run, j, a.rest_length_mm),
                      approachSlackLengthsFrom(study, run, u.approach_u, a.rest_length_mm));
        }
}

TEST(SensitivityInputs, GroupsOfTheDefaultStudy) {
    const StudyDescription study = readDefaultStudy();
    const SensitivityPlan plan = planSensitivity(study, study.runs[0].id, 16);
    const std::set<std::string> groups(plan.groups.begin(), plan.groups.end());
    for (const Ligament& l : study.base.ligaments)
        for (const char* what : {" attachments", " material", " slack factor"})
            EXPECT_TRUE(groups.count(l.name + what)) << l.name + what;
    EXPECT_TRUE(groups.count("contact centres"));
    EXPECT_TRUE(groups.count("moduli"));
    EXPECT_TRUE(groups.count("Eq. (2) of the approaches"));
    EXPECT_EQ(groups.size(), 3 * study.base.ligaments.size() + 3 + (study.perturb_radii ? 1 : 0));
    EXPECT_THROW(planSensitivity(study, study.runs[0].id, 1000), std::invalid_argument);
    EXPECT_THROW(planSensitivity(study, "no such run", 16), std::invalid_argument);
}
