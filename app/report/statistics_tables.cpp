#include "app/report/statistics_tables.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "app/report/paper_values.h"
#include "app/study/precision_study.h"
#include "description/validate.h"

namespace ankle::report {
namespace {

bool excludesZero(const PairComparison& c) { return c.ci95_lo > 0 || c.ci95_hi < 0; }
bool significant(const PairComparison& c) { return std::isfinite(c.holm_p) && c.holm_p < kSignificance; }

std::string pct(double share) { return std::isfinite(share) ? fixed(100 * share, 0) + " %" : std::string(kDash); }

// A comparison seen from the closer approach on average (the first of the pair when equal).
struct Oriented {
    std::string closer, other;
    double diff = 0, lo = 0, hi = 0;  // how much closer (in the error's unit), > 0
    double share = 0;                 // share of models on which `closer` is closer
    double other_share = 0;
};

Oriented orient(const PairComparison& c) {
    if (c.mean_diff <= 0) return {c.a, c.b, -c.mean_diff, -c.ci95_hi, -c.ci95_lo, c.a_better_share, c.b_better_share};
    return {c.b, c.a, c.mean_diff, c.ci95_lo, c.ci95_hi, c.b_better_share, c.a_better_share};
}

// The error's unit, every run's.
std::string unitOf(const std::vector<RunRow>& rows) { return rows.empty() ? "deg" : rows.front().unit(); }

std::string interval(double lo, double hi) { return "[" + fixed(lo, 3) + ", " + fixed(hi, 3) + "]"; }

std::string verdict(const PairComparison& c) {
    const bool sig = significant(c), ci = excludesZero(c);
    if (sig && ci) return "*" + orient(c).closer + "* closer";
    if (!sig && !ci) return "no significant difference";
    if (ci) return "interval excludes 0, test does not reject";
    return "test rejects, interval includes 0";
}

// The pair's cell in the findings: "a < b (0.743°)" when a is significantly closer, "a ≈ b"
// when not distinguished, "a ≲ b (0.121°)" when the interval and the test disagree.
std::string findingCell(const RunRow& r, const PairComparison& c) {
    const Oriented o = orient(c);
    const bool sig = significant(c), ci = excludesZero(c);
    if (sig && ci) return o.closer + " < " + o.other + " (" + r.withUnit(o.diff, 3) + ")";
    if (!sig && !ci) return o.closer + " ≈ " + o.other;
    return o.closer + " ≲ " + o.other + " (" + r.withUnit(o.diff, 3) + ", " + (ci ? "interval only" : "test only") +
           ")";
}

// The paper's claim (strain-free closer than 2 % shortening) on a run: its comparison, or
// nullptr when the run has not both approaches.
struct Claim {
    const PairComparison* c = nullptr;
    double diff = 0, lo = 0, hi = 0, share = 0;  // strain-free − 2 %
    std::string verdict;
};

Claim claimOf(const RunRow& r) {
    Claim k;
    if (!r.summary) return k;
    for (const PairComparison& c : r.summary->comparisons) {
        const int pa = paper::approachIndex(c.a), pb = paper::approachIndex(c.b);
        if (!((pa == 0 && pb == 1) || (pa == 1 && pb == 0))) continue;
        const bool sf_first = pa == 0;
        k.c = &c;
        k.diff = sf_first ? c.mean_diff : -c.mean_diff;
        k.lo = sf_first ? c.ci95_lo : -c.ci95_hi;
        k.hi = sf_first ? c.ci95_hi : -c.ci95_lo;
        k.share = sf_first ? c.a_better_share : c.b_better_share;
        if (!significant(c) && !excludesZero(c)) k.verdict = "not shown: no significant difference";
        else if (significant(c) && excludesZero(c))
            k.verdict = k.diff < 0 ? "holds" : "contradicted: 2 % shortening is closer";
        else k.verdict = "undecided: the interval and the test disagree";
    }
    return k;
}

std::string withInterval(const ApproachError& e) { return fixed(e.avg, 2) + " " + meanIntervalCell(e); }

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
    if (!std::isfinite(e.ci95_lo)) return kDash;
    return "[" + fixed(e.ci95_lo, 2) + ", " + fixed(e.ci95_hi, 2) + "]";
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
    const std::string unit = unitOf(rows);
    table << "| run | a | b | n | a − b [" << unit << "] | 95 % CI [" << unit
          << "] | Wilcoxon p | Holm p | a closer | verdict |\n"
          << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const RunRow& r : rows) {
        if (!r.summary) continue;
        for (const PairComparison& c : r.summary->comparisons) {
            any = true;
            table << "| " << cell(r.id) << " | " << cell(c.a) << " | " << cell(c.b) << " | " << c.n << " | "
                  << fixed(c.mean_diff, 3) << " | " << interval(c.ci95_lo, c.ci95_hi) << " | " << pValue(c.wilcoxon_p)
                  << " | " << pValue(c.holm_p) << " | " << pct(c.a_better_share) << " | " << cell(verdict(c)) << " |\n";
        }
    }
    if (any) md << table.str() << "\n";
    else md << "Nothing to compare: the study has a single approach (or no accepted model).\n\n";
    return md.str();
}

