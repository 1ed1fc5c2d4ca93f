#include "app/study/study_summary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "app/common/json_writer.h"
#include "app/study/run_statistics.h"
#include "description/approach_kinds.h"

namespace ankle {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double mean(double sum, int n) { return n > 0 ? sum / n : kNaN; }

}  // namespace

StudySummary summarize(const StudyDescription& study, const std::vector<CandidateRecord>& records) {
    // Sums in (run, index) order, so the last bits do not depend on the order given.
    std::vector<const CandidateRecord*> sorted;
    for (const CandidateRecord& r : records) sorted.push_back(&r);
    std::sort(sorted.begin(), sorted.end(), [](const CandidateRecord* a, const CandidateRecord* b) {
        return a->run != b->run ? a->run < b->run : a->index < b->index;
    });

    const std::vector<std::string> approaches = approachNames(study);
    const size_t n_lig = study.base.ligaments.size();
    StudySummary out;
    for (size_t r = 0; r < study.runs.size(); ++r) {
        const StudyRun& run = study.runs[r];
        RunSummary s;
        s.id = run.id;
        s.geo_mod_mm = run.geo_mod_mm;
        s.mat_mod_pct = run.mat_mod_pct;
        s.m = run.m;
        std::vector<double> prestrain_sum(n_lig, 0), prestrain_max(n_lig, kNaN);
        std::vector<int> slack(n_lig, 0);
        std::vector<double> error_sum(approaches.size(), 0), error_max(approaches.size(), kNaN);
        // The error's range over the neutral zones: sums and maxima of each end.
        std::vector<double> lo_sum(approaches.size(), 0), hi_sum(approaches.size(), 0);
        std::vector<double> lo_max(approaches.size(), kNaN), hi_max(approaches.size(), kNaN);
        std::vector<int> zones(approaches.size(), 0);
        const auto maxOf = [](double acc, double x) { return std::isnan(acc) ? x : std::max(acc, x); };
        std::map<std::string, int> rejections;
        for (const CandidateRecord* c : sorted) {
            if (c->run != static_cast<int>(r)) continue;
            ++s.candidates;
            if (!c->accepted) {
                ++rejections[c->reject_reason + " (" + c->failed_variant + ")"];
                continue;
            }
            ++s.accepted;
            for (size_t i = 0; i < n_lig; ++i) {
                const double pct = 100.0 * std::max(0.0, c->prestrain.at(i));
                slack[i] += c->prestrain[i] <= 0;
                prestrain_sum[i] += pct;
                prestrain_max[i] = std::isnan(prestrain_max[i]) ? pct : std::max(prestrain_max[i], pct);
            }
            s.reference_zones += c->reference_zone.exists;
            for (size_t k = 0; k < approaches.size(); ++k) {
                const double e = c->error_deg.at(k);
                error_sum[k] += e;
                error_max[k] = std::isnan(error_max[k]) ? e : std::max(error_max[k], e);
                // Records from before the zones were bounded have no range: the error alone.
                const bool ranged = k < c->error_range_deg.size();
                const double lo = ranged ? c->error_range_deg[k].at(0) : e,
                             hi = ranged ? c->error_range_deg[k].at(1) : e;
                lo_sum[k] += lo;
                hi_sum[k] += hi;
                lo_max[k] = maxOf(lo_max[k], lo);
                hi_max[k] = maxOf(hi_max[k], hi);
                zones[k] += k < c->approach_zone.size() && c->approach_zone[k].exists;
            }
        }
        for (size_t i = 0; i < n_lig; ++i)
            s.prestrain.push_back({study.base.ligaments[i].name, mean(prestrain_sum[i], s.accepted), prestrain_max[i],
                                   s.accepted > 0 ? static_cast<double>(slack[i]) / s.accepted : kNaN});
        for (size_t k = 0; k < approaches.size(); ++k)
            s.error_deg.push_back({approaches[k], mean(error_sum[k], s.accepted), error_max[k],
                                   mean(lo_sum[k], s.accepted), mean(hi_sum[k], s.accepted), lo_max[k], hi_max[k],
                                   zones[k]});
        s.rejections.assign(rejections.begin(), rejections.end());
        out.candidates += s.candidates;
        out.accepted += s.accepted;
        out.runs.push_back(std::move(s));
    }
    out.success_ratio = out.candidates > 0 ? static_cast<double>(out.accepted) / out.candidates : kNaN;
    addPairedStatistics(study, sorted, out);
    return out;
}

