// Hard cases that are about a formulation's limits rather than accuracy: a zero-pressure region
// (the DISPH family divides by P), two particles at the same position (r_ij = 0), and a
// Tillotson granite impact (P < 0 in tension, a non-ideal EOS).
#include "HardCase.hpp"

#include "io/VtpReader.hpp"

namespace shizuku::testing {
namespace {

// ---- Zero-pressure region: u = 0 for |x| < 0.25 in an ideal gas ----------------------------

// Runs the zero-pressure case; returns the error message, or "" if it ran to the end.
std::string zeroPressure(const std::string& formulation, HardRun* keep = nullptr) {
    HardRun r = prepareHard("zeroPressure", formulation);
    try {
        r.sim->run();
    } catch (const RunError& e) {
        return e.what();
    }
    EXPECT_TRUE(allFinite(r.sim->particles()));
    EXPECT_GE(minOf(r.sim->particles(), field::internalEnergy), 0.0);
    EXPECT_LT(std::abs(energyError(*r.sim)), 1e-3);
    report("zeroPressure", formulation, "energyError", energyError(*r.sim));
    if (keep) *keep = std::move(r);
    return "";
}

// The particle the message must name: the cold slab starts at id 0 (it is filled first).
bool namesAParticle(const std::string& what) { return what.find("particle") != std::string::npos && what.find("id ") != std::string::npos; }

TEST(HardZeroPressure, DisphStopsNamingTheParticle) {
    std::string what = zeroPressure("type: disph");
    ASSERT_FALSE(what.empty()) << "disph ran through a zero-pressure region without a floor";
    EXPECT_TRUE(namesAParticle(what)) << what;
    std::printf("HARD zeroPressure disph refused: %s\n", what.substr(0, 300).c_str());
}

// DISPH's weight is U = m u itself: at u = 0 the particle has no volume, which a floor on P does
// not give back (disph/README.md). The floor does not hide that: it still stops, naming it.
TEST(HardZeroPressure, DisphWithFloorStillStopsAtZeroEnergy) {
    std::string what = zeroPressure("type: disph, pressureFloor: 1e-3");
    ASSERT_FALSE(what.empty());
    EXPECT_TRUE(namesAParticle(what)) << what;
    std::printf("HARD zeroPressure disph+floor refused: %s\n", what.substr(0, 300).c_str());
}

TEST(HardZeroPressure, YdisphStopsNamingTheParticleAndPointsToTheFloor) {
    std::string what = zeroPressure("type: ydisph");
    ASSERT_FALSE(what.empty()) << "ydisph ran through a zero-pressure region without a floor";
    EXPECT_TRUE(namesAParticle(what)) << what;
    EXPECT_NE(what.find("pressureFloor"), std::string::npos) << what;
    std::printf("HARD zeroPressure ydisph refused: %s\n", what.substr(0, 300).c_str());
}

// With a floor ydisph starts, but the floored p does work in dU = -p dV on gas that has no
// energy to give: the cold slab's u goes below zero within the first steps (measured: u = -1.6e-9
// at t = 7e-4 for floor 1e-3), and the EOS inverse of the reconciliation stops the run, naming
// the particle. The floor does not make u = 0 gas representable in ydisph either.
TEST(HardZeroPressure, YdisphWithAFloorStopsWhenTheFloorDrivesUBelowZero) {
    std::string what = zeroPressure("type: ydisph, pressureFloor: 1e-3");
    ASSERT_FALSE(what.empty()) << "ydisph with a floor now runs the u = 0 slab: update tests/hard/README.md";
    EXPECT_TRUE(namesAParticle(what)) << what;
    EXPECT_NE(what.find("internal energy u = -"), std::string::npos) << what;
    std::printf("HARD zeroPressure ydisph+floor refused: %s\n", what.substr(0, 300).c_str());
}
TEST(HardZeroPressure, VolumeRunsWithoutAFloor) { EXPECT_EQ(zeroPressure("type: volume"), ""); }
TEST(HardZeroPressure, StandardSphRuns) { EXPECT_EQ(zeroPressure("type: standardSPH"), ""); }

// ---- Two particles at the same position ------------------------------------------------------

class HardCoincident : public ::testing::TestWithParam<std::string> {};

// A uniform 16 x 16 gas at rest plus a copy of particle 100 at exactly its position, moving at
// (0.1, 0): the pair has r_ij = 0 at the start. It must run without a NaN, separate, and conserve
// energy; total mass grows by the extra particle only.
TEST_P(HardCoincident, PairAtTheSamePositionSeparates) {
    const std::string f = GetParam();
    CaseCopy c(hardCase("coincident"), "coincident");
    c.replace("system/sphSchemes", "formulation: {type: standardSPH}", "formulation: {type: " + f + "}");
    c.initialise();
    VtpData d = readVtp(c.dir() / "0/particles.vtp", 2);
    Particles& in = d.particles;
    const std::size_t n = in.size(), twin = 100;
    Particles out(2);
    for (const auto& name : in.fieldNames()) {
        if (in.field(name).vector) out.addVector(name, true); else out.addScalar(name, true);
    }
    out.resize(n + 1);
    for (const auto& name : in.fieldNames()) {
        for (int k = 0; k < in.field(name).components(); ++k) {
            std::copy_n(in.field(name).data[k].begin(), n, out.field(name).data[k].begin());
            out.field(name).data[k][n] = in.field(name).data[k][twin];
        }
    }
    std::copy(in.ids().begin(), in.ids().end(), out.ids().begin());
    std::copy(in.materials().begin(), in.materials().end(), out.materials().begin());
    out.ids()[n] = static_cast<std::int64_t>(n);
    out.materials()[n] = in.materials()[twin];
    out.component(field::velocity, 0)[n] = 0.1;
    writeVtp(c.dir() / "0/particles.vtp", out, 0.0);

    Case cs(c.dir());
    Simulation sim(cs);
    sim.run();
    const Particles& p = sim.particles();
    ASSERT_TRUE(allFinite(p));
    std::size_t a = 0, b = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.ids()[i] == static_cast<std::int64_t>(twin)) a = i;
        if (p.ids()[i] == static_cast<std::int64_t>(n)) b = i;
    }
    double dx = p.component(field::position, 0)[a] - p.component(field::position, 0)[b];
    double dy = p.component(field::position, 1)[a] - p.component(field::position, 1)[b];
    double sep = std::sqrt(dx * dx + dy * dy);
    report("coincident", f, "separation/spacing", sep / 0.0625);
    report("coincident", f, "energyError", energyError(sim));
    EXPECT_GT(sep, 1e-3 * 0.0625) << "the pair never separated";
    EXPECT_LT(std::abs(energyError(sim)), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Formulations, HardCoincident, ::testing::ValuesIn(allFormulations()),
                         [](const auto& info) { return info.param; });

// ---- Tillotson granite impact, 2D -----------------------------------------------------------

// Runs the impact; returns the message of a refusal, or "" after checking the run.
std::string impact(const std::string& formulation, const std::string& integrator = "") {
    HardRun r = prepareHard("impact2D", formulation, [&](CaseCopy& c) {
        if (!integrator.empty()) {
            c.replace("system/sphSchemes", "integrator: {type: leapfrog, cfl: 0.3}", "integrator: {" + integrator + "}");
        }
    });
    try {
        r.sim->run();
    } catch (const RunError& e) {
        return e.what();
    }
    const Particles& p = r.sim->particles();
    EXPECT_TRUE(allFinite(p));
    EXPECT_GT(minOf(p, field::density), 0.0);
    // The projectile (ids 0..31: its 32 lattice points are filled first; id 32 is the slab's first
    // particle, its corner) has slowed down: momentum went into the slab.
    double vy = 0, m = 0, py = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        double mi = p.scalar(field::mass)[i], v = p.component(field::velocity, 1)[i];
        py += mi * v;
        if (p.ids()[i] < 32) {
            vy += mi * v;
            m += mi;
        }
    }
    Totals t0 = r.sim->initialTotals();
    report("impact2D", formulation, "projectileVy", vy / m);
    report("impact2D", formulation, "momentumError", (py - t0.momentum[1]) / std::abs(t0.momentum[1]));
    report("impact2D", formulation, "energyError", energyError(*r.sim));
    report("impact2D", formulation, "maxDensity/rho0", maxOf(p, field::density) / 2680);
    EXPECT_GT(vy / m, -1000.0 * 0.95) << "the projectile did not slow down";
    EXPECT_LT(std::abs(py - t0.momentum[1]), 1e-10 * std::abs(t0.momentum[1]));
    EXPECT_LT(std::abs(energyError(*r.sim)), 1e-2);
    return "";
}

