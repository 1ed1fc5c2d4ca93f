// The registry of prestrain approach kinds, and what follows from it for a study's
// declared approaches: their checks, the names of the variants they stand for, and the
// format's documentation. Adding a kind is its file in description/approaches/, its test,
// and its line in approach_kinds.cpp.
#pragma once

#include <string>
#include <vector>

#include "description/approach_kind.h"
#include "description/study_description.h"

namespace ankle {

// Every kind, in the order the documentation lists them.
const std::vector<const ApproachKind*>& approachKinds();
// nullptr when no kind has that tag.
const ApproachKind* findApproachKind(const std::string& tag);
// The kind of a declared approach; throws std::invalid_argument for an unknown one.
const ApproachKind& approachKind(const ApproachDescription& approach);

// The variants the approaches stand for, in the order they are solved: the names the
// records, summary.json and the report use ("strain-free", "random #0", ...).
std::vector<std::string> approachVariantNames(const std::vector<ApproachDescription>& approaches);
// How many of them are random (summary.json's `random_approaches`).
int randomApproachCount(const std::vector<ApproachDescription>& approaches);

// classicApproaches(): in description/study_description.h.

// Throws InputError(study.source_file, line, ...) unless the approaches are usable: at
// least one; unique names and variant names, none of them "reference" or "geometry" (the
// records' other variants); a known kind and generator; every parameter present and in its
// range; per-ligament values only where the kind takes them, each naming a ligament of the
// base model once, in range.
void validateApproaches(const StudyDescription& study);

// "slack_factor = 0.98", "random = eq2, count = 3", "reference_strain = 0.02, ATF 0.03":
// an approach's declaration in one line, for the report.
std::string approachSummary(const ApproachDescription& approach);

// The markdown of xml/README.md's approach-kind tables (a test checks the README holds it).
std::string approachKindsMarkdown();

}  // namespace ankle
