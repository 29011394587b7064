// Registry / RegistryIndex: run-time selection, did-you-mean for unknown types, listing.
#include "TestUtil.hpp"

#include "core/Registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace shizuku;
using shizuku::test::expectThrow;

namespace {
struct Model {
    virtual ~Model() = default;
    virtual std::string kind() const = 0;
    double value = 0;
    double extra = 0;
};
struct Tait : Model {
    std::string kind() const override { return "tait"; }
};
struct IdealGas : Model {
    std::string kind() const override { return "idealGas"; }
};

using TestRegistry = Registry<Model>;

// A family registered once, like the real ones (function-local static).
TestRegistry& testRegistry() {
    static TestRegistry r("testEos");
    return r;
}

void fill(TestRegistry& r) {
    r.add({"tait", "Tait: P = B((ρ/ρ0)^γ - 1)",
           {ParamSpec::requiredReal("rho0", "reference density").above(0),
            ParamSpec::real("gamma", 7, "exponent").above(0)},
           [](const Params& p) {
               auto m = std::make_unique<Tait>();
               m->value = p.real("rho0") * p.real("gamma");
               return m;
           }});
    r.add({"idealGas", "P = (γ-1) ρ u", {ParamSpec::real("gamma", 1.4, "adiabatic index").above(1)},
           [](const Params& p) {
               auto m = std::make_unique<IdealGas>();
               m->value = p.real("gamma");
               return m;
           }});
}

Dictionary dict(const std::string& text) { return Dictionary::fromString(text, "constant/materials"); }
} // namespace

class RegistryTest : public ::testing::Test {
protected:
    RegistryTest() : reg("testFamily") { fill(reg); }
    TestRegistry reg;
};

TEST_F(RegistryTest, AddAndNames) {
    EXPECT_EQ(reg.family(), "testFamily");
    EXPECT_TRUE(reg.has("tait"));
    EXPECT_TRUE(reg.has("idealGas"));
    EXPECT_FALSE(reg.has("Tait"));
    EXPECT_EQ(reg.names(), (std::vector<std::string>{"idealGas", "tait"})); // sorted
    EXPECT_EQ(reg.entry("tait").description, "Tait: P = B((ρ/ρ0)^γ - 1)");
    EXPECT_EQ(reg.entry("tait").params.size(), 2u);
}

TEST_F(RegistryTest, SelectByType) {
    Dictionary d = dict("type: idealGas\n");
    EXPECT_EQ(reg.select(d).name, "idealGas");
    Dictionary other = dict("model: tait\n");
    EXPECT_EQ(reg.select(other, "model").name, "tait");
}

TEST_F(RegistryTest, CreateBuildsTheSelectedModelWithItsParameters) {
    Dictionary d = dict("type: tait\nrho0: 1000\ngamma: 7\n");
    auto m = reg.create(d);
    ASSERT_TRUE(m);
    EXPECT_EQ(m->kind(), "tait");
    EXPECT_DOUBLE_EQ(m->value, 7000.0);
    EXPECT_NO_THROW(d.requireAllRead()); // "type" and both parameters were consumed

    auto g = reg.create(dict("type: idealGas\n"));
    EXPECT_EQ(g->kind(), "idealGas");
    EXPECT_DOUBLE_EQ(g->value, 1.4);
}

TEST_F(RegistryTest, UnknownTypeSuggestsAndListsValidNames) {
    Dictionary d = dict("name: water\ntype: Taitt\n");
    auto e = expectThrow([&] { reg.create(d); });
    EXPECT_EQ(e.key(), "type");
    EXPECT_EQ(e.line(), 2);
    std::string w = e.what();
    EXPECT_CONTAINS(w, "constant/materials:2: 'type'");
    EXPECT_CONTAINS(w, "unknown testFamily type 'Taitt'");
    EXPECT_CONTAINS(w, "did you mean 'tait'");
    EXPECT_CONTAINS(w, "Valid testFamily types: idealGas, tait");
}

