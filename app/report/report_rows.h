// The report's view of a study: one row per run (its parameters, its summary, the paper's
// matching run), the runs grouped by geo_mod, and the lists the tables iterate over.
#pragma once

#include <string>
#include <vector>

#include "app/report/report_format.h"
#include "app/study/study_types.h"
#include "description/response_quantity.h"

namespace ankle::report {

struct RunRow {
    std::string id;
    double geo = 0, mat = 0, m = 0;
    int candidates = 0, accepted = 0;
    const RunSummary* summary = nullptr;
    int paper = -1;  // row of the paper's tables, or -1
    // The sweep's response (description/response_quantity.h), whose unit the error shares, and
    // a value in it as the text writes it: "0.743°" or "0.743 mm".
    ResponseQuantity response{"dtheta", "deg"};
    const std::string& unit() const { return response.unit; }
    std::string withUnit(double v, int digits) const {
        return fixed(v, digits) + (unit() == "deg" ? "°" : " " + unit());
    }
    std::string label() const { return "run " + id; }
    std::string params() const { return "geo ±" + param(geo) + " mm, mat ±" + param(mat) + " %, m = " + param(m); }
};

std::vector<RunRow> runRows(const StudyDescription& study, const StudySummary& summary);

// Runs sharing a geo_mod: one panel of Fig. 2, one figure of the responses.
struct GeoGroup {
    double geo = 0;
    std::vector<int> runs;
    std::string runList(const std::vector<RunRow>& rows) const {
        std::vector<std::string> ids;
        for (int r : runs) ids.push_back(rows[r].id);
        return (runs.size() == 1 ? "run " : "runs ") + numberList(ids);
    }
};

std::vector<GeoGroup> geoGroups(const std::vector<RunRow>& rows);

// The approaches in the summary's order (the study's declared order when nothing was summarized).
std::vector<std::string> approachList(const StudyDescription& study, const StudySummary& summary);

// The ligaments in the paper's column order first, then any others in the model's order.
std::vector<std::string> ligamentList(const StudyDescription& study, const StudySummary& summary);

const LigamentPrestrain* findPrestrain(const RunRow& row, const std::string& ligament);
const ApproachError* findError(const RunRow& row, const std::string& approach);

// The records of the known runs, by run and then by candidate.
std::vector<const CandidateRecord*> sortedRecords(const std::vector<CandidateRecord>& records,
                                                  const std::vector<RunRow>& rows);
std::vector<const CandidateRecord*> acceptedOf(const std::vector<const CandidateRecord*>& sorted,
                                               const std::vector<int>& runs);

// errors[k][i]: approach k's error on run `run`'s i-th accepted model, in candidate order:
// the summary's, which has every accepted candidate (the records given to the report may
// be a sample of them), or, for a summary without them, the records' (NaN where a record
// has fewer than `approaches`).
// The summary's are returned as they are (no copy); the records' are built in `storage`.
const std::vector<std::vector<double>>& runErrors(const RunRow& row, const std::vector<const CandidateRecord*>& sorted,
                                                  int run, std::size_t approaches,
                                                  std::vector<std::vector<double>>& storage);

// The sweep moments [N·m] of n load steps.
std::vector<double> momentsFor(const Load& load, const StudySummary& summary, std::size_t n);

}  // namespace ankle::report
