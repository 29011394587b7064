// Hostile input: each reproducer of a crash, a hang or silently wrong data on input values is
// refused with a message naming the file, the line and the key, and what would be valid. Named
// after the bug each one covered.
#include "CaseFixture.hpp"

#include "../../applications/utilities/sphStudy/StudyDict.hpp"
#include "core/Dictionary.hpp"
#include "core/FieldNames.hpp"
#include "core/Threads.hpp"
#include "io/VtpReader.hpp"

#include <fmt/format.h>
#include <sys/resource.h>

#include <csignal>
#include <functional>
#include <limits>
#include <random>

namespace shizuku::testing {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The Sod case with one edit; the InputError's message ("" if none was thrown).
std::string errorOf(const std::string& file, const std::string& from, const std::string& to) {
    CaseCopy c(tutorial("shockTube/sod"), "sod");
    c.replace(file, from, to);
    return inputErrorOf(c);
}

std::string controlDictError(const std::string& extra) {
    return errorOf("system/controlDict", "progressInterval: 2", "progressInterval: 2\n" + extra);
}

// The Sod case with its initial particles changed by `edit` (after sphInit) and written at `time`.
std::string particlesError(const std::function<void(Particles&)>& edit, double time = 0.0) {
    CaseCopy c(tutorial("shockTube/sod"), "sod");
    Case cs(c.dir());
    Materials materials = Materials::fromDictionary(cs.materials());
    Particles p = generateParticles(cs.initDict(), 1, materials);
    edit(p);
    fs::create_directories(c.dir() / "0");
    writeVtp(c.dir() / "0/particles.vtp", p, time);
    return inputErrorOf(c, false);
}

// The Sod case's initial particles as sphInit writes them, with the file's text changed by `edit`;
// the InputError's message when the case starts ("" if none was thrown).
std::string damagedVtpError(const std::function<void(std::string&)>& edit) {
    CaseCopy c(tutorial("shockTube/sod"), "sod");
    c.initialise();
    std::string text = c.read("0/particles.vtp");
    edit(text);
    c.write("0/particles.vtp", text);
    return inputErrorOf(c, false);
}

// The first byte of the appended data, after its '_' (TimeValue's header is at offset 0).
std::size_t appendedStart(const std::string& text) { return text.find('_', text.find("<AppendedData")) + 1; }

std::string dictionaryError(const std::string& text) {
    try {
        Dictionary::fromString(text, "system/controlDict");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// ---- crashes ------------------------------------------------------------------------------

TEST(HostileInput, WriteIntervalHalfWithTimeStepControlWasADivisionByZero) {
    std::string m = errorOf("system/controlDict", "writeControl: runTime\nwriteInterval: 0.05",
                            "writeControl: timeStep\nwriteInterval: 0.5");
    EXPECT_TRUE(contains(m, "system/controlDict:4: 'writeInterval'")) << m;
    EXPECT_TRUE(contains(m, "whole number of steps, at least 1")) << m;
    // A whole step count is valid.
    EXPECT_EQ(errorOf("system/controlDict", "writeControl: runTime\nwriteInterval: 0.05",
                      "writeControl: timeStep\nwriteInterval: 20"),
              "");
}

TEST(HostileInput, HundredThousandThreadsInControlDictCrashedLibgomp) {
    std::string m = controlDictError("threads: 100000");
    EXPECT_TRUE(contains(m, "system/controlDict:6: 'threads'")) << m;
    EXPECT_TRUE(contains(m, fmt::format("<= {}", maxThreads))) << m;
}

TEST(HostileInput, ThreadCountsOutsideOneToTheLimitAreRefused) {
    EXPECT_NE(threadCountProblem(0), "");
    EXPECT_NE(threadCountProblem(-3), "");
    EXPECT_NE(threadCountProblem(maxThreads + 1), "");
    EXPECT_TRUE(contains(threadCountProblem(100000), fmt::format("at most {}", maxThreads)));
    EXPECT_EQ(threadCountProblem(1), "");
    EXPECT_EQ(threadCountProblem(maxThreads), "");
    EXPECT_EQ(threadCountText(1), "1 thread");
    EXPECT_EQ(threadCountText(2), "2 threads");
}

TEST(HostileInput, RunHeaderSaysOneThreadNotOneThreads) {
    CaseCopy c(tutorial("shockTube/sod"), "sod");
    c.replace("system/controlDict", "progressInterval: 2", "progressInterval: 2\nthreads: 1");
    c.initialise();
    Case cs(c.dir());
    Simulation sim(cs);
    EXPECT_TRUE(contains(sim.pipeline(), "particles, 1 thread)")) << sim.pipeline();
}

// An extra `<DataArray type="String">` among the point data crashed VTK 9.1's reader.
TEST(HostileInput, StringDataArrayInInitialParticlesCrashedVtk) {
    std::string m = damagedVtpError([](std::string& text) {
        const std::size_t at = text.find("<PointData");
        ASSERT_NE(at, std::string::npos);
        text.insert(text.find('>', at) + 1, "\n<DataArray type=\"String\" Name=\"Label\" format=\"ascii\">a b</DataArray>");
    });
    EXPECT_TRUE(contains(m, "0/particles.vtp:")) << m;
    EXPECT_TRUE(contains(m, "array 'Label' in <PointData> has type 'String'")) << m;
    EXPECT_TRUE(contains(m, "Float64")) << m;
}

TEST(HostileInput, StringArrayElementAndOddComponentsAreRefusedBeforeVtk) {
    CaseCopy c(tutorial("shockTube/sod"), "sod");
    c.initialise();
    const std::string valid = c.read("0/particles.vtp");
    auto errorWith = [&](const std::string& after, const std::string& insert) {
        std::string text = valid;
        const std::size_t at = text.find(after);
        EXPECT_NE(at, std::string::npos) << after;
        text.insert(text.find('>', at) + 1, insert);
        c.write("0/particles.vtp", text);
        try {
            readVtp(c.dir() / "0/particles.vtp", 1);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    std::string m = errorWith("<FieldData", "<Array type=\"String\" Name=\"Note\" NumberOfTuples=\"1\" format=\"ascii\">x</Array>");
    EXPECT_TRUE(contains(m, "unexpected element <Array 'Note'> in <FieldData>")) << m;
    // The writer's own string arrays (MaterialNames, FieldUnits) pass in <FieldData>, nowhere else.
    m = errorWith("<PointData", "<Array type=\"String\" Name=\"MaterialNames\" NumberOfTuples=\"1\" format=\"ascii\">x</Array>");
    EXPECT_TRUE(contains(m, "unexpected element <Array 'MaterialNames'> in <PointData>")) << m;
    m = errorWith("<PointData", "<DataArray type=\"Float64\" Name=\"Odd\" NumberOfComponents=\"0\" format=\"ascii\"></DataArray>");
    EXPECT_TRUE(contains(m, "array 'Odd' in <PointData> has NumberOfComponents '0'")) << m;
    m = errorWith("<PointData", "<DataArray type=\"Float64\" Name=\"Odd\" format=\"ascii\"");
    EXPECT_TRUE(contains(m, "malformed .vtp file")) << m;
}

// Found by vtpFuzzer: a compression header whose block size is 0xc000000000000080 made VTK's
// reader allocate that much before decompressing (a bad_alloc, or an abort under ASan).
TEST(HostileInput, HugeCompressionBlockSizeIsRefusedBeforeVtkAllocatesIt) {
    std::string m = damagedVtpError([](std::string& text) {
        const std::size_t data = appendedStart(text);
        for (int word = 1; word <= 2; ++word) { // block size, last block size
            for (int b = 0; b < 8; ++b) text[data + 8 * word + b] = static_cast<char>(b == 0 ? 0x80 : b == 7 ? 0xc0 : 0);
        }
    });
    EXPECT_TRUE(contains(m, "0/particles.vtp:4: corrupt .vtp file: array 'TimeValue': compression block size "
                            "13835058055282163840 is over 268435456 bytes"))
        << m;
}

// Found by vtpFuzzer: with one array's `format` attribute damaged (`f1rmat="appended"`) the size
// check skipped it as not appended, but VTK reads any array with an offset from the appended
// block, and a 12 TB request followed from its compression header. The check and VTK now see the
// same arrays: an offset belongs to format="appended" only.
TEST(HostileInput, DamagedFormatAttributeHidAnAppendedArrayFromTheSizeCheck) {
    std::string m = damagedVtpError([](std::string& text) {
        const std::size_t polys = text.find("<Polys>");
        ASSERT_NE(polys, std::string::npos);
        text.replace(text.find("format=\"appended\"", text.find("Name=\"offsets\"", polys)), 6, "f1rmat");
    });
    EXPECT_TRUE(contains(m, "refused .vtp file: array 'offsets' in <Polys> has an offset but format ''; an offset "
                            "belongs to format 'appended' only"))
        << m;
}

// Found by vtpFuzzer: a compression header with no blocks but a last-block size made VTK 9.1's
// reader compute the data's size as 0 - block size + last size, wrap round and read a block that
// does not exist (a null read in vtkXMLDataParser::ReadBlock).
TEST(HostileInput, CompressionHeaderWithNoBlocksButALastBlockReadANullBlock) {
    std::string m = damagedVtpError([](std::string& text) {
        const std::size_t data = appendedStart(text);
        for (int b = 0; b < 8; ++b) text[data + b] = 0; // number of blocks: 0
    });
    EXPECT_TRUE(contains(m, "0/particles.vtp:4: corrupt .vtp file: array 'TimeValue': no blocks, but a last block of 8 bytes"))
        << m;
}

// Found by vtpFuzzer: text inserted before the '_' that opens the appended data. VTK takes the
// first character after the tag and its white space to be the '_' without looking, so its offsets
// counted from elsewhere than the size check's (which looked for the '_'), and it read a
// compression header of 1.6e9 blocks (a 6.5 GB allocation). The '_' must come first now.
TEST(HostileInput, TextBeforeTheAppendedUnderscoreMovedVtksOffsets) {
    std::string m = damagedVtpError([](std::string& text) { text.insert(appendedStart(text) - 1, "NumberOfPoints=\" "); });
    EXPECT_TRUE(contains(m, "0/particles.vtp: corrupt .vtp file: the appended data do not begin with '_'")) << m;
}

// Found by vtpFuzzer: an appended FieldUnits string array whose NumberOfTuples does not match
// its data made VTK 9.1's reader read freed memory (ASan: heap-use-after-free in
// vtkXMLReader::ReadArrayValues). The reader now hands VTK the file without its string arrays
// (the writer's MaterialNames and FieldUnits, which nothing read through VTK needs): the damaged
// count is never parsed and the particles read as before.
TEST(HostileInput, DamagedStringFieldDataReadOutOfBoundsInVtk) {
    CaseCopy c(tutorial("shockTube/sod"), "sod");
    c.initialise();
    const VtpData before = readVtp(c.dir() / "0/particles.vtp", 1);
    std::string text = c.read("0/particles.vtp");
    const std::size_t units = text.find("Name=\"FieldUnits\" NumberOfTuples=\"");
    ASSERT_NE(units, std::string::npos);
    const std::size_t count = units + std::string("Name=\"FieldUnits\" NumberOfTuples=\"").size();
    text.replace(count, text.find('"', count) - count, "100000");
    c.write("0/particles.vtp", text);
    const VtpData after = readVtp(c.dir() / "0/particles.vtp", 1);
    EXPECT_EQ(after.particles.size(), before.particles.size());
    EXPECT_EQ(after.time, before.time);
    EXPECT_EQ(differingFields(after.particles, before.particles), "");
}

// checkParticles kept pointers into the temporary list of field names: the report of a
// non-finite value printed std::bad_alloc (or garbage) instead of naming the field. A zero mass
// (refused in the initial particles, so set here after the start) and a NaN internal energy
// must each give the instability report: step, time, particle id, the field and its values.
TEST(HostileInput, WatchdogReportNamedAFreedFieldName) {
    struct Damage {
        const char* field;
        double value;
        const char* reported; // the field the report names
    };
    for (const Damage& d : {Damage{field::internalEnergy, std::numeric_limits<double>::quiet_NaN(), "InternalEnergy"},
                            Damage{field::mass, 0.0, nullptr}}) {
        CaseCopy c(tutorial("shockTube/sod"), "sod");
        c.initialise();
        Case cs(c.dir());
        Simulation sim(cs);
        sim.initialise();
        const std::size_t bad = sim.particles().size() / 2;
        const std::int64_t id = sim.particles().ids()[bad];
        sim.particles().scalar(d.field)[bad] = d.value;
        try {
            for (int step = 0; step < 3; ++step) sim.step(1.0);
            ADD_FAILURE() << d.field << " = " << d.value << " was not reported";
        } catch (const RunError& e) {
            const std::string m = e.what();
            EXPECT_TRUE(contains(m, "run became unstable at step ")) << m;
            EXPECT_TRUE(contains(m, ", t = ")) << m;
            if (d.reported) {
                EXPECT_TRUE(contains(m, fmt::format("a non-finite value (NaN or Inf) in {}", d.reported))) << m;
            }
            EXPECT_TRUE(contains(m, fmt::format("particle id {} ", id))) << m;
            EXPECT_TRUE(contains(m, "\n    Mass = ")) << m; // the particle's fields are listed
        }
    }
}

// ---- hangs and endless runs ---------------------------------------------------------------

TEST(HostileInput, TinyCheckpointIntervalSpunForever) {
    std::string m = controlDictError("checkpointInterval: 1e-20");
    EXPECT_TRUE(contains(m, "system/controlDict:6: 'checkpointInterval'")) << m;
    EXPECT_TRUE(contains(m, "at most 100000 are allowed: use 0 (none) or at least 2e-06")) << m;
}

TEST(HostileInput, TinyWriteIntervalWroteAFileEveryStep) {
    std::string m = errorOf("system/controlDict", "writeInterval: 0.05", "writeInterval: 1e-20");
    EXPECT_TRUE(contains(m, "system/controlDict:4: 'writeInterval'")) << m;
    EXPECT_TRUE(contains(m, "at least 2e-06")) << m;
}

TEST(HostileInput, InfiniteEndTimeRanForever) {
    std::string m = errorOf("system/controlDict", "endTime: 0.2", "endTime: .inf");
    EXPECT_TRUE(contains(m, "system/controlDict:2: 'endTime': expected a finite real number, got '.inf'")) << m;
}

TEST(HostileInput, InfiniteGammaPassedTheRangeCheck) {
    std::string m = errorOf("constant/materials", "gamma: 1.4", "gamma: .inf");
    EXPECT_TRUE(contains(m, "constant/materials:2: 'gas.eos.gamma': expected a finite real number, got '.inf' (infinite)"))
        << m;
    m = errorOf("constant/materials", "gamma: 1.4", "gamma: .nan");
    EXPECT_TRUE(contains(m, "'gas.eos.gamma': expected a finite real number, got '.nan' (not a number)")) << m;
    // Read outside Params alike: sphInit's particle spacing.
    m = errorOf("system/initDict", "particleMass: 5.5555555555555556e-4", "particleMass: .inf");
    EXPECT_TRUE(contains(m, "system/initDict:6: 'regions[0].particleMass': expected a finite real number, got '.inf'")) << m;
}

TEST(HostileInput, TinyCflRanWithAnEtaNeverReached) {
    std::string m = errorOf("system/sphSchemes", "cfl: 0.3", "cfl: 1e-300");
    EXPECT_TRUE(contains(m, "system/sphSchemes:7: 'integrator.cfl'")) << m;
    EXPECT_TRUE(contains(m, ">= 0.001 and <= 1")) << m;
    m = errorOf("system/sphSchemes", "cfl: 0.3", "cfl: 0.3, maxDeltaT: 1e-300");
    EXPECT_TRUE(contains(m, "'integrator.maxDeltaT'")) << m;
    EXPECT_TRUE(contains(m, "use 0 (no cap) or at least 2e-10")) << m;
}

// Nine levels of nine aliases each: 9^9 nodes for anyone who walks the parsed file.
std::string aliasBomb(bool maps) {
    std::string text = "l0: &l0 x\n";
    for (int level = 1; level <= 9; ++level) {
        std::string items;
        for (int k = 0; k < 9; ++k) {
            items += maps ? fmt::format("{}k{}: *l{}", k ? ", " : "", k, level - 1)
                          : fmt::format("{}*l{}", k ? ", " : "", level - 1);
        }
        text += fmt::format("l{}: &l{} {}{}{}\n", level, level, maps ? "{" : "[", items, maps ? "}" : "]");
    }
    return text;
}

TEST(HostileInput, YamlAliasBombTookExponentialTime) {
    for (bool maps : {false, true}) {
        std::string m = dictionaryError(aliasBomb(maps));
        EXPECT_TRUE(contains(m, "system/controlDict:")) << m;
        EXPECT_TRUE(contains(m, "more than 100000 entries once aliases (*name) are expanded")) << m;
    }
    // In a case, `libs: *l9` alike.
    std::string m = controlDictError(aliasBomb(false) + "libs: *l9\n");
    EXPECT_TRUE(contains(m, "aliases")) << m;
    // Few nodes but long text: twenty aliases of a 100 kB value are 2 MB once expanded.
    std::string wide = "a: &a " + std::string(100000, 'x') + "\nb: [*a";
    for (int k = 1; k < 20; ++k) wide += ", *a";
    m = dictionaryError(wide + "]\n");
    EXPECT_TRUE(contains(m, "system/controlDict:1: 'b[")) << m; // an alias has the line of its anchor
    EXPECT_TRUE(contains(m, "more than 1048576 bytes of keys and values once aliases (*name) are expanded")) << m;
    // Aliases within the budget still work.
    Dictionary d = Dictionary::fromString("a: &x 3\nb: *x\n", "f");
    EXPECT_EQ(d.get<double>("b"), 3);
}

TEST(HostileInput, DeepYamlNestingIsRefused) {
    std::string text = "a: " + std::string(200, '[') + std::string(200, ']') + "\n";
    std::string m = dictionaryError(text);
    EXPECT_TRUE(contains(m, "system/controlDict:1")) << m;
    EXPECT_TRUE(contains(m, "levels deep")) << m;
}

TEST(HostileInput, SecondYamlDocumentWasIgnored) {
    std::string m = controlDictError("---\nendTime: 5\n");
    EXPECT_TRUE(contains(m, "system/controlDict:6")) << m; // the line of its '---'
    // yaml-cpp's LoadAll never returned on this input (documents that do not advance the parser).
    EXPECT_TRUE(contains(dictionaryError(",]!j"), "system/controlDict:1: a second YAML document")) << dictionaryError(",]!j");
    EXPECT_TRUE(contains(m, "a second YAML document")) << m;
}

TEST(HostileInput, ComplexKeyWasIgnored) {
    std::string m = controlDictError("? [endTime, writeInterval]\n: 1\n");
    EXPECT_TRUE(contains(m, "system/controlDict:6")) << m;
    EXPECT_TRUE(contains(m, "a key must be a plain word, not a list or a dictionary")) << m;
}

// A 10 MB value was echoed into a 10 MB message. Files over 1 MiB are refused before they are
// parsed (yaml-cpp takes seconds over 10 MB); a long value within that is shortened when echoed.
TEST(HostileInput, TenMegabyteValueWasEchoedIntoTheMessage) {
    std::string m = errorOf("system/controlDict", "endTime: 0.2", "endTime: " + std::string(10 << 20, 'x'));
    EXPECT_TRUE(contains(m, "system/controlDict: 10485")) << m.substr(0, 300);
    EXPECT_TRUE(contains(m, "bytes: a dictionary file may hold at most 1048576 (1 MiB)")) << m.substr(0, 300);
    const std::string huge(500000, 'x');
    m = errorOf("system/controlDict", "endTime: 0.2", "endTime: " + huge);
    EXPECT_TRUE(contains(m, "system/controlDict:2: 'endTime': expected a real number, got 'xxx")) << m.substr(0, 300);
    EXPECT_TRUE(contains(m, fmt::format("({} characters in all)", huge.size()))) << m.substr(0, 300);
    EXPECT_LE(m.size(), InputError::maxMessageLength);
    m = errorOf("system/sphSchemes", "cubicSpline", huge);
    EXPECT_TRUE(contains(m, "unknown kernel type 'xxx")) << m.substr(0, 300);
    EXPECT_LE(m.size(), InputError::maxMessageLength);
}

// ---- silently wrong data ------------------------------------------------------------------

TEST(HostileInput, InfiniteDomainRanNonPeriodic) {
    std::string m = errorOf("system/sphSchemes", "min: [-1], max: [1]", "min: [-.inf], max: [1]");
    EXPECT_TRUE(contains(m, "system/sphSchemes:8: 'domain.min': expected a finite real number, got '-.inf'")) << m;
    m = errorOf("system/sphSchemes", "min: [-1], max: [1]", "min: [-1.7e308], max: [1.7e308]");
    EXPECT_TRUE(contains(m, "'domain.max'")) << m;
    EXPECT_TRUE(contains(m, "overflows")) << m;
}

TEST(HostileInput, PeriodicListOfTheWrongLengthIsRefused) {
    std::string m = errorOf("system/sphSchemes", "periodic: [true]", "periodic: [true, true]");
    EXPECT_TRUE(contains(m, "system/sphSchemes:8: 'domain.periodic'")) << m;
    EXPECT_TRUE(contains(m, "expected 1 entries (one per dimension), got 2")) << m;
}

TEST(HostileInput, InitialTimeAfterEndTimeRanNoStepAndExitedZero) {
    std::string m = particlesError([](Particles&) {}, 1.0);
    EXPECT_TRUE(contains(m, "0/particles.vtp: 'TimeValue'")) << m;
    EXPECT_TRUE(contains(m, "t = 1, after endTime 0.2")) << m;
    EXPECT_EQ(particlesError([](Particles&) {}, 0.1), ""); // before endTime: a continued run
}

TEST(HostileInput, BadInitialParticleValuesEndedInMisleadingMessages) {
    auto at = [](const char* name, std::size_t i, double v) {
        return [=](Particles& p) { p.field(name).data[0][i] = v; };
    };
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    struct Expect {
        std::function<void(Particles&)> edit;
        const char* text;
    };
    for (const Expect& e : {Expect{at(field::position, 5, nan), "'Position': particle id 5 (index 5): Position[0] = nan"},
                            Expect{at(field::mass, 7, inf), "'Mass': particle id 7 (index 7): Mass = inf is not a finite number"},
                            Expect{at(field::mass, 3, 0.0), "'Mass': particle id 3 (index 3): Mass = 0: every particle needs a positive mass"},
                            Expect{at(field::mass, 4, -1.0), "'Mass': particle id 4 (index 4): Mass = -1"},
                            Expect{at(field::internalEnergy, 2, -1.0), "'InternalEnergy': particle id 2 (index 2)"},
                            Expect{[](Particles& p) { p.resize(0); }, "0/particles.vtp: holds no particles"}}) {
        std::string m = particlesError(e.edit);
        EXPECT_TRUE(contains(m, "0/particles.vtp")) << m;
        EXPECT_TRUE(contains(m, e.text)) << m << "\nexpected: " << e.text;
    }
}

// A full disk gave a VTK pipeline dump without the reason. A file-size limit (RLIMIT_FSIZE, 64 KiB)
// stands for the full disk: writes past it fail as they do on a full device. (A link to
// /dev/full planted at the temporary's name no longer works: the writer's temporary is created
// O_EXCL | O_NOFOLLOW after removing whatever was there.)
class FileSizeLimit {
public:
    explicit FileSizeLimit(rlim_t bytes) {
        getrlimit(RLIMIT_FSIZE, &old_);
        previous_ = std::signal(SIGXFSZ, SIG_IGN); // the write fails with EFBIG instead of a signal
        rlimit limit = old_;
        limit.rlim_cur = bytes;
        setrlimit(RLIMIT_FSIZE, &limit);
    }
    ~FileSizeLimit() {
        setrlimit(RLIMIT_FSIZE, &old_);
        std::signal(SIGXFSZ, previous_);
    }

private:
    rlimit old_{};
    void (*previous_)(int) = nullptr;
};

TEST(HostileInput, FullDiskGaveAPipelineDumpWithoutTheReason) {
    CaseCopy c(tutorial("shockTube/sod"), "sod");
    const fs::path file = c.dir() / "out.vtp";
    Particles p(1);
    p.addScalar(field::mass, true);
    p.resize(100000); // random values (zlib cannot shrink them) fill more than the stream's buffer
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> uniform(0, 1);
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.scalar(field::mass)[i] = uniform(random);
        p.component(field::position, 0)[i] = uniform(random);
    }
    try {
        const FileSizeLimit full(64 * 1024);
        writeVtp(file, p, 0.0);
        FAIL() << "writing to a full disk succeeded";
    } catch (const std::runtime_error& e) {
        const std::string m = e.what();
        // The reason as the system gives it: EFBIG here, ENOSPC ("No space left on device") on a
        // full device; no pipeline trace.
        EXPECT_TRUE(contains(m, "cannot write '" + file.string() + "': File too large")) << m;
        EXPECT_FALSE(contains(m, "vtkInformation")) << m;
        EXPECT_LT(m.size(), 300u) << m;
    }
}

// ---- sphStudy's studyDict -----------------------------------------------------------------

std::string studyError(const std::string& text) {
    try {
        readStudyDict(Dictionary::fromString(text, "system/studyDict"));
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(HostileInput, StudyThreadsAndParallelAreBounded) {
    const std::string axes = "axes:\n  - name: k\n    values:\n      - {label: a, set: {\"system/sphSchemes:kernel.type\": cubicSpline}}\n";
    const std::string head = "case: c\nerror: {field: Density}\n";
    EXPECT_EQ(studyError(head + "threads: 1\nparallel: 2\n" + axes), "");
    std::string m = studyError(head + "threads: 100000\n" + axes);
    EXPECT_TRUE(contains(m, "system/studyDict:3: 'threads'")) << m;
    EXPECT_TRUE(contains(m, fmt::format("at most {}", maxThreads))) << m;
    m = studyError(head + "threads: 1\nparallel: 0\n" + axes);
    EXPECT_TRUE(contains(m, "system/studyDict:4: 'parallel'")) << m;
    m = studyError(head + aliasBomb(false) + axes);
    EXPECT_TRUE(contains(m, "aliases")) << m;
}

} // namespace
} // namespace shizuku::testing
