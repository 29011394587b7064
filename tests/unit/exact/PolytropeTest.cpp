// The n = 1 polytrope of exact/PolytropeExact.cpp: its density profile is the Lane-Emden solution,
// it holds the mass it was given, and it is in hydrostatic equilibrium, dP/dr = -G m(r) ρ / r².
#include "core/Dictionary.hpp"
#include "core/FieldNames.hpp"
#include "exact/ExactRegistry.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

namespace {

std::unique_ptr<shizuku::ExactSolution> polytrope(double mass, double radius, double G) {
    auto d = shizuku::Dictionary::fromString(
        fmt::format("exact: {{type: polytrope, mass: {}, radius: {}, G: {}, centre: [0.5, 0, 0]}}\n", mass, radius, G),
        "sampleDict");
    return shizuku::exactRegistry().create(d.sub("exact"));
}

TEST(Polytrope, HoldsItsMassAndIsInHydrostaticEquilibrium) {
    const double M = 2.0, R = 0.7, G = 1.5;
    const auto e = polytrope(M, R, G);
    auto rho = [&](double r) { return e->value(shizuku::field::density, {0.5 + r, 0, 0}, 0); };
    auto P = [&](double r) { return e->value(shizuku::field::pressure, {0.5, r, 0}, 0); };
    EXPECT_EQ(rho(R), 0.0) << "vacuum outside";
    EXPECT_NEAR(rho(0) / rho(R / 2), (M_PI / 2) / std::sin(M_PI / 2), 1e-12) << "sin(xi)/xi at xi = pi/2";
    // m(r) by the midpoint rule, and the equilibrium at each radius.
    const int steps = 20000;
    const double dr = R / steps;
    double m = 0, worst = 0;
    for (int k = 0; k < steps; ++k) {
        const double r = (k + 0.5) * dr;
        m += 4 * M_PI * r * r * rho(r) * dr;
        if (k % 1000 == 999 && k + 1 < steps) { // inside the surface, where ρ > 0
            const double rr = (k + 1) * dr;
            const double dPdr = (P(rr + 1e-6) - P(rr - 1e-6)) / 2e-6;
            worst = std::max(worst, std::abs(dPdr + G * m * rho(rr) / (rr * rr)) / (G * m * rho(rr) / (rr * rr)));
        }
    }
    EXPECT_NEAR(m, M, 1e-6 * M);
    EXPECT_LT(worst, 1e-4);
}

} // namespace
