// The written-out 3 × 3 solvers of a planar Newton step give Eigen's bits (the study's
// results depend on them): random, symmetric, indefinite, singular and tied matrices.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cstring>
#include <random>

#include "model/small_linear_algebra.h"

namespace ankle {
namespace {

GenMatrix randomMatrix(std::mt19937_64& rng, int kind) {
    std::uniform_real_distribution<double> u(-1, 1);
    std::uniform_int_distribution<int> small(-2, 2);
    GenMatrix K(3, 3);
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) K(i, j) = kind == 3 ? small(rng) : u(rng) * std::pow(10.0, 4 * u(rng));
    switch (kind) {
        case 1: K = K * K.transpose() + 1e-3 * GenMatrix::Identity(3, 3); break;  // positive definite
        case 2: K.col(2) = K.col(0) + K.col(1); break;                            // singular
        default: break;  // general; or small integers: ties in the pivot search, zeros
    }
    return K;
}

TEST(SmallLinearAlgebra, CholeskyDecisionIsEigens) {
    std::mt19937_64 rng(11);
    int positive = 0;
    for (int k = 0; k < 200000; ++k) {
        const GenMatrix K = randomMatrix(rng, k % 4);
        const bool eigen = Eigen::LLT<GenMatrix>(0.5 * (K + K.transpose())).info() == Eigen::Success;
        ASSERT_EQ(eigen, symmetricPartCholeskySucceeds3(K)) << K;
        positive += eigen;
    }
    EXPECT_GT(positive, 50000);
    EXPECT_LT(positive, 150000);
}

TEST(SmallLinearAlgebra, LuSolveIsEigensToTheBit) {
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < 200000; ++k) {
        const GenMatrix A = randomMatrix(rng, k % 4);
        GenVector b(3);
        b << u(rng), u(rng), k % 7 == 0 ? 0.0 : u(rng);
        const GenVector eigen = Eigen::PartialPivLU<GenMatrix>(A).solve(b);
        const GenVector ours = partialPivLuSolve3(A, b);
        ASSERT_EQ(0, std::memcmp(eigen.data(), ours.data(), 3 * sizeof(double))) << A << "\n" << eigen << "\n" << ours;
    }
}

}  // namespace
}  // namespace ankle
