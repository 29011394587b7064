// Tillotson specifics: the table, the α/β convention, continuity across the branch boundaries and
// the analytic derivatives of each branch.
#include "EosTestSupport.hpp"
#include "eos/Tillotson.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

namespace shizuku::test {
namespace {

const Tillotson& asTillotson(const EquationOfState& eos) { return dynamic_cast<const Tillotson&>(eos); }

struct Row {
    const char* name;
    double rho0, a, b, A, B, u0, uiv, ucv, alpha, beta;
};
// doc/science.md §3, typed in again here so that a typo in the library's table is caught.
const Row table[] = {
    {"granite", 2680, 0.5, 1.3, 1.8e10, 1.8e10, 1.6e7, 3.5e6, 1.8e7, 5, 5},
    {"basalt", 2700, 0.5, 1.5, 2.67e10, 2.67e10, 4.87e8, 4.72e6, 1.82e7, 5, 5},
    {"iron", 7800, 0.5, 1.5, 1.28e11, 1.05e11, 9.5e6, 2.4e6, 8.67e6, 5, 5},
    {"water", 998, 0.7, 0.15, 2.18e9, 1.325e10, 7.0e6, 4.19e5, 2.69e6, 10, 5},
    {"ice", 917, 0.3, 0.1, 9.47e9, 9.47e9, 1.0e7, 7.73e5, 3.04e6, 10, 5},
};

TEST(Tillotson, NamedSetsMatchTheTable) {
    EXPECT_EQ(tillotsonMaterialNames().size(), std::size(table));
    for (const Row& r : table) {
        auto eos = makeEos(fmt::format("type: tillotson\nmaterial: {}", r.name));
        const TillotsonParameters& t = asTillotson(*eos).parameters();
        SCOPED_TRACE(r.name);
        EXPECT_EQ(t.rho0, r.rho0);
        EXPECT_EQ(t.a, r.a);
        EXPECT_EQ(t.b, r.b);
        EXPECT_EQ(t.A, r.A);
        EXPECT_EQ(t.B, r.B);
        EXPECT_EQ(t.u0, r.u0);
        EXPECT_EQ(t.uiv, r.uiv);
        EXPECT_EQ(t.ucv, r.ucv);
        EXPECT_EQ(t.alpha, r.alpha);
        EXPECT_EQ(t.beta, r.beta);
        EXPECT_EQ(asTillotson(*eos).cFloor2(), r.A / r.rho0); // SWIFT's floor by default
        EXPECT_EQ(eos->referenceDensity(), r.rho0);
    }
}

TEST(Tillotson, ExplicitValuesOverrideANamedSet) {
    auto eos = makeEos("type: tillotson\nmaterial: granite\nA: 2e10\ncFloor2: 0\npressureFloor: 100");
    const auto& t = asTillotson(*eos);
    EXPECT_EQ(t.parameters().A, 2e10);
    EXPECT_EQ(t.parameters().B, 1.8e10);
    EXPECT_EQ(t.cFloor2(), 0.0);
    EXPECT_EQ(t.pressureFloor(), 100.0);
    EXPECT_NE(eos->describe().find("granite, modified"), std::string::npos) << eos->describe();
    auto explicitSet = makeEos("type: tillotson\nrho0: 998\na: 0.7\nb: 0.15\nA: 2.18e9\nB: 1.325e10\nu0: 7e6\n"
                               "uiv: 4.19e5\nucv: 2.69e6\nalpha: 10\nbeta: 5");
    auto named = makeEos("type: tillotson\nmaterial: water");
    EXPECT_EQ(explicitSet->pressure(500, 5e6), named->pressure(500, 5e6));
}

// Each branch written out again from doc/science.md §3, α on ν² and β on ν.
double melosh(const Row& t, double rho, double u, bool expanded) {
    double eta = rho / t.rho0, mu = eta - 1, nu = 1 / eta - 1, w = u / (t.u0 * eta * eta) + 1;
    if (!expanded) return (t.a + t.b / w) * rho * u + t.A * mu + t.B * mu * mu;
    return t.a * rho * u + (t.b * rho * u / w + t.A * mu * std::exp(-t.beta * nu)) * std::exp(-t.alpha * nu * nu);
}

TEST(Tillotson, FollowsMeloshConventionForAlphaAndBeta) {
    const Row& water = table[3]; // α = 10 ≠ β = 5, so a swap shows
    auto eos = makeEos("type: tillotson\nmaterial: water");
    // Near ρ0 and just above u_cv, where the exponential bracket is a large part of P.
    for (double eta : {0.7, 0.85, 0.95}) {
        double rho = eta * water.rho0, u = 1.2 * water.ucv;
        double expected = melosh(water, rho, u, true);
        Row swapped = water;
        std::swap(swapped.alpha, swapped.beta);
        ASSERT_GT(relDiff(expected, melosh(swapped, rho, u, true)), 1e-4); // the check can tell them apart
        EXPECT_LT(relDiff(eos->pressure(rho, u), expected), 1e-14) << "eta " << eta;
    }
    // Cold branch, compressed and (below u_iv) expanded.
    for (double eta : {0.7, 1.0, 1.5}) {
        double rho = eta * water.rho0, u = 0.5 * water.uiv;
        EXPECT_LT(relDiff(eos->pressure(rho, u), melosh(water, rho, u, false)), 1e-14) << "eta " << eta;
    }
    // Blend: linear in u between the two branches.
    double rho = 0.6 * water.rho0, u = water.uiv + 0.25 * (water.ucv - water.uiv);
    double blend = 0.75 * melosh(water, rho, u, false) + 0.25 * melosh(water, rho, u, true);
    EXPECT_LT(relDiff(eos->pressure(rho, u), blend), 1e-13);
}

TEST(Tillotson, BranchesFollowTheRule) {
    auto eos = makeEos("type: tillotson\nmaterial: granite");
    const auto& t = asTillotson(*eos);
    using B = Tillotson::Branch;
    EXPECT_EQ(t.branch(3000, 1e8), B::Cold);   // η >= 1: cold whatever u
    EXPECT_EQ(t.branch(2680, 1e8), B::Cold);   // η = 1 exactly
    EXPECT_EQ(t.branch(2000, 1e6), B::Cold);   // u < u_iv
    EXPECT_EQ(t.branch(2000, 1e7), B::Blend);  // u_iv <= u <= u_cv
    EXPECT_EQ(t.branch(2000, 1.9e7), B::Hot);  // u > u_cv
}

// |P(x(1+δ)) - P(x(1-δ))| relative to |P|, approaching a boundary x from both sides.
double jump(const EquationOfState& eos, double rho, double u, bool inRho, double delta = 1e-13) {
    double lo = inRho ? eos.pressure(rho * (1 - delta), u) : eos.pressure(rho, u * (1 - delta));
    double hi = inRho ? eos.pressure(rho * (1 + delta), u) : eos.pressure(rho, u * (1 + delta));
    return relDiff(lo, hi);
}

TEST(Tillotson, PressureIsContinuousAcrossEveryBoundary) {
    for (const Row& r : table) {
        SCOPED_TRACE(r.name);
        auto eos = makeEos(fmt::format("type: tillotson\nmaterial: {}\ncFloor2: 0", r.name));
        for (double eta : {0.3, 0.5, 0.7, 0.9, 0.99}) {
            double rho = eta * r.rho0;
            ASSERT_GT(std::abs(eos->pressure(rho, r.uiv)), 1e3); // a relative jump means something
            EXPECT_LT(jump(*eos, rho, r.uiv, false), 1e-9) << "u_iv, eta " << eta;
            EXPECT_LT(jump(*eos, rho, r.ucv, false), 1e-9) << "u_cv, eta " << eta;
        }
        for (double u : {0.5 * r.uiv, 0.5 * (r.uiv + r.ucv), 2 * r.ucv, 10 * r.ucv}) {
            EXPECT_LT(jump(*eos, r.rho0, u, true), 1e-9) << "rho0, u " << u;
            // c² is continuous across ρ0 too (not across u_iv, u_cv: the blend weight has kinks there).
            double cLo = eos->soundSpeed(r.rho0 * (1 - 1e-13), u), cHi = eos->soundSpeed(r.rho0 * (1 + 1e-13), u);
            EXPECT_LT(relDiff(cLo, cHi), 1e-9) << "c at rho0, u " << u;
        }
    }
}

TEST(Tillotson, BlendDerivativeIncludesTheWeight) {
    // ∂P/∂u in the blend carries (Pe - Pc)/(u_cv - u_iv); check it against a difference in u alone.
    auto eos = makeEos("type: tillotson\nmaterial: iron\ncFloor2: 0");
    const auto& t = asTillotson(*eos);
    for (double eta : {0.4, 0.8}) {
        double rho = eta * 7800, u = 5e6, h = 1e-4 * u;
        auto d = t.evaluate(rho, u);
        double numU = (eos->pressure(rho, u + h) - eos->pressure(rho, u - h)) / (2 * h);
        double numR = (eos->pressure(rho * (1 + 1e-6), u) - eos->pressure(rho * (1 - 1e-6), u)) / (2e-6 * rho);
        EXPECT_LT(relDiff(d.dpdu, numU), 1e-7) << "eta " << eta;
        EXPECT_LT(relDiff(d.dpdrho, numR), 1e-6) << "eta " << eta;
    }
}

TEST(Tillotson, FloorsApplyAndAreDocumentedInDescribe) {
    auto eos = makeEos("type: tillotson\nmaterial: granite\npressureFloor: 1e7");
    const double rho = 0.5 * 2680;
    EXPECT_LT(makeEos("type: tillotson\nmaterial: granite")->pressure(rho, 0), 0); // tension without the floor
    EXPECT_EQ(eos->pressure(rho, 0), 1e7);
    EXPECT_DOUBLE_EQ(eos->soundSpeed(rho, 0), std::sqrt(1.8e10 / 2680)); // flat P: only cFloor2 remains
    EXPECT_NE(eos->describe().find("pressureFloor = 1e+07"), std::string::npos) << eos->describe();
    auto unfloored = makeEos("type: tillotson\nmaterial: granite\ncFloor2: 0");
    EXPECT_GE(unfloored->soundSpeed(0.3 * 2680, 2e7), 0.0);
}

} // namespace
} // namespace shizuku::test
