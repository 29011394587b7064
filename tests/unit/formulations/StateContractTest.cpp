// The state contract between formulations and effects (libraries/sph/StateContract.hpp): each
// built-in formulation states what its equations need, and the effects act on the contract,
// not on which particle fields exist.
#include "FormulationFixture.hpp"

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "core/FieldNames.hpp"
#include "formulations/Formulation.hpp"
#include "physics/Effect.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

namespace shizuku::test {
namespace {

std::unique_ptr<Formulation> formulation(const std::string& yaml) {
    return formulationRegistry().create(Dictionary::fromString(yaml, "sphSchemes"));
}

std::unique_ptr<Effect> effect(const std::string& yaml, int dim) {
    return effectRegistry().create(Dictionary::fromString(yaml, "constant/physics"), dim);
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
}

// Every field a contract names is one the formulation declares, and a held rate is the rate of
// one of its evolved fields: an effect that uses the contract never finds a field missing.
void expectContractNamesDeclaredFields(const Formulation& f) {
    Particles p(2);
    f.declareFields(p);
    const StateContract s = f.stateContract();
    EXPECT_TRUE(p.has(s.viscosityDensity)) << f.name() << ": " << s.viscosityDensity;
    if (s.evolvedVolume) {
        EXPECT_TRUE(p.has(s.evolvedVolume->value)) << f.name();
        EXPECT_TRUE(p.has(s.evolvedVolume->rate)) << f.name();
    }
    if (s.boundaryOverride) {
        EXPECT_TRUE(static_cast<bool>(s.boundaryOverride->complete)) << f.name() << ": nothing completes the state";
        for (const auto& name : s.boundaryOverride->fields) EXPECT_TRUE(p.has(name)) << f.name() << ": " << name;
        std::vector<std::string> rates;
        for (const auto& e : f.evolvedFields()) rates.push_back(e.rate);
        for (const auto& name : s.boundaryOverride->heldRates) {
            EXPECT_TRUE(contains(rates, name)) << f.name() << ": " << name;
        }
    }
}

// Particles 0..3 with ρ = 2, 4, 5, 8 and m = 1, and every formulation field preset to -1.
Particles fourParticles(const Formulation& f) {
    Particles p(2);
    f.declareFields(p);
    p.resize(4);
    for (const auto& name : p.fieldNames()) {
        for (int k = 0; k < p.field(name).components(); ++k) std::fill_n(p.component(name, k), 4, -1.0);
    }
    const double rho[] = {2, 4, 5, 8};
    for (std::size_t i = 0; i < 4; ++i) {
        p.scalar(field::mass)[i] = 1;
        p.scalar(field::density)[i] = rho[i];
    }
    return p;
}

const std::vector<std::size_t> overridden = {1, 3};

} // namespace

TEST(StateContract, StandardSPHLetsABoundarySetPAndRhoWithUnitGradHFactor) {
    auto f = formulation("{type: standardSPH}");
    const StateContract s = f->stateContract();
    EXPECT_FALSE(s.evolvedVolume) << "rho = sum m W is not evolved: no volume rate to add to";
    ASSERT_TRUE(s.boundaryOverride) << "its force reads f P / rho^2 after the effects' prepare()";
    EXPECT_EQ(s.boundaryOverride->fields, std::vector<std::string>{field::gradHFactor});
    EXPECT_TRUE(s.boundaryOverride->heldRates.empty());
    EXPECT_EQ(s.viscosityDensity, field::density); // its own density is the mass sum
    expectContractNamesDeclaredFields(*f);

    Particles p = fourParticles(*f);
    s.boundaryOverride->complete(p, overridden);
    const double* gradH = p.scalar(field::gradHFactor);
    EXPECT_EQ(gradH[0], -1.0); // only the boundary's particles are touched
    EXPECT_EQ(gradH[1], 1.0);
    EXPECT_EQ(gradH[2], -1.0);
    EXPECT_EQ(gradH[3], 1.0);
}

TEST(StateContract, VolumeSPHEvolvesTheVolumeAndABoundarySetsItFromRho) {
    auto f = formulation("{type: volume}");
    const StateContract s = f->stateContract();
    ASSERT_TRUE(s.evolvedVolume);
    EXPECT_EQ(s.evolvedVolume->value, field::volume);
    EXPECT_EQ(s.evolvedVolume->rate, field::volumeRate);
    ASSERT_EQ(f->evolvedFields().size(), 1u);
    EXPECT_EQ(f->evolvedFields()[0].value, s.evolvedVolume->value); // the volume is what the integrator advances
    ASSERT_TRUE(s.boundaryOverride) << "its force reads P and V after the effects' prepare()";
    EXPECT_EQ(s.boundaryOverride->fields, std::vector<std::string>{field::volume});
    EXPECT_EQ(s.boundaryOverride->heldRates, std::vector<std::string>{field::volumeRate});
    EXPECT_EQ(s.viscosityDensity, field::density);
    expectContractNamesDeclaredFields(*f);

    Particles p = fourParticles(*f);
    s.boundaryOverride->complete(p, overridden);
    const double* V = p.scalar(field::volume);
    EXPECT_EQ(V[0], -1.0);
    EXPECT_EQ(V[1], 1.0 / 4); // V = m / rho
    EXPECT_EQ(V[2], -1.0);
    EXPECT_EQ(V[3], 1.0 / 8);
}

TEST(StateContract, DisphAndYDisphAllowNoBoundaryOverrideAndEvolveNoVolume) {
    for (const char* type : {"disph", "ydisph"}) {
        auto f = formulation(fmt::format("{{type: {}}}", type));
        const StateContract s = f->stateContract();
        // P from q = sum U W or p = sum Y W, fixed before the effects' prepare().
        EXPECT_FALSE(s.boundaryOverride) << type;
        // Y-DISPH evolves Y = pV, which is not a volume: a density rate does not enter it as -(V/rho) D.
        EXPECT_FALSE(s.evolvedVolume) << type;
        EXPECT_EQ(s.viscosityDensity, field::density) << type; // viscosityDensity: own (the default)
        expectContractNamesDeclaredFields(*f);

        auto withMass = formulation(fmt::format("{{type: {}, viscosityDensity: mass}}", type));
        EXPECT_EQ(withMass->stateContract().viscosityDensity, field::massDensity) << type;
        expectContractNamesDeclaredFields(*withMass);
    }
    EXPECT_FALSE(formulation("{type: ydisph}")->evolvedFields().empty()); // it does evolve Y
}

TEST(StateContract, EveryRegisteredFormulationNamesOnlyFieldsItDeclares) {
    // Built-in and test formulations alike, with their default parameters.
    for (const auto& name : formulationRegistry().names()) {
        SCOPED_TRACE(name);
        expectContractNamesDeclaredFields(*formulation("{type: " + name + "}"));
    }
}

TEST(StateContract, EffectsRefuseWhatTheContractRulesOut) {
    // Adami walls and density diffusion read the contract they were bound to: disph and ydisph
    // refused for the walls, every formulation but volume for the diffusion.
    for (const char* type : {"standardSPH", "volume", "disph", "ydisph"}) {
        auto f = formulation(fmt::format("{{type: {}}}", type));
        Particles p(2);
        f->declareFields(p);
        auto walls = effect("{type: walls, material: wall}", 2);
        walls->bind(f->stateContract());
        const bool wallsAllowed = std::string(type) == "standardSPH" || std::string(type) == "volume";
        if (wallsAllowed) {
            EXPECT_NO_THROW(walls->declareFields(p)) << type;
        } else {
            try {
                walls->declareFields(p);
                ADD_FAILURE() << "Adami walls accepted with " << type;
            } catch (const InputError& e) {
                EXPECT_NE(std::string(e.what()).find("Adami walls need a formulation whose force reads each "
                                                     "particle's P and rho"),
                          std::string::npos)
                    << e.what();
            }
        }
        auto dynamic = effect("{type: walls, material: wall, boundary: dynamic}", 2);
        dynamic->bind(f->stateContract());
        EXPECT_NO_THROW(dynamic->declareFields(p)) << type << ": a dynamic boundary overrides nothing";

        auto diffusion = effect("{type: densityDiffusion}", 2);
        diffusion->bind(f->stateContract());
        if (std::string(type) == "volume") {
            EXPECT_NO_THROW(diffusion->declareFields(p));
        } else {
            EXPECT_THROW(diffusion->declareFields(p), InputError) << type;
        }
    }
}

// --- Regression: effects inferred the formulation from which fields existed -------------------
//
// Adami walls refused any formulation with a field named q or Y, density diffusion accepted any
// with a VolumeRate, and the artificial viscosity used MassDensity wherever it existed. The test
// formulations below are standard SPH or volume SPH with extra fields or another contract, so
// the old inference and the contract disagree on them.
namespace {

struct Variant {
    std::string inner;                 // the built-in formulation that does the work
    std::vector<std::string> extra;    // fields declared on top of the inner formulation's
    bool keepContract = true;          // false: the default contract (promises nothing)
    bool massDensityTwiceRho = false;  // writes MassDensity = 2 rho (a density the contract does not name)
};

// Delegates to the inner formulation. It overrides neither start nor afterUpdate: the inner
// ones used in runs here (standardSPH) have none.
class VariantFormulation final : public Formulation {
public:
    VariantFormulation(std::string name, Variant v)
        : name_(std::move(name)), v_(std::move(v)), inner_(formulation("{type: " + v_.inner + "}")) {}
    std::string name() const override { return name_; }
    std::string describe() const override { return name_ + " (test): " + inner_->describe(); }
    void declareFields(Particles& p) const override {
        inner_->declareFields(p);
        for (const auto& f : v_.extra) p.addScalar(f, false);
    }
    std::string materialsLimitation(const Materials& m) const override { return inner_->materialsLimitation(m); }
    const double* smoothingWeights(const StepContext& ctx) override { return inner_->smoothingWeights(ctx); }
    bool evaluatesPairTerms() const override { return inner_->evaluatesPairTerms(); }
    void computeState(StepContext& ctx) override {
        inner_->computeState(ctx);
        if (!v_.massDensityTwiceRho) return;
        Particles& p = ctx.particles;
        for (std::size_t i = 0; i < p.size(); ++i) p.scalar(field::massDensity)[i] = 2 * p.scalar(field::density)[i];
    }
    std::vector<std::string> ghostFields() const override {
        std::vector<std::string> g = inner_->ghostFields();
        g.insert(g.end(), v_.extra.begin(), v_.extra.end());
        return g;
    }
    void computeRates(StepContext& ctx) override { inner_->computeRates(ctx); }
    std::vector<EvolvedField> evolvedFields() const override { return inner_->evolvedFields(); }
    std::string individualTimeStepsLimitation() const override { return inner_->individualTimeStepsLimitation(); }
    StateContract stateContract() const override { return v_.keepContract ? inner_->stateContract() : StateContract{}; }

private:
    std::string name_;
    Variant v_;
    std::unique_ptr<Formulation> inner_;
};

void registerVariant(const std::string& name, const Variant& v) {
    formulationRegistry().add({name, "test formulation (StateContractTest.cpp)", {},
                               [name, v](const Params&) { return std::make_unique<VariantFormulation>(name, v); }});
}

// Registered when the test binary loads, like a plugin's formulations.
const bool registered = [] {
    registerVariant("contractTestStandardWithQAndY", {"standardSPH", {field::energyDensity, field::pressureVolume}});
    registerVariant("contractTestVolumeWithoutContract", {"volume", {}, false});
    registerVariant("contractTestStandardWithMassDensity", {"standardSPH", {field::massDensity}, true, true});
    return true;
}();

// A liquid compressed above its rest density (P > 0), and walls of the same EOS (P = 0 at rho0
// for wall particles out of the liquid's reach).
const std::string twoMaterials = "liquid:\n  eos: {type: tait, rho0: 0.9, c0: 10}\n"
                                 "wall:\n  eos: {type: tait, rho0: 0.9, c0: 10}\n";

// A 2D liquid, slightly stirred, on a floor of wall particles (the lowest three rows), in an open box.
ParticleSet liquidOnAFloor() {
    ParticleSet set = jitteredLattice({.dim = 2, .perSide = 12, .jitter = 0.1, .speed = 0.05});
    for (std::size_t i = 0; i < set.size(); ++i) {
        if (set.x[i][1] < 3.0 / 12) {
            set.material[i] = 1;
            set.v[i] = {0, 0, 0};
        }
    }
    return set;
}

void expectSameState(const Particles& a, const Particles& b, const std::vector<std::string>& fields) {
    ASSERT_EQ(a.size(), b.size());
    for (const auto& name : fields) {
        for (int k = 0; k < a.field(name).components(); ++k) {
            const double* x = a.component(name, k);
            const double* y = b.component(name, k);
            for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(x[i], y[i]) << name << "[" << k << "] of " << i;
        }
    }
}

} // namespace

TEST(StateContractRegression, AdamiWallsAcceptAFormulationWithAFieldNamedQWhenItsContractAllows) {
    ASSERT_TRUE(registered);
    const std::string physics = "walls: {type: walls, material: wall}\n";
    const ParticleSet set = liquidOnAFloor();
    const CaseSpec base{.materials = twoMaterials, .physics = physics, .periodic = false, .margin = 0.5};
    CaseSpec variant = base;
    variant.formulation = "{type: contractTestStandardWithQAndY}";
    // Before the contract, the fields q and Y alone made the walls refuse this formulation as DISPH.
    std::unique_ptr<TinyCase> withQ;
    ASSERT_NO_THROW(withQ = std::make_unique<TinyCase>(set, variant));
    TinyCase plain(set, base);
    withQ->sim().initialise();
    plain.sim().initialise();
    // The walls acted: every wall particle is held, with f = 1, and those in reach carry a pressure.
    const Particles& p = withQ->particles();
    const double* P = p.scalar(field::pressure);
    const double* f = p.scalar(field::gradHFactor);
    int wallsInReach = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.materials()[i] != 1) continue;
        EXPECT_EQ(f[i], 1.0);
        EXPECT_EQ(p.component(field::acceleration, 1)[i], 0.0);
        wallsInReach += P[i] > 0;
    }
    EXPECT_GT(wallsInReach, 12); // at least the top row of the floor sees the liquid
    // And the run is standard SPH's with the same walls, bit for bit.
    expectSameState(p, plain.particles(),
                    {field::density, field::pressure, field::gradHFactor, field::acceleration, field::energyRate});
}

