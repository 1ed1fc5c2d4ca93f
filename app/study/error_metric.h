// Step 6 of the study: how far an approach's angular response is from the reference's.
#pragma once

#include "app/study/study_types.h"

namespace ankle {

// The mean over the load steps of |Δθ_approach − Δθ_reference| [deg], each curve taken
// from its own variant's rest location (the paper's "average angle difference per load
// point"). NaN if the curves are empty or of different lengths.
double meanAbsoluteDifference_deg(const Curve& approach, const Curve& reference);

}  // namespace ankle