std::string summaryJson(const StudyDescription& study, const StudySummary& summary) {
    JsonWriter w;
    w.beginObject();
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
    // How the intervals and tests of runs[].error_deg and runs[].comparisons were made.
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
        .field("error", "deg")
        .endObject();
    w.key("runs").beginArray();
    for (size_t r = 0; r < summary.runs.size(); ++r) {
        const RunSummary& s = summary.runs[r];
        w.beginObject();
        w.field("id", s.id).field("geo_mod_mm", s.geo_mod_mm).field("mat_mod_pct", s.mat_mod_pct).field("m", s.m);
        w.field("seed", static_cast<long long>(study.runs.at(r).seed));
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
        w.key("error_deg").beginObject();
        for (const ApproachError& e : s.error_deg)
            w.key(e.approach)
                .beginObject()
                .field("avg", e.avg_deg)
                .field("max", e.max_deg)
                .key("ci95")
                .beginArray()
                .value(e.ci95_lo_deg)
                .value(e.ci95_hi_deg)
                .endArray()
                .field("best_share", e.best_share)
                .endObject();
        w.endObject();
        w.key("comparisons").beginArray();
        for (const PairComparison& c : s.comparisons)
            w.beginObject()
                .field("a", c.a)
                .field("b", c.b)
                .field("n", c.n)
                .field("mean_diff_deg", c.mean_diff_deg)
                .key("ci95_deg")
                .beginArray()
                .value(c.ci95_lo_deg)
                .value(c.ci95_hi_deg)
                .endArray()
                .field("wilcoxon_p", c.wilcoxon_p)
                .field("holm_p", c.holm_p)
                .field("a_better_share", c.a_better_share)
                .endObject();
        w.endArray();
        // The neutral zones: how many variants have one, and how far the errors move as
        // every rest slides across its zone ([smallest, largest] of avg and of max).
        w.key("neutral_zones").beginObject();
        w.field("reference", s.reference_zones);
        for (const ApproachError& e : s.error_deg) w.field(e.approach, e.zones);
        w.endObject();
        w.key("error_range_deg").beginObject();
        for (const ApproachError& e : s.error_deg) {
            w.key(e.approach).beginObject();
            w.key("avg").beginArray().value(e.avg_lo_deg).value(e.avg_hi_deg).endArray();
            w.key("max").beginArray().value(e.max_lo_deg).value(e.max_hi_deg).endArray();
            w.endObject();
        }
        w.endObject();
        w.key("rejections").beginObject();
        for (const auto& [why, n] : s.rejections) w.field(why, n);
        w.endObject();
        w.endObject();
    }
    w.endArray();
    w.field("candidates", summary.candidates);
    w.field("accepted", summary.accepted);
    w.field("success_ratio", summary.success_ratio);
    w.key("seeds").beginArray();
    for (const StudyRun& run : study.runs) w.value(static_cast<long long>(run.seed));
    w.endArray();
    // The base model's own curve (its own slack lengths), for plotting beside the candidates'.
    w.key("base_model_response").beginObject();
    w.key("moment_Nm").beginArray();
    for (double m : summary.moments_Nm) w.value(m);
    w.endArray();
    w.key("dtheta_deg").beginArray();
    for (double d : summary.base_response.dtheta_deg) w.value(d);
    w.endArray();
    w.endObject();
    w.endObject();
    return w.str() + "\n";
}

}  // namespace ankle
