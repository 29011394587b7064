// Star states of the exact Riemann solver against the published values (doc/science.md §6,
// Toro's tables), plus the vacuum cases and the argument checks.
#include "exact/RiemannSolver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using shizuku::GasState;
using shizuku::RiemannSolver;

namespace {

// Agreement "to the printed digits": within half a unit of the last printed decimal.
::testing::AssertionResult printedAgrees(double value, double printed, int decimals) {
    double tol = 0.5 * std::pow(10.0, -decimals) * (1 + 1e-9);
    if (std::abs(value - printed) <= tol) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << value << " differs from the printed " << printed << " by "
           << std::abs(value - printed) << " > " << tol;
}

const double gamma14 = 1.4;

} // namespace

TEST(RiemannSolver, SodStarStateAndShockSpeed) {
    RiemannSolver s({1, 0, 1}, {0.125, 0, 0.1}, gamma14);
    EXPECT_FALSE(s.vacuum());
    EXPECT_TRUE(printedAgrees(s.starPressure(), 0.303130, 6));
    EXPECT_TRUE(printedAgrees(s.starVelocity(), 0.927453, 6));
    EXPECT_TRUE(printedAgrees(s.starDensityLeft(), 0.426319, 6));
    EXPECT_TRUE(printedAgrees(s.starDensityRight(), 0.265574, 6));
    ASSERT_TRUE(s.leftWave().isRarefaction());
    ASSERT_TRUE(s.rightWave().isShock());
    EXPECT_TRUE(printedAgrees(s.rightWave().head, 1.752156, 6));
    EXPECT_EQ(s.rightWave().head, s.rightWave().tail);
    // Rarefaction head moves at -c_L, its tail at u* - c*_L.
    EXPECT_DOUBLE_EQ(s.leftWave().head, -std::sqrt(1.4));
    EXPECT_LT(s.leftWave().head, s.leftWave().tail);
    EXPECT_LT(s.leftWave().tail, s.starVelocity());
}

TEST(RiemannSolver, HernquistKatzTube) {
    RiemannSolver s({1, 0, 1}, {0.25, 0, 0.1795}, gamma14);
    EXPECT_TRUE(printedAgrees(s.starPressure(), 0.429346, 6));
    EXPECT_TRUE(printedAgrees(s.starVelocity(), 0.673103, 6));
}

TEST(RiemannSolver, ToroTest3StrongShock) {
    RiemannSolver s({1, 0, 1000}, {1, 0, 0.01}, gamma14);
    EXPECT_TRUE(printedAgrees(s.starPressure(), 460.894, 3));
    EXPECT_TRUE(printedAgrees(s.starVelocity(), 19.5975, 4));
    EXPECT_LT(s.iterations(), 20);
}

TEST(RiemannSolver, ToroTest2NearVacuum123) {
    RiemannSolver s({1, -2, 0.4}, {1, 2, 0.4}, gamma14);
    EXPECT_FALSE(s.vacuum());
    EXPECT_TRUE(printedAgrees(s.starPressure(), 0.00189, 5));
    EXPECT_GT(s.starPressure(), 0);
    EXPECT_NEAR(s.starVelocity(), 0, 1e-12);
    EXPECT_NEAR(s.starDensityLeft(), s.starDensityRight(), 1e-12);
    for (int k = -500; k <= 500; ++k) {
        GasState w = s.sample(0.01 * k);
        ASSERT_TRUE(std::isfinite(w.rho) && std::isfinite(w.u) && std::isfinite(w.p)) << k;
        ASSERT_GT(w.rho, 0) << k;
        ASSERT_GT(w.p, 0) << k;
    }
}

// The star pressure is the root of f_L + f_R + Δu: u* reached from the left through the
// rarefaction's Riemann invariant must equal u* reached from the right through the shock's
// Rankine-Hugoniot relation. Written here independently of the solver's own formulas.
TEST(RiemannSolver, StarPressureIsTheRootToRoundOff) {
    const double g = gamma14;
    GasState l{1, 0, 1}, r{0.125, 0, 0.1};
    RiemannSolver s(l, r, g);
    double p = s.starPressure();
    double cL = std::sqrt(g * l.p / l.rho);
    double uFromLeft = l.u - 2 * cL / (g - 1) * (std::pow(p / l.p, (g - 1) / (2 * g)) - 1);
    double a = 2 / ((g + 1) * r.rho), b = (g - 1) / (g + 1) * r.p;
    double uFromRight = r.u + (p - r.p) * std::sqrt(a / (p + b));
    EXPECT_NEAR(uFromLeft, uFromRight, 1e-12);
    EXPECT_NEAR(s.starVelocity(), uFromLeft, 1e-12);
}

