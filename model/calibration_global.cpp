#include "model/calibration_global.h"

#include <stdexcept>

namespace ankle {

GlobalFitResult calibrateSlackLengthsGlobally(const ModelDescription& model, const std::vector<CurvePoint>& curve,
                                              const std::vector<std::vector<double>>& starts_mm,
                                              const GlobalFitSettings& settings) {
    GlobalFitResult out;
    out.fit = calibrateSlackLengths(model, curve, settings.local);
    out.starts = 1;
    out.optimum = out.fit.evaluated && out.fit.rms <= settings.optimum_rms_deg;
    CalibrationSettings further = settings.local;
    further.max_starts = 1;
    further.max_iterations = settings.further_max_iterations;
    for (size_t s = 0; s < starts_mm.size() && !out.optimum; ++s) {
        ModelDescription start = model;
        for (size_t i = 0; i < start.ligaments.size(); ++i) {
            start.ligaments[i].slack_kind = SlackKind::Length;
            start.ligaments[i].slack_value = starts_mm[s].at(i);
        }
        ++out.starts;
        CalibrationResult fit;
        try {
            fit = calibrateSlackLengths(start, curve, further);
        } catch (const std::invalid_argument&) {
            continue;  // this start's model does not solve: the others may
        }
        if (!fit.evaluated || (out.fit.evaluated && fit.rms >= out.fit.rms)) continue;
        out.fit = std::move(fit);
        out.best_start = static_cast<int>(s) + 1;
        out.optimum = out.fit.rms <= settings.optimum_rms_deg;
    }
    return out;
}

}  // namespace ankle