TEST(StateContractRegression, EffectsRefuseAFormulationWithVolumeFieldsWhoseContractPromisesNothing) {
    ASSERT_TRUE(registered);
    const ParticleSet set = liquidOnAFloor();
    CaseSpec spec{.formulation = "{type: contractTestVolumeWithoutContract}", .materials = twoMaterials,
                  .periodic = false, .margin = 0.5};
    // Without effects it is volume SPH and builds.
    EXPECT_NO_THROW((TinyCase{set, spec}));
    // Before the contract, its Volume and VolumeRate fields made both effects accept it.
    spec.physics = "walls: {type: walls, material: wall}\n";
    try {
        TinyCase c(set, spec);
        ADD_FAILURE() << "Adami walls accepted a formulation that does not let them set P and rho";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("Adami walls need a formulation"), std::string::npos) << e.what();
    }
    spec.physics = "diffusion: {type: densityDiffusion, materials: [liquid]}\n";
    try {
        TinyCase c(set, spec);
        ADD_FAILURE() << "densityDiffusion accepted a formulation that names no evolved volume";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("densityDiffusion needs a formulation that evolves the density"),
                  std::string::npos)
            << e.what();
    }
}

TEST(StateContractRegression, ArtificialViscosityUsesTheDensityTheContractNamesNotAnyMassDensityField) {
    ASSERT_TRUE(registered);
    const ParticleSet set = jitteredLattice({.dim = 2, .perSide = 12, .jitter = 0.2, .speed = 0.3});
    const CaseSpec base{.physics = "viscosity: {type: artificialViscosity, alpha: 1, balsara: true}\n"};
    CaseSpec variant = base;
    // MassDensity = 2 rho: read, it would halve the viscosity and double the Balsara switch's div v.
    variant.formulation = "{type: contractTestStandardWithMassDensity}";
    TinyCase withMassDensity(set, variant);
    TinyCase plain(set, base);
    withMassDensity.sim().initialise();
    plain.sim().initialise();
    const Particles& p = withMassDensity.particles();
    EXPECT_EQ(p.scalar(field::massDensity)[0], 2 * p.scalar(field::density)[0]); // the decoy is there
    expectSameState(p, plain.particles(),
                    {field::acceleration, field::energyRate, field::velocityDivergence, field::balsara});
    // The viscosity did act (its rates are not standard SPH's without it).
    TinyCase inviscid(set, CaseSpec{});
    inviscid.sim().initialise();
    EXPECT_NE(p.component(field::acceleration, 0)[0], inviscid.particles().component(field::acceleration, 0)[0]);
}

} // namespace shizuku::test
