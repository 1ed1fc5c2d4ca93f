// A candidate's record as one line of candidates.jsonl, and back.
//
// The line holds everything in CandidateRecord; the perturbed model is written as its
// perturbed parameters only (the rest comes from the study's base model). Numbers are
// written shortest-round-trip, so reading a line back gives the same record, and the
// bytes depend on the record alone (not on threads, shards or timing).
#pragma once

#include <string>

#include "app/study/json_reader.h"
#include "app/study/study_types.h"

namespace ankle {

// The record as compact JSON, without a trailing newline.
std::string recordJsonLine(const StudyDescription& study, const CandidateRecord& record);

// The record a line describes, the model rebuilt from `study.base`. Throws JsonError if the
// value is not a record of this study (another run, other ligaments or contacts).
CandidateRecord recordFromJson(const StudyDescription& study, const JsonValue& value);

}  // namespace ankle