std::string statisticalFindings(const std::vector<RunRow>& rows) {
    std::ostringstream md;
    md << "## Findings from the statistics\n\n"
       << "Generated from the comparisons above, one row per run. *a < b (d)*: *a* is closer than *b* by d on "
          "average, the interval excluding 0 and the Holm-adjusted Wilcoxon p below "
       << fixed(kSignificance, 2)
       << "; *a ≈ b*: no significant difference; *a ≲ b*: only one of the interval and the test says so (the mean "
          "and the signed ranks disagree, as a skewed difference can make them).\n\n";
    std::ostringstream table;
    table << "| run | lowest mean error | most often closest | closer | not distinguished | undecided |\n"
          << "|---|---|---|---|---|---|\n";
    bool any = false;
    for (const RunRow& r : rows) {
        if (!r.summary || r.accepted <= 0 || r.summary->comparisons.empty()) continue;
        any = true;
        // The lowest mean and the most often closest need not be the same approach.
        const ApproachError *lowest = nullptr, *most = nullptr;
        for (const ApproachError& e : r.summary->errors) {
            if (!std::isfinite(e.avg)) continue;
            if (!lowest || e.avg < lowest->avg) lowest = &e;
            if (!most || e.best_share > most->best_share) most = &e;
        }
        std::vector<std::string> closer, same, undecided;
        for (const PairComparison& c : r.summary->comparisons) {
            const bool sig = significant(c), ci = excludesZero(c);
            (sig && ci ? closer : !sig && !ci ? same : undecided).push_back(findingCell(r, c));
        }
        const auto list = [](const std::vector<std::string>& v) {
            return v.empty() ? std::string(kDash) : numberList(v);
        };
        table << "| " << cell(r.id) << " | "
              << (lowest ? cell(lowest->approach) + " (" + r.withUnit(lowest->avg, 3) + ")" : std::string(kDash))
              << " | "
              << (most ? cell(most->approach) + " (" + pct(most->best_share) + " of models)" : std::string(kDash))
              << " | " << cell(list(closer)) << " | " << cell(list(same)) << " | " << cell(list(undecided)) << " |\n";
    }
    if (any) md << table.str() << "\n";
    else md << "Nothing to compare: the study has a single approach (or no accepted model).\n\n";
    return md.str();
}