// The slab's corner particle (id 32) is the weak point: at a free-surface corner the kernel
// estimate of the density is about half of rho0 (ydisph reports rho = 1450 there at t = 0), which
// the Tillotson EOS turns into P = -4e9 Pa of tension, the note's surface argument in a solid.
// Standard SPH pulls that particle in and cools it (P < 0 while compressed) until u / |du/dt|
// collapses the time step at t = 1.8 us; the watchdog stops the run naming it.
TEST(HardImpact, StandardSphStopsAtTheSlabCorner) {
    std::string what = impact("type: standardSPH");
    ASSERT_FALSE(what.empty()) << "standard SPH now runs the impact: update tests/hard/README.md";
    EXPECT_NE(what.find("time step collapsed"), std::string::npos) << what;
    EXPECT_NE(what.find("particle id 32 "), std::string::npos) << what;
    std::printf("HARD impact2D standardSPH refused: %s\n", what.substr(0, 300).c_str());
}
// Volume SPH starts from V = m / rho0 everywhere (no surface deficit) and runs.
TEST(HardImpact, Volume) { EXPECT_EQ(impact("type: volume"), ""); }
// ydisph with a floor runs the impact because the time step keeps Y's fall within a step to 0.3
// of Y (volumeFactor): Γ = ρc²/p reaches 1e5 in the slab where p sits at the floor, so
// d ln Y/dt = (1 - Γ) ∇·v is enormous there; and the Newton reconciliation keeps p on the EOS.
TEST(HardImpact, YdisphWithFloorRuns) { EXPECT_EQ(impact("type: ydisph, pressureFloor: 1e5"), ""); }
// Without that limit (volumeFactor at its largest, 1) a particle's Y is driven negative within a
// step, which the reconciliation's kernel sum then reports.
TEST(HardImpact, YdisphWithFloorStopsWithoutTheVolumeStepLimit) {
    std::string what = impact("type: ydisph, pressureFloor: 1e5", "type: leapfrog, cfl: 0.3, volumeFactor: 1");
    ASSERT_FALSE(what.empty()) << "ydisph runs the impact without the volume step limit: update tests/hard/README.md";
    EXPECT_NE(what.find("is not positive"), std::string::npos) << what;
    std::printf("HARD impact2D ydisph+floor, volumeFactor 1, refused: %s\n", what.substr(0, 300).c_str());
}
TEST(HardImpact, YdisphWithoutFloorStops) {
    std::string what = impact("type: ydisph");
    std::printf("HARD impact2D ydisph refused: %s\n", what.substr(0, 300).c_str());
    EXPECT_NE(what.find("pressureFloor"), std::string::npos) << what;
    EXPECT_NE(what.find("particle id 32 "), std::string::npos) << what;
}
// disph is the ideal-gas form; a Tillotson material is refused, pointing to ydisph.
TEST(HardImpact, DisphRefusesTillotson) {
    std::string what;
    try {
        what = impact("type: disph");
    } catch (const std::exception& e) {
        what = e.what();
    }
    std::printf("HARD impact2D disph refused: %s\n", what.substr(0, 300).c_str());
    EXPECT_NE(what.find("ydisph"), std::string::npos) << what;
}

} // namespace
} // namespace shizuku::testing
