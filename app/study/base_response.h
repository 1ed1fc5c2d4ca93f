// The base model's own angular response, drawn beside the candidates' in the report
// (Figs. 3–4 analogues) and kept in summary.json.
#pragma once

#include "app/study/study_types.h"

namespace ankle {

// Δθ [deg] of the base model as described (its own slack lengths, rest strains solved
// with its rest as `ankle solve` does) at each load step;
// empty if it does not solve.
Curve baseModelResponse(const StudyDescription& study);

// The base model's slack lengths [mm] per ligament, rest strains solved with its rest; the
// start of a calibrated approach's fit. Empty if its rest strains have no rest.
std::vector<double> baseSlackLengths_mm(const StudyDescription& study);

// The sweep moments [N·m] of the base model's load steps.
std::vector<double> loadMoments_Nm(const StudyDescription& study);

}  // namespace ankle
