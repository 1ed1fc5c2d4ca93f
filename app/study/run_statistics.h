// The paired statistics of a run: every candidate is solved under every approach, so the
// approaches are compared candidate by candidate. Per approach: a bootstrap interval of the
// mean error and how often it is the closest; per pair: the mean difference with its
// bootstrap interval, the Wilcoxon signed-rank test, Holm's adjustment over the run's
// pairs, and how often the first is the closer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/study/study_types.h"

namespace ankle {

constexpr int kBootstrapResamples = 10000;
// Above this many accepted candidates a run's bootstrap resamples draw this many rows and are
// rescaled (stats::bootstrapMeans): the intervals keep their width and the cost stops growing
// with the study: at any size they cost what the default study's 500 a run cost.
constexpr std::size_t kBootstrapMaxRows = 500;

// How the resamples are drawn, as summary.json's "statistics" says it.
std::string bootstrapRowsDescription();

struct RunStatistics {
    std::vector<ApproachError> approaches;    // avg, max, ci95, best_share, in the order given
    std::vector<PairComparison> comparisons;  // (0,1), (0,2), …, (1,2), …
};

// `errors[k][i]`: approach k's error on accepted candidate i (every approach the same
// candidates, in a fixed order). The bootstrap resamples are seeded by `seed` alone.
RunStatistics pairedStatistics(const std::vector<std::string>& names, const std::vector<std::vector<double>>& errors,
                               std::uint64_t seed, int resamples = kBootstrapResamples,
                               std::size_t max_rows = kBootstrapMaxRows);

// The bootstrap seed of a run: derived from the run's own (recorded) seed.
std::uint64_t bootstrapSeed(std::uint64_t run_seed);

// The accepted candidates' errors of run `run` from its records, in candidate order:
// errors[k][i] for approach k (of `approaches` approaches).
std::vector<std::vector<double>> acceptedErrors(const std::vector<const CandidateRecord*>& sorted, int run,
                                                std::size_t approaches);

// Fills each run's errors' intervals and best shares and its comparisons, from the run's
// accepted_errors.
void addPairedStatistics(const StudyDescription& study, StudySummary& summary);

}  // namespace ankle
