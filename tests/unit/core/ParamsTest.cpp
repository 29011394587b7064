// ParamSpec / Params: defaults, ranges, choices, required and unknown parameters, -help text.
#include "TestUtil.hpp"

#include "core/Params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace shizuku;
using shizuku::test::expectThrow;

namespace {
ParamList specs() {
    return {
        ParamSpec::real("gamma", 1.4, "adiabatic index").above(1),
        ParamSpec::real("cfl", 0.3, "Courant number").above(0).atMost(1),
        ParamSpec::integer("neighbours", 48, "target neighbour number").atLeast(1).below(1000),
        ParamSpec::word("scheme", "tait", "pressure model", {"tait", "idealGas"}),
        ParamSpec::requiredReal("rho0", "reference density", "kg/m^3").above(0),
        ParamSpec::flag("balsara", true, "Balsara switch"),
        ParamSpec::reals("origin", {0, 0, 0}, "box origin", "m"),
        ParamSpec::words("fields", {"Density"}, "fields to write"),
        ParamSpec::reals("weights", {1}, "weights").atLeast(0).atMost(1),
        ParamSpec::word("label", "", "free text"),
    };
}

Dictionary dict(const std::string& text) { return Dictionary::fromString(text, "constant/eos"); }
} // namespace

TEST(ParamSpec, Builders) {
    ParamSpec r = ParamSpec::real("gamma", 1.4, "adiabatic index", "-");
    EXPECT_EQ(r.name, "gamma");
    EXPECT_EQ(r.kind, ParamSpec::Kind::Real);
    EXPECT_DOUBLE_EQ(r.realDefault, 1.4);
    EXPECT_EQ(r.description, "adiabatic index");
    EXPECT_EQ(r.units, "-");
    EXPECT_FALSE(r.required);
    EXPECT_TRUE(ParamSpec::requiredReal("rho0", "d").required);
    EXPECT_TRUE(ParamSpec::requiredWord("w", "d").required);
    EXPECT_TRUE(ParamSpec::requiredReals("x", "d").required);
    EXPECT_EQ(ParamSpec::integer("n", 3, "d").kind, ParamSpec::Kind::Integer);
    EXPECT_EQ(ParamSpec::flag("f", true, "d").kind, ParamSpec::Kind::Flag);
    EXPECT_EQ(ParamSpec::words("w", {"a"}, "d").wordsDefault, (std::vector<std::string>{"a"}));
}

TEST(ParamSpec, RangeEnds) {
    ParamSpec above = ParamSpec::real("x", 2, "").above(1);
    EXPECT_FALSE(above.inRange(1.0));
    EXPECT_TRUE(above.inRange(std::nextafter(1.0, 2.0)));
    EXPECT_FALSE(above.inRange(0.0));
    EXPECT_TRUE(above.inRange(1e300));

    ParamSpec atLeast = ParamSpec::real("x", 2, "").atLeast(1);
    EXPECT_TRUE(atLeast.inRange(1.0));
    EXPECT_FALSE(atLeast.inRange(std::nextafter(1.0, 0.0)));

    ParamSpec below = ParamSpec::real("x", 0, "").below(1);
    EXPECT_FALSE(below.inRange(1.0));
    EXPECT_TRUE(below.inRange(std::nextafter(1.0, 0.0)));
    EXPECT_TRUE(below.inRange(-1e300));

    ParamSpec atMost = ParamSpec::real("x", 0, "").atMost(1);
    EXPECT_TRUE(atMost.inRange(1.0));
    EXPECT_FALSE(atMost.inRange(std::nextafter(1.0, 2.0)));

    ParamSpec both = ParamSpec::real("x", 0.5, "").above(0).below(1);
    EXPECT_FALSE(both.inRange(0.0));
    EXPECT_TRUE(both.inRange(0.5));
    EXPECT_FALSE(both.inRange(1.0));

    ParamSpec free = ParamSpec::real("x", 0, "");
    EXPECT_TRUE(free.inRange(-1e300));
    EXPECT_TRUE(free.inRange(INFINITY));
    EXPECT_FALSE(free.inRange(NAN)); // NaN is never a valid value
    EXPECT_FALSE(both.inRange(NAN));
}

