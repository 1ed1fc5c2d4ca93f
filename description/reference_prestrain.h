// How a study prestrains its candidates' reference models: Eq. (2) with the run's m (the
// paper's), or, with <reference_prestrain>, target strains at each candidate's own rest,
// drawn per ligament uniformly from a stated range and solved jointly with that rest, so
// that the reference dataset's prestrain is what was asked for.
#pragma once

#include <string>

#include "description/parameter_spec.h"

namespace ankle {

struct ReferencePrestrain {
    bool rest_strain = false;  // false: Eq. (2)
    double min = 0, max = 0;   // the range of the target strains
    int line = 0;              // of <reference_prestrain>; 0 when the study has none

    // The target strain for the uniform u in [0, 1).
    double strainFor(double u) const { return min + u * (max - min); }
};

// The attributes of <reference_prestrain>, for the reader and xml/README.md's table.
const KindSpec& referencePrestrainSpec();
// Its table in xml/README.md (a test checks the README holds exactly this text).
std::string referencePrestrainMarkdown();

}  // namespace ankle
