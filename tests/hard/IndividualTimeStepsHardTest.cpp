// The 2D Sedov blast of the hard suite (48^2, t = 0.05, background u = 1e-6) with individual
// time steps (libraries/integrators/BlockTimeSteps.hpp): with the Saitoh & Makino limiter the
// shock radius and the energy are those of global steps; without it the blast runs into
// particles asleep in bin 0 and both are far off. tests/hard/README.md has the table and the
// larger study (tutorials/studies/individualTimeSteps).
#include "HardCase.hpp"

#include "integrators/IndividualLeapfrog.hpp"

namespace shizuku::testing {
namespace {

struct SedovResult {
    double radiusError, energyError, peakDensity;
    std::uint64_t subSteps, updates;
};

SedovResult sedovWith(const std::string& name, const std::string& steps, const std::string& formulation) {
    HardRun r = prepareHard("sedov2D", "type: " + formulation, [&](CaseCopy& c) {
        c.replace("system/sphSchemes", "integrator: {type: leapfrog, cfl: 0.3}",
                  "integrator: {type: leapfrog, cfl: 0.3, individualTimeSteps: {" + steps + "}}");
    });
    r.sim->run();
    const Particles& p = r.sim->particles();
    EXPECT_TRUE(allFinite(p));
    const double E = r.sim->initialTotals().energy();
    const double exact = 1.15379 * std::pow(E * 0.05 * 0.05, 0.25);
    const BlockTimeSteps* b = &dynamic_cast<const IndividualLeapfrog&>(r.sim->integrator()).blocks();
    SedovResult s{densityPeakRadius(p, 0.25 / 48, 0.48) / exact - 1, energyError(*r.sim), maxOf(p, field::density),
                  b->subSteps(), b->updates()};
    const std::string label = formulation + "-" + name;
    report("sedov2D-its", label, "shockRadiusError", s.radiusError);
    report("sedov2D-its", label, "energyError", s.energyError);
    report("sedov2D-its", label, "peakDensity", s.peakDensity);
    report("sedov2D-its", label, "subSteps", static_cast<double>(s.subSteps));
    report("sedov2D-its", label, "particleUpdates", static_cast<double>(s.updates));
    return s;
}

// Global steps measured on this case (README): R -4.8 %, ΔE/E -3.5e-4, 135 steps of all 2304
// particles (311 040 particle-updates). With the limiter: R -4.8 %, ΔE/E -6.4e-4, 81 212
// particle-updates (3.8 times fewer) in 190 sub-steps. The bound on R is 5 %; the
// energy is held to the hard suite's 1e-3.
TEST(HardIndividualSteps, Sedov2DWithTheLimiterMatchesGlobalSteps) {
    const SedovResult s = sedovWith("limiter", "maxLevels: 10, limiter: true, neighbourRatio: 4", "standardSPH");
    EXPECT_LT(std::abs(s.radiusError), 0.05);
    EXPECT_LT(std::abs(s.energyError), 1e-3);
    EXPECT_GT(s.peakDensity, 3.0); // the strong-shock compression (limit 4) is there
    EXPECT_LT(s.updates, 311040u / 3);
}

// DISPH runs too, but misses: measured R +26 % (global steps: +2.1 %) and ΔE/E -2.6e-3 (global
// -6.5e-4). Its density-peak radius was already unreliable with global steps (ρ = m q/U peaks at
// twice the strong-shock limit where cold particles sit next to hot ones, README), and with
// individual steps the weights U_j = m u_j of inactive neighbours are predicted, not evaluated.
// Held to what it does, so that a regression still fails.
TEST(HardIndividualSteps, Sedov2DWithTheLimiterDISPH) {
    const SedovResult s = sedovWith("limiter", "maxLevels: 10", "disph");
    EXPECT_LT(std::abs(s.radiusError), 0.35);
    EXPECT_LT(std::abs(s.energyError), 4e-3);
}

// Without the limiter the cold gas stays in bin 0 (one step for the whole run) while the blast
// reaches it: measured R -16.5 %, peak density 1.7 instead of 3.2, and the energy grows by a
// factor 3.5. This is what the limiter is for; the test keeps it visible.
TEST(HardIndividualSteps, Sedov2DWithoutTheLimiterFails) {
    const SedovResult s = sedovWith("noLimiter", "maxLevels: 10, limiter: false", "standardSPH");
    EXPECT_GT(std::abs(s.radiusError), 0.10);
    EXPECT_GT(std::abs(s.energyError), 0.5);
    EXPECT_LT(s.peakDensity, 2.5);
}

} // namespace
} // namespace shizuku::testing
