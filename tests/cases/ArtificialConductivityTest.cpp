// The artificialConductivity effect (libraries/physics/artificialConductivity): its rate on a
// periodic 2D box with a jump in u conserves Σ m u to round-off and moves heat from hot to cold
// only; with the velocity signal it does nothing at rest; with walls it must be told the fluid's
// materials. (Its removal of standard SPH's pressure blip at a contact: SquareTest.cpp.)
#include "CaseFixture.hpp"

#include "core/FieldNames.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

namespace shizuku::testing {
namespace {

// 20 x 20 particles, ρ = 1, a hot left half (P = 2) and a cold right half (P = 1), the halves
// moving towards each other at ±speed; standard SPH, no other effect than `physics`.
struct Rates {
    std::vector<double> dudt, m, u, x;
};
Rates ratesOfJump(const std::string& physics, double speed) {
    CaseCopy c(tutorial("shockTube/sod"), "conduction");
    c.write("system/controlDict", "endTime: 1\nwriteControl: none\n");
    c.write("system/sphSchemes",
            "dimension: 2\nformulation: {type: standardSPH}\nkernel: {type: wendlandC2}\n"
            "integrator: {type: leapfrog, cfl: 0.3}\n"
            "domain: {min: [0, 0], max: [1, 1], periodic: [true, true]}\n");
    c.write("system/initDict",
            fmt::format("regions:\n"
                        "  - shape: {{type: box, min: [0, 0], max: [0.5, 1]}}\n    spacing: 0.05\n    material: gas\n"
                        "    fields: {{Density: 1, Pressure: 2, Velocity: [{0}, 0]}}\n"
                        "  - shape: {{type: box, min: [0.5, 0], max: [1, 1]}}\n    spacing: 0.05\n    material: gas\n"
                        "    fields: {{Density: 1, Pressure: 1, Velocity: [{1}, 0]}}\n",
                        speed, -speed));
    c.write("constant/materials", "gas:\n  eos: {type: idealGas, gamma: 1.6666666666666667}\n");
    c.write("constant/physics", physics);
    c.initialise();
    Case cs(c.dir());
    Simulation sim(cs);
    sim.initialise();
    sim.computeRates();
    const Particles& p = sim.particles();
    Rates r;
    for (std::size_t i = 0; i < p.size(); ++i) {
        r.dudt.push_back(p.scalar(field::energyRate)[i]);
        r.m.push_back(p.scalar(field::mass)[i]);
        r.u.push_back(p.scalar(field::internalEnergy)[i]);
        r.x.push_back(p.component(field::position, 0)[i]);
    }
    return r;
}

// The conduction's own du/dt: the run's with the effect minus the run's without (the same
// particles: initialisation is deterministic).
struct Conduction {
    std::vector<double> dudt;
    Rates base;
};
Conduction conduction(const std::string& entry, double speed) {
    Conduction c{{}, ratesOfJump("", speed)};
    const Rates with = ratesOfJump("conduction: " + entry + "\n", speed);
    EXPECT_EQ(with.dudt.size(), c.base.dudt.size());
    for (std::size_t i = 0; i < with.dudt.size(); ++i) c.dudt.push_back(with.dudt[i] - c.base.dudt[i]);
    return c;
}

// Σ m du/dt against the scale Σ m |du/dt|, and that no particle gains heat unless it is colder
// than the hotter half, and none loses unless hotter than the colder.
void expectConservedAndDownhill(const Conduction& c) {
    double sum = 0, scale = 0;
    const double uCold = 1.5, uHot = 3.0; // P / ((γ - 1) ρ)
    for (std::size_t i = 0; i < c.dudt.size(); ++i) {
        sum += c.base.m[i] * c.dudt[i];
        scale += c.base.m[i] * std::abs(c.dudt[i]);
        if (std::abs(c.base.u[i] - uHot) < 1e-12) {
            EXPECT_LE(c.dudt[i], 0.0) << "hot particle " << i << " heated";
        }
        if (std::abs(c.base.u[i] - uCold) < 1e-12) {
            EXPECT_GE(c.dudt[i], 0.0) << "cold particle " << i << " cooled";
        }
    }
    EXPECT_GT(scale, 0.0);
    EXPECT_LT(std::abs(sum), 1e-13 * scale) << "sum m du/dt = " << sum << " of " << scale;
}

TEST(ArtificialConductivity, PressureSignalConservesEnergyAndConductsDownhill) {
    const Conduction c = conduction("{type: artificialConductivity, signalVelocity: pressure}", 0.0);
    expectConservedAndDownhill(c);
    // Only the two interfaces (x = 0.5 and the periodic one at 0 = 1) conduct: a particle more
    // than a kernel support (here 0.12) from both has neighbours of its own u only, and no rate.
    for (std::size_t i = 0; i < c.dudt.size(); ++i) {
        const double d = std::min({std::abs(c.base.x[i] - 0.5), c.base.x[i], 1 - c.base.x[i]});
        if (d > 0.2) {
            EXPECT_EQ(c.dudt[i], 0.0) << "x = " << c.base.x[i];
        }
    }
}

TEST(ArtificialConductivity, VelocitySignalDoesNothingAtRestAndConductsWhereTheHalvesMeet) {
    const Conduction rest = conduction("{type: artificialConductivity}", 0.0);
    for (double r : rest.dudt) ASSERT_EQ(r, 0.0);
    const Conduction moving = conduction("{type: artificialConductivity, alpha: 0.5}", 0.3);
    expectConservedAndDownhill(moving);
}

TEST(ArtificialConductivity, WithWallsTheFluidsMaterialsMustBeNamed) {
    CaseCopy c(tutorial("freeSurface/stillTank"), "stillTank");
    const std::string physics = c.read("constant/physics");
    c.write("constant/physics", physics + "conduction: {type: artificialConductivity}\n");
    const std::string m = inputErrorOf(c);
    EXPECT_NE(m.find("constant/physics:"), std::string::npos) << m;
    EXPECT_NE(m.find("'conduction.materials'"), std::string::npos) << m;
    EXPECT_NE(m.find("lists walls"), std::string::npos) << m;
    c.write("constant/physics", physics + "conduction: {type: artificialConductivity, materials: [water]}\n");
    EXPECT_EQ(inputErrorOf(c), "");
}

} // namespace
} // namespace shizuku::testing
