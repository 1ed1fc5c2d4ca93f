// Step 6 of the study: how far an approach's response is from the reference's, in the
// response's unit (description/response_quantity.h: degrees for a rotation, mm for a
// displacement), which the records and the summary name the error by.
#pragma once

#include "app/study/study_types.h"

namespace ankle {

// The mean over the load steps of |Δ_approach − Δ_reference|, each curve taken
// from its own variant's rest location (the paper's "average angle difference per load
// point"). NaN if the curves are empty or of different lengths.
double meanAbsoluteDifference(const Curve& approach, const Curve& reference);

// A variant's response at its rest by the rest rule, and the response's range over its
// neutral zone, in the response's unit and on one scale: the flexion [deg] on the two-body
// path, the tree path's response measured from its rest (model/tree_zone.h's
// TreeResponseRange).
struct RestResponse {
    double rest = 0, lo = 0, hi = 0;
};

// The metric's smallest and largest value as each variant's rest slides across its zone
// (the curves' points at non-zero load do not move, since each chain starts from the
// zone's end in its load's direction; their Δ shift by the rest's change, and the step at
// no load stays 0). `steps` are the load steps. The error at the rules' rests lies
// between the two. {NaN, NaN} as meanAbsoluteDifference.
std::vector<double> errorRangeOverZones(const Curve& approach, const RestResponse& approach_rest,
                                        const Curve& reference, const RestResponse& reference_rest,
                                        const std::vector<double>& steps);

}  // namespace ankle
