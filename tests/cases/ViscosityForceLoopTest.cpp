// The artificial viscosity's pair term evaluated inside the formulation's force loop
// (sph/PairTerms.hpp, formulations/common/PressureForce.cpp) against the effect's own pass
// (`forceLoop: false`): the same pair terms, summed in another order (a vectorised reduction
// instead of a sequential sum), so the rates agree to round-off and a run stays with it.
#include "CaseFixture.hpp"

#include "core/FieldNames.hpp"
#include "exact/ErrorNorms.hpp"
#include "exact/ExactSolution.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shizuku::testing {
namespace {

struct Rates {
    std::vector<double> a, dudt, vsig; // by id: a_x, a_y interleaved
    std::string pipeline;
};

// `viscosity` empty: no effect at all.
Rates ratesOf(const std::string& formulation, const std::string& viscosity, bool forceLoop) {
    CaseCopy c(tutorial("instability/kelvinHelmholtz"), "kh");
    c.replace("system/initDict", "spacing: 0.015625", "spacing: 0.03125");
    // The shear layers with a strong converging and diverging flow across them, so that the
    // viscosity acts on most pairs.
    c.replace("system/initDict", "\"0.01*sin(4*pi*x)\"", "\"-0.5*sin(2*pi*y)\"");
    c.replace("system/sphSchemes", "formulation: {type: disph}", "formulation: {type: " + formulation + "}");
    c.write("constant/physics", viscosity.empty() ? std::string()
                                                  : "viscosity: {type: artificialViscosity, " + viscosity +
                                                        (forceLoop ? "" : ", forceLoop: false") + "}\n");
    c.initialise();
    Case cs(c.dir());
    Simulation sim(cs);
    sim.initialise();
    const Particles& p = sim.particles();
    Rates r;
    r.pipeline = sim.pipeline();
    const std::size_t n = p.size();
    r.a.resize(2 * n);
    r.dudt.resize(n);
    r.vsig.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto id = static_cast<std::size_t>(p.ids()[i]);
        for (int k = 0; k < 2; ++k) r.a[2 * id + k] = p.component(field::acceleration, k)[i];
        r.dudt[id] = p.scalar(field::energyRate)[i];
        r.vsig[id] = p.scalar(field::signalVelocity)[i];
    }
    return r;
}

double largestDifference(const std::vector<double>& x, const std::vector<double>& y) {
    double d = 0;
    for (std::size_t i = 0; i < x.size(); ++i) d = std::max(d, std::abs(x[i] - y[i]));
    return d;
}

// The shear layers of the Kelvin-Helmholtz box at 32² with a converging flow across them, α = 1
// with Balsara's switch, and the time-dependent α: the rates with the viscosity in the force loop
// against those of its own pass, relative to what the viscosity adds (the rates with it less
// those without it). Bound: 1e-12 of that (measured: at most 7.8e-16 absolute in a and 8.9e-16 in
// du/dt, 4e-15 of the viscous term: the round-off of the reordered sums).
TEST(ViscosityForceLoop, SameRatesAsTheEffectsOwnPassToRoundOff) {
    for (const std::string formulation : {"standardSPH", "disph", "volume", "ydisph"}) {
        const Rates none = ratesOf(formulation, "", true);
        for (const std::string viscosity : {"alpha: 1.0, balsara: true", "alpha: 1.0, alphaMin: 0.1, balsara: false"}) {
            const Rates fused = ratesOf(formulation, viscosity, true);
            const Rates own = ratesOf(formulation, viscosity, false);
            EXPECT_NE(fused.pipeline.find("in the formulation's force loop"), std::string::npos) << formulation;
            EXPECT_EQ(own.pipeline.find("in the formulation's force loop"), std::string::npos) << formulation;
            const std::string what = formulation + ", " + viscosity;
            const double viscousA = largestDifference(own.a, none.a), viscousU = largestDifference(own.dudt, none.dudt);
            ASSERT_GT(viscousA, 0.0) << what;
            const double da = largestDifference(fused.a, own.a), du = largestDifference(fused.dudt, own.dudt);
            std::printf("[ measured ] %s: |da| %.3g of the viscous %.3g, |du/dt| %.3g of %.3g\n", what.c_str(), da,
                        viscousA, du, viscousU);
            EXPECT_LE(da, 1e-12 * viscousA) << what;
            EXPECT_LE(du, 1e-12 * viscousU) << what;
            EXPECT_EQ(fused.vsig, own.vsig) << what << ": a maximum does not depend on the order";
            EXPECT_GT(largestDifference(fused.a, own.a), 0.0) << what << ": the two paths are really different sums";
        }
    }
}

// A whole Sod run (1D, α = 1, 900 particles per unit) with either path: the round-off differences
// do not grow into a different solution.
TEST(ViscosityForceLoop, SodRunsToTheSameSolution) {
    double l1[2] = {0, 0};
    for (int fused = 0; fused < 2; ++fused) {
        CaseCopy c(tutorial("shockTube/sod"), "sod");
        c.replace("system/initDict", "5.5555555555555556e-4", fmt::format("{:.17g}", 1.0 / 900));
        c.replace("system/controlDict", "writeControl: runTime", "writeControl: none");
        c.write("constant/physics", fused ? "viscosity: {type: artificialViscosity, alpha: 1.0}\n"
                                          : "viscosity: {type: artificialViscosity, alpha: 1.0, forceLoop: false}\n");
        c.initialise();
        Case cs(c.dir());
        Simulation sim(cs);
        sim.run();
        RiemannExact exact({1, 0, 1}, {0.125, 0, 0.1}, 1.4, 0.0, std::make_pair(-1.0, 1.0));
        l1[fused] = riemannErrors(sim.particles(), exact, sim.time(), -0.5, 0.5).density;
    }
    std::printf("[ measured ] Sod L1(density): force loop %.10e, own pass %.10e\n", l1[1], l1[0]);
    EXPECT_NEAR(l1[1], l1[0], 1e-6 * l1[0]);
}

} // namespace
} // namespace shizuku::testing