TEST(RiemannSolver, GeneratedVacuum) {
    RiemannSolver s({1, -5, 0.4}, {1, 5, 0.4}, gamma14);
    ASSERT_TRUE(s.vacuum());
    EXPECT_EQ(s.starPressure(), 0);
    EXPECT_EQ(s.starDensityLeft(), 0);
    EXPECT_EQ(s.starDensityRight(), 0);
    EXPECT_NEAR(s.starVelocity(), 0, 1e-14);
    // Vacuum fronts at u_K ± 2c/(γ-1).
    double front = 5 - 2 * std::sqrt(1.4 * 0.4) / 0.4;
    EXPECT_NEAR(s.leftWave().tail, -front, 1e-13);
    EXPECT_NEAR(s.rightWave().tail, front, 1e-13);
    GasState mid = s.sample(0);
    EXPECT_EQ(mid.rho, 0);
    EXPECT_EQ(mid.p, 0);
    EXPECT_TRUE(std::isfinite(mid.u));
    for (int k = -1000; k <= 1000; ++k) {
        double xi = 0.01 * k;
        GasState w = s.sample(xi);
        ASSERT_TRUE(std::isfinite(w.rho) && std::isfinite(w.u) && std::isfinite(w.p)) << xi;
        ASSERT_GE(w.rho, 0) << xi;
        ASSERT_GE(w.p, 0) << xi;
        if (std::abs(xi) < front) {
            EXPECT_EQ(w.rho, 0) << xi;
        }
        if (std::abs(xi) > front + 1e-9) {
            EXPECT_GT(w.rho, 0) << xi;
        }
    }
    // The fans thin out to nothing at the fronts, with the gas moving at the front speed.
    GasState edge = s.sample(-front - 1e-9);
    EXPECT_LT(edge.rho, 1e-6);
    EXPECT_NEAR(edge.u, -front, 1e-6);
}

TEST(RiemannSolver, ExpansionIntoInitialVacuum) {
    const double g = gamma14;
    RiemannSolver s({1, 0, 1}, {0, 0, 0}, g);
    ASSERT_TRUE(s.vacuum());
    ASSERT_TRUE(s.leftWave().isRarefaction());
    EXPECT_EQ(s.rightWave().kind, shizuku::RiemannWave::Kind::None);
    double front = 2 * std::sqrt(g) / (g - 1);
    EXPECT_NEAR(s.leftWave().tail, front, 1e-13);
    EXPECT_NEAR(s.starVelocity(), front, 1e-13);
    EXPECT_EQ(s.sample(front + 0.1).rho, 0);
    EXPECT_GT(s.sample(front - 0.1).rho, 0);
    EXPECT_EQ(s.sample(-2).rho, 1);

    RiemannSolver m({0, 0, 0}, {1, 0, 1}, g); // the mirror image
    EXPECT_NEAR(m.rightWave().tail, -front, 1e-13);
    EXPECT_EQ(m.sample(-front - 0.1).rho, 0);
    EXPECT_GT(m.sample(-front + 0.1).rho, 0);
}

TEST(RiemannSolver, RejectsInvalidStates) {
    EXPECT_THROW(RiemannSolver({1, 0, 1}, {1, 0, 1}, 1.0), std::invalid_argument);
    EXPECT_THROW(RiemannSolver({-1, 0, 1}, {1, 0, 1}, 1.4), std::invalid_argument);
    EXPECT_THROW(RiemannSolver({1, 0, 0}, {1, 0, 1}, 1.4), std::invalid_argument);
    EXPECT_THROW(RiemannSolver({1, 0, 1}, {0, 0, 1}, 1.4), std::invalid_argument);
    EXPECT_THROW(RiemannSolver({1, NAN, 1}, {1, 0, 1}, 1.4), std::invalid_argument);
}

TEST(RiemannSolver, UniformStateIsUnchanged) {
    RiemannSolver s({2, 0.3, 5}, {2, 0.3, 5}, 5.0 / 3);
    EXPECT_NEAR(s.starPressure(), 5, 1e-12);
    EXPECT_NEAR(s.starVelocity(), 0.3, 1e-12);
    EXPECT_NEAR(s.sample(0.1).rho, 2, 1e-12);
}
