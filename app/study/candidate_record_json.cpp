#include "app/study/candidate_record_json.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

#include "app/common/json_writer.h"
#include "app/study/record_model_json.h"
#include "description/approach_kinds.h"
#include "description/joint_types.h"
#include "description/ligament_laws.h"

namespace ankle {
namespace {

void writeNumbers(JsonWriter& w, const std::vector<double>& v) {
    w.beginArray();
    for (double x : v) w.value(x);
    w.endArray();
}

void writeStats(JsonWriter& w, const SolverStats& s) {
    w.beginObject()
        .field("solves", s.solves)
        .field("iterations", s.iterations)
        .field("newton", s.newton)
        .field("assembler", s.assembler)
        .field("ipopt", s.ipopt)
        .field("max_subdivisions", s.max_subdivisions)
        .field("max_residual", s.max_residual)
        .endObject();
}

void writeOptionalString(JsonWriter& w, const char* key, const std::string& s) {
    w.key(key);
    if (s.empty()) w.null();
    else w.value(s);
}

SolverStats readStats(const JsonValue& v) {
    SolverStats s;
    s.solves = v.at("solves").asInt();
    s.iterations = v.at("iterations").asInt();
    s.newton = v.at("newton").asInt();
    s.assembler = v.at("assembler").asInt();
    s.ipopt = v.at("ipopt").asInt();
    s.max_subdivisions = v.at("max_subdivisions").asInt();
    s.max_residual = v.at("max_residual").asNumber();
    return s;
}

// A zone as response.json has it: {"theta_deg": [lo, hi], ...}; null if there is none.
void writeZone(JsonWriter& w, const ZoneBounds& z, const std::vector<std::string>& names) {
    if (z.lo.empty()) {
        w.null();
        return;
    }
    w.beginObject();
    for (size_t k = 0; k < names.size(); ++k)
        w.key(names[k]).beginArray().value(z.lo.at(k)).value(z.hi.at(k)).endArray();
    w.endObject();
}

// A rest location as {"theta_deg": ..., "x_mm": ..., ...}; null if it did not solve.
void writeRest(JsonWriter& w, const std::vector<double>& c, const std::vector<std::string>& names) {
    if (c.empty()) {
        w.null();
        return;
    }
    w.beginObject();
    for (size_t k = 0; k < names.size(); ++k) w.field(names[k], c.at(k));
    w.endObject();
}

void writeRejection(JsonWriter& w, const CandidateRecord& r) {
    writeOptionalString(w, "reject_reason", r.reject_reason);
    writeOptionalString(w, "failed_variant", r.failed_variant);
    writeOptionalString(w, "reject_detail", r.reject_detail);
}

// The reference: its rest location, the prestrains there, its response.
void writeReference(JsonWriter& w, const RecordLayout& layout, const CandidateRecord& r, bool full) {
    const VariantResult& ref = r.reference();
    w.key("rest");
    writeRest(w, ref.rest, layout.coordinates);
    if (full || ref.zone.wide()) {
        w.key("neutral_zone");
        writeZone(w, ref.zone, layout.coordinates);
    }
    w.key("rest_length_mm");
    writeNumbers(w, r.rest_length_mm);
    w.key("prestrain");
    writeNumbers(w, r.prestrain);
    w.key("reference");
    if (r.failed_variant == "geometry") {
        w.null();
        return;
    }
    w.beginObject().field("solved", !ref.curve.response.empty());
    w.key(layout.curveKey());
    writeNumbers(w, ref.curve.response);
    if (!ref.warnings.empty()) {
        w.key("warnings").beginArray();
        for (const std::string& s : ref.warnings) w.value(s);
        w.endArray();
    }
    if (full) {
        w.key("stats");
        writeStats(w, ref.stats);
    }
    w.endObject();
}

// Approach k's variant: a compact record keeps its name, the slack lengths its kind solves
// for, a zone where there is one, and its error.
void writeApproach(JsonWriter& w, const RecordLayout& layout, const VariantResult& a, size_t k, bool full) {
    w.beginObject().field("name", layout.approach_names.at(k));
    if (full) w.field("solved", a.solved);
    if (full || (layout.solves_slack.at(k) && !a.slack_mm.empty())) {
        w.key("slack_mm");
        writeNumbers(w, a.slack_mm);
    }
    if (full) {
        w.key(layout.curveKey());
        writeNumbers(w, a.curve.response);
        w.key("rest");
        writeRest(w, a.rest, layout.coordinates);
    }
    if (full || a.zone.wide()) {
        w.key("neutral_zone");
        writeZone(w, a.zone, layout.coordinates);
    }
    w.key(layout.errorKey());
    if (a.solved) w.value(a.error);
    else w.null();
    w.key(layout.errorRangeKey());
    if (a.solved && !a.error_range.empty()) writeNumbers(w, a.error_range);
    else w.null();
    if (a.fit.fitted) {
        w.key("fit").beginObject().field(layout.fitRmsKey(), a.fit.rms).field("starts", a.fit.starts);
        w.field("optimum", a.fit.optimum).endObject();
    }
    if (full) {
        w.key("stats");
        writeStats(w, a.stats);
    }
    w.endObject();
}

std::string optionalString(const JsonValue& v) { return v.isNull() ? std::string() : v.asString(); }
double numberOrNaN(const JsonValue& v) { return v.isNull() ? std::numeric_limits<double>::quiet_NaN() : v.asNumber(); }

}  // namespace

const char* recordDetailName(RecordDetail detail) { return detail == RecordDetail::Full ? "full" : "compact"; }

RecordDetail parseRecordDetail(const std::string& name) {
    if (name == "compact") return RecordDetail::Compact;
    if (name == "full") return RecordDetail::Full;
    throw std::invalid_argument("records '" + name + "': expected compact or full");
}

RecordLayout::RecordLayout(const StudyDescription& s)
    : study(s),
      approach_names(approachNames(s)),
      coordinates(recordedCoordinates(s.base)),
      parameters(recordedParameters(s.base)),
      response(sweepResponse(s.base)) {
    for (const ApproachDescription& a : study.approaches) {
        const ApproachKind& kind = approachKind(a);
        solves_slack.resize(solves_slack.size() + kind.variantNames(a).size(), kind.solvesSlack());
    }
}

std::string recordJsonLine(const StudyDescription& study, const CandidateRecord& r, RecordDetail detail) {
    return recordJsonLine(RecordLayout(study), r, detail);
}

std::string recordJsonLine(const RecordLayout& layout, const CandidateRecord& r, RecordDetail detail) {
    const bool full = detail == RecordDetail::Full;
    JsonWriter w(false);
    w.beginObject();
    w.field("run", r.run).field("run_id", layout.study.runs.at(r.run).id).field("index", r.index);
    w.field("accepted", r.accepted);
    if (full || !r.accepted) writeRejection(w, r);
    writeRecordedModel(w, layout.parameters, r);
    writeReference(w, layout, r, full);
    w.key("approaches").beginArray();
    for (size_t k = 0; k < r.approachCount(); ++k) writeApproach(w, layout, r.approach(k), k, full);
    w.endArray();
    w.field("solves", r.solves);
    w.endObject();
    return w.str();
}

RecordReader::RecordReader(const StudyDescription& study) : layout_(study) {}

RecordReader::RecordReader(RecordLayout layout) : layout_(std::move(layout)) {}

CandidateRecord RecordReader::readLine(std::string_view line) {
    document_.parse(line);
    return read(document_.root());
}

ZoneBounds RecordReader::readZone(const JsonValue* v) const {
    ZoneBounds z;
    if (!v || v->isNull()) return z;
    z.lo.reserve(layout_.coordinates.size());
    z.hi.reserve(layout_.coordinates.size());
    for (const std::string& name : layout_.coordinates) {
        double r[2];
        readFixed(v->at(name), r, "a neutral-zone range needs [lo, hi]");
        z.lo.push_back(r[0]);
        z.hi.push_back(r[1]);
        z.exists = z.exists || r[1] > r[0];
    }
    return z;
}

std::vector<double> RecordReader::readRest(const JsonValue* v) const {
    std::vector<double> c;
    if (!v || v->isNull()) return c;
    c.reserve(layout_.coordinates.size());
    for (const std::string& name : layout_.coordinates) c.push_back(v->at(name).asNumber());
    return c;
}

VariantResult RecordReader::readApproach(const JsonValue& a, size_t k) const {
    const std::string& expected = layout_.approach_names[k];
    if (const std::string_view name = a.at("name").asStringView(); name != expected)
        throw JsonError("approach '" + std::string(name) + "' is not '" + expected + "'");
    // Absent from a compact record: the curve, slack lengths (but the solved ones), rest
    // location and stats.
    VariantResult out;
    if (const JsonValue* slack = a.find("slack_mm")) slack->asNumbers(out.slack_mm);
    if (const JsonValue* curve = a.find(layout_.curveKey())) curve->asNumbers(out.curve.response);
    if (const JsonValue& e = a.at(layout_.errorKey()); !e.isNull()) {
        out.solved = true;
        out.error = e.asNumber();
    }
    if (const JsonValue* rest = a.find("rest")) out.rest = readRest(rest);
    out.zone = readZone(a.find("neutral_zone"));
    if (const JsonValue* e = a.find(layout_.errorRangeKey()); e && !e->isNull()) {
        e->asNumbers(out.error_range);
        if (out.error_range.size() != 2) throw JsonError(layout_.errorRangeKey() + " needs [min, max]");
    }
    if (const JsonValue* stats = a.find("stats")) out.stats = readStats(*stats);
    if (const JsonValue* fit = a.find("fit"))
        out.fit = {true, numberOrNaN(fit->at(layout_.fitRmsKey())), fit->at("starts").asInt(),
                   fit->at("optimum").asBool()};
    return out;
}

CandidateRecord RecordReader::read(const JsonValue& v) const {
    const StudyDescription& study = layout_.study;
    CandidateRecord r;
    r.run = v.at("run").asInt();
    r.index = v.at("index").asInt();
    if (r.run < 0 || r.run >= static_cast<int>(study.runs.size())) throw JsonError("run out of range");
    const StudyRun& run = study.runs[r.run];
    if (const std::string_view id = v.at("run_id").asStringView(); id != run.id)
        throw JsonError("run id '" + std::string(id) + "' is not run " + std::to_string(r.run) + " of the study");
    if (r.index < 0 || r.index >= run.candidates) throw JsonError("candidate index out of range");
    r.accepted = v.at("accepted").asBool();
    // A compact record has the reject fields only when rejected.
    for (auto [key, field] :
         {std::pair{"reject_reason", &r.reject_reason}, std::pair{"failed_variant", &r.failed_variant},
          std::pair{"reject_detail", &r.reject_detail}})
        if (const JsonValue* f = v.find(key)) *field = optionalString(*f);

    r.model = study.base;
    readRecordedModel(v, layout_.parameters, r);
    VariantResult& ref = r.reference();
    ref.rest = readRest(&v.at("rest"));
    ref.zone = readZone(v.find("neutral_zone"));
    v.at("rest_length_mm").asNumbers(r.rest_length_mm);
    v.at("prestrain").asNumbers(r.prestrain);
    if (const JsonValue& reference = v.at("reference"); !reference.isNull()) {
        reference.at(layout_.curveKey()).asNumbers(ref.curve.response);
        ref.solved = !ref.curve.response.empty();
        if (const JsonValue* stats = reference.find("stats")) ref.stats = readStats(*stats);
        if (const JsonValue* warnings = reference.find("warnings"))
            for (const JsonValue& s : warnings->asArray()) ref.warnings.push_back(s.asString());
    }
    const JsonValue::Elements approaches = v.at("approaches").asArray();
    if (approaches.size() > layout_.approach_names.size()) throw JsonError("more approaches than the study has");
    r.variants.reserve(1 + approaches.size());
    for (size_t k = 0; k < approaches.size(); ++k) r.variants.push_back(readApproach(approaches[k], k));
    r.solves = v.at("solves").asInt();
    // What the summary relies on: an accepted record is complete.
    if (r.accepted) {
        checkRecordSize(r.approachCount(), layout_.approach_names.size(), "approaches of an accepted record");
        checkRecordSize(r.errors().size(), layout_.approach_names.size(), "errors of an accepted record");
        checkRecordSize(r.prestrain.size(), r.model.ligaments.size(), "prestrains of an accepted record");
        if (!r.reject_reason.empty()) throw JsonError("an accepted record has a reject reason");
    } else if (r.reject_reason.empty() || r.failed_variant.empty()) {
        throw JsonError("a rejected record needs reject_reason and failed_variant");
    }
    return r;
}

CandidateRecord recordFromJson(const StudyDescription& study, const JsonValue& value) {
    return RecordReader(study).read(value);
}

CandidateRecord recordFromJsonLine(const StudyDescription& study, std::string_view line) {
    return RecordReader(study).readLine(line);
}

}  // namespace ankle