std::string summarySection(const StudyDescription& study, const StudySummary& summary,
                           const std::vector<RunRow>& rows) {
    std::ostringstream md;
    md << "## Summary\n\n"
       << "Per run: the approach closest to the reference on average (the lowest mean error) with its mean error "
          "["
       << unitOf(rows)
       << "] and 95 % interval, the second closest, whether the two are separated (the interval of their "
          "paired difference excludes 0, as `--precision` judges it), and the paper's claim that strain-free is "
          "closer than 2 % shortening on our paired data (both as the sections below detail).\n\n"
       << "| run | geo_mod, mat_mod, m | accepted | closest | second | separated from the second | the paper's "
          "claim |\n|---|---|---|---|---|---|---|\n";
    for (const RunRow& r : rows) {
        md << "| " << cell(r.id) << " | ±" << param(r.geo) << " mm, ±" << param(r.mat) << " %, " << param(r.m) << " | "
           << r.accepted << " of " << r.candidates << " | ";
        if (!r.summary || r.accepted <= 0) {
            md << kDash << " | " << kDash << " | " << kDash << " | " << kDash << " |\n";
            continue;
        }
        const RunPrecision p = precisionOf({r.summary->errors, r.summary->comparisons},
                                           std::numeric_limits<double>::infinity(), r.accepted);
        const auto named = [&](const std::string& name) -> const ApproachError* {
            for (const ApproachError& e : r.summary->errors)
                if (e.approach == name) return &e;
            return nullptr;
        };
        const ApproachError *best = named(p.best), *second = named(p.second);
        md << (best ? cell(best->approach) + ": " + withInterval(*best) : std::string(kDash)) << " | "
           << (second ? cell(second->approach) + ": " + withInterval(*second) : std::string(kDash)) << " | ";
        const PairComparison* pair = nullptr;
        if (best && second)
            for (const PairComparison& c : r.summary->comparisons)
                if ((c.a == p.best && c.b == p.second) || (c.a == p.second && c.b == p.best)) pair = &c;
        if (pair) {
            const Oriented o = orient(*pair);
            md << (p.separated ? "yes, " : "no, ") << "by " << r.withUnit(o.diff, 3) << " " << interval(o.lo, o.hi);
        } else {
            md << kDash;
        }
        const Claim k = claimOf(r);
        md << " | " << (k.c ? k.verdict : std::string(kDash)) << " |\n";
    }
    const double ours = summary.candidates > 0 ? 100.0 * summary.accepted / summary.candidates : 0;
    if (!fitsTwoBodyPath(study.base)) {
        // Not the paper's model: its acceptance has nothing of the paper's to be set against.
        md << "\n**Acceptance:** " << summary.accepted << " of " << summary.candidates << " candidates ("
           << fixed(ours, 1)
           << " %). The model takes the general statics: the rest by the two-body path's neutral-zone rest rule in "
              "the free coordinates where no ligament need be taut, else Newton from the reference pose backed by a "
              "minimisation of the energy (model/tree_rest.h); the load steps by Newton, backed where the loads "
              "have a potential (a force, or a moment in the plane) by a minimisation of the energy under the "
              "step's load, with halved steps where a step fails, to a residual below "
           << param(study.base.solver.tolerance)
           << ", with no Assembler or Ipopt fallback: a candidate whose rest or load step is not reached is "
              "rejected, and the Rejections section says where and why.\n\n";
        return md.str();
    }
    md << "\n**Acceptance:** " << summary.accepted << " of " << summary.candidates << " candidates (" << fixed(ours, 1)
       << " %), the paper " << paper::kAccepted << " of " << paper::kTested << " ("
       << fixed(100.0 * paper::kAccepted / paper::kTested, 1)
       << " %). The paper solves every variant with SciPy's Levenberg–Marquardt and removes a model when any of its "
          "prestrain cases “did not converge” to residual loads below 1e-8, so its share is that of the models this "
          "method converged on. Here each load step "
          "starts from the previous step's equilibrium, a step that fails is retried halved (up to "
       << study.base.solver.max_subdivisions
       << " times), and Newton is backed by Simbody's Assembler and by Ipopt, to a residual below "
       << param(study.base.solver.tolerance)
       << " (N + N·mm); a candidate is rejected only when a point still fails, and the Rejections section says "
          "where and why. The paper's method re-run on our models fails on part of them only "
          "(`validation/paper_solver_failures.py`, docs/reliability.md: 16 of the first 100 candidates of the Table 1 "
          "study, 84 % kept; 73 % with every step started from the rest): its failures account for part of the "
          "difference, and the paper's own models (not published) would be needed for the rest.\n\n";
    return md.str();
}

std::string paperClaimVerdict(const std::vector<RunRow>& rows) {
    std::ostringstream md;
    md << "## The paper's claim on our data\n\n"
       << "The paper concludes that the strain-free approach gives the closest results, “strongly outperforming "
          "the more common 2 % shortening approach”, from Table 3's averages and maxima alone. On our models, "
          "paired:\n\n"
       << "| run | paper avg strain-free / 2 % [deg] | ours strain-free − 2 % [" << unitOf(rows)
       << "] | 95 % CI | Holm p | "
          "strain-free closer | verdict |\n|---|---|---|---|---|---|---|\n";
    for (const RunRow& r : rows) {
        const Claim k = claimOf(r);
        if (!k.c) continue;
        md << "| " << cell(r.id) << " | "
           << (r.paper >= 0 ? fixed(paper::kErrorAvg[r.paper][0], 2) + " / " + fixed(paper::kErrorAvg[r.paper][1], 2)
                            : std::string(kDash))
           << " | " << fixed(k.diff, 3) << " | " << interval(k.lo, k.hi) << " | " << pValue(k.c->holm_p) << " | "
           << pct(k.share) << " | " << k.verdict << " |\n";
    }
    md << "\n";
    return md.str();
}

}  // namespace ankle::report
