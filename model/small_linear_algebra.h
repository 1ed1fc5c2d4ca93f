// The 3 × 3 linear algebra of a planar joint's Newton step, written out: Eigen's
// algorithms for a dynamic-size matrix (what GenMatrix is), operation for operation, so
// the same bits, without the dynamic-size loops, blocks and copies around a 3 × 3.
// (Eigen's own fixed-size 3 × 3 solvers unroll in another order, and so round otherwise.)
// tests/test_small_linear_algebra.cpp checks the bits against Eigen.
#pragma once

#include <cmath>
#include <utility>

#include "model/generalized_loads.h"

namespace ankle {

// Eigen::LLT<GenMatrix>(0.5 * (K + Kᵀ)).info() == Eigen::Success for a 3 × 3 K: the
// unblocked Cholesky of the symmetric part's lower triangle, failing at a pivot ≤ 0.
inline bool symmetricPartCholeskySucceeds3(const GenMatrix& K) {
    const double s00 = 0.5 * (K(0, 0) + K(0, 0));
    const double s10 = 0.5 * (K(1, 0) + K(0, 1)), s11 = 0.5 * (K(1, 1) + K(1, 1));
    const double s20 = 0.5 * (K(2, 0) + K(0, 2)), s21 = 0.5 * (K(2, 1) + K(1, 2)), s22 = 0.5 * (K(2, 2) + K(2, 2));
    double x = s00;
    if (x <= 0) return false;
    const double l00 = std::sqrt(x);
    const double l10 = s10 / l00, l20 = s20 / l00;
    x = s11 - l10 * l10;
    if (x <= 0) return false;
    const double l11 = std::sqrt(x);
    const double l21 = (s21 - l20 * l10) / l11;
    x = s22 - (l20 * l20 + l21 * l21);
    return !(x <= 0);
}

// Eigen::PartialPivLU<GenMatrix>(A).solve(b) for a 3 × 3 A: the unblocked LU with row
// pivoting (the first largest |pivot|), the row permutation of b, then the unit-lower and
// the upper column-oriented triangular solves, each skipping a zero right-hand side.
inline GenVector partialPivLuSolve3(const GenMatrix& A, const GenVector& b) {
    double lu[3][3];  // [column][row], as Eigen's column-major storage
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) lu[j][i] = A(i, j);
    int transposition[3];
    for (int k = 0; k < 3; ++k) {
        int pivot = k;
        double biggest = std::abs(lu[k][k]);
        for (int i = k + 1; i < 3; ++i)
            if (std::abs(lu[k][i]) > biggest) {
                biggest = std::abs(lu[k][i]);
                pivot = i;
            }
        transposition[k] = pivot;
        if (biggest != 0) {
            if (pivot != k)
                for (int j = 0; j < 3; ++j) std::swap(lu[j][k], lu[j][pivot]);
            for (int i = k + 1; i < 3; ++i) lu[k][i] /= lu[k][k];
        }
        for (int j = k + 1; j < 3; ++j)
            for (int i = k + 1; i < 3; ++i) lu[j][i] -= lu[j][k] * lu[k][i];
    }
    double x[3] = {b[0], b[1], b[2]};
    for (int k = 0; k < 3; ++k) std::swap(x[k], x[transposition[k]]);
    for (int i = 0; i < 3; ++i)
        if (x[i] != 0)
            for (int s = i + 1; s < 3; ++s) x[s] -= x[i] * lu[i][s];
    for (int i = 2; i >= 0; --i)
        if (x[i] != 0) {
            x[i] /= lu[i][i];
            for (int s = 0; s < i; ++s) x[s] -= x[i] * lu[i][s];
        }
    GenVector out(3);
    out << x[0], x[1], x[2];
    return out;
}

}  // namespace ankle
