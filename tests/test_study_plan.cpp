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

TEST(StudyPlan, OverridesTheCandidateCount) {
    StudyDescription s = threeRuns();
    overrideCandidateCount(s, 9);
    EXPECT_EQ(totalCandidates(s), 27);
    EXPECT_THROW(overrideCandidateCount(s, 0), std::invalid_argument);
    EXPECT_THROW(overrideCandidateCount(s, 0x7fffffff), std::invalid_argument);
}

}  // namespace
}  // namespace ankle
