// The 3 × 3 (and 4 × 4) linear algebra of a planar joint's Newton steps, and the LU of a
// tree's few coordinates, written out: Eigen's algorithms for a dynamic-size matrix (what
// GenMatrix and Eigen::MatrixXd are), operation for operation, so the same bits, without
// the dynamic-size loops, blocks and copies.
// (Eigen's own fixed-size 3 × 3 solvers unroll in another order, and so round otherwise.)
// tests/test_small_linear_algebra.cpp checks the bits against Eigen.
#pragma once

#include <Eigen/LU>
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

// Eigen's unblocked LU with row pivoting (the first largest |pivot|), in place on the
// n × n top-left of lu ([column][row], as Eigen's column-major storage), the row
// transpositions into `transposition`.
template <int Max>
inline void partialPivLuInPlace(double (&lu)[Max][Max], int n, int* transposition) {
    for (int k = 0; k < n; ++k) {
        int pivot = k;
        double biggest = std::abs(lu[k][k]);
        for (int i = k + 1; i < n; ++i)
            if (std::abs(lu[k][i]) > biggest) {
                biggest = std::abs(lu[k][i]);
                pivot = i;
            }
        transposition[k] = pivot;
        if (biggest != 0) {
            if (pivot != k)
                for (int j = 0; j < n; ++j) std::swap(lu[j][k], lu[j][pivot]);
            for (int i = k + 1; i < n; ++i) lu[k][i] /= lu[k][k];
        }
        for (int j = k + 1; j < n; ++j)
            for (int i = k + 1; i < n; ++i) lu[j][i] -= lu[j][k] * lu[k][i];
    }
}

// x = A⁻¹ x from partialPivLuInPlace's factors: the row permutation, then the unit-lower and
// the upper column-oriented triangular solves, each skipping a zero right-hand side
// (Eigen's, in one panel up to 8 rows).
template <int Max>
inline void partialPivLuSolveInPlace(const double (&lu)[Max][Max], const int* transposition, int n, double* x) {
    for (int k = 0; k < n; ++k) std::swap(x[k], x[transposition[k]]);
    for (int i = 0; i < n; ++i)
        if (x[i] != 0)
            for (int s = i + 1; s < n; ++s) x[s] -= x[i] * lu[i][s];
    for (int i = n - 1; i >= 0; --i)
        if (x[i] != 0) {
            x[i] /= lu[i][i];
            for (int s = 0; s < i; ++s) x[s] -= x[i] * lu[i][s];
        }
}

// Eigen::PartialPivLU<GenMatrix>(A).solve(b) for a 3 × 3 A.
inline GenVector partialPivLuSolve3(const GenMatrix& A, const GenVector& b) {
    double lu[3][3];
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) lu[j][i] = A(i, j);
    int transposition[3];
    partialPivLuInPlace(lu, 3, transposition);
    double x[3] = {b[0], b[1], b[2]};
    partialPivLuSolveInPlace(lu, transposition, 3, x);
    GenVector out(3);
    out << x[0], x[1], x[2];
    return out;
}

// Eigen's dot product of two dynamic-size vectors of n ≤ 4 (its packets of two: for
// n = 4 the pairs (0, 2) and (1, 3) are summed first).
inline double dynamicDot4(const double* a, const double* b, int n) {
    if (n == 4) return (a[0] * b[0] + a[2] * b[2]) + (a[1] * b[1] + a[3] * b[3]);
    double sum = a[0] * b[0];
    for (int i = 1; i < n; ++i) sum += a[i] * b[i];
    return sum;
}

// x = Eigen::LLT<M>(A + shift·I).solve(b) for a dynamic-size n × n A, n ≤ 4, reading
// A's lower triangle; false where the LLT fails (a pivot ≤ 0), x then unset. Eigen's
// unblocked Cholesky (sums in turn), the column-oriented forward solve skipping a zero
// right-hand side, and the row-oriented back solve with the dot products above.
template <class Matrix>
bool shiftedCholeskySolve4(const Matrix& A, double shift, const double* b, double* x) {
    const int n = static_cast<int>(A.rows());
    double L[4][4];  // [row][column], lower triangle
    for (int j = 0; j < n; ++j)
        for (int i = j; i < n; ++i) L[i][j] = i == j ? A(i, i) + shift : A(i, j);
    for (int k = 0; k < n; ++k) {
        double x_kk = L[k][k];
        if (k > 0) {
            double squared = L[k][0] * L[k][0];
            for (int m = 1; m < k; ++m) squared += L[k][m] * L[k][m];
            x_kk -= squared;
        }
        if (x_kk <= 0) return false;
        L[k][k] = x_kk = std::sqrt(x_kk);
        for (int i = k + 1; i < n; ++i) {
            if (k > 0) {
                double sum = L[i][0] * L[k][0];
                for (int m = 1; m < k; ++m) sum += L[i][m] * L[k][m];
                L[i][k] -= sum;
            }
            L[i][k] /= x_kk;
        }
    }
    for (int i = 0; i < n; ++i) x[i] = b[i];
    for (int i = 0; i < n; ++i)
        if (x[i] != 0) {
            x[i] /= L[i][i];
            for (int s = i + 1; s < n; ++s) x[s] -= x[i] * L[s][i];
        }
    for (int i = n - 1; i >= 0; --i) {
        if (i < n - 1) {
            double column[4];
            for (int s = i + 1; s < n; ++s) column[s - i - 1] = L[s][i];
            x[i] -= dynamicDot4(column, x + i + 1, n - 1 - i);
        }
        if (x[i] != 0) x[i] /= L[i][i];
    }
    return true;
}

// Eigen::PartialPivLU<Eigen::MatrixXd>: its factorisation once, then any number of solves,
// with Eigen's bits. Up to kWrittenOut rows it is written out as partialPivLuSolve3 is
// (Eigen runs the unblocked LU below 16 rows and its triangular solves in panels of 8);
// more go to Eigen itself.
class SmallPartialPivLu {
public:
    static constexpr int kWrittenOut = 8;

    void compute(const Eigen::MatrixXd& A) {
        n_ = static_cast<int>(A.rows());
        if (n_ > kWrittenOut) {
            big_.compute(A);
            return;
        }
        for (int j = 0; j < n_; ++j)
            for (int i = 0; i < n_; ++i) lu_[j][i] = A(i, j);
        partialPivLuInPlace(lu_, n_, transposition_);
    }

    // x = A⁻¹ b for the A last computed (x resized to it).
    void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
        if (n_ > kWrittenOut) {
            x = big_.solve(b);
            return;
        }
        x = b;
        partialPivLuSolveInPlace(lu_, transposition_, n_, x.data());
    }

private:
    int n_ = 0;
    double lu_[kWrittenOut][kWrittenOut] = {};  // [column][row], as Eigen's column-major storage
    int transposition_[kWrittenOut] = {};
    Eigen::PartialPivLU<Eigen::MatrixXd> big_;
};

}  // namespace ankle
