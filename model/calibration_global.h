// The global phase of a fit to a curve the model can fit exactly (a study candidate's own
// reference curve, which its own slack lengths reproduce): a local fit (calibrate()) from
// the model's slack lengths can stop in a local minimum behind a kink of the response (a
// ligament going slack at some step), so further local fits start from other points until
// one reaches the noise-free optimum or the budget of starts ends. The starts are the
// caller's, in order (other estimates of the slack lengths first, then seeded points), so
// the outcome depends on nothing but the inputs.
#pragma once

#include <vector>

#include "model/calibration.h"

namespace ankle {

struct GlobalFitSettings {
    // The local fits': each one's box is calibrate()'s around its own start.
    CalibrationSettings local;
    // The noise-free optimum: an RMS residual [deg] at most this ends the search. A curve
    // the model reproduces exactly is fitted to ~1e-12 deg; 1e-6 deg is far below any
    // difference between approaches.
    double optimum_rms_deg = 1e-6;
    // Each further start's local fit: one Ipopt run (no escape starts of its own: the
    // further starts are the escapes) of at most this many iterations.
    int further_max_iterations = 60;
};

struct GlobalFitResult {
    CalibrationResult fit;  // the best local fit's (the lowest RMS among those that solved)
    int starts = 0;         // local fits tried, the model's own included
    int best_start = 0;     // 0: the model's own slack lengths; k: starts_mm[k − 1]
    bool optimum = false;   // fit.rms ≤ optimum_rms_deg
};

// Every slack length of `model` fitted to `curve`: locally from the model's own slack
// lengths, then from each of `starts_mm` (per ligament [mm]) in order until a fit reaches
// settings.optimum_rms_deg. A start whose fit throws (its model does not solve) is passed
// over. Throws as calibrate() only for the model's own start.
GlobalFitResult calibrateSlackLengthsGlobally(const ModelDescription& model, const std::vector<CurvePoint>& curve,
                                              const std::vector<std::vector<double>>& starts_mm,
                                              const GlobalFitSettings& settings = {});

}  // namespace ankle
