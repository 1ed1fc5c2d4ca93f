// The study plan on its own: shard parsing, ordinals across runs, and shards that
// partition the candidates.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "app/study/study_plan.h"

namespace ankle {
namespace {

StudyDescription threeRuns() {
    StudyDescription s;
    for (int n : {4, 0, 3}) {
        StudyRun r;
        r.candidates = n;
        s.runs.push_back(r);
    }
    return s;
}

TEST(StudyPlan, ParsesShards) {
    const Shard s = parseShard("2/5");
    EXPECT_EQ(s.index, 2);
    EXPECT_EQ(s.count, 5);
    EXPECT_EQ(s.str(), "2/5");
    EXPECT_TRUE(parseShard("0/1").whole());
    for (const char* bad : {"", "1", "5/5", "3/2", "-1/2", "1/0", "a/2", "1/2x", "1 /2", "99999999999/2"})
        EXPECT_THROW(parseShard(bad), std::invalid_argument) << bad;
}

TEST(StudyPlan, OrdinalsRunAcrossRuns) {
    const StudyDescription s = threeRuns();
    EXPECT_EQ(totalCandidates(s), 7);
    EXPECT_EQ(ordinalOf(s, 0, 3), 3);
    EXPECT_EQ(ordinalOf(s, 2, 0), 4);
    EXPECT_EQ(ordinalOf(s, 2, 2), 6);
    const std::vector<CandidateId> all = planCandidates(s, Shard{});
    ASSERT_EQ(all.size(), 7u);
    for (size_t k = 0; k < all.size(); ++k) {
        EXPECT_EQ(all[k].ordinal, static_cast<int>(k));
        EXPECT_EQ(ordinalOf(s, all[k].run, all[k].index), all[k].ordinal);
    }
}

TEST(StudyPlan, ShardsPartitionTheCandidates) {
    const StudyDescription s = threeRuns();
    std::set<int> seen;
    for (int k = 0; k < 3; ++k)
        for (const CandidateId& c : planCandidates(s, Shard{k, 3})) {
            EXPECT_EQ(c.ordinal % 3, k);
            EXPECT_TRUE(seen.insert(c.ordinal).second) << "ordinal " << c.ordinal << " in two shards";
        }
    EXPECT_EQ(seen.size(), 7u);
}

// The computed plan is the listed one, position by position, for any share (and a run of
// no candidates in between).
TEST(StudyPlan, AViewIsTheListedPlan) {
    StudyDescription study = threeRuns();
    study.runs[1].candidates = 0;
    for (const Shard shard : {Shard{}, Shard{0, 3}, Shard{2, 3}, Shard{4, 7}, Shard{9, 10}}) {
        const std::vector<CandidateId> listed = planCandidates(study, shard);
        const PlanView view(study, shard);
        ASSERT_EQ(view.size(), listed.size()) << shard.str();
        for (std::size_t p = 0; p < listed.size(); ++p) {
            EXPECT_EQ(view[p].run, listed[p].run);
            EXPECT_EQ(view[p].index, listed[p].index);
            EXPECT_EQ(view[p].ordinal, listed[p].ordinal);
        }
    }
}

TEST(StudyPlan, OverridesTheCandidateCount) {
    StudyDescription s = threeRuns();
    overrideCandidateCount(s, 9);
    EXPECT_EQ(totalCandidates(s), 27);
    EXPECT_THROW(overrideCandidateCount(s, 0), std::invalid_argument);
    EXPECT_THROW(overrideCandidateCount(s, 0x7fffffff), std::invalid_argument);
}

}  // namespace
}  // namespace ankle
