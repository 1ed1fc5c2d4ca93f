#include "app/report/report_tables.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "app/report/paper_values.h"
#include "app/report/response_axes.h"
#include "app/report/statistics_tables.h"
#include "description/response_quantity.h"

namespace ankle::report {
namespace {

struct Rejection {
    std::string reason, variant;
    std::map<int, int> per_run;
    int total = 0;
    std::string example;
};

std::vector<Rejection> rejections(const std::vector<const CandidateRecord*>& sorted, const std::vector<RunRow>& rows) {
    std::vector<Rejection> out;
    auto add = [&](const std::string& reason, const std::string& variant, int run, int count,
                   const std::string& example) {
        auto it = std::find_if(out.begin(), out.end(),
                               [&](const Rejection& r) { return r.reason == reason && r.variant == variant; });
        if (it == out.end()) {
            out.push_back({reason, variant, {}, 0, example});
            it = out.end() - 1;
        }
        it->per_run[run] += count;
        it->total += count;
    };
    bool any = false;
    for (const CandidateRecord* r : sorted)
        if (!r->accepted) {
            any = true;
            std::string example;
            if (r->run >= 0 && r->run < static_cast<int>(rows.size()))
                example = "run " + rows[r->run].id + " #" + std::to_string(r->index);
            if (!r->reject_detail.empty()) example += (example.empty() ? "" : ": ") + r->reject_detail;
            if (example.size() > 120) example = example.substr(0, 117) + "...";
            add(r->reject_reason.empty() ? "(no reason given)" : r->reject_reason,
                r->failed_variant.empty() ? kDash : r->failed_variant, r->run, 1, example);
        }
    if (!any)  // no records given: the summary's "reason (variant)" counts
        for (std::size_t run = 0; run < rows.size(); ++run)
            if (rows[run].summary)
                for (const auto& [what, count] : rows[run].summary->rejections)
                    add(what, kDash, static_cast<int>(run), count, "");
    // Grouped by reason (the most frequent first), then by variant (the most frequent first).
    std::map<std::string, int> by_reason;
    for (const Rejection& r : out) by_reason[r.reason] += r.total;
    std::stable_sort(out.begin(), out.end(), [&](const Rejection& a, const Rejection& b) {
        const int ra = by_reason[a.reason], rb = by_reason[b.reason];
        if (ra != rb) return ra > rb;
        if (a.reason != b.reason) return a.reason < b.reason;
        return a.total > b.total;
    });
    return out;
}

std::string successCell(int accepted, int candidates) {
    if (candidates <= 0) return kDash;
    return fixed(100.0 * accepted / candidates, 1) + " %";
}

}  // namespace

std::string runsTable(const StudySummary& summary, const std::vector<RunRow>& rows) {
    std::ostringstream md;
    // Table 1.
    md << "## Table 1: runs\n\n"
       << "| id | geo_mod [mm] | mat_mod [%] | m | candidates | accepted | success | paper run |\n"
       << "|---|---|---|---|---|---|---|---|\n";
    for (const RunRow& r : rows) {
        md << "| " << cell(r.id) << " | " << param(r.geo) << " | " << param(r.mat) << " | " << param(r.m) << " | "
           << r.candidates << " | " << r.accepted << " | " << successCell(r.accepted, r.candidates) << " | ";
        if (r.paper >= 0) {
            const paper::Run& p = paper::kRunTable[r.paper];
            md << p.id << " (" << param(p.geo_mod_mm) << ", " << param(p.mat_mod_pct) << ", " << param(p.m) << ")";
        } else {
            md << kDash;
        }
        md << " |\n";
    }
    md << "| **all** | | | | " << summary.candidates << " | " << summary.accepted << " | "
       << successCell(summary.accepted, summary.candidates) << " | paper: " << paper::kTested << " tested, "
       << paper::kAccepted << " accepted, " << successCell(paper::kAccepted, paper::kTested) << " |\n\n"
       << "The paper publishes the candidates and acceptances only in total (2000 tested, 592 accepted, “nearly "
          "30 %”), not per run. A candidate is accepted when its reference and every approach solve at every load "
          "step.\n\n";
    return md.str();
}

std::string prestrainTable(const StudyDescription& study, const StudySummary& summary,
                           const std::vector<RunRow>& rows) {
    std::ostringstream md;
    const std::vector<std::string> ligaments = ligamentList(study, summary);
    // Table 2.
    md << "## Table 2: prestrain at the rest location [%]\n\n"
       << "Average/maximal prestrain of each ligament over the accepted models of each run (a slack ligament counts "
          "as 0 % in the average); *slack* is the share of the accepted models in which the ligament is slack at "
          "its rest location.\n\n";
    md << "| id | |";
    for (const std::string& l : ligaments) md << " " << cell(l) << " [%] |";
    md << "\n|---|---|";
    for (std::size_t i = 0; i < ligaments.size(); ++i) md << "---|";
    md << "\n";
    for (const RunRow& r : rows) {
        md << "| " << cell(r.id) << " | ours mean/max |";
        for (const std::string& l : ligaments) {
            const LigamentPrestrain* p = r.accepted > 0 ? findPrestrain(r, l) : nullptr;
            md << " " << (p ? fixed(p->mean_pct, 2) + "/" + fixed(p->max_pct, 2) : kDash) << " |";
        }
        md << "\n| | ours slack |";
        for (const std::string& l : ligaments) {
            const LigamentPrestrain* p = r.accepted > 0 ? findPrestrain(r, l) : nullptr;
            md << " " << (p ? fixed(100 * p->slack_share, 0) + " %" : kDash) << " |";
        }
        md << "\n| | paper mean/max |";
        for (const std::string& l : ligaments) {
            const int pl = paper::ligamentIndex(l);
            md << " "
               << (r.paper >= 0 && pl >= 0 ? fixed(paper::kPrestrainMean[r.paper][pl], 1) + "/" +
                                                 fixed(paper::kPrestrainMax[r.paper][pl], 1)
                                           : kDash)
               << " |";
        }
        md << "\n";
    }
    md << "\n";
    return md.str();
}

std::string errorTable(const StudyDescription& study, const StudySummary& summary, const std::vector<RunRow>& rows) {
    std::ostringstream md;
    const std::vector<std::string> approaches = approachList(study, summary);
    const ResponseQuantity response = sweepResponse(study.base);
    const std::string d = responseAxes(response).symbol;
    // Table 3.
    md << "## Table 3: error of the prestrain approaches [" << response.unit << "]\n\n"
       << "Each approach's error on a model is the mean over the load steps of |" << d << "_approach − " << d
       << "_reference|, each " << d
       << " from the variant's own rest location; *avg*/*max* are over the accepted models of the run; *95 % CI* is "
          "the bootstrap percentile interval of our avg, *closest* the share of models on which the approach is the "
          "closest of all (ties split).\n\n";
    md << "| id | |";
    for (const std::string& a : approaches) md << " " << cell(a) << " [" << response.unit << "] |";
    md << "\n|---|---|";
    for (std::size_t i = 0; i < approaches.size(); ++i) md << "---|";
    md << "\n";
    for (const RunRow& r : rows) {
        for (int which = 0; which < 6; ++which) {
            static const char* const kLabels[] = {"ours avg",  "ours max",     "paper avg",
                                                  "paper max", "ours 95 % CI", "ours closest"};
            md << (which == 0 ? "| " + cell(r.id) + " | " : std::string("| | ")) << kLabels[which] << " |";
            for (const std::string& a : approaches) {
                std::string v = kDash;
                if (which < 2) {
                    const ApproachError* e = r.accepted > 0 ? findError(r, a) : nullptr;
                    if (e) v = fixed(which == 0 ? e->avg : e->max, 2);
                } else if (which >= 4) {
                    const ApproachError* e = r.accepted > 0 ? findError(r, a) : nullptr;
                    if (e) v = which == 4 ? meanIntervalCell(*e) : bestShareCell(*e);
                } else {
                    const int pa = paper::approachIndex(a);
                    if (r.paper >= 0 && pa >= 0)
                        v = fixed(which == 2 ? paper::kErrorAvg[r.paper][pa] : paper::kErrorMax[r.paper][pa], 2);
                }
                md << " " << v << " |";
            }
            md << "\n";
        }
    }
    md << "\n";
    return md.str();
}

std::string neutralZoneTable(const StudyDescription& study, const StudySummary& summary,
                             const std::vector<RunRow>& rows) {
    std::ostringstream md;
    const std::vector<std::string> approaches = approachList(study, summary);
    md << "## Neutral zones: how much of the error the rest rule decides\n\n"
       << "Where no ligament is taut and no contact touches, the no-load equilibria form a set (the neutral zone) "
          "and the rest location is not a point. Every rest is the zone's pose nearest the reference pose (the rest "
          "rule, `model/neutral_zone.h`). *zones* counts the accepted models whose variant has a zone; *avg range* "
          "and *max range* are the run's average and largest error with every variant's rest moved across its "
          "zone's flexion range to the end that makes the error smallest, and largest (Table 3's values lie "
          "between).\n\n";
    md << "| id | reference zones |";
    for (const std::string& a : approaches)
        md << " " << cell(a) << ": zones; avg range; max range [" << sweepResponse(study.base).unit << "] |";
    md << "\n|---|---|";
    for (std::size_t i = 0; i < approaches.size(); ++i) md << "---|";
    md << "\n";
    for (const RunRow& r : rows) {
        md << "| " << cell(r.id) << " | " << (r.summary ? std::to_string(r.summary->reference_zones) : kDash) << " |";
        for (const std::string& a : approaches) {
            const ApproachError* e = r.accepted > 0 ? findError(r, a) : nullptr;
            if (!e) {
                md << " " << kDash << " |";
                continue;
            }
            md << " " << e->zones << "; " << fixed(e->avg_lo, 2) << "–" << fixed(e->avg_hi, 2) << "; "
               << fixed(e->max_lo, 2) << "–" << fixed(e->max_hi, 2) << " |";
        }
        md << "\n";
    }
    md << "\n";
    return md.str();
}

std::string paperFindings(const StudyDescription& study, const StudySummary& summary, const std::vector<RunRow>& rows) {
    std::ostringstream md;
    const std::vector<std::string> approaches = approachList(study, summary);
    // The paper's findings, checked on ours: which approach comes closest and which is worst.
    std::ostringstream findings;
    for (const RunRow& r : rows) {
        if (r.accepted <= 0) continue;
        const ApproachError *best = nullptr, *worst = nullptr;
        for (const std::string& a : approaches)
            if (const ApproachError* e = findError(r, a); e && std::isfinite(e->avg)) {
                if (!best || e->avg < best->avg) best = e;
                if (!worst || e->avg > worst->avg) worst = e;
            }
        if (!best) continue;
        findings << "- run " << r.id << ": closest on average *" << best->approach << "* (" << r.withUnit(best->avg, 2)
                 << "), farthest *" << worst->approach << "* (" << r.withUnit(worst->avg, 2) << ")";
        if (r.paper >= 0) {
            int pb = 0, pw = 0;
            for (int k = 1; k < paper::kApproaches; ++k) {
                if (paper::kErrorAvg[r.paper][k] < paper::kErrorAvg[r.paper][pb]) pb = k;
                if (paper::kErrorAvg[r.paper][k] > paper::kErrorAvg[r.paper][pw]) pw = k;
            }
            findings << "; paper: closest *" << paper::kApproachNames[pb] << "* ("
                     << fixed(paper::kErrorAvg[r.paper][pb], 2) << "°), farthest *" << paper::kApproachNames[pw]
                     << "* (" << fixed(paper::kErrorAvg[r.paper][pw], 2) << "°)";
        }
        findings << "\n";
    }
    if (!findings.str().empty())
        md << "The paper finds 2 % shortening the worst approach in every run and the random approaches roughly "
              "comparable to strain-free. Here:\n\n"
           << findings.str() << "\n";
    return md.str();
}

std::string rejectionsSection(const std::vector<const CandidateRecord*>& sorted, const std::vector<RunRow>& rows) {
    std::ostringstream md;
    // Rejections.
    md << "## Rejections\n\n";
    const std::vector<Rejection> rej = rejections(sorted, rows);
    if (rej.empty()) {
        md << "No candidate was rejected.\n\n";
    } else {
        md << "Candidates rejected, by reason and by the variant that failed first (*reference* = the candidate's "
              "own slack lengths; *geometry* = an invalid perturbed model).\n\n"
           << "| reason | variant |";
        for (const RunRow& r : rows) md << " run " << cell(r.id) << " |";
        md << " all | example |\n|---|---|";
        for (std::size_t i = 0; i < rows.size(); ++i) md << "---|";
        md << "---|---|\n";
        for (const Rejection& x : rej) {
            md << "| " << cell(x.reason) << " | " << cell(x.variant) << " |";
            for (std::size_t i = 0; i < rows.size(); ++i) {
                const auto it = x.per_run.find(static_cast<int>(i));
                md << " " << (it == x.per_run.end() ? 0 : it->second) << " |";
            }
            md << " " << x.total << " | " << cell(x.example) << " |\n";
        }
        md << "\n";
    }
    return md.str();
}

}  // namespace ankle::report
