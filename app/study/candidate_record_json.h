// A candidate's record as one line of candidates.jsonl, and back.
//
// The line holds everything in CandidateRecord; the perturbed model is written as its
// perturbed parameters only (the rest comes from the study's base model). Numbers are
// written shortest-round-trip, so reading a line back gives the same record, and the
// bytes depend on the record alone (not on threads, shards or timing).
//
// The response curves and the solver's residuals are kept at the resolution they mean
// (roundToRecordedResolution), in memory as in the file, so that a study summarized from
// its records in memory and one read back from the file (--resume, merge) agree.
#pragma once

#include <string>

#include "app/study/json_reader.h"
#include "app/study/study_types.h"

namespace ankle {

// Δθ [deg] of every curve to kCurveResolution_deg, the statistics' max_residual to 3
// significant digits: what solving to a residual of 1e-8 can tell, and less than half the
// digits of a double. The approaches' errors are computed before, from the full curves.
constexpr double kCurveResolution_deg = 1e-6;
void roundToRecordedResolution(CandidateRecord& record);

// The record as compact JSON, without a trailing newline.
std::string recordJsonLine(const StudyDescription& study, const CandidateRecord& record);

// The record a line describes, the model rebuilt from `study.base`. Throws JsonError if the
// value is not a record of this study (another run, other ligaments or contacts).
CandidateRecord recordFromJson(const StudyDescription& study, const JsonValue& value);

}  // namespace ankle
