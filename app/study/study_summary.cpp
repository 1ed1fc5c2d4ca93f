#include "app/study/study_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "app/common/json_writer.h"
#include "app/study/run_statistics.h"
#include "description/approach_kinds.h"
#include "description/response_quantity.h"

namespace ankle {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double mean(double sum, int n) { return n > 0 ? sum / n : kNaN; }

// The study's own fields, and how its numbers are made and in which units.
void writeStudyHeader(JsonWriter& w, const StudyDescription& study, const std::string& unit) {
    w.field("study", study.name);
    w.field("study_file", study.source_file);
    w.field("base_model", study.base_model_file);
    w.field("random_approaches", randomApproachCount(study.approaches));
    w.key("perturb")
        .beginObject()
        .field("geometry", study.perturb_geometry)
        .field("materials", study.perturb_materials)
        .field("radii", study.perturb_radii)
        .endObject();
    // How the intervals and tests of runs[].error_UNIT and runs[].comparisons were made.
    w.key("statistics")
        .beginObject()
        .field("bootstrap_resamples", kBootstrapResamples)
        .field("bootstrap_seed", "derived from each run's seed")
        .field("bootstrap_rows", bootstrapRowsDescription())
        .field("interval", "95 % bootstrap percentile")
        .field("test",
               "two-sided Wilcoxon signed-rank, zero differences dropped, exact for n <= 50, else normal "
               "approximation with tie correction")
        .field("adjustment", "Holm over each run's pairs")
        .endObject();
    w.key("units")
        .beginObject()
        .field("geo_mod", "mm")
        .field("mat_mod", "%")
        .field("prestrain", "%")
        .field("error", unit)
        .endObject();
}

// runs[].comparisons: every pair of approaches, candidate by candidate.
void writeComparisons(JsonWriter& w, const RunSummary& s, const std::string& unit) {
    w.key("comparisons").beginArray();
    for (const PairComparison& c : s.comparisons)
        w.beginObject()
            .field("a", c.a)
            .field("b", c.b)
            .field("n", c.n)
            .field("mean_diff_" + unit, c.mean_diff)
            .key("ci95_" + unit)
            .beginArray()
            .value(c.ci95_lo)
            .value(c.ci95_hi)
            .endArray()
            .field("wilcoxon_p", c.wilcoxon_p)
            .field("holm_p", c.holm_p)
            .field("a_better_share", c.a_better_share)
            .endObject();
    w.endArray();
}

// The neutral zones: how many variants have one, and how far the errors move as every
// rest slides across its zone ([smallest, largest] of avg and of max).
void writeZoneRanges(JsonWriter& w, const RunSummary& s, const std::string& unit) {
    w.key("neutral_zones").beginObject();
    w.field("reference", s.reference_zones);
    for (const ApproachError& e : s.errors) w.field(e.approach, e.zones);
    w.endObject();
    w.key("error_range_" + unit).beginObject();
    for (const ApproachError& e : s.errors) {
        w.key(e.approach).beginObject();
        w.key("avg").beginArray().value(e.avg_lo).value(e.avg_hi).endArray();
        w.key("max").beginArray().value(e.max_lo).value(e.max_hi).endArray();
        w.endObject();
    }
    w.endObject();
}

// One element of runs[].
void writeRun(JsonWriter& w, const StudyRun& run, const RunSummary& s, const std::string& unit) {
    w.beginObject();
    w.field("id", s.id).field("geo_mod_mm", s.geo_mod_mm).field("mat_mod_pct", s.mat_mod_pct).field("m", s.m);
    w.field("seed", static_cast<long long>(run.seed));
    w.field("candidates", s.candidates).field("accepted", s.accepted);
    w.field("success_ratio", s.candidates > 0 ? static_cast<double>(s.accepted) / s.candidates : kNaN);
    w.key("prestrain").beginObject();
    for (const LigamentPrestrain& p : s.prestrain)
        w.key(p.ligament)
            .beginObject()
            .field("mean_pct", p.mean_pct)
            .field("max_pct", p.max_pct)
            .field("slack_share", p.slack_share)
            .endObject();
    w.endObject();
    w.key("error_" + unit).beginObject();
    for (const ApproachError& e : s.errors)
        w.key(e.approach)
            .beginObject()
            .field("avg", e.avg)
            .field("max", e.max)
            .key("ci95")
            .beginArray()
            .value(e.ci95_lo)
            .value(e.ci95_hi)
            .endArray()
            .field("best_share", e.best_share)
            .endObject();
    w.endObject();
    writeComparisons(w, s, unit);
    writeZoneRanges(w, s, unit);
    w.key("rejections").beginObject();
    for (const auto& [why, n] : s.rejections) w.field(why, n);
    w.endObject();
    w.field("plausibility_warnings", s.implausible);
    w.endObject();
}

}  // namespace

