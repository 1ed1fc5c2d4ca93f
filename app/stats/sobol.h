// Sobol sensitivity indices from Saltelli's sampling, with Jansen's estimators
// (Jansen 1999, in the form of Saltelli et al. 2010, "Variance based sensitivity analysis of
// model output. Design and estimator for the total sensitivity index", Table 2).
//
// Given two independent N×d input matrices A and B and k groups of their columns, AB_g is A
// with group g's columns taken from B. With the model's outputs on the rows of A, B and every
// AB_g (N·(k+2) evaluations), and V the variance of the outputs on A and B together:
//   S_g  = (V − 1/(2N) Σ_j (f(B)_j − f(AB_g)_j)²) / V
//   ST_g = 1/(2N) Σ_j (f(A)_j − f(AB_g)_j)² / V
#pragma once

#include <cstdint>
#include <vector>

#include "app/stats/bootstrap.h"

namespace ankle::stats {

// The rows a Sobol design evaluates: row j of A, of B, or of AB_g.
struct SaltelliRow {
    int matrix = 0;  // -2: A, -1: B, g ≥ 0: AB_g
    int j = 0;
};

// The evaluations' order: for j = 0 … N−1, A_j, B_j, AB_0,j … AB_{k−1},j (a row's N·(k+2)
// evaluations are adjacent, so a prefix of the design is a smaller design).
std::vector<SaltelliRow> saltelliRows(int n, int groups);

// One input row: A's or B's row j, or AB_g's, from the uniforms of A and B (`a`, `b`: row j
// of each), with `group_of[c]` the group of column c.
std::vector<double> saltelliInputs(const SaltelliRow& row, const std::vector<double>& a, const std::vector<double>& b,
                                   const std::vector<int>& group_of);

struct SobolIndices {
    std::vector<double> first, total;          // per group
    std::vector<Interval> first_ci, total_ci;  // bootstrap percentile intervals (95 %)
    double variance = 0;
    double mean = 0;
};

// The indices from the outputs f_a[j], f_b[j] and f_ab[g][j]; the intervals from `resamples`
// bootstrap resamples of j (the same j for A, B and every AB_g), seeded by `seed`.
SobolIndices jansenIndices(const std::vector<double>& f_a, const std::vector<double>& f_b,
                           const std::vector<std::vector<double>>& f_ab, int resamples, std::uint64_t seed);

}  // namespace ankle::stats
