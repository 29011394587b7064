// The watchdog's u < 0 check (issue #17 item 4): impossible only where the material's EOS reads
// u. A barotropic liquid (tait) whose u, the account of its -P dV work, falls below 0 is not
// stopped; an ideal gas with u < 0 still is; without the per-material list every material is
// checked, as before. The initial-particle check follows the same rule.
#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "core/FieldNames.hpp"
#include "eos/Materials.hpp"
#include "simulation/InitialParticleChecks.hpp"
#include "simulation/Watchdog.hpp"

#include <gtest/gtest.h>

#include <string>

namespace shizuku {
namespace {

Materials waterAndGas() {
    return Materials::fromDictionary(Dictionary::fromString("water:\n"
                                                            "  eos: {type: tait, rho0: 1000, c0: 30}\n"
                                                            "gas:\n"
                                                            "  eos: {type: idealGas, gamma: 1.4}\n",
                                                            "constant/materials"));
}

// Two healthy particles: index 0 water (material 0), index 1 gas (material 1).
Particles twoParticles() {
    Particles p(2);
    for (const char* s : {field::density, field::smoothingLength, field::internalEnergy, field::pressure,
                          field::soundSpeed})
        p.addScalar(s);
    p.addVector(field::velocity);
    p.resize(2);
    for (std::size_t i = 0; i < 2; ++i) {
        p.ids()[i] = 20 + static_cast<std::int64_t>(i);
        p.materials()[i] = static_cast<std::int32_t>(i);
        p.scalar(field::density)[i] = 1000;
        p.scalar(field::smoothingLength)[i] = 0.1;
        p.scalar(field::internalEnergy)[i] = 1;
        p.scalar(field::soundSpeed)[i] = 30;
    }
    return p;
}

std::string stopMessage(const Particles& p, const std::vector<char>& checked) {
    NeighbourList none;
    try {
        checkParticles(p, none, 3, 0.25, "the test", {}, checked);
    } catch (const RunError& e) {
        return e.what();
    }
    return "";
}

TEST(WatchdogEnergy, onlyMaterialsWhoseEosReadsEnergyAreChecked) {
    const std::vector<char> checked = energyCheckedMaterials(waterAndGas());
    ASSERT_EQ(checked.size(), 2u);
    EXPECT_EQ(checked[0], 0) << "tait ignores u";
    EXPECT_EQ(checked[1], 1) << "an ideal gas reads u";
}

TEST(WatchdogEnergy, barotropicLiquidWithNegativeEnergyIsNotStopped) {
    const std::vector<char> checked = energyCheckedMaterials(waterAndGas());
    Particles p = twoParticles();
    p.scalar(field::internalEnergy)[0] = -166; // the water did more -P dV work than its u held
    EXPECT_EQ(stopMessage(p, checked), "");
    // Without the list every material is checked, as a caller that passes none expects.
    const std::string all = stopMessage(p, {});
    EXPECT_NE(all.find("negative internal energy for particle id 20"), std::string::npos) << all;
}

TEST(WatchdogEnergy, idealGasWithNegativeEnergyIsStillStopped) {
    const std::vector<char> checked = energyCheckedMaterials(waterAndGas());
    Particles p = twoParticles();
    p.scalar(field::internalEnergy)[0] = -166;
    p.scalar(field::internalEnergy)[1] = -1e-9;
    const std::string w = stopMessage(p, checked);
    EXPECT_NE(w.find("negative internal energy for particle id 21"), std::string::npos) << w;
    EXPECT_NE(w.find("step 3"), std::string::npos) << w;
    // Other impossible states of a barotropic material are still caught.
    p.scalar(field::internalEnergy)[1] = 1;
    p.scalar(field::density)[0] = -1;
    const std::string d = stopMessage(p, checked);
    EXPECT_NE(d.find("non-positive density for particle id 20"), std::string::npos) << d;
}

TEST(WatchdogEnergy, initialParticlesFollowTheSameRule) {
    const std::vector<char> checked = energyCheckedMaterials(waterAndGas());
    Particles p = twoParticles();
    p.scalar(field::internalEnergy)[0] = -5;
    EXPECT_NO_THROW(checkInitialParticles("0/particles.vtp", p, checked));
    EXPECT_THROW(checkInitialParticles("0/particles.vtp", p), InputError);
    p.scalar(field::internalEnergy)[1] = -5;
    try {
        checkInitialParticles("0/particles.vtp", p, checked);
        ADD_FAILURE() << "a gas with u < 0 passed";
    } catch (const InputError& e) {
        const std::string w = e.what();
        EXPECT_NE(w.find("particle id 21"), std::string::npos) << w;
        EXPECT_NE(w.find("cannot be negative"), std::string::npos) << w;
    }
}

} // namespace
} // namespace shizuku
