#include "app/study/calibrated_fit.h"

#include <stdexcept>

#include "app/study/candidate_random.h"
#include "model/calibration_global.h"

namespace ankle {

CalibratedSlack fitCalibratedSlack(const CandidateRecord& rec, const std::vector<double>& base_slack_mm,
                                   const std::vector<std::vector<double>>& other_slack_mm, std::uint64_t seed, int run,
                                   int index) {
    CalibratedSlack out;
    ModelDescription start = rec.model;
    const size_t n_lig = start.ligaments.size();
    for (size_t i = 0; i < n_lig; ++i) {
        start.ligaments[i].slack_kind = SlackKind::Length;
        start.ligaments[i].slack_value = base_slack_mm.at(i);
    }
    std::vector<CurvePoint> curve;
    for (size_t k = 0; k < rec.reference().curve.response.size(); ++k)
        curve.push_back({rec.model.load.sweepAt(static_cast<int>(k)), rec.reference().curve.response[k]});

    GlobalFitSettings settings;
    // The curve is fitted exactly at the optimum, so a start that stalls short of it has
    // not found the fit: no stall criterion.
    settings.local.stall_iterations = 0;
    settings.optimum_rms_deg = kCalibratedOptimum_deg;
    settings.local.good_fit_rms = settings.optimum_rms_deg;
    std::vector<std::vector<double>> starts;
    for (const std::vector<double>& s : other_slack_mm)
        if (s.size() == n_lig && s != base_slack_mm) starts.push_back(s);
    CandidateRandom rng(seed, run, index, RandomStream::CalibrationStarts);
    for (int s = 0; s < kSeededStarts; ++s) {
        std::vector<double> x(n_lig);
        for (size_t i = 0; i < n_lig; ++i) {
            const double lo = settings.local.slack_lower_factor, hi = settings.local.slack_upper_factor;
            x[i] = base_slack_mm[i] * (lo + (hi - lo) * rng.uniform01());
        }
        starts.push_back(std::move(x));
    }
    try {
        const GlobalFitResult fit = calibrateSlackLengthsGlobally(start, curve, starts, settings);
        out.outcome = {true, fit.fit.rms, fit.starts, fit.optimum};
        if (fit.fit.evaluated) {
            out.solved = true;
            out.slack_mm = fit.fit.slack_mm;
            return out;
        }
        out.detail = "calibration: " + fit.fit.status;
    } catch (const std::invalid_argument& e) {
        out.detail = std::string("calibration: ") + e.what();
    }
    return out;
}

}  // namespace ankle