TEST(ParamSpec, RangeText) {
    EXPECT_EQ(ParamSpec::real("x", 2, "").above(1).rangeText(), "> 1");
    EXPECT_EQ(ParamSpec::real("x", 2, "").atLeast(1).rangeText(), ">= 1");
    EXPECT_EQ(ParamSpec::real("x", 0, "").below(1).rangeText(), "< 1");
    EXPECT_EQ(ParamSpec::real("x", 0, "").atMost(1).rangeText(), "<= 1");
    EXPECT_EQ(ParamSpec::real("x", 0, "").above(0).atMost(1).rangeText(), "> 0 and <= 1");
    EXPECT_EQ(ParamSpec::real("x", 0, "").atLeast(0.25).below(0.5).rangeText(), ">= 0.25 and < 0.5");
    EXPECT_EQ(ParamSpec::real("x", 0, "").rangeText(), "");
    EXPECT_EQ(ParamSpec::word("w", "a", "", {"a", "b"}).rangeText(), "one of a, b");
}

TEST(ParamSpec, DefaultText) {
    EXPECT_EQ(ParamSpec::real("x", 1.4, "").defaultText(), "1.4");
    EXPECT_EQ(ParamSpec::real("x", 1e-12, "").defaultText(), "1e-12");
    EXPECT_EQ(ParamSpec::requiredReal("x", "").defaultText(), "required");
    EXPECT_EQ(ParamSpec::integer("n", 48, "").defaultText(), "48");
    EXPECT_EQ(ParamSpec::word("w", "tait", "").defaultText(), "tait");
    EXPECT_EQ(ParamSpec::word("w", "", "").defaultText(), "\"\"");
    EXPECT_EQ(ParamSpec::flag("f", true, "").defaultText(), "true");
    EXPECT_EQ(ParamSpec::flag("f", false, "").defaultText(), "false");
    EXPECT_EQ(ParamSpec::reals("r", {0, 0.5}, "").defaultText(), "[0, 0.5]");
    EXPECT_EQ(ParamSpec::words("w", {"a", "b"}, "").defaultText(), "[a, b]");
}

TEST(Params, DefaultsApplied) {
    ParamList s = specs();
    Params p(dict("type: test\nrho0: 1000\n"), s, "eos 'test'");
    EXPECT_DOUBLE_EQ(p.real("gamma"), 1.4);
    EXPECT_DOUBLE_EQ(p.real("cfl"), 0.3);
    EXPECT_EQ(p.integer("neighbours"), 48);
    EXPECT_EQ(p.word("scheme"), "tait");
    EXPECT_DOUBLE_EQ(p.real("rho0"), 1000.0);
    EXPECT_TRUE(p.flag("balsara"));
    EXPECT_EQ(p.reals("origin"), (std::vector<double>{0, 0, 0}));
    EXPECT_EQ(p.words("fields"), (std::vector<std::string>{"Density"}));
    EXPECT_EQ(p.word("label"), "");
    EXPECT_TRUE(p.given("rho0"));
    EXPECT_FALSE(p.given("gamma"));
    EXPECT_EQ(p.owner(), "eos 'test'");
}