TEST_F(RegistryTest, UnknownFarTypeHasNoSuggestion) {
    auto e = expectThrow([&] { reg.select(dict("type: vanDerWaals\n")); });
    EXPECT_NOT_CONTAINS(std::string(e.what()), "did you mean");
    EXPECT_CONTAINS(std::string(e.what()), "Valid testFamily types: idealGas, tait");
}

TEST_F(RegistryTest, MissingTypeIsAnInputError) {
    auto e = expectThrow([&] { reg.create(dict("rho0: 1\n")); });
    EXPECT_EQ(e.key(), "type");
    EXPECT_CONTAINS(std::string(e.what()), "missing");
}

TEST_F(RegistryTest, ParameterErrorsNameTheModel) {
    auto e = expectThrow([&] { reg.create(dict("type: tait\nrho0: 1\ngamme: 7\n")); });
    EXPECT_EQ(e.key(), "gamme");
    EXPECT_CONTAINS(std::string(e.what()), "unknown parameter of testFamily 'tait'");
    EXPECT_CONTAINS(std::string(e.what()), "did you mean 'gamma'");
    auto e2 = expectThrow([&] { reg.create(dict("type: tait\n")); });
    EXPECT_EQ(e2.key(), "rho0");
    EXPECT_CONTAINS(std::string(e2.what()), "testFamily 'tait'");
    auto e3 = expectThrow([&] { reg.create(dict("type: idealGas\ngamma: 0.5\n")); });
    EXPECT_CONTAINS(std::string(e3.what()), "must be > 1");
}

TEST_F(RegistryTest, DuplicateRegistrationThrowsLogicError) {
    Registry<Model>::Entry again{"tait", "again", {}, [](const Params&) { return std::make_unique<Tait>(); }};
    EXPECT_THROW(reg.add(again), std::logic_error);
    try {
        reg.add(again);
    } catch (const std::logic_error& e) {
        EXPECT_CONTAINS(std::string(e.what()), "testFamily 'tait' registered twice");
    }
    EXPECT_EQ(reg.entry("tait").description, "Tait: P = B((ρ/ρ0)^γ - 1)"); // first one kept
}

TEST_F(RegistryTest, CreateByNameWithExtraKeys) {
    Dictionary d = dict("rho0: 2\neos: tait\n");
    auto m = reg.create("tait", d, {"eos"});
    EXPECT_DOUBLE_EQ(m->value, 14.0);
    auto e = expectThrow([&] { reg.create("tiat", d, {"eos"}); });
    EXPECT_CONTAINS(std::string(e.what()), "unknown testFamily type 'tiat'");
    EXPECT_CONTAINS(std::string(e.what()), "did you mean 'tait'");
    EXPECT_CONTAINS(std::string(e.what()), "constant/materials");
}

TEST(Registry, ExtraConstructorArguments) {
    Registry<Model, double, const std::string&> reg("testFamilyArgs");
    reg.add({"tait", "", {}, [](const Params&, double x, const std::string& s) {
                 auto m = std::make_unique<Tait>();
                 m->value = x;
                 m->extra = static_cast<double>(s.size());
                 return m;
             }});
    std::string word = "four";
    auto m = reg.create(dict("type: tait\n"), 2.5, word);
    EXPECT_DOUBLE_EQ(m->value, 2.5);
    EXPECT_DOUBLE_EQ(m->extra, 4.0);
    auto n = reg.create("tait", dict("x: 1\n"), {"x"}, 3.5, word);
    EXPECT_DOUBLE_EQ(n->value, 3.5);
}

TEST_F(RegistryTest, IndexListsTheFamily) {
    RegistryIndex& index = RegistryIndex::instance();
    EXPECT_TRUE(index.hasFamily("testFamily"));
    auto families = index.families();
    EXPECT_NE(std::find(families.begin(), families.end(), "testFamily"), families.end());
    auto models = index.models("testFamily");
    ASSERT_EQ(models.size(), 2u);
    EXPECT_EQ(models[0].name, "idealGas");
    EXPECT_EQ(models[0].description, "P = (γ-1) ρ u");
    ASSERT_EQ(models[0].params.size(), 1u);
    EXPECT_EQ(models[0].params[0].name, "gamma");
    EXPECT_EQ(models[1].name, "tait");
    // The index sees later registrations too (it asks the registry, it keeps no copy).
    reg.add({"stiffenedGas", "", {}, [](const Params&) { return std::make_unique<Tait>(); }});
    EXPECT_EQ(index.models("testFamily").size(), 3u);
}

