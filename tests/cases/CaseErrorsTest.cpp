// Bad input fails with a message naming the file, the line and the key, and what would be valid.
#include "CaseFixture.hpp"

#include "core/FieldNames.hpp"

#include <functional>

namespace shizuku::testing {
namespace {

// Builds the Sod case with one edit and returns the InputError's message ("" if none was thrown).
std::string errorOf(const std::string& file, const std::string& from, const std::string& to) {
    CaseCopy c(tutorial("shockTube/sod"), "sod");
    c.replace(file, from, to);
    return inputErrorOf(c);
}

TEST(CaseErrors, MisspelledKeyNamesFileLineKeyAndSuggestion) {
    std::string m = errorOf("system/controlDict", "endTime: 0.2", "endTme: 0.2\nendTime: 0.2");
    EXPECT_NE(m.find("system/controlDict:"), std::string::npos) << m;
    EXPECT_NE(m.find("'endTme'"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'endTime'"), std::string::npos) << m;
}

TEST(CaseErrors, MisspelledModelParameterIsRefused) {
    std::string m = errorOf("constant/physics", "alpha: 1.0", "alpah: 1.0");
    EXPECT_NE(m.find("constant/physics:2"), std::string::npos) << m;
    EXPECT_NE(m.find("alpah"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'alpha'"), std::string::npos) << m;
}

TEST(CaseErrors, UnknownModelListsValidNames) {
    std::string m = errorOf("system/sphSchemes", "cubicSpline", "cubicSplne");
    EXPECT_NE(m.find("system/sphSchemes:5"), std::string::npos) << m;
    EXPECT_NE(m.find("'kernel.type'"), std::string::npos) << m;
    EXPECT_NE(m.find("unknown kernel type 'cubicSplne'"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'cubicSpline'"), std::string::npos) << m;
    EXPECT_NE(m.find("wendlandC2"), std::string::npos) << m;
}

TEST(CaseErrors, UnknownEosNamesMaterialsFile) {
    std::string m = errorOf("constant/materials", "idealGas", "idealGass");
    EXPECT_NE(m.find("constant/materials:2"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'idealGas'"), std::string::npos) << m;
}

TEST(CaseErrors, OutOfRangeValueStatesTheRange) {
    std::string m = errorOf("system/sphSchemes", "cfl: 0.3", "cfl: 3");
    EXPECT_NE(m.find("system/sphSchemes:7"), std::string::npos) << m;
    EXPECT_NE(m.find("<= 1"), std::string::npos) << m;
}

TEST(CaseErrors, WrongTypeSaysWhatWasExpected) {
    std::string m = errorOf("system/controlDict", "endTime: 0.2", "endTime: soon");
    EXPECT_NE(m.find("system/controlDict:2"), std::string::npos) << m;
    EXPECT_NE(m.find("expected a real number, got 'soon'"), std::string::npos) << m;
}

TEST(CaseErrors, MalformedYamlNamesFileAndLine) {
    std::string m = errorOf("system/sphSchemes", "dimension: 1", "dimension: [1");
    EXPECT_NE(m.find("system/sphSchemes:"), std::string::npos) << m;
    EXPECT_NE(m.find("malformed YAML"), std::string::npos) << m;
}

TEST(CaseErrors, MissingCaseFileIsNamed) {
    CaseCopy c(tutorial("shockTube/sod"), "sod");
    fs::remove(c.dir() / "constant/materials");
    try {
        Case cs(c.dir());
        FAIL() << "no error for a missing constant/materials";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("constant/materials"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("missing case file"), std::string::npos) << e.what();
    }
}

TEST(CaseErrors, MissingInitialParticlesSayRunSphInit) {
    CaseCopy c(tutorial("shockTube/sod"), "sod");
    try {
        Case cs(c.dir());
        Simulation sim(cs);
        FAIL() << "no error without 0/particles.vtp";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("initialParticles"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("sphInit"), std::string::npos) << e.what();
    }
}

TEST(CaseErrors, MissingPluginReportsDlerror) {
    std::string m = errorOf("system/controlDict", "endTime: 0.2", "endTime: 0.2\nlibs: [libnoSuchPlugin.so]");
    EXPECT_NE(m.find("'libs'"), std::string::npos) << m;
    EXPECT_NE(m.find("libnoSuchPlugin.so"), std::string::npos) << m;
    EXPECT_NE(m.find("cannot open shared object file"), std::string::npos) << m;
}

TEST(CaseErrors, ValidCaseBuildsWithoutError) {
    EXPECT_EQ(errorOf("system/controlDict", "endTime: 0.2", "endTime: 0.1"), "");
}

// ---- Gaps filled for issue 7 (bad input, one test per failure class) ----

// The line of a YAML syntax error is the line of the file, not of the entry.
TEST(CaseErrors, MalformedYamlGivesTheLineOfTheFault) {
    std::string m = errorOf("system/controlDict", "writeInterval: 0.05", "writeInterval: [0.05");
    EXPECT_NE(m.find("system/controlDict:"), std::string::npos) << m;
    EXPECT_NE(m.find("malformed YAML"), std::string::npos) << m;
    // The unclosed '[' is on line 4; yaml-cpp reports where it notices: line 4 or the next.
    EXPECT_TRUE(m.find("controlDict:4:") != std::string::npos || m.find("controlDict:5:") != std::string::npos) << m;
}

TEST(CaseErrors, WordOutsideItsChoicesListsThem) {
    std::string m = errorOf("system/controlDict", "writeControl: runTime", "writeControl: sometimes");
    EXPECT_NE(m.find("system/controlDict:3"), std::string::npos) << m;
    EXPECT_NE(m.find("writeControl"), std::string::npos) << m;
    for (const char* valid : {"runTime", "timeStep", "none"}) EXPECT_NE(m.find(valid), std::string::npos) << m;
}

// Broken initial conditions: a .vtp cut short, one without a required array, and one whose
// particles name a material the case does not define. Each names the file and what is wrong.
std::string initialParticlesError(const std::function<void(const fs::path&)>& damage) {
    CaseCopy c(tutorial("shockTube/sod"), "sod");
    c.initialise();
    damage(c.dir() / "0/particles.vtp");
    return inputErrorOf(c, false);
}

TEST(CaseErrors, TruncatedInitialParticlesNameTheFile) {
    std::string m = initialParticlesError([](const fs::path& f) { fs::resize_file(f, fs::file_size(f) / 2); });
    EXPECT_NE(m.find("0/particles.vtp"), std::string::npos) << m;
    EXPECT_FALSE(m.empty());
}

TEST(CaseErrors, InitialParticlesWithoutMassNameTheArray) {
    std::string m = initialParticlesError([](const fs::path& f) {
        Particles p(1);
        p.addScalar(field::internalEnergy, true);
        p.resize(2);
        p.component(field::position, 0)[1] = 0.5;
        writeVtp(f, p, 0.0);
    });
    EXPECT_NE(m.find("0/particles.vtp"), std::string::npos) << m;
    EXPECT_NE(m.find("'Mass'"), std::string::npos) << m;
}

TEST(CaseErrors, InitialParticlesWithAnUnknownMaterialSayWhichExist) {
    std::string m = initialParticlesError([](const fs::path& f) {
        Particles p(1);
        p.addScalar(field::internalEnergy, true);
        p.addScalar(field::mass, true);
        p.resize(2);
        p.materials()[1] = 3;
        writeVtp(f, p, 0.0);
    });
    EXPECT_NE(m.find("0/particles.vtp"), std::string::npos) << m;
    EXPECT_NE(m.find("material 3"), std::string::npos) << m;
    EXPECT_NE(m.find("constant/materials defines 1"), std::string::npos) << m;
}

// Regression: the materials an effect names were looked up at its first evaluation, so
// sphSolve -validate (which builds the case and evaluates nothing) passed a misspelt one that the
// run then refused. Simulation::checkStartup, which the run and -validate both call, refuses each.
TEST(CaseErrors, MaterialsNamedByEffectsAreCheckedAtStartup) {
    struct Edit {
        std::string from, to, key;
    };
    const std::vector<Edit> edits = {
        {"walls: {type: walls, material: wall,", "walls: {type: walls, material: wal,", "'walls.material'"},
        {"materials: [water]}", "materials: [watr]}", "'diffusion.materials'"},
        {"viscosity: {type: artificialViscosity",
         "noSlip: {type: laminarViscosity, nu: 1.0e-6, noSlip: wal}\nviscosity: {type: artificialViscosity",
         "'noSlip.noSlip'"},
    };
    for (const Edit& e : edits) {
        CaseCopy c(tutorial("freeSurface/stillTank"), "tank");
        c.initialise(); // with the tutorial's names: sphInit does not read constant/physics
        c.replace("constant/physics", e.from, e.to);
        Case cs(c.dir());
        Simulation sim(cs); // assembled without looking the names up
        std::string m;
        try {
            sim.checkStartup();
        } catch (const InputError& error) {
            m = error.what();
        }
        EXPECT_NE(m.find("constant/physics:"), std::string::npos) << e.key << ": " << m;
        EXPECT_NE(m.find(e.key), std::string::npos) << m;
        EXPECT_NE(m.find("unknown material"), std::string::npos) << m;
        EXPECT_NE(m.find("Materials: water, wall"), std::string::npos) << m;
    }
}

} // namespace
} // namespace shizuku::testing
