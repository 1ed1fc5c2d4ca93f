// How the report's figures name a study's sweep and its response: a moment sweep's angular
// response in degrees (flexion, inversion or internal rotation, as the moment's axis makes
// it), or a force sweep's displacement in mm (the response of description/response_quantity.h,
// whose unit the error shares).
#pragma once

#include <string>
#include <vector>

#include "app/report/report_rows.h"
#include "description/response_quantity.h"

namespace ankle::report {

struct ResponseAxes {
    std::string unit;            // "deg" or "mm"
    std::string load_label;      // "external flexion moment M [N·m]"
    std::string response_label;  // "angular displacement Δθ [deg]"
    std::string responses;       // "angular responses"
    std::string symbol;          // "Δθ"
    std::string load_symbol;     // "M"
    std::string unit_word;       // "degrees"
};

ResponseAxes responseAxes(const ResponseQuantity& response);

// The axes of the runs' errors (every run's response is the base model's).
inline ResponseAxes responseAxes(const std::vector<RunRow>& rows) {
    return responseAxes(rows.empty() ? ResponseQuantity{"dtheta", "deg"} : rows.front().response);
}

}  // namespace ankle::report
