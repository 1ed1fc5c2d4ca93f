#include "app/report/statistics_tables.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/report/paper_values.h"

namespace ankle::report {
namespace {

bool excludesZero(const PairComparison& c) { return c.ci95_lo_deg > 0 || c.ci95_hi_deg < 0; }
bool significant(const PairComparison& c) { return std::isfinite(c.holm_p) && c.holm_p < kSignificance; }

std::string pct(double share) { return std::isfinite(share) ? fixed(100 * share, 0) + " %" : std::string(kDash); }

// A comparison seen from the closer approach on average (the first of the pair when equal).
struct Oriented {
    std::string closer, other;
    double diff = 0, lo = 0, hi = 0;  // how much closer [deg], > 0
    double share = 0;                 // share of models on which `closer` is closer
    double other_share = 0;
};

Oriented orient(const PairComparison& c) {
    if (c.mean_diff_deg <= 0)
        return {c.a, c.b, -c.mean_diff_deg, -c.ci95_hi_deg, -c.ci95_lo_deg, c.a_better_share, c.b_better_share};
    return {c.b, c.a, c.mean_diff_deg, c.ci95_lo_deg, c.ci95_hi_deg, c.b_better_share, c.a_better_share};
}

std::string degrees(double v) { return fixed(v, 3) + "°"; }
std::string interval(double lo, double hi) { return "[" + fixed(lo, 3) + ", " + fixed(hi, 3) + "]"; }

std::string verdict(const PairComparison& c) {
    const bool sig = significant(c), ci = excludesZero(c);
    if (sig && ci) return "*" + orient(c).closer + "* closer";
    if (!sig && !ci) return "no significant difference";
    if (ci) return "interval excludes 0, test does not reject";
    return "test rejects, interval includes 0";
}

std::string sentence(const RunRow& r, const PairComparison& c) {
    const Oriented o = orient(c);
    std::ostringstream s;
    const std::string tests = "Wilcoxon p = " + pValue(c.wilcoxon_p) + ", Holm-adjusted p = " + pValue(c.holm_p);
    const bool sig = significant(c), ci = excludesZero(c);
    s << "- run " << r.id << ": ";
    if (sig && ci) {
        s << "*" << o.closer << "* is closer than *" << o.other << "* by " << degrees(o.diff) << " "
          << interval(o.lo, o.hi) << " (" << tests << ", closer on " << pct(o.share) << " of models).";
    } else if (!sig && !ci) {
        s << "no significant difference between *" << o.closer << "* and *" << o.other << "*: mean difference "
          << degrees(o.diff) << " " << interval(o.lo, o.hi) << " (" << tests << "; *" << o.closer << "* closer on "
          << pct(o.share) << " of models, *" << o.other << "* on " << pct(o.other_share) << ").";
    } else if (ci) {
        s << "*" << o.closer << "* is closer than *" << o.other << "* on average by " << degrees(o.diff) << " "
          << interval(o.lo, o.hi) << ", an interval that excludes 0, but the Holm-adjusted Wilcoxon test does not "
          << "reject (" << tests << "; closer on " << pct(o.share)
          << " of models): the mean and the signed ranks disagree, as a skewed difference can make them.";
    } else {
        s << "the Holm-adjusted Wilcoxon test rejects equality of *" << o.closer << "* and *" << o.other << "* ("
          << tests << "), but the interval of the mean difference, " << degrees(o.diff) << " " << interval(o.lo, o.hi)
          << ", includes 0: the signed ranks and the mean disagree, as a skewed difference can make them (*" << o.closer
          << "* closer on " << pct(o.share) << " of models, *" << o.other << "* on " << pct(o.other_share) << ").";
    }
    return s.str();
}

}  // namespace

std::string pValue(double p) {
    if (!std::isfinite(p)) return kDash;
    if (p < 1e-300) return "< 1e-300";  // the normal tail underflows a double
    char buf[32];
    if (p < 0.001) std::snprintf(buf, sizeof buf, "%.1e", p);
    else std::snprintf(buf, sizeof buf, "%.3f", p);
    return buf;
}

std::string meanIntervalCell(const ApproachError& e) {
    if (!std::isfinite(e.ci95_lo_deg)) return kDash;
    return "[" + fixed(e.ci95_lo_deg, 2) + ", " + fixed(e.ci95_hi_deg, 2) + "]";
}

std::string bestShareCell(const ApproachError& e) { return pct(e.best_share); }

std::string comparisonTable(const std::vector<RunRow>& rows) {
    std::ostringstream md;
    md << "## Pairwise comparisons\n\n"
       << "Every accepted model is solved under every approach, so the approaches are compared model by model. "
          "*a − b* is the mean over the accepted models of err_a − err_b (negative: *a* closer); its interval is the "
          "95 % bootstrap percentile interval (10,000 resamples of the models, seeded from the run's seed). The test "
          "is the two-sided Wilcoxon signed-rank test of err_a − err_b (zero differences dropped; exact for n ≤ 50, "
          "else the normal approximation with the tie correction), Holm-adjusted over the run's pairs; a difference "
          "is called significant when the Holm-adjusted p is below "
       << fixed(kSignificance, 2) << ". *a closer* is the share of models with err_a < err_b.\n\n";
    bool any = false;
    std::ostringstream table;
    table << "| run | a | b | n | a − b [deg] | 95 % CI [deg] | Wilcoxon p | Holm p | a closer | verdict |\n"
          << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const RunRow& r : rows) {
        if (!r.summary) continue;
        for (const PairComparison& c : r.summary->comparisons) {
            any = true;
            table << "| " << cell(r.id) << " | " << cell(c.a) << " | " << cell(c.b) << " | " << c.n << " | "
                  << fixed(c.mean_diff_deg, 3) << " | " << interval(c.ci95_lo_deg, c.ci95_hi_deg) << " | "
                  << pValue(c.wilcoxon_p) << " | " << pValue(c.holm_p) << " | " << pct(c.a_better_share) << " | "
                  << cell(verdict(c)) << " |\n";
        }
    }
    if (any) md << table.str() << "\n";
    else md << "Nothing to compare: the study has a single approach (or no accepted model).\n\n";
    return md.str();
}

