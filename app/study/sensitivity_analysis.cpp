#include "app/study/sensitivity_analysis.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>

#include "app/common/json_reader.h"
#include "app/common/json_writer.h"
#include "app/study/candidate_generator.h"
#include "app/study/candidate_random.h"
#include "app/study/parallel_evaluation.h"
#include "app/study/study_progress.h"
#include "description/response_quantity.h"

namespace ankle {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Rows j of A and B: uniforms in [0, 1) from a generator seeded by (plan seed, j) alone.
void baseRows(const SensitivityPlan& plan, int j, std::vector<double>& a, std::vector<double>& b) {
    std::mt19937_64 rng(splitMix64(plan.seed ^ splitMix64(static_cast<std::uint64_t>(j) + 1)));
    const std::size_t d = plan.group_of.size();
    a.resize(d);
    b.resize(d);
    for (double& x : a) x = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    for (double& x : b) x = static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

std::vector<double> outputsOf(const CandidateRecord& rec, std::size_t outputs) {
    std::vector<double> v(outputs, kNaN);
    if (!rec.accepted) return v;
    const std::vector<double> errors = rec.errors();
    const std::size_t k = errors.size();
    for (std::size_t i = 0; i < k && i < outputs; ++i) v[i] = errors[i];
    if (const Curve& reference = rec.reference().curve; !reference.response.empty() && outputs >= k + 2) {
        v[k] = reference.response.front();
        v[k + 1] = reference.response.back();
    }
    return v;
}

}  // namespace

SensitivityPlan planSensitivity(const StudyDescription& study, const std::string& run_id, int samples) {
    SensitivityPlan plan;
    plan.run = -1;
    for (std::size_t r = 0; r < study.runs.size(); ++r)
        if (study.runs[r].id == run_id) plan.run = static_cast<int>(r);
    if (plan.run < 0) {
        std::string ids;
        for (const StudyRun& r : study.runs) ids += (ids.empty() ? "" : ", ") + r.id;
        throw std::invalid_argument("--run " + run_id + ": no such run in the study (its runs: " + ids + ")");
    }
    if (samples < 2 || (samples & (samples - 1)) != 0)
        throw std::invalid_argument("--samples " + std::to_string(samples) +
                                    ": must be a power of two (≥ 2), e.g. 1024");
    plan.samples = samples;
    const InputGroups groups = candidateInputGroups(study);
    plan.model_inputs = static_cast<int>(groups.model.size());
    auto add = [&](const std::string& g) {
        if (g.empty()) return plan.group_of.push_back(-1);
        auto it = std::find(plan.groups.begin(), plan.groups.end(), g);
        if (it == plan.groups.end()) it = plan.groups.insert(plan.groups.end(), g);
        plan.group_of.push_back(static_cast<int>(it - plan.groups.begin()));
    };
    for (const std::string& g : groups.model) add(g);
    for (const std::string& g : groups.approach) add(g);
    plan.seed = splitMix64(splitMix64(study.runs[plan.run].seed) ^ 0x736f626f6c53414cULL /* "sobolSAL" */);
    plan.outputs = approachNames(study);
    for (std::string& o : plan.outputs) o = "error of " + o;
    // The reference's response at the sweep's two ends: "reference dtheta at -5 N·m",
    // "reference displacement at 100 N".
    const Load& load = study.base.load;
    const std::string response = sweepResponse(study.base).name;
    for (int step : {0, load.steps - 1}) {
        char label[96];
        std::snprintf(label, sizeof label, "reference %s at %g %s", response.c_str(), load.sweepAt(step),
                      load.force_sweep ? "N" : "N·m");
        plan.outputs.push_back(label);
    }
    return plan;
}

double evaluateSensitivity(const StudyDescription& study, const SensitivityPlan& plan, const Shard& shard, int threads,
                           bool progress, const std::function<void(SampleOutputs&&)>& deliver) {
    const int k = static_cast<int>(plan.groups.size());
    const int per_sample = k + 2;
    std::vector<int> js;
    for (int j = 0; j < plan.samples; ++j)
        if (shard.owns(j)) js.push_back(j);
    const std::size_t n = js.size() * per_sample;
    ProgressMeter meter(static_cast<int>(n), 0, progress);
    SampleOutputs current;
    int accepted = 0;
    const auto start = std::chrono::steady_clock::now();
    ParallelCallbacks callbacks;
    callbacks.deliver = [&](size_t t, CandidateRecord&& rec) {
        const std::size_t m = t % per_sample;
        if (m == 0) current = SampleOutputs{js[t / per_sample], {}};
        current.values.push_back(outputsOf(rec, plan.outputs.size()));
        accepted += rec.accepted;
        if (m + 1 == static_cast<std::size_t>(per_sample)) deliver(std::move(current));
        meter.update(static_cast<int>(t + 1), accepted);
    };
    callbacks.idle = [] {};
    const std::vector<stats::SaltelliRow> order = stats::saltelliRows(1, k);  // the k + 2 matrices of one j
    evaluateTasksInOrder(
        study, n, threads,
        [&](CandidateEvaluator& evaluator, size_t t) {
            std::vector<double> a, b;
            baseRows(plan, js[t / per_sample], a, b);
            const std::vector<double> x = stats::saltelliInputs(order[t % per_sample], a, b, plan.group_of);
            CandidateInputs inputs;
            inputs.model_u.assign(x.begin(), x.begin() + plan.model_inputs);
            inputs.approach_u.assign(x.begin() + plan.model_inputs, x.end());
            return evaluator.evaluateInputs(plan.run, inputs);
        },
        callbacks);
    meter.finish(static_cast<int>(n), accepted);
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return n / std::max(wall_s, 1e-9);
}

std::string sampleJsonLine(const SampleOutputs& s) {
    JsonWriter w;
    w.beginObject().field("j", s.j).key("values").beginArray();
    for (const std::vector<double>& v : s.values) {
        w.beginArray();
        for (double x : v) w.value(x);
        w.endArray();
    }
    w.endArray().endObject();
    std::string line = w.str();
    line.erase(std::remove(line.begin(), line.end(), '\n'), line.end());
    return line;
}

SampleOutputs parseSampleLine(const std::string& line) {
    const JsonDocument doc = parseJson(line);
    const JsonValue& v = doc.root();
    SampleOutputs s;
    s.j = v.at("j").asInt();
    for (const JsonValue& m : v.at("values").asArray()) {
        std::vector<double> row;
        for (const JsonValue& x : m.asArray()) row.push_back(x.isNull() ? kNaN : x.asNumber());
        s.values.push_back(std::move(row));
    }
    return s;
}

std::vector<OutputSensitivity> sobolIndicesOf(const SensitivityPlan& plan, const std::vector<SampleOutputs>& samples) {
    const std::size_t k = plan.groups.size();
    std::vector<OutputSensitivity> out;
    for (std::size_t o = 0; o < plan.outputs.size(); ++o) {
        std::vector<double> f_a, f_b;
        std::vector<std::vector<double>> f_ab(k);
        for (const SampleOutputs& s : samples) {
            bool all = s.values.size() == k + 2;
            for (std::size_t m = 0; all && m < k + 2; ++m) all = std::isfinite(s.values[m].at(o));
            if (!all) continue;  // a rejected model: the base sample is left out for this output
            f_a.push_back(s.values[0][o]);
            f_b.push_back(s.values[1][o]);
            for (std::size_t g = 0; g < k; ++g) f_ab[g].push_back(s.values[2 + g][o]);
        }
        OutputSensitivity r;
        r.output = plan.outputs[o];
        r.used = static_cast<int>(f_a.size());
        if (r.used >= 2)
            r.indices = stats::jansenIndices(f_a, f_b, f_ab, kSensitivityBootstrap, splitMix64(plan.seed + o + 1));
        out.push_back(std::move(r));
    }
    return out;
}

std::string sensitivityJson(const StudyDescription& study, const SensitivityPlan& plan,
                            const std::vector<OutputSensitivity>& result) {
    const StudyRun& run = study.runs.at(plan.run);
    JsonWriter w;
    w.beginObject();
    w.field("study", study.name).field("study_file", study.source_file).field("run", run.id);
    w.field("seed", static_cast<long long>(run.seed));
    w.field("samples", plan.samples).field("groups_count", static_cast<int>(plan.groups.size()));
    w.field("evaluations", plan.samples * static_cast<int>(plan.groups.size() + 2));
    w.field("method",
            "Saltelli sampling, Jansen estimators (Saltelli et al. 2010); 95 % bootstrap percentile "
            "intervals over the base samples");
    w.field("bootstrap_resamples", kSensitivityBootstrap);
    w.key("groups").beginArray();
    for (const std::string& g : plan.groups) w.value(g);
    w.endArray();
    w.key("outputs").beginArray();
    for (const OutputSensitivity& r : result) {
        w.beginObject().field("output", r.output).field("base_samples_used", r.used);
        w.field("mean", r.used >= 2 ? r.indices.mean : kNaN).field("variance", r.used >= 2 ? r.indices.variance : kNaN);
        w.key("indices").beginArray();
        for (std::size_t g = 0; g < plan.groups.size(); ++g) {
            const bool ok = r.used >= 2;
            w.beginObject().field("group", plan.groups[g]);
            w.field("S1", ok ? r.indices.first[g] : kNaN);
            w.key("S1_ci95")
                .beginArray()
                .value(ok ? r.indices.first_ci[g].lo : kNaN)
                .value(ok ? r.indices.first_ci[g].hi : kNaN)
                .endArray();
            w.field("ST", ok ? r.indices.total[g] : kNaN);
            w.key("ST_ci95")
                .beginArray()
                .value(ok ? r.indices.total_ci[g].lo : kNaN)
                .value(ok ? r.indices.total_ci[g].hi : kNaN)
                .endArray();
            w.endObject();
        }
        w.endArray().endObject();
    }
    w.endArray().endObject();
    return w.str() + "\n";
}

}  // namespace ankle
