#include "app/report/report_rows.h"

#include <limits>

#include <algorithm>
#include <cmath>

#include "app/report/paper_values.h"
#include "description/response_quantity.h"
#include "description/validate.h"

namespace ankle::report {

std::vector<RunRow> runRows(const StudyDescription& study, const StudySummary& summary) {
    std::vector<RunRow> rows;
    const std::size_t n = std::max(study.runs.size(), summary.runs.size());
    for (std::size_t i = 0; i < n; ++i) {
        RunRow row;
        if (i < summary.runs.size()) {
            const RunSummary& s = summary.runs[i];
            row.id = s.id;
            row.geo = s.geo_mod_mm;
            row.mat = s.mat_mod_pct;
            row.m = s.m;
            row.candidates = s.candidates;
            row.accepted = s.accepted;
            row.summary = &s;
        } else {
            const StudyRun& r = study.runs[i];
            row.id = r.id;
            row.geo = r.geo_mod_mm;
            row.mat = r.mat_mod_pct;
            row.m = r.m;
        }
        if (row.id.empty()) row.id = std::to_string(i + 1);
        // The paper's tables are the two-body planar ankle's: no other model's runs match them.
        row.paper = fitsTwoBodyPath(study.base) ? paper::runIndex(row.geo, row.mat, row.m) : -1;
        row.response = sweepResponse(study.base);
        rows.push_back(row);
    }
    return rows;
}

std::vector<GeoGroup> geoGroups(const std::vector<RunRow>& rows) {
    std::vector<GeoGroup> groups;
    for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
        auto it = std::find_if(groups.begin(), groups.end(), [&](const GeoGroup& g) {
            return std::fabs(g.geo - rows[r].geo) <= 1e-12 * (1 + std::fabs(g.geo));
        });
        if (it == groups.end()) {
            groups.push_back({rows[r].geo, {}});
            it = groups.end() - 1;
        }
        it->runs.push_back(r);
    }
    return groups;
}

std::vector<std::string> approachList(const StudyDescription& study, const StudySummary& summary) {
    std::vector<std::string> names;
    for (const RunSummary& r : summary.runs) {
        if (r.errors.empty()) continue;
        for (const ApproachError& e : r.errors) names.push_back(e.approach);
        return names;
    }
    return approachNames(study);
}

std::vector<std::string> ligamentList(const StudyDescription& study, const StudySummary& summary) {
    std::vector<std::string> ours;
    for (const Ligament& l : study.base.ligaments) ours.push_back(l.name);
    if (ours.empty())
        for (const RunSummary& r : summary.runs)
            if (!r.prestrain.empty()) {
                for (const LigamentPrestrain& p : r.prestrain) ours.push_back(p.ligament);
                break;
            }
    std::vector<std::string> ordered;
    for (const char* name : paper::kLigamentNames)
        if (std::find(ours.begin(), ours.end(), name) != ours.end()) ordered.push_back(name);
    for (const std::string& name : ours)
        if (std::find(ordered.begin(), ordered.end(), name) == ordered.end()) ordered.push_back(name);
    return ordered;
}

const LigamentPrestrain* findPrestrain(const RunRow& row, const std::string& ligament) {
    if (!row.summary) return nullptr;
    for (const LigamentPrestrain& p : row.summary->prestrain)
        if (p.ligament == ligament) return &p;
    return nullptr;
}

const ApproachError* findError(const RunRow& row, const std::string& approach) {
    if (!row.summary) return nullptr;
    for (const ApproachError& e : row.summary->errors)
        if (e.approach == approach) return &e;
    return nullptr;
}

std::vector<const CandidateRecord*> acceptedOf(const std::vector<const CandidateRecord*>& sorted,
                                               const std::vector<int>& runs) {
    std::vector<const CandidateRecord*> out;
    for (const CandidateRecord* r : sorted)
        if (r->accepted && std::find(runs.begin(), runs.end(), r->run) != runs.end()) out.push_back(r);
    return out;
}

std::vector<const CandidateRecord*> sortedRecords(const std::vector<CandidateRecord>& records,
                                                  const std::vector<RunRow>& rows) {
    std::vector<const CandidateRecord*> sorted;
    for (const CandidateRecord& r : records)
        if (r.run >= 0 && r.run < static_cast<int>(rows.size())) sorted.push_back(&r);
    std::stable_sort(sorted.begin(), sorted.end(), [](const CandidateRecord* a, const CandidateRecord* b) {
        return a->run != b->run ? a->run < b->run : a->index < b->index;
    });
    return sorted;
}

const std::vector<std::vector<double>>& runErrors(const RunRow& row, const std::vector<const CandidateRecord*>& sorted,
                                                  int run, std::size_t approaches,
                                                  std::vector<std::vector<double>>& storage) {
    if (row.summary && row.summary->accepted_errors.size() == approaches &&
        (approaches == 0 || static_cast<int>(row.summary->accepted_errors[0].size()) == row.summary->accepted))
        return row.summary->accepted_errors;
    std::vector<std::vector<double>>& out = storage;
    out.assign(approaches, {});
    for (const CandidateRecord* rec : acceptedOf(sorted, {run})) {
        const std::vector<double> errors = rec->errors();
        if (errors.empty()) continue;
        for (std::size_t k = 0; k < approaches; ++k)
            out[k].push_back(k < errors.size() ? errors[k] : std::numeric_limits<double>::quiet_NaN());
    }
    return out;
}

std::vector<double> momentsFor(const Load& load, const StudySummary& summary, std::size_t n) {
    if (summary.moments_Nm.size() == n) return summary.moments_Nm;
    std::vector<double> m(n);
    if (load.steps == static_cast<int>(n))
        for (std::size_t k = 0; k < n; ++k) m[k] = load.sweepAt(static_cast<int>(k));
    else
        for (std::size_t k = 0; k < n; ++k) m[k] = static_cast<double>(k);  // should not happen
    return m;
}

}  // namespace ankle::report
