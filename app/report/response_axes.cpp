#include "app/report/response_axes.h"

namespace ankle::report {

ResponseAxes responseAxes(const ResponseQuantity& response) {
    if (response.unit == "mm")
        return {response.unit, "external force F [N]", "displacement Δd [mm]", "displacements", "Δd", "F", "mm"};
    // A moment about x or y turns the loaded body about that axis: the angles of the z–x–y
    // sequence that the response column names.
    if (response.name == "dinversion")
        return {
            response.unit, "external inversion moment M [N·m]", "inversion Δφ [deg]", "inversion responses", "Δφ", "M",
            "degrees"};
    if (response.name == "dinternal_rotation")
        return {response.unit,
                "external internal-rotation moment M [N·m]",
                "internal rotation Δψ [deg]",
                "internal-rotation responses",
                "Δψ",
                "M",
                "degrees"};
    return {response.unit,
            "external flexion moment M [N·m]",
            "angular displacement Δθ [deg]",
            "angular responses",
            "Δθ",
            "M",
            "degrees"};
}

}  // namespace ankle::report
