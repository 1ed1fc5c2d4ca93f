// Global sensitivity of one run (`ankle sensitivity`): Sobol first-order and total indices
// (app/stats/sobol.h: Saltelli's sampling, Jansen's estimators, bootstrap intervals) of each
// approach's error and of the reference Δθ at the two extreme loads, over the groups of the
// run's random inputs (candidateInputGroups: each ligament's attachments, material and slack
// factor, the contact centres, the moduli, and the approaches' Eq. (2) draws).
//
// Base sample j (rows j of A and B) depends only on (run seed, j), so shards (j % N == K)
// and their merge give the same bytes as an unsharded analysis, for any thread count.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/stats/sobol.h"
#include "app/study/study_plan.h"
#include "app/study/study_types.h"

namespace ankle {

constexpr int kSensitivityDefaultSamples = 1024;
constexpr int kSensitivityBootstrap = 1000;

struct SensitivityPlan {
    int run = 0;
    int samples = 0;                   // N, a power of two
    std::vector<std::string> groups;   // in first-draw order
    std::vector<int> group_of;         // per input column (model draws, then approach draws); −1: not perturbed
    int model_inputs = 0;              // the first columns are the Model stream's
    std::uint64_t seed = 0;            // of the base samples, from the run's seed
    std::vector<std::string> outputs;  // each approach's error, then the reference Δθ at the extreme loads
};

// Throws InputError-free std::invalid_argument with the message for a bad run id or sample count.
SensitivityPlan planSensitivity(const StudyDescription& study, const std::string& run_id, int samples);

// The outputs of base sample j: values[m][o] for the evaluations A_j, B_j, AB_0,j, …
// (m = 0, 1, 2 + g), NaN where the model was rejected.
struct SampleOutputs {
    int j = 0;
    std::vector<std::vector<double>> values;
};

// Evaluates the shard's base samples on `threads` workers; `deliver` gets them in j order.
// Returns the models evaluated per second of wall time.
double evaluateSensitivity(const StudyDescription& study, const SensitivityPlan& plan, const Shard& shard, int threads,
                           bool progress, const std::function<void(SampleOutputs&&)>& deliver);

std::string sampleJsonLine(const SampleOutputs& s);
SampleOutputs parseSampleLine(const std::string& line);

struct OutputSensitivity {
    std::string output;
    int used = 0;  // base samples whose k + 2 models were all accepted
    stats::SobolIndices indices;
};

// The indices of every output over `samples` (all N base samples, in j order).
std::vector<OutputSensitivity> sobolIndicesOf(const SensitivityPlan& plan, const std::vector<SampleOutputs>& samples);

// sensitivity.json.
std::string sensitivityJson(const StudyDescription& study, const SensitivityPlan& plan,
                            const std::vector<OutputSensitivity>& result);

}  // namespace ankle
