// A candidate's record as one line of candidates.jsonl, and back.
//
// A full record holds everything in CandidateRecord; the perturbed model is written as its
// perturbed parameters only (the rest comes from the study's base model). A compact record
// (the default) keeps what the summary, the statistics, the report and --resume need, at a
// third of the bytes: it drops the approaches' curves, slack lengths, rest locations and
// every variant's solver statistics, writes a neutral zone only where one exists, and the
// reject fields only when rejected. Numbers are written shortest-round-trip, so reading a
// line back gives the same values, and the bytes depend on the record alone (not on
// threads, shards or timing).
//
// Every variant (the reference, then each approach) is written and read by one pair of
// functions; the keys follow from the study: the rest location's and the neutral zone's
// are recordedCoordinates() (description/response_quantity.h), the curves' and the
// error's carry the response's unit (description/response_quantity.h: `dtheta_deg`,
// `error_deg`, `error_range_deg` for a rotation).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "app/common/json_reader.h"
#include "app/study/record_model_json.h"
#include "app/study/study_types.h"
#include "description/response_quantity.h"

namespace ankle {

// How much of a record candidates.jsonl keeps (`ankle study --records`; study.json says which).
enum class RecordDetail { Compact, Full };
const char* recordDetailName(RecordDetail detail);  // "compact", "full"
// Throws std::invalid_argument naming the choices for another name.
RecordDetail parseRecordDetail(const std::string& name);

// What every record of one study shares, worked out once: the names of its approaches,
// coordinates and parameters, and the response's unit.
struct RecordLayout {
    explicit RecordLayout(const StudyDescription& study);  // `study` must outlive the layout
    const StudyDescription& study;
    std::vector<std::string> approach_names;
    std::vector<bool> solves_slack;        // per approach variant: its kind solves for its slack lengths
    std::vector<std::string> coordinates;  // the rest's and the zones' keys: recordedCoordinates()
    std::vector<std::vector<RecordedParameter>> parameters;  // per base-model ligament
    ResponseQuantity response;                               // sweepResponse() of the base model's load
    std::string curveKey() const { return response.column(); }
    std::string errorKey() const { return "error_" + response.unit; }
    std::string errorRangeKey() const { return "error_range_" + response.unit; }
    std::string fitRmsKey() const { return "rms_" + response.unit; }  // a calibrated approach's fit
};

// The record as JSON on one line, without a trailing newline.
std::string recordJsonLine(const StudyDescription& study, const CandidateRecord& record,
                           RecordDetail detail = RecordDetail::Compact);
std::string recordJsonLine(const RecordLayout& layout, const CandidateRecord& record,
                           RecordDetail detail = RecordDetail::Compact);

// The record a line of either detail describes, the model rebuilt from `study.base`; what a
// compact line leaves out reads as absent (no approach curves, slack lengths, rest locations
// or solver statistics; a neutral zone only where one exists). Throws JsonError if the value
// is not a record of this study (another run, other ligaments or contacts).
CandidateRecord recordFromJson(const StudyDescription& study, const JsonValue& value);
// The record one line of candidates.jsonl describes (recordFromJson's rules).
CandidateRecord recordFromJsonLine(const StudyDescription& study, std::string_view line);

// Reads the records of one study line after line, as recordFromJson does: the layout
// worked out once, and one JSON document's storage reused for every line.
class RecordReader {
public:
    explicit RecordReader(const StudyDescription& study);  // `study` must outlive the reader
    explicit RecordReader(RecordLayout layout);
    CandidateRecord read(const JsonValue& value) const;
    CandidateRecord readLine(std::string_view line);

private:
    ZoneBounds readZone(const JsonValue* v) const;
    std::vector<double> readRest(const JsonValue* v) const;
    VariantResult readApproach(const JsonValue& a, size_t k) const;

    RecordLayout layout_;
    JsonDocument document_;
};

}  // namespace ankle
