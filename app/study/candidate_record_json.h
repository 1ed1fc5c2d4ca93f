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
#pragma once

#include <string>

#include "app/study/json_reader.h"
#include "app/study/study_types.h"

namespace ankle {

// How much of a record candidates.jsonl keeps (`ankle study --records`; study.json says which).
enum class RecordDetail { Compact, Full };
const char* recordDetailName(RecordDetail detail);  // "compact", "full"
// Throws std::invalid_argument naming the choices for another name.
RecordDetail parseRecordDetail(const std::string& name);

// The record as JSON on one line, without a trailing newline.
std::string recordJsonLine(const StudyDescription& study, const CandidateRecord& record,
                           RecordDetail detail = RecordDetail::Compact);

// The record a line of either detail describes, the model rebuilt from `study.base`; what a
// compact line leaves out reads as absent (no approach curves, slack lengths, rest locations
// or solver statistics; a neutral zone only where one exists). Throws JsonError if the value
// is not a record of this study (another run, other ligaments or contacts).
CandidateRecord recordFromJson(const StudyDescription& study, const JsonValue& value);

}  // namespace ankle
