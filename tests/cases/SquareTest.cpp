// The square test (tutorials/contact/squareTest) in-process at half its resolution (32 particles
// per unit length outside, 1792 particles) to t = 0.5: with one h for every particle DISPH keeps
// the pressure uniform and the square in place, standard SPH shows its contact error, and
// artificial conductivity with the pressure signal (Price 2008) cuts its pressure blip.
#include "CaseFixture.hpp"

#include "core/FieldNames.hpp"

#include <cmath>

namespace shizuku::testing {
namespace {

struct SquareResult {
    double meanDeviation, maxDeviation; // |P - 2.5| / 2.5 over all particles
    double inside;                      // inner-material particles still inside |x|, |y| < 1/4
    double energyChange;                // relative
};

// `physics`: constant/physics ("": the tutorial's, which lists nothing).
SquareResult runSquare(const std::string& formulation, const std::string& physics = "") {
    CaseCopy c(tutorial("contact/squareTest"), "squareTest");
    c.replace("system/initDict", "spacing: 0.015625", "spacing: 0.03125");
    c.replace("system/initDict", "spacing: 0.0078125", "spacing: 0.015625");
    c.replace("system/sphSchemes", "hMin: 0.03, hMax: 0.03", "hMin: 0.06, hMax: 0.06"); // 1.92 outer spacings
    c.replace("system/sphSchemes", "formulation: {type: disph}", "formulation: {type: " + formulation + "}");
    c.replace("system/controlDict", "endTime: 8", "endTime: 0.5");
    c.replace("system/controlDict", "writeControl: runTime", "writeControl: none");
    if (!physics.empty()) c.write("constant/physics", physics);
    c.initialise();
    Case cs(c.dir());
    Simulation sim(cs);
    sim.run();
    EXPECT_NEAR(sim.time(), 0.5, 1e-12);
    const Particles& p = sim.particles();
    SquareResult r{0, 0, 0, 0};
    std::size_t inner = 0, in = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double dev = std::abs(p.scalar(field::pressure)[i] / 2.5 - 1);
        r.meanDeviation += dev;
        r.maxDeviation = std::max(r.maxDeviation, dev);
        if (p.materials()[i] != 0) continue; // 'inner' is the first material
        ++inner;
        auto wrapped = [&](int k) { return std::remainder(p.component(field::position, k)[i], 1.0); };
        in += std::abs(wrapped(0)) < 0.25 && std::abs(wrapped(1)) < 0.25;
    }
    r.meanDeviation /= p.size();
    r.inside = static_cast<double>(in) / inner;
    r.energyChange = (sim.totals().energy() - sim.initialTotals().energy()) / sim.initialTotals().energy();
    return r;
}

TEST(SquareTest, DisphKeepsTheSquareAndStandardSphShowsItsContactError) {
    const SquareResult d = runSquare("disph");
    const SquareResult s = runSquare("standardSPH");
    std::printf("[ measured ] t = 0.5: disph mean %.3e max %.3e inside %.4f dE/E %.2e; standardSPH mean %.3e max "
                "%.3e inside %.4f\n",
                d.meanDeviation, d.maxDeviation, d.inside, d.energyChange, s.meanDeviation, s.maxDeviation, s.inside);
    // Measured at t = 0.5: DISPH 0.17 %, 0.64 %, inside 1; standard SPH 11.6 %, 56 %, 0.92 (t = 1 to 8
    // at full resolution: tutorial README). DISPH with the old per-particle h: 5.0 %, 35 %, 0.93.
    EXPECT_LT(d.meanDeviation, 0.01);
    EXPECT_LT(d.maxDeviation, 0.05);
    EXPECT_GT(d.inside, 0.98);
    EXPECT_LT(std::abs(d.energyChange), 1e-3);
    EXPECT_GT(s.meanDeviation, 5 * d.meanDeviation);
    EXPECT_GT(s.maxDeviation, 0.2); // the surface-tension blip at the contact
}

// Standard SPH's blip is the pressure of particles that keep their own u while ρ is smoothed over
// the jump; conduction spreads u until P is smooth (libraries/physics/artificialConductivity).
TEST(SquareTest, ArtificialConductivityCutsStandardSphsPressureBlip) {
    const SquareResult none = runSquare("standardSPH");
    const SquareResult on =
        runSquare("standardSPH", "conduction: {type: artificialConductivity, signalVelocity: pressure}\n");
    std::printf("[ measured ] t = 0.5, standard SPH: mean %.3e max %.3e without conduction, %.3e %.3e with; "
                "inside %.4f; dE/E %.2e\n",
                none.meanDeviation, none.maxDeviation, on.meanDeviation, on.maxDeviation, on.inside, on.energyChange);
    // Measured: mean 0.083 -> 0.054, max 0.358 -> 0.129, dE/E 8.2e-6.
    EXPECT_LT(on.meanDeviation, 0.8 * none.meanDeviation);
    EXPECT_LT(on.maxDeviation, 0.5 * none.maxDeviation);
    EXPECT_LT(std::abs(on.energyChange), 1e-3);
}

} // namespace
} // namespace shizuku::testing