std::string statisticalFindings(const std::vector<RunRow>& rows) {
    std::ostringstream md;
    md << "## Findings from the statistics\n\n"
       << "Generated from the comparisons above; significance is judged by the Holm-adjusted Wilcoxon p at "
       << fixed(kSignificance, 2) << ".\n\n";
    bool any = false;
    for (const RunRow& r : rows) {
        if (!r.summary || r.accepted <= 0) continue;
        for (const PairComparison& c : r.summary->comparisons) {
            md << sentence(r, c) << "\n";
            any = true;
        }
        // The lowest mean and the most often closest need not be the same approach.
        const ApproachError *lowest = nullptr, *most = nullptr;
        for (const ApproachError& e : r.summary->error_deg) {
            if (!std::isfinite(e.avg_deg)) continue;
            if (!lowest || e.avg_deg < lowest->avg_deg) lowest = &e;
            if (!most || e.best_share > most->best_share) most = &e;
        }
        if (lowest && most && lowest != most)
            md << "- run " << r.id << ": the lowest mean error is *" << lowest->approach << "*'s ("
               << fixed(lowest->avg_deg, 3) << "°, closest of all on " << pct(lowest->best_share)
               << " of models), but the approach most often closest of all is *" << most->approach << "* ("
               << pct(most->best_share) << " of models, mean " << fixed(most->avg_deg, 3) << "°).\n";
        else if (lowest)
            md << "- run " << r.id << ": *" << lowest->approach << "* has the lowest mean error ("
               << fixed(lowest->avg_deg, 3) << "°) and is also the most often closest of all ("
               << pct(lowest->best_share) << " of models).\n";
    }
    if (!any) md << "Nothing to compare: the study has a single approach (or no accepted model).\n";
    md << "\n";
    return md.str();
}

std::string paperClaimVerdict(const std::vector<RunRow>& rows) {
    std::ostringstream md;
    md << "## The paper's claim on our data\n\n"
       << "The paper concludes that the strain-free approach gives the closest results, “strongly outperforming "
          "the more common 2 % shortening approach”, from Table 3's averages and maxima alone. On our models, "
          "paired:\n\n"
       << "| run | paper avg strain-free / 2 % [deg] | ours strain-free − 2 % [deg] | 95 % CI | Holm p | "
          "strain-free closer | verdict |\n|---|---|---|---|---|---|---|\n";
    for (const RunRow& r : rows) {
        if (!r.summary) continue;
        for (const PairComparison& c : r.summary->comparisons) {
            const int pa = paper::approachIndex(c.a), pb = paper::approachIndex(c.b);
            if (!((pa == 0 && pb == 1) || (pa == 1 && pb == 0))) continue;
            const bool sf_first = pa == 0;
            const double d = sf_first ? c.mean_diff_deg : -c.mean_diff_deg;
            const double lo = sf_first ? c.ci95_lo_deg : -c.ci95_hi_deg, hi = sf_first ? c.ci95_hi_deg : -c.ci95_lo_deg;
            const double share = sf_first ? c.a_better_share : c.b_better_share;
            std::string v;
            if (!significant(c) && !excludesZero(c)) v = "not shown: no significant difference";
            else if (significant(c) && excludesZero(c)) v = d < 0 ? "holds" : "contradicted: 2 % shortening is closer";
            else v = "undecided: the interval and the test disagree";
            md << "| " << cell(r.id) << " | "
               << (r.paper >= 0
                       ? fixed(paper::kErrorAvg[r.paper][0], 2) + " / " + fixed(paper::kErrorAvg[r.paper][1], 2)
                       : std::string(kDash))
               << " | " << fixed(d, 3) << " | " << interval(lo, hi) << " | " << pValue(c.holm_p) << " | " << pct(share)
               << " | " << v << " |\n";
        }
    }
    md << "\n";
    return md.str();
}

}  // namespace ankle::report
