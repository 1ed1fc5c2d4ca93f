// The published values of the study this program reproduces: A. Ciszkiewicz, "Analyzing
// ligament prestrain in a multibody model of an ankle joint with random sampling", Acta of
// Bioengineering and Biomechanics (2024), Tables 1–3 and section 3.1, as printed.
#pragma once

#include <cmath>
#include <string>

namespace ankle {
namespace paper {

// Table 1: the runs, by (geo_mod [mm], mat_mod [%], m). The candidates per run are not
// published, only the totals: 2000 tested, 592 accepted, "nearly 30 %".
struct Run {
    int id;
    double geo_mod_mm, mat_mod_pct, m;
};
inline constexpr int kRuns = 4;
inline constexpr Run kRunTable[kRuns] = {{1, 0.5, 0.5, 5}, {2, 0.5, 0.5, 7}, {3, 1.5, 0.5, 5}, {4, 1.5, 0.5, 7}};
inline constexpr int kTested = 2000;
inline constexpr int kAccepted = 592;

// Table 2: average/maximal prestrain [%] per ligament at the new rest location, per run.
inline constexpr int kLigaments = 6;
inline constexpr const char* kLigamentNames[kLigaments] = {"ATF", "ATT", "TC", "CF", "PTT", "PTF"};
inline constexpr double kPrestrainMean[kRuns][kLigaments] = {
    {1.5, 0.8, 1.2, 1.3, 1.0, 1.6},
    {2.1, 1.1, 1.7, 1.8, 1.4, 2.2},
    {1.6, 0.8, 1.2, 1.3, 0.9, 1.9},
    {2.2, 1.1, 1.6, 1.8, 1.3, 2.6},
};
inline constexpr double kPrestrainMax[kRuns][kLigaments] = {
    {5.3, 4.1, 3.1, 2.8, 5.8, 6.7},
    {6.2, 5.9, 4.0, 3.9, 8.1, 9.8},
    {6.5, 8.9, 3.4, 3.4, 6.0, 8.8},
    {6.7, 10.2, 4.2, 4.3, 8.5, 11.6},
};

// Table 3: average/maximal error [deg per load step] of each approach, per run.
inline constexpr int kApproaches = 5;
inline constexpr const char* kApproachNames[kApproaches] = {"strain-free", "2% shortening", "random #0", "random #1",
                                                            "random #2"};
inline constexpr double kErrorAvg[kRuns][kApproaches] = {
    {1.32, 2.05, 1.11, 1.40, 1.12},
    {1.79, 2.07, 1.58, 1.79, 1.59},
    {1.32, 2.51, 1.37, 1.38, 1.33},
    {1.73, 2.30, 1.62, 1.70, 1.57},
};
inline constexpr double kErrorMax[kRuns][kApproaches] = {
    {1.55, 2.97, 1.87, 1.64, 1.86},
    {2.38, 3.66, 2.71, 2.48, 2.71},
    {2.72, 5.16, 3.88, 3.98, 4.31},
    {2.06, 3.13, 2.09, 2.24, 2.13},
};

// The row of the paper's tables for a run with these parameters, or -1 if none matches.
inline int runIndex(double geo_mod_mm, double mat_mod_pct, double m) {
    auto same = [](double a, double b) { return std::fabs(a - b) <= 1e-9 * (1 + std::fabs(b)); };
    for (int i = 0; i < kRuns; ++i)
        if (same(geo_mod_mm, kRunTable[i].geo_mod_mm) && same(mat_mod_pct, kRunTable[i].mat_mod_pct) &&
            same(m, kRunTable[i].m))
            return i;
    return -1;
}

inline int ligamentIndex(const std::string& name) {
    for (int i = 0; i < kLigaments; ++i)
        if (name == kLigamentNames[i]) return i;
    return -1;
}

inline int approachIndex(const std::string& name) {
    for (int i = 0; i < kApproaches; ++i)
        if (name == kApproachNames[i]) return i;
    return -1;
}

}  // namespace paper
}  // namespace ankle
