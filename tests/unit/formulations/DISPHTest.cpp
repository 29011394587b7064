// DISPH specifics: its state follows q = Σ U W (P = (γ-1) q, ρ = m q / U), it refuses an EOS
// other than the ideal gas (asked through the EOS's constantGamma() capability, so a plugin ideal
// gas is accepted), and a particle without energy stops the run by name.
#include "FormulationFixture.hpp"

#include "core/Error.hpp"
#include "core/FieldNames.hpp"
#include "eos/EquationOfState.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace shizuku::test {
namespace {

// An ideal gas as a plugin would write it: its own class (not eos/IdealGas), registered under its
// own name. It declares the constant-γ capability, which is all DISPH may ask.
class PluginIdealGas final : public EquationOfState {
public:
    explicit PluginIdealGas(double gamma) : gamma_(gamma) {}
    double pressure(double rho, double u) const override { return (gamma_ - 1) * rho * u; }
    double soundSpeed(double, double u) const override { return std::sqrt(gamma_ * (gamma_ - 1) * u); }
    double adiabaticIndex(double, double) const override { return gamma_; }
    std::optional<double> constantGamma() const override { return gamma_; }
    std::string describe() const override { return "pluginIdealGas"; }

private:
    double gamma_;
};
const bool pluginIdealGasRegistered = eosRegistry().add(
    {"pluginIdealGasForDisphTest", "an ideal gas defined outside the EOS library (DISPHTest)",
     {ParamSpec::real("gamma", 5.0 / 3.0, "adiabatic index").above(1)},
     [](const Params& p) { return std::make_unique<PluginIdealGas>(p.real("gamma")); }});

// Regression: DISPH refused every EOS that was not the class eos/IdealGas (a dynamic_cast), so a
// plugin ideal gas could not run it. Now it runs, with the very rates of the built-in one.
TEST(DISPH, AcceptsAPluginIdealGasWithTheBuiltinRates) {
    ASSERT_TRUE(pluginIdealGasRegistered);
    ParticleSet set = jitteredLattice({.dim = 2, .perSide = 12, .jitter = 0.3, .uMin = 0.5, .uMax = 2, .seed = 5});
    TinyCase builtin(set, {.formulation = "{type: disph}", .materials = "gas:\n  eos: {type: idealGas, gamma: 1.4}\n"});
    TinyCase plugin(set, {.formulation = "{type: disph}",
                          .materials = "gas:\n  eos: {type: pluginIdealGasForDisphTest, gamma: 1.4}\n"});
    EXPECT_EQ(plugin.sim().formulation().materialsLimitation(plugin.sim().materials()), "");
    builtin.sim().initialise();
    plugin.sim().initialise();
    const Particles& a = builtin.particles();
    const Particles& b = plugin.particles();
    ASSERT_EQ(a.size(), b.size());
    double largest = 0;
    for (const char* name : {field::pressure, field::density, field::soundSpeed, field::energyRate}) {
        for (std::size_t i = 0; i < a.size(); ++i) {
            ASSERT_EQ(a.scalar(name)[i], b.scalar(name)[i]) << name << " of particle " << i;
        }
    }
    for (int k = 0; k < 2; ++k) {
        for (std::size_t i = 0; i < a.size(); ++i) {
            ASSERT_EQ(a.component(field::acceleration, k)[i], b.component(field::acceleration, k)[i]) << i;
            largest = std::max(largest, std::abs(a.component(field::acceleration, k)[i]));
        }
    }
    EXPECT_GT(largest, 0.0); // a jittered lattice has forces: the comparison is not of zeros
}

TEST(DISPH, StateFollowsTheEnergyDensity) {
    ParticleSet set = jitteredLattice({.dim = 2, .perSide = 16, .jitter = 0.3, .uMin = 0.5, .uMax = 2, .seed = 3});
    TinyCase c(set, {.formulation = "{type: disph}"});
    c.sim().initialise();
    const Particles& p = c.particles();
    const double* q = p.scalar(field::energyDensity);
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double U = p.scalar(field::mass)[i] * p.scalar(field::internalEnergy)[i];
        EXPECT_DOUBLE_EQ(q[i], p.scalar(field::kernelSum)[i]);
        EXPECT_NEAR(p.scalar(field::pressure)[i], 0.4 * q[i], 1e-14 * q[i]);
        EXPECT_NEAR(p.scalar(field::density)[i], p.scalar(field::mass)[i] * q[i] / U, 1e-13);
    }
}

// The capability is what is asked: Tait declares none, and the message is the one the run and
// sphSolve -validate give (Simulation::checkStartup).
TEST(DISPH, RefusesAnEosWithoutConstantGammaAtStartup) {
    ParticleSet set = jitteredLattice({.dim = 1, .perSide = 32});
    TinyCase c(set, {.formulation = "{type: disph}", .materials = "water:\n  eos: {type: tait, rho0: 1, c0: 10}\n"});
    try {
        c.sim().checkStartup();
        FAIL() << "checkStartup passed disph with a tait EOS";
    } catch (const InputError& e) {
        std::string what = e.what();
        EXPECT_NE(what.find("sphSchemes"), std::string::npos) << what;
        EXPECT_NE(what.find("formulation disph needs an ideal-gas EOS"), std::string::npos) << what;
        EXPECT_NE(what.find("material 'water' uses tait"), std::string::npos) << what;
        EXPECT_NE(what.find("use ydisph"), std::string::npos) << what;
    }
}

TEST(DISPH, RefusesANonIdealGasEos) {
    ParticleSet set = jitteredLattice({.dim = 1, .perSide = 32});
    TinyCase c(set, {.formulation = "{type: disph}", .materials = "water:\n  eos: {type: tait, rho0: 1, c0: 10}\n"});
    try {
        c.sim().initialise();
        FAIL() << "disph ran with a tait EOS";
    } catch (const RunError& e) {
        std::string what = e.what();
        EXPECT_NE(what.find("ideal-gas"), std::string::npos) << what;
        EXPECT_NE(what.find("'water'"), std::string::npos) << what;
        EXPECT_NE(what.find("ydisph"), std::string::npos) << what;
    }
}

TEST(DISPH, AParticleWithoutEnergyIsNamed) {
    ParticleSet set = jitteredLattice({.dim = 1, .perSide = 32});
    set.u[11] = 0; // id 11
    TinyCase c(set, {.formulation = "{type: disph}"});
    try {
        c.sim().initialise();
        FAIL() << "disph accepted u = 0";
    } catch (const RunError& e) {
        std::string what = e.what();
        EXPECT_NE(what.find("particle id 11 at (0.359375)"), std::string::npos) << what;
        EXPECT_NE(what.find("t = 0"), std::string::npos) << what;
    }
}

TEST(DISPH, PressureFloorRaisesLowPressures) {
    ParticleSet set = jitteredLattice({.dim = 1, .perSide = 32, .uMin = 1, .uMax = 1});
    TinyCase c(set, {.formulation = "{type: disph, pressureFloor: 2}"});
    c.sim().initialise();
    for (std::size_t i = 0; i < c.particles().size(); ++i) EXPECT_EQ(c.particles().scalar(field::pressure)[i], 2.0);
}

} // namespace
} // namespace shizuku::test
