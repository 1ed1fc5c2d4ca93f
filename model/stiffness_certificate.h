// Whether a stiffness's symmetric part certainly says stable and well conditioned, without
// its eigenvalues: what both statics paths (model/statics.cpp, model/multibody_statics.cpp)
// settle by a Cholesky factorisation alone where the eigenvalues are not reported
// (EigenvalueReport::WhenUndecided, the study's case).
#pragma once

#include <algorithm>
#include <cmath>

#include "model/statics.h"

namespace ankle {

// The most coordinates the certificate factors; beyond them the eigenvalues decide.
constexpr int kCertifiedCoordinates = 8;

// Whether S − τI has a Cholesky factorisation with τ = 2·kNearSingular·‖S‖∞ (a bound on
// |λmax|): then λmin > τ less roundoff of order n·ε·‖S‖∞, far above kNearSingular·|λmax|,
// and eigenvalues computed to within roundoff would say stable and well conditioned too.
template <class Matrix>
bool certainlyWellConditioned(const Matrix& S) {
    const int n = static_cast<int>(S.rows());
    if (n > kCertifiedCoordinates) return false;
    double norm = 0;  // ‖S‖∞, the largest absolute row sum
    for (int i = 0; i < n; ++i) {
        double row = 0;
        for (int j = 0; j < n; ++j) row += std::abs(S(i, j));
        norm = std::max(norm, row);
    }
    const double tau = 2 * StaticsSolver::kNearSingular * norm;
    double L[kCertifiedCoordinates][kCertifiedCoordinates];
    for (int i = 0; i < n; ++i)
        for (int j = 0; j <= i; ++j) {
            double sum = S(i, j) - (i == j ? tau : 0.0);
            for (int k = 0; k < j; ++k) sum -= L[i][k] * L[j][k];
            if (i == j) {
                if (!(sum > 0)) return false;
                L[i][i] = std::sqrt(sum);
            } else {
                L[i][j] = sum / L[j][j];
            }
        }
    return true;
}

}  // namespace ankle