struct SummaryAccumulator::Run {
    RunSummary s;
    std::vector<double> prestrain_sum, prestrain_max;
    std::vector<int> slack;
    std::vector<double> error_sum, error_max;
    // The error's range over the neutral zones: sums and maxima of each end.
    std::vector<double> lo_sum, hi_sum, lo_max, hi_max;
    std::vector<int> zones;
    std::map<std::string, int> rejections;
    std::vector<CandidateRecord> sample;  // accepted models kept for the report
    std::size_t stride = 1;               // every stride-th accepted model is in the sample
    std::vector<CandidateRecord> rejected;
};

SummaryAccumulator::SummaryAccumulator(const StudyDescription& study, std::size_t report_sample)
    : study_(study), sample_(std::max<std::size_t>(1, report_sample)) {
    const std::size_t n_lig = study.base.ligaments.size(), n_app = approachNames(study).size();
    for (const StudyRun& run : study.runs) {
        auto r = std::make_unique<Run>();
        r->s.id = run.id;
        r->s.geo_mod_mm = run.geo_mod_mm;
        r->s.mat_mod_pct = run.mat_mod_pct;
        r->s.m = run.m;
        r->prestrain_sum.assign(n_lig, 0);
        r->prestrain_max.assign(n_lig, kNaN);
        r->slack.assign(n_lig, 0);
        r->error_sum.assign(n_app, 0);
        r->error_max.assign(n_app, kNaN);
        r->lo_sum.assign(n_app, 0);
        r->hi_sum.assign(n_app, 0);
        r->lo_max.assign(n_app, kNaN);
        r->hi_max.assign(n_app, kNaN);
        r->zones.assign(n_app, 0);
        // Reserved whole: no doubling slack, and no holes left in the heap as they grow.
        r->s.accepted_errors.resize(n_app);
        for (std::vector<double>& e : r->s.accepted_errors)
            e.reserve(static_cast<std::size_t>(std::max(0, run.candidates)));
        runs_.push_back(std::move(r));
    }
}

SummaryAccumulator::~SummaryAccumulator() = default;

void SummaryAccumulator::add(const CandidateRecord& c) {
    Run& r = *runs_.at(static_cast<std::size_t>(c.run));
    RunSummary& s = r.s;
    ++s.candidates;
    if (!c.accepted) {
        ++r.rejections[c.reject_reason + " (" + c.failed_variant + ")"];
        CandidateRecord slim;  // what the report's rejection table shows
        slim.run = c.run;
        slim.index = c.index;
        slim.reject_reason = c.reject_reason;
        slim.failed_variant = c.failed_variant;
        slim.reject_detail = c.reject_detail;
        r.rejected.push_back(std::move(slim));
        return;
    }
    s.implausible += !c.reference().warnings.empty();
    const std::size_t n_lig = r.prestrain_sum.size(), n_app = r.error_sum.size();
    const auto maxOf = [](double acc, double x) { return std::isnan(acc) ? x : std::max(acc, x); };
    const std::size_t ordinal = static_cast<std::size_t>(s.accepted++);
    for (std::size_t i = 0; i < n_lig; ++i) {
        const double pct = 100.0 * std::max(0.0, c.prestrain.at(i));
        r.slack[i] += c.prestrain[i] <= 0;
        r.prestrain_sum[i] += pct;
        r.prestrain_max[i] = maxOf(r.prestrain_max[i], pct);
    }
    // Zones by their width, as a record read back has them (ZoneBounds::wide), so that a
    // resumed or merged study counts what a fresh one does.
    s.reference_zones += c.reference().zone.wide();
    for (std::size_t k = 0; k < n_app; ++k) {
        const VariantResult& a = c.approach(k);
        const double e = a.error;
        r.error_sum[k] += e;
        r.error_max[k] = maxOf(r.error_max[k], e);
        // A record without an error range (one written before ranges were recorded) counts its error alone.
        const bool ranged = !a.error_range.empty();
        const double lo = ranged ? a.error_range.at(0) : e, hi = ranged ? a.error_range.at(1) : e;
        r.lo_sum[k] += lo;
        r.hi_sum[k] += hi;
        r.lo_max[k] = maxOf(r.lo_max[k], lo);
        r.hi_max[k] = maxOf(r.hi_max[k], hi);
        r.zones[k] += a.zone.wide();
        s.accepted_errors[k].push_back(e);
    }
    if (ordinal % r.stride != 0) return;
    CandidateRecord slim;  // what the report's figures draw of a model
    slim.run = c.run;
    slim.index = c.index;
    slim.accepted = true;
    slim.model = c.model;
    slim.prestrain = c.prestrain;
    slim.solves = c.solves;
    // Every variant's slack lengths (the slack-recovery figure's), rest and error.
    slim.variants.clear();
    for (const VariantResult& v : c.variants) {
        VariantResult& kept = slim.variants.emplace_back();
        kept.slack_mm = v.slack_mm;
        kept.rest = v.rest;
        kept.solved = v.solved;
        kept.error = v.error;
    }
    slim.reference().curve = c.reference().curve;
    r.sample.push_back(std::move(slim));
    if (r.sample.size() > 2 * sample_) {  // every other one goes: the stride doubles
        std::size_t kept = 0;
        for (std::size_t j = 0; j < r.sample.size(); j += 2) r.sample[kept++] = std::move(r.sample[j]);
        r.sample.resize(kept);
        r.stride *= 2;
    }
}

