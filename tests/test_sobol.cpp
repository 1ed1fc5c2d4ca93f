// Saltelli sampling with Jansen's estimators on the Ishigami function (a = 7, b = 0.1),
// whose indices are known analytically (Saltelli et al. 2010; Sobol' & Levitan 1999).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "app/stats/sobol.h"

using namespace ankle::stats;

namespace {

double ishigami(const std::vector<double>& u) {  // u ∈ [0, 1)^3 mapped to [−π, π)^3
    const double x1 = M_PI * (2 * u[0] - 1), x2 = M_PI * (2 * u[1] - 1), x3 = M_PI * (2 * u[2] - 1);
    return std::sin(x1) + 7 * std::sin(x2) * std::sin(x2) + 0.1 * std::pow(x3, 4) * std::sin(x1);
}

}  // namespace

TEST(Sobol, IshigamiIndicesWithinTwoHundredths) {
    const int n = 1 << 14;
    const std::vector<int> group_of = {0, 1, 2};
    std::mt19937_64 rng(2026);
    std::vector<double> f_a(n), f_b(n);
    std::vector<std::vector<double>> f_ab(3, std::vector<double>(n));
    std::vector<std::vector<double>> a(n, std::vector<double>(3)), b = a;
    for (int j = 0; j < n; ++j)
        for (int c = 0; c < 3; ++c) {
            a[j][c] = (rng() >> 11) * 0x1.0p-53;
            b[j][c] = (rng() >> 11) * 0x1.0p-53;
        }
    for (const SaltelliRow& row : saltelliRows(n, 3)) {
        const double f = ishigami(saltelliInputs(row, a[row.j], b[row.j], group_of));
        if (row.matrix == -2) f_a[row.j] = f;
        else if (row.matrix == -1) f_b[row.j] = f;
        else f_ab[row.matrix][row.j] = f;
    }
    const SobolIndices s = jansenIndices(f_a, f_b, f_ab, 200, 5);
    const double s1[] = {0.3139, 0.4424, 0.0}, st[] = {0.5576, 0.4424, 0.2437};
    for (int g = 0; g < 3; ++g) {
        EXPECT_NEAR(s.first[g], s1[g], 0.02) << "S1 of x" << g + 1;
        EXPECT_NEAR(s.total[g], st[g], 0.02) << "ST of x" << g + 1;
        EXPECT_LE(s.first_ci[g].lo, s.first[g]);
        EXPECT_GE(s.first_ci[g].hi, s.first[g]);
        EXPECT_LE(s.total_ci[g].lo, s.total[g]);
        EXPECT_GE(s.total_ci[g].hi, s.total[g]);
    }
    // Var = a²/8 + b π⁴/5 + b² π⁸/18 + 1/2 = 13.8446
    EXPECT_NEAR(s.variance, 13.8446, 0.5);
}

TEST(Sobol, DesignOrderAndInputs) {
    const auto rows = saltelliRows(2, 2);
    ASSERT_EQ(rows.size(), 8u);
    EXPECT_EQ(rows[0].matrix, -2);
    EXPECT_EQ(rows[1].matrix, -1);
    EXPECT_EQ(rows[3].matrix, 1);
    EXPECT_EQ(rows[4].j, 1);
    const std::vector<double> a = {0.1, 0.2, 0.3}, b = {0.7, 0.8, 0.9};
    EXPECT_EQ(saltelliInputs({1, 0}, a, b, {0, 1, 1}), (std::vector<double>{0.1, 0.8, 0.9}));
    EXPECT_EQ(saltelliInputs({0, 0}, a, b, {0, 1, 1}), (std::vector<double>{0.7, 0.2, 0.3}));
}
