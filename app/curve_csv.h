// Reading a reference response curve for `ankle calibrate`: a CSV whose header names the
// columns `moment_Nm` and `dtheta_deg` (others are ignored, so `ankle solve`'s
// response.csv reads as a curve), one point per line, each moment one of the model's load
// steps. Every fault is an InputError at the CSV's file and line.
#pragma once

#include <string>
#include <vector>

#include "description/description.h"
#include "model/calibration.h"

namespace ankle {

// Reads `path` against `load` (the model's load steps). Throws InputError.
std::vector<CurvePoint> readCurveFile(const std::string& path, const Load& load);
// The same from text, `file` naming it in messages.
std::vector<CurvePoint> readCurveString(const std::string& text, const std::string& file, const Load& load);

}  // namespace ankle