StudySummary SummaryAccumulator::finish() {
    StudySummary out;
    const std::vector<std::string> approaches = approachNames(study_);
    for (std::size_t i = 0; i < runs_.size(); ++i) {
        Run& r = *runs_[i];
        RunSummary s = std::move(r.s);  // the errors are the one part that grows with the run: not copied
        const std::size_t n_lig = r.prestrain_sum.size();
        for (std::size_t l = 0; l < n_lig; ++l)
            s.prestrain.push_back({study_.base.ligaments[l].name, mean(r.prestrain_sum[l], s.accepted),
                                   r.prestrain_max[l],
                                   s.accepted > 0 ? static_cast<double>(r.slack[l]) / s.accepted : kNaN});
        for (std::size_t k = 0; k < approaches.size(); ++k)
            s.errors.push_back({approaches[k], mean(r.error_sum[k], s.accepted), r.error_max[k],
                                mean(r.lo_sum[k], s.accepted), mean(r.hi_sum[k], s.accepted), r.lo_max[k], r.hi_max[k],
                                r.zones[k]});
        s.rejections.assign(r.rejections.begin(), r.rejections.end());
        out.candidates += s.candidates;
        out.accepted += s.accepted;
        out.runs.push_back(std::move(s));
    }
    out.success_ratio = out.candidates > 0 ? static_cast<double>(out.accepted) / out.candidates : kNaN;
    addPairedStatistics(study_, out);
    return out;
}

std::vector<CandidateRecord> SummaryAccumulator::takeReportRecords() {
    std::vector<CandidateRecord> out;
    for (const std::unique_ptr<Run>& r : runs_) {
        // Both lists are in candidate order: merge them.
        std::size_t a = 0, b = 0;
        while (a < r->sample.size() || b < r->rejected.size()) {
            const bool take_sample =
                b == r->rejected.size() || (a < r->sample.size() && r->sample[a].index < r->rejected[b].index);
            out.push_back(std::move(take_sample ? r->sample[a++] : r->rejected[b++]));
        }
        r->sample.clear();
        r->rejected.clear();
    }
    return out;
}

void SummaryAccumulator::addAll(const std::vector<CandidateRecord>& records) {
    std::vector<const CandidateRecord*> sorted;
    for (const CandidateRecord& r : records) sorted.push_back(&r);
    std::stable_sort(sorted.begin(), sorted.end(), [](const CandidateRecord* a, const CandidateRecord* b) {
        return a->run != b->run ? a->run < b->run : a->index < b->index;
    });
    for (const CandidateRecord* r : sorted) add(*r);
}

StudySummary summarize(const StudyDescription& study, const std::vector<CandidateRecord>& records) {
    SummaryAccumulator acc(study);
    acc.addAll(records);
    return acc.finish();
}

std::string summaryJson(const StudyDescription& study, const StudySummary& summary) {
    JsonWriter w;
    // The error is in the unit of the sweep's response, and its keys say so.
    const ResponseQuantity response = sweepResponse(study.base);
    w.beginObject();
    writeStudyHeader(w, study, response.unit);
    w.key("runs").beginArray();
    for (size_t r = 0; r < summary.runs.size(); ++r) writeRun(w, study.runs.at(r), summary.runs[r], response.unit);
    w.endArray();
    w.field("candidates", summary.candidates);
    w.field("accepted", summary.accepted);
    w.field("success_ratio", summary.success_ratio);
    w.key("seeds").beginArray();
    for (const StudyRun& run : study.runs) w.value(static_cast<long long>(run.seed));
    w.endArray();
    // The base model's own curve (its own slack lengths), for plotting beside the candidates'.
    w.key("base_model_response").beginObject();
    w.key(study.base.load.force_sweep ? "force_N" : "moment_Nm").beginArray();
    for (double m : summary.moments_Nm) w.value(m);
    w.endArray();
    w.key(response.column()).beginArray();
    for (double d : summary.base_response.response) w.value(d);
    w.endArray();
    w.endObject();
    w.endObject();
    return w.str() + "\n";
}

}  // namespace ankle