TEST(Params, ValuesFromTheFileWin) {
    ParamList s = specs();
    Params p(dict("rho0: 1\ngamma: 1.67\ncfl: 1\nneighbours: 57\nscheme: idealGas\nbalsara: false\n"
                  "origin: [1, 2, 3]\nfields: [Pressure, Y]\nlabel: run1\n"),
             s, "eos 'test'");
    EXPECT_DOUBLE_EQ(p.real("gamma"), 1.67);
    EXPECT_DOUBLE_EQ(p.real("cfl"), 1.0);
    EXPECT_EQ(p.integer("neighbours"), 57);
    EXPECT_EQ(p.word("scheme"), "idealGas");
    EXPECT_FALSE(p.flag("balsara"));
    EXPECT_EQ(p.reals("origin"), (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(p.words("fields"), (std::vector<std::string>{"Pressure", "Y"}));
    EXPECT_EQ(p.word("label"), "run1");
    EXPECT_TRUE(p.given("gamma"));
}

TEST(Params, OpenLowerEndIsEnforced) {
    ParamList s = specs();
    Params p(dict("rho0: 1\ngamma: 1\n"), s, "eos 'test'");
    auto e = expectThrow([&] { p.real("gamma"); });
    EXPECT_EQ(e.key(), "gamma");
    EXPECT_EQ(e.line(), 2);
    EXPECT_CONTAINS(std::string(e.what()), "constant/eos:2: 'gamma'");
    EXPECT_CONTAINS(std::string(e.what()), "eos 'test'");
    EXPECT_CONTAINS(std::string(e.what()), "must be > 1");
    EXPECT_CONTAINS(std::string(e.what()), "value 1 ");
}

TEST(Params, ClosedUpperEndIsEnforced) {
    ParamList s = specs();
    EXPECT_DOUBLE_EQ(Params(dict("rho0: 1\ncfl: 1\n"), s, "o").real("cfl"), 1.0);
    auto e = expectThrow([&] { Params(dict("rho0: 1\ncfl: 1.01\n"), s, "o").real("cfl"); });
    EXPECT_CONTAINS(std::string(e.what()), "must be > 0 and <= 1");
    EXPECT_THROW(Params(dict("rho0: 1\ncfl: 0\n"), s, "o").real("cfl"), InputError);
    EXPECT_THROW(Params(dict("rho0: 1\ncfl: -0.1\n"), s, "o").real("cfl"), InputError);
}

TEST(Params, IntegerRange) {
    ParamList s = specs();
    EXPECT_EQ(Params(dict("rho0: 1\nneighbours: 1\n"), s, "o").integer("neighbours"), 1);
    EXPECT_EQ(Params(dict("rho0: 1\nneighbours: 999\n"), s, "o").integer("neighbours"), 999);
    EXPECT_THROW(Params(dict("rho0: 1\nneighbours: 0\n"), s, "o").integer("neighbours"), InputError);
    auto e = expectThrow([&] { Params(dict("rho0: 1\nneighbours: 1000\n"), s, "o").integer("neighbours"); });
    EXPECT_CONTAINS(std::string(e.what()), "must be >= 1 and < 1000");
    auto e2 = expectThrow([&] { Params(dict("rho0: 1\nneighbours: 4.5\n"), s, "o").integer("neighbours"); });
    EXPECT_CONTAINS(std::string(e2.what()), "expected an integer");
}

TEST(Params, NanIsRejectedEvenWithoutARange) {
    ParamList s = {ParamSpec::real("x", 0, "free")};
    auto e = expectThrow([&] { Params(dict("x: .nan\n"), s, "o").real("x"); });
    EXPECT_EQ(e.key(), "x");
    EXPECT_CONTAINS(std::string(e.what()), "not a number");
}

TEST(Params, EveryListElementIsRangeChecked) {
    ParamList s = specs();
    EXPECT_EQ(Params(dict("rho0: 1\nweights: [0, 0.5, 1]\n"), s, "o").reals("weights"),
              (std::vector<double>{0, 0.5, 1}));
    auto e = expectThrow([&] { Params(dict("rho0: 1\nweights: [0, 1.5]\n"), s, "o").reals("weights"); });
    EXPECT_CONTAINS(std::string(e.what()), "value 1.5");
    EXPECT_CONTAINS(std::string(e.what()), ">= 0 and <= 1");
}

TEST(Params, WordChoicesWithDidYouMean) {
    ParamList s = specs();
    auto e = expectThrow([&] { Params(dict("rho0: 1\nscheme: Taitt\n"), s, "eos 'test'").word("scheme"); });
    EXPECT_EQ(e.key(), "scheme");
    EXPECT_EQ(e.line(), 2);
    EXPECT_CONTAINS(std::string(e.what()), "'Taitt' is not valid for eos 'test'");
    EXPECT_CONTAINS(std::string(e.what()), "did you mean 'tait'");
    EXPECT_CONTAINS(std::string(e.what()), "Valid: tait, idealGas");
    auto far = expectThrow([&] { Params(dict("rho0: 1\nscheme: banana\n"), s, "o").word("scheme"); });
    EXPECT_NOT_CONTAINS(std::string(far.what()), "did you mean");
    EXPECT_CONTAINS(std::string(far.what()), "Valid: tait, idealGas");
}

TEST(Params, RequiredParameterMissing) {
    ParamList s = specs();
    auto e = expectThrow([&] { Params(dict("gamma: 1.5\n"), s, "eos 'test'"); });
    EXPECT_EQ(e.key(), "rho0");
    EXPECT_CONTAINS(std::string(e.what()), "required parameter of eos 'test' is missing");
    EXPECT_CONTAINS(std::string(e.what()), "reference density");
    EXPECT_CONTAINS(std::string(e.what()), "constant/eos");
}

TEST(Params, RequiredWordAndReals) {
    ParamList s = {ParamSpec::requiredWord("model", "which", {"a", "b"}),
                   ParamSpec::requiredReals("box", "extent")};
    EXPECT_THROW(Params(dict("box: [1]\n"), s, "o"), InputError);
    EXPECT_THROW(Params(dict("model: a\n"), s, "o"), InputError);
    Params p(dict("model: b\nbox: [1, 2]\n"), s, "o");
    EXPECT_EQ(p.word("model"), "b");
    EXPECT_EQ(p.reals("box"), (std::vector<double>{1, 2}));
}

TEST(Params, UnknownKeyNamesOwnerAndListsValidParameters) {
    ParamList s = specs();
    auto e = expectThrow([&] { Params(dict("type: test\nrho0: 1\ngama: 1.5\n"), s, "eos 'test'"); });
    EXPECT_EQ(e.key(), "gama");
    EXPECT_EQ(e.line(), 3);
    std::string w = e.what();
    EXPECT_CONTAINS(w, "constant/eos:3: 'gama'");
    EXPECT_CONTAINS(w, "unknown parameter of eos 'test'");
    EXPECT_CONTAINS(w, "did you mean 'gamma'");
    EXPECT_CONTAINS(w, "Valid parameters: gamma, cfl, neighbours, scheme, rho0, balsara, origin, fields, "
                       "weights, label");
}

TEST(Params, UnknownKeyInANestedModelDictionary) {
    Dictionary root = Dictionary::fromString("materials:\n  water:\n    eos:\n      type: tait\n      rh0: 1\n",
                                             "constant/materials");
    ParamList s = {ParamSpec::requiredReal("rho0", "reference density")};
    Dictionary eos = root.sub("materials").sub("water").sub("eos");
    auto e = expectThrow([&] { Params(eos, s, "eos 'tait'"); });
    EXPECT_EQ(e.key(), "materials.water.eos.rh0");
    EXPECT_CONTAINS(std::string(e.what()), "constant/materials:5: 'materials.water.eos.rh0'");
    EXPECT_CONTAINS(std::string(e.what()), "did you mean 'rho0'");
}

TEST(Params, ModelWithoutParametersSaysNone) {
    ParamList none;
    auto e = expectThrow([&] { Params(dict("type: x\nfoo: 1\n"), none, "kernel 'x'"); });
    EXPECT_CONTAINS(std::string(e.what()), "Valid parameters: none");
    EXPECT_NO_THROW(Params(dict("type: x\n"), none, "kernel 'x'"));
}

TEST(Params, ExtraKeysAreAllowed) {
    ParamList s = {ParamSpec::real("a", 1, "")};
    EXPECT_NO_THROW(Params(dict("a: 2\neos: {type: tait}\n"), s, "o", {"eos"}));
    // "type" is only allowed by default; with an explicit list it must be named.
    EXPECT_THROW(Params(dict("type: x\n"), s, "o", {"eos"}), InputError);
    EXPECT_NO_THROW(Params(dict("type: x\n"), s, "o"));
}

TEST(Params, UndeclaredParameterIsAProgrammingError) {
    ParamList s = specs();
    Params p(dict("rho0: 1\n"), s, "eos 'test'");
    EXPECT_THROW(p.real("undeclared"), std::logic_error);
}

TEST(Params, ReadParametersCountAsRead) {
    ParamList s = specs();
    Dictionary d = dict("type: test\nrho0: 1\ngamma: 2\n");
    Params p(d, s, "o");
    d.markRead("type");
    p.real("rho0");
    EXPECT_EQ(d.unread().size(), 1u); // gamma not read yet
    p.real("gamma");
    EXPECT_NO_THROW(d.requireAllRead());
}

TEST(Params, SpecListMayBeATemporary) {
    // Params must not keep a pointer to a list that is gone after the constructor.
    Dictionary d = dict("alpha: 0.5\nname: abc\n");
    Params p(d,
             ParamList{ParamSpec::real("alpha", 1.0, "a").atLeast(0), ParamSpec::word("name", "x", "n"),
                       ParamSpec::real("beta", 2.0, "b")},
             "o");
    std::vector<std::vector<double>> churn(64, std::vector<double>(64, -1.0)); // reuse freed memory
    EXPECT_DOUBLE_EQ(p.real("alpha"), 0.5);
    EXPECT_DOUBLE_EQ(p.real("beta"), 2.0);
    EXPECT_EQ(p.word("name"), "abc");
}

TEST(Params, ErrorHelperPointsAtTheKey) {
    ParamList s = specs();
    Params p(dict("rho0: 1\ngamma: 2\n"), s, "o");
    InputError e = p.error("gamma", "inconsistent with rho0");
    EXPECT_STREQ(e.what(), "constant/eos:2: 'gamma': inconsistent with rho0");
}

TEST(DescribeParams, ListsNamesDefaultsRangesUnitsAndDescriptions) {
    std::string text = describeParams(specs());
    for (const char* part : {"gamma", "1.4", "(> 1)", "adiabatic index", "cfl", "(> 0 and <= 1)", "neighbours",
                             "48", "(>= 1 and < 1000)", "scheme", "(one of tait, idealGas)", "rho0",
                             "required", "[kg/m^3]", "reference density", "balsara", "true", "origin",
                             "[0, 0, 0]", "fields", "[Density]", "list of reals", "list of words", "integer",
                             "bool"}) {
        EXPECT_CONTAINS(text, part);
    }
    // One entry per parameter, in declaration order.
    EXPECT_LT(text.find("gamma"), text.find("cfl"));
    EXPECT_LT(text.find("cfl"), text.find("neighbours"));
    EXPECT_LT(text.find("rho0"), text.find("balsara"));
    EXPECT_EQ(describeParams({}), "  (no parameters)\n");
}

// A nested dictionary parameter (e.g. integrator.individualTimeSteps): its own declared
// parameters, defaults when absent, unknown keys inside refused with the file, line and key path.
TEST(Params, NestedDictionary) {
    ParamList outer = {ParamSpec::real("cfl", 0.3, "Courant number"),
                       ParamSpec::dict("steps", {ParamSpec::integer("levels", 10, "bins").atLeast(0),
                                                 ParamSpec::flag("limiter", true, "limit")},
                                       "individual steps")};
    EXPECT_EQ(outer[1].kind, ParamSpec::Kind::Dict);
    EXPECT_EQ(outer[1].kindName(), "dictionary");
    {
        Params p(dict("type: x\nsteps: {levels: 4}\n"), outer, "integrator 'x'");
        ASSERT_TRUE(p.given("steps"));
        Params s = p.sub("steps");
        EXPECT_EQ(s.integer("levels"), 4);
        EXPECT_TRUE(s.flag("limiter"));
    }
    {
        Params p(dict("type: x\n"), outer, "integrator 'x'");
        EXPECT_FALSE(p.given("steps"));
        EXPECT_EQ(p.sub("steps").integer("levels"), 10);
    }
    auto refused = [&](const std::string& text, const std::function<void(const Params&)>& read,
                       const std::vector<std::string>& pieces) {
        const std::string what =
            expectThrow<InputError>([&] { read(Params(dict(text), outer, "integrator 'x'")); }).what();
        for (const auto& piece : pieces) EXPECT_NE(what.find(piece), std::string::npos) << what;
    };
    refused("type: x\nsteps: {levls: 4}\n", [](const Params& p) { p.sub("steps"); },
            {"constant/eos:2", "steps.levls", "did you mean 'levels'", "Valid parameters: levels, limiter"});
    refused("type: x\nsteps: {levels: -1}\n", [](const Params& p) { p.sub("steps").integer("levels"); },
            {"steps.levels", "out of range", ">= 0"});
    refused("type: x\nsteps: 3\n", [](const Params& p) { p.sub("steps"); }, {"steps", "nested dictionary"});
    EXPECT_THROW(Params(dict("type: x\n"), outer, "integrator 'x'").sub("cfl"), std::logic_error);
    const std::string help = describeParams(outer);
    EXPECT_NE(help.find("steps"), std::string::npos);
    EXPECT_NE(help.find("      levels"), std::string::npos) << help; // nested, indented
}

// The forms a case dictionary declares (system/sphSchemes, initDict, studyDict): a model selection
// pointing to its family's help, a list of dictionaries, a list of bools, a default computed at
// run time. -help prints each with its type and default; a missing required one is named.
TEST(Params, CaseDictionaryForms) {
    ParamList specs = {
        ParamSpec::model("kernel", "kernel", "the smoothing kernel"),
        ParamSpec::flags("periodic", "[false, ...]", "periodic axes"),
        ParamSpec::integer("parallel", 1, "runs at a time").atLeast(1).absentMeans("cores / threads"),
        ParamSpec::dicts("regions", {ParamSpec::requiredWord("material", "a material")}, "the regions").require(),
    };
    EXPECT_TRUE(specs[0].required);
    EXPECT_EQ(specs[0].kindName(), "kernel {type: ...}");
    EXPECT_EQ(specs[1].kindName(), "list of bools");
    EXPECT_EQ(specs[1].defaultText(), "[false, ...]");
    EXPECT_EQ(specs[2].defaultText(), "cores / threads");
    EXPECT_EQ(specs[3].kindName(), "list of dicts");
    EXPECT_EQ(specs[3].defaultText(), "required");
    EXPECT_EQ(paramNames(specs), (std::vector<std::string>{"kernel", "periodic", "parallel", "regions"}));
    EXPECT_EQ(subParams(specs, "regions").at(0).name, "material");
    EXPECT_THROW(subParams(specs, "periodic"), std::logic_error);
    const std::string help = describeParams(specs);
    EXPECT_CONTAINS(help, "(its parameters: -help kernel NAME)");
    EXPECT_CONTAINS(help, "      material"); // a list's entries' keys, indented under it
    Params p(dict("kernel: {type: cubicSpline}\nperiodic: [true, false]\nregions: []\n"), specs, "system/sphSchemes", {});
    EXPECT_EQ(p.flags("periodic", {}), (std::vector<bool>{true, false}));
    const std::string missing =
        expectThrow<InputError>([&] { Params(dict("regions: []\n"), specs, "system/sphSchemes", {}); }).what();
    EXPECT_CONTAINS(missing, "required parameter of system/sphSchemes is missing");
    EXPECT_CONTAINS(missing, "kernel");
    const std::string typo = expectThrow<InputError>([&] {
                                 Params(dict("kernel: {}\nregions: []\nperiodc: [true]\n"), specs, "system/sphSchemes", {});
                             }).what();
    EXPECT_CONTAINS(typo, "did you mean 'periodic'");
    EXPECT_CONTAINS(typo, "Valid parameters: kernel, periodic, parallel, regions");
}
