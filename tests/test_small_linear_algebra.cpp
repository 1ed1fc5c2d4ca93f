// The written-out solvers of a planar Newton step (3 × 3) and of a tree's few coordinates
// give Eigen's bits (the study's results depend on them): random, symmetric, indefinite,
// singular and tied matrices.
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

// The neutral zone's barrier systems (3 × 3, and 4 × 4 in phase I), with a diagonal shift.
TEST(SmallLinearAlgebra, ShiftedCholeskySolveAndDotAreEigensToTheBit) {
    using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 7, 1>;
    using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 7, 7>;
    std::mt19937_64 rng(14);
    std::uniform_real_distribution<double> u(-1, 1);
    int solved = 0, failed = 0;
    for (int k = 0; k < 200000; ++k) {
        const int n = 3 + k % 2;
        Matrix K(n, n);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) K(i, j) = u(rng) * std::pow(10.0, 3 * u(rng));
        if (k % 3 != 0) K = (K * K.transpose()).eval();  // positive (semi)definite; else indefinite
        if (k % 5 == 0) K(1, 0) = 0;
        Vector b(n);
        for (int i = 0; i < n; ++i) b[i] = k % 7 == 0 && i == 1 ? 0.0 : u(rng);
        const double shift = k % 4 == 0 ? 0.0 : std::pow(10.0, 6 * u(rng));
        Matrix A = K;
        A.diagonal().array() += shift;
        const Eigen::LLT<Matrix> llt(A);
        double x[4];
        const bool ours = shiftedCholeskySolve4(K, shift, b.data(), x);
        ASSERT_EQ(llt.info() == Eigen::Success, ours) << K;
        if (!ours) {
            ++failed;
            continue;
        }
        ++solved;
        const Vector eigen = llt.solve(b);
        ASSERT_EQ(0, std::memcmp(eigen.data(), x, n * sizeof(double))) << K << "\n" << eigen;
        const double dot = b.dot(eigen), our_dot = dynamicDot4(b.data(), x, n);
        ASSERT_EQ(0, std::memcmp(&dot, &our_dot, sizeof dot));
    }
    EXPECT_GT(solved, 50000);
    EXPECT_GT(failed, 10000);
}

// A tree's Newton steps: one factorisation, several right-hand sides, 1 to 10 rows (the
// written-out ones and Eigen's beyond them).
TEST(SmallLinearAlgebra, PartialPivLuIsEigensToTheBit) {
    std::mt19937_64 rng(15);
    std::uniform_real_distribution<double> u(-1, 1);
    std::uniform_int_distribution<int> small(-2, 2);
    SmallPartialPivLu ours;
    Eigen::VectorXd x;
    int singular = 0;
    for (int k = 0; k < 100000; ++k) {
        const int n = 1 + k % 10, kind = (k / 10) % 4;
        Eigen::MatrixXd A(n, n);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) A(i, j) = kind == 3 ? small(rng) : u(rng) * std::pow(10.0, 4 * u(rng));
        if (kind == 1) A = (A * A.transpose()).eval();    // symmetric
        if (kind == 2 && n > 1) A.col(n - 1) = A.col(0);  // singular
        const Eigen::PartialPivLU<Eigen::MatrixXd> eigen(A);
        ours.compute(A);
        for (int r = 0; r < 2; ++r) {
            Eigen::VectorXd b(n);
            for (int i = 0; i < n; ++i) b[i] = (k + i + r) % 5 == 0 ? 0.0 : u(rng);
            const Eigen::VectorXd expected = eigen.solve(b);
            ours.solve(b, x);
            ASSERT_EQ(n, x.size());
            ASSERT_EQ(0, std::memcmp(expected.data(), x.data(), n * sizeof(double))) << A << "\n"
                                                                                     << expected.transpose() << "\n"
                                                                                     << x.transpose();
            singular += !expected.allFinite();
        }
    }
    EXPECT_GT(singular, 1000);  // the zero pivots' infinities and NaNs compared too
}

}  // namespace
}  // namespace ankle
