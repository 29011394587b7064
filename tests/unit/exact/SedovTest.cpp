// The Sedov-Taylor solution: energy constants against the literature, the shock against the
// strong-shock jump conditions, and the profile against the two integrals it must satisfy (the
// blast's energy, and all swept-up mass inside the shock). The integrals are independent checks:
// they are computed here by quadrature of the returned profile, not from the solver's internals.
#include "core/Dictionary.hpp"
#include "core/FieldNames.hpp"
#include "exact/ExactRegistry.hpp"
#include "exact/ExactSolution.hpp"

#include <gtest/gtest.h>

#include <cmath>

using shizuku::SedovExact;
using shizuku::SedovTaylor;

namespace {
constexpr double pi = 3.14159265358979323846;
double sigma(int j) { return j == 1 ? 2.0 : j == 2 ? 2 * pi : 4 * pi; }

// Simpson's rule over [0, b] with n (even) intervals.
template <class F> double simpson(F f, double b, int n) {
    double h = b / n, sum = f(0) + f(b);
    for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * f(i * h);
    return sum * h / 3;
}
} // namespace

TEST(SedovTaylor, EnergyConstantsMatchTheLiterature) {
    // doc/science.md §6; 1.033 for 3D γ = 1.4 is Sedov's classic air value (Taylor's 1.033).
    EXPECT_NEAR(SedovTaylor(3, 5.0 / 3).xi0(), 1.15167, 1e-4);
    EXPECT_NEAR(SedovTaylor(2, 5.0 / 3).xi0(), 1.15379, 1e-4);
    EXPECT_NEAR(SedovTaylor(3, 1.4).xi0(), 1.033, 1e-3);
}

TEST(SedovTaylor, PostShockStateIsTheStrongShockJump) {
    for (int j : {1, 2, 3}) {
        for (double g : {1.4, 5.0 / 3}) {
            SedovTaylor s(j, g);
            const double E = 2.5, rho0 = 0.7, t = 0.3;
            const double R = s.shockRadius(t, E, rho0), D = 2 * R / ((j + 2) * t);
            auto in = s.state(R * (1 - 1e-12), t, E, rho0);
            EXPECT_NEAR(in.rho, rho0 * (g + 1) / (g - 1), 1e-9) << j << " " << g;
            EXPECT_NEAR(in.v, 2 * D / (g + 1), 1e-9 * D);
            EXPECT_NEAR(in.p, 2 * rho0 * D * D / (g + 1), 1e-9 * rho0 * D * D);
            auto out = s.state(R * (1 + 1e-12), t, E, rho0);
            EXPECT_EQ(out.rho, rho0);
            EXPECT_EQ(out.v, 0);
            EXPECT_EQ(out.p, 0);
        }
    }
}

TEST(SedovTaylor, ProfileHoldsTheEnergyAndTheSweptMass) {
    for (int j : {1, 2, 3}) {
        for (double g : {1.4, 5.0 / 3, 3.0}) {
            SedovTaylor s(j, g);
            const double E = 1.7, rho0 = 1.3, t = 0.05;
            const double R = s.shockRadius(t, E, rho0);
            auto energy = [&](double r) {
                auto q = s.state(std::min(r, R * (1 - 1e-14)), t, E, rho0);
                return (0.5 * q.rho * q.v * q.v + q.p / (g - 1)) * sigma(j) * std::pow(r, j - 1);
            };
            auto mass = [&](double r) {
                return s.state(std::min(r, R * (1 - 1e-14)), t, E, rho0).rho * sigma(j) * std::pow(r, j - 1);
            };
            EXPECT_NEAR(simpson(energy, R, 20000) / E, 1.0, 1e-5) << "geometry " << j << ", gamma " << g;
            EXPECT_NEAR(simpson(mass, R, 20000) / (rho0 * sigma(j) * std::pow(R, j) / j), 1.0, 1e-5)
                << "geometry " << j << ", gamma " << g;
        }
    }
}

TEST(SedovTaylor, CentreIsHotAndEmptyAndExpandsHomologously) {
    SedovTaylor s(3, 5.0 / 3);
    auto c = s.scaled(1e-3), c2 = s.scaled(2e-3);
    EXPECT_NEAR(c.velocity / 1e-3, 3.0 / 5, 1e-6);           // U → λ/γ
    EXPECT_NEAR(c2.density / c.density, std::pow(2.0, 4.5), 1e-3 * std::pow(2.0, 4.5)); // G ∝ λ^(j/(γ-1))
    EXPECT_NEAR(c2.pressure / c.pressure, 1.0, 1e-6);      // P flat
    EXPECT_GT(c.pressure, 0.1);
    EXPECT_EQ(s.scaled(0).density, 0);
    // The profile is continuous across the switch to the centre's power law.
    const double lamS = std::exp(-10.0 / 3);
    EXPECT_NEAR(s.scaled(lamS * (1 + 1e-9)).density / s.scaled(lamS * (1 - 1e-9)).density, 1.0, 1e-6);
}

TEST(SedovTaylor, RejectsBadInput) {
    EXPECT_THROW(SedovTaylor(4, 1.4), std::invalid_argument);
    EXPECT_THROW(SedovTaylor(2, 1.0), std::invalid_argument);
    EXPECT_THROW(SedovTaylor(2, 1.4).scaled(1.5), std::invalid_argument);
}

TEST(SedovExact, RegisteredAndOffCentre) {
    auto d = shizuku::Dictionary::fromString(
        "exact: {type: sedov, geometry: 2, gamma: 1.6666666666666667, energy: 1, density: 1, centre: [0.1, -0.2]}",
        "sampleDict");
    auto e = shizuku::exactRegistry().create(d.sub("exact"));
    ASSERT_TRUE(e->centre());
    EXPECT_DOUBLE_EQ((*e->centre())[0], 0.1);
    const double t = 0.1, R = 1.15379 * std::pow(t * t, 0.25);
    // At 0.9 R along +x from the centre, Velocity (x) equals RadialVelocity; along -y it is 0.
    std::array<double, 3> px{0.1 + 0.9 * R, -0.2, 0}, py{0.1, -0.2 - 0.9 * R, 0};
    double vr = e->value(shizuku::field::radialVelocity, px, t);
    EXPECT_GT(vr, 0);
    EXPECT_DOUBLE_EQ(e->value(shizuku::field::velocity, px, t), vr);
    EXPECT_NEAR(e->value(shizuku::field::velocity, py, t), 0, 1e-15);
    EXPECT_DOUBLE_EQ(e->value(shizuku::field::radialVelocity, py, t), vr);
    EXPECT_EQ(e->value(shizuku::field::density, {0.1 + 1.01 * R, -0.2, 0}, t), 1.0);
    EXPECT_THROW(e->value("Densty", px, t), std::invalid_argument);
}
