// summarize() and summaryJson() on hand-made records: every statistic follows its
// definition, the order of the records does not matter, and rejections are counted by
// reason and variant.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/common/json_reader.h"
#include "app/study/study_summary.h"
#include "support/reference_model.h"

namespace ankle {
namespace {

StudyDescription twoRunStudy() {
    StudyDescription s;
    s.name = "hand-made";
    s.base = test::referenceModel();
    for (const char* id : {"x", "y"}) {
        StudyRun r;
        r.id = id;
        r.candidates = 3;
        s.runs.push_back(r);
    }
    return s;
}

CandidateRecord accepted(int run, int index, double prestrain0, double error_scale) {
    const StudyDescription s = twoRunStudy();
    CandidateRecord c;
    c.run = run;
    c.index = index;
    c.accepted = true;
    c.prestrain.assign(s.base.ligaments.size(), 0.01);
    c.prestrain[0] = prestrain0;
    const size_t n_approaches = approachNames(s).size();
    for (size_t k = 0; k < n_approaches; ++k) {
        VariantResult& a = c.variants.emplace_back();
        a.solved = true;
        a.error = error_scale * (k + 1);
    }
    return c;
}

CandidateRecord rejected(int run, int index, const std::string& reason, const std::string& variant) {
    CandidateRecord c;
    c.run = run;
    c.index = index;
    c.reject_reason = reason;
    c.failed_variant = variant;
    return c;
}

std::vector<CandidateRecord> records() {
    return {accepted(0, 0, 0.02, 1.0),
            accepted(0, 1, -0.01, 3.0),
            rejected(0, 2, "unstable", "reference"),
            accepted(1, 0, 0.04, 2.0),
            rejected(1, 1, "no_convergence", "2% shortening"),
            rejected(1, 2, "no_convergence", "2% shortening")};
}

TEST(StudySummary, StatisticsFollowTheirDefinitions) {
    const StudyDescription study = twoRunStudy();
    const StudySummary s = summarize(study, records());
    ASSERT_EQ(s.runs.size(), 2u);
    EXPECT_EQ(s.candidates, 6);
    EXPECT_EQ(s.accepted, 3);
    EXPECT_DOUBLE_EQ(s.success_ratio, 0.5);
    const RunSummary& x = s.runs[0];
    EXPECT_EQ(x.candidates, 3);
    EXPECT_EQ(x.accepted, 2);
    // A slack ligament (prestrain ≤ 0) counts as 0 % in the mean and in the slack share.
    EXPECT_DOUBLE_EQ(x.prestrain[0].mean_pct, (2.0 + 0.0) / 2);
    EXPECT_DOUBLE_EQ(x.prestrain[0].max_pct, 2.0);
    EXPECT_DOUBLE_EQ(x.prestrain[0].slack_share, 0.5);
    EXPECT_DOUBLE_EQ(x.prestrain[1].mean_pct, 1.0);
    EXPECT_DOUBLE_EQ(x.prestrain[1].slack_share, 0.0);
    ASSERT_EQ(x.errors.size(), approachNames(study).size());
    for (size_t k = 0; k < x.errors.size(); ++k) {
        EXPECT_DOUBLE_EQ(x.errors[k].avg, 2.0 * (k + 1));  // mean of 1(k+1) and 3(k+1)
        EXPECT_DOUBLE_EQ(x.errors[k].max, 3.0 * (k + 1));
    }
    EXPECT_EQ(x.rejections, (std::vector<std::pair<std::string, int>>{{"unstable (reference)", 1}}));
    EXPECT_EQ(s.runs[1].rejections, (std::vector<std::pair<std::string, int>>{{"no_convergence (2% shortening)", 2}}));
}

TEST(StudySummary, TheOrderOfTheRecordsDoesNotMatter) {
    const StudyDescription study = twoRunStudy();
    std::vector<CandidateRecord> r = records();
    const std::string forward = summaryJson(study, summarize(study, r));
    std::reverse(r.begin(), r.end());
    EXPECT_EQ(summaryJson(study, summarize(study, r)), forward);
}

TEST(StudySummary, ARunWithNothingAcceptedHasNoAverages) {
    const StudyDescription study = twoRunStudy();
    const StudySummary s = summarize(study, {rejected(0, 0, "unstable", "reference")});
    EXPECT_EQ(s.runs[0].accepted, 0);
    EXPECT_TRUE(std::isnan(s.runs[0].prestrain[0].mean_pct));
    EXPECT_TRUE(std::isnan(s.runs[0].errors[0].avg));
    EXPECT_EQ(s.runs[1].candidates, 0);
    // NaN is written as null, so the file is valid JSON.
    const JsonDocument doc = parseJson(summaryJson(study, s));
    const JsonValue& v = doc.root();
    EXPECT_TRUE(v.at("runs").asArray()[0].at("error_deg").at("strain-free").at("avg").isNull());
}

// The streaming summary keeps every accepted candidate's errors and, for the report, an
// evenly spread sample: all of a run's accepted models up to twice the sample size, then
// every 2^k-th, in candidate order.
TEST(SummaryAccumulator, KeepsEveryErrorAndAnEvenSampleOfTheModels) {
    StudyDescription study = twoRunStudy();
    study.runs[0].candidates = 12;
    SummaryAccumulator acc(study, 2);
    std::vector<CandidateRecord> all;
    for (int j = 0; j < 12; ++j)
        all.push_back(j == 3 ? rejected(0, j, "unstable", "reference") : accepted(0, j, 0.01 * j, 1.0 + j));
    for (const CandidateRecord& c : all) acc.add(c);
    const StudySummary s = acc.finish();
    EXPECT_EQ(summaryJson(study, s), summaryJson(study, summarize(study, all)));
    ASSERT_EQ(s.runs[0].accepted_errors.size(), approachNames(study).size());
    ASSERT_EQ(s.runs[0].accepted_errors[0].size(), 11u);
    EXPECT_EQ(s.runs[0].accepted_errors[1][3], 2 * (1.0 + 4));  // the 4th accepted is candidate 4
    // 11 accepted, at most 4 kept: positions 0, 4, 8 among the accepted (candidates 0, 5, 9),
    // and the rejected one, in candidate order.
    std::vector<int> kept;
    for (const CandidateRecord& c : acc.takeReportRecords()) kept.push_back(c.index);
    EXPECT_EQ(kept, (std::vector<int>{0, 3, 5, 9}));
}

}  // namespace
}  // namespace ankle