TEST(RegistryIndex, UnknownFamilySuggests) {
    Registry<Model> reg("testFamilyForIndex");
    try {
        RegistryIndex::instance().models("testFamilyForIndx");
        FAIL() << "did not throw";
    } catch (const std::invalid_argument& e) {
        EXPECT_CONTAINS(std::string(e.what()), "unknown model family 'testFamilyForIndx'");
        EXPECT_CONTAINS(std::string(e.what()), "did you mean 'testFamilyForIndex'");
    }
}

TEST(RegistryIndex, ADestroyedRegistryLeavesTheIndex) {
    {
        Registry<Model> scoped("testScopedFamily");
        EXPECT_TRUE(RegistryIndex::instance().hasFamily("testScopedFamily"));
    }
    // The index must not keep calling into a registry that no longer exists.
    EXPECT_FALSE(RegistryIndex::instance().hasFamily("testScopedFamily"));
    EXPECT_THROW(RegistryIndex::instance().models("testScopedFamily"), std::invalid_argument);
    // ... and the family name can be used again.
    Registry<Model> again("testScopedFamily");
    EXPECT_TRUE(RegistryIndex::instance().models("testScopedFamily").empty());
}

TEST(RegistryIndex, TwoRegistriesForOneFamilyIsAProgrammingError) {
    Registry<Model> first("testTwiceFamily");
    EXPECT_THROW(Registry<Model>("testTwiceFamily"), std::logic_error);
    EXPECT_TRUE(RegistryIndex::instance().hasFamily("testTwiceFamily")); // the first is still listed
}

TEST(Registry, FunctionStaticRegistryIsListed) {
    TestRegistry& r = testRegistry();
    if (!r.has("tait")) fill(r);
    EXPECT_TRUE(RegistryIndex::instance().hasFamily("testEos"));
    EXPECT_EQ(RegistryIndex::instance().models("testEos").size(), 2u);
}

// SHIZUKU_REGISTER, the one registration form: entries are in the registry before main runs,
// two in one file do not collide (each gets its own hidden name), and a second registration of
// a name fails as add() does.
namespace {
TestRegistry& macroRegistry() {
    static TestRegistry r("macroFamily");
    return r;
}
SHIZUKU_REGISTER(macroRegistry(), {"tait", "first entry of this file", {ParamSpec::real("gamma", 7, "exponent")},
                                   [](const Params& p) {
                                       auto m = std::make_unique<Tait>();
                                       m->value = p.real("gamma");
                                       return m;
                                   }});
SHIZUKU_REGISTER(macroRegistry(), {"idealGas", "second entry of this file", {},
                                   [](const Params&) { return std::make_unique<IdealGas>(); }});
} // namespace

TEST(RegisterMacro, AddsEveryEntryOfAFileBeforeMain) {
    EXPECT_EQ(macroRegistry().names(), (std::vector<std::string>{"idealGas", "tait"}));
    auto m = macroRegistry().create(dict("type: tait\ngamma: 5\n"));
    EXPECT_EQ(m->kind(), "tait");
    EXPECT_DOUBLE_EQ(m->value, 5);
    ASSERT_TRUE(RegistryIndex::instance().hasFamily("macroFamily"));
    EXPECT_EQ(RegistryIndex::instance().models("macroFamily").size(), 2u);
    auto e = expectThrow<std::logic_error>([] { macroRegistry().add({"tait", "again", {}, nullptr}); });
    EXPECT_TRUE(shizuku::test::contains(e.what(), "macroFamily 'tait' registered twice")) << e.what();
}
