// Checkpoints and restart (doc/architecture.md, "Output and restart"; libraries/simulation/README.md):
// a run of 2N steps equals N steps + restart + N steps bit for bit; damaged checkpoints are
// refused with the file and the reason; the state does not depend on the number of threads; a
// run killed at any moment leaves a readable series and a usable checkpoint.
#include "CaseFixture.hpp"

#include "core/FieldNames.hpp"
#include "io/AtomicFile.hpp"
#include "io/PvdSeries.hpp"
#include "io/VtpReader.hpp"
#include "simulation/Checkpoint.hpp"

#include <fcntl.h>
#include <omp.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <cstring>
#include <memory>
#include <set>
#include <thread>


namespace shizuku::testing {
namespace {

// A case and its Simulation (which refers to the Case).
struct CaseRun {
    std::unique_ptr<Case> cs;
    std::unique_ptr<Simulation> sim;
};

CaseRun openCase(const fs::path& dir) {
    CaseRun r;
    r.cs = std::make_unique<Case>(dir);
    r.sim = std::make_unique<Simulation>(*r.cs);
    return r;
}

CaseRun runCase(const fs::path& dir) {
    CaseRun r = openCase(dir);
    r.sim->run();
    return r;
}

// Simulation sets the process's OpenMP thread count from controlDict; put it back afterwards.
struct ThreadGuard {
    int n = omp_get_max_threads();
    ~ThreadGuard() { omp_set_num_threads(n); }
};

std::string readBytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeBytes(const fs::path& file, const std::string& bytes) {
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

// The Sod tutorial at `perUnit` particles per unit length on the dense side (the tutorial has
// 1800; 450 gives about 500 particles).
void sod(CaseCopy& c, double perUnit = 450) {
    c.replace("system/initDict", "5.5555555555555556e-4", fmt::format("{:.17g}", 1.0 / perUnit));
}

std::string control(long maxSteps, bool restart, const std::string& extra = "",
                    const std::string& write = "writeControl: runTime\nwriteInterval: 0.01\n") {
    return fmt::format("endTime: 0.2\n{}progressInterval: 1000\nmaxSteps: {}\n{}{}", write, maxSteps,
                       restart ? "startFrom: latestTime\n" : "", extra);
}

// A 2D periodic shear layer (Kelvin-Helmholtz-like): a band moving at +0.5 in a flow at -0.5,
// with a transverse perturbation; 32 x 32 particles.
void shearLayer(CaseCopy& c, const std::string& formulation = "standardSPH") {
    c.write("system/sphSchemes", fmt::format("dimension: 2\n"
                                             "formulation: {{type: {}}}\n"
                                             "kernel: {{type: cubicSpline}}\n"
                                             "smoothingLength: {{eta: 1.2}}\n"
                                             "integrator: {{type: leapfrog, cfl: 0.3}}\n"
                                             "domain: {{min: [0, 0], max: [1, 1], periodic: [true, true]}}\n",
                                             formulation));
    c.write("system/initDict", "regions:\n"
                               "  - name: layer\n"
                               "    shape: {type: box, min: [0, 0], max: [1, 1]}\n"
                               "    spacing: 0.03125\n"
                               "    material: gas\n"
                               "    fields:\n"
                               "      Density: 1\n"
                               "      Pressure: 2.5\n"
                               "      Velocity: [\"abs(y - 0.5) < 0.25 ? 0.5 : -0.5\", \"0.05*sin(4*pi*x)\"]\n");
}

// Ids, materials, every component of every field of every real particle, in storage order (the
// order is part of the state: the next step's cell sort is stable), the step count and the time.
void expectIdentical(const Simulation& a, const Simulation& b) {
    EXPECT_EQ(a.steps(), b.steps());
    const double ta = a.time(), tb = b.time();
    EXPECT_EQ(std::memcmp(&ta, &tb, sizeof ta), 0) << fmt::format("time {:.17g} vs {:.17g}", ta, tb);
    const Particles& p = a.particles();
    const Particles& q = b.particles();
    ASSERT_EQ(p.size(), q.size());
    ASSERT_EQ(p.fieldNames(), q.fieldNames());
    const std::size_t n = p.size();
    EXPECT_TRUE(std::equal(p.ids().begin(), p.ids().begin() + n, q.ids().begin())) << "particle order differs";
    EXPECT_TRUE(std::equal(p.materials().begin(), p.materials().begin() + n, q.materials().begin()));
    const std::string differing = differingFields(p, q);
    EXPECT_TRUE(differing.empty()) << "fields differ:" << differing;
}

// The case's .pvd: strictly increasing times, no file listed twice, every listed file exists and
// reads back with the listed time. Returns the times.
std::vector<double> checkSeries(const fs::path& caseDir, int dim) {
    PvdSeries series(caseDir / "VTK", caseDir.filename().string());
    const auto& e = series.entries();
    EXPECT_FALSE(e.empty());
    std::set<std::string> files;
    std::vector<double> times;
    for (std::size_t i = 0; i < e.size(); ++i) {
        if (i > 0) {
            EXPECT_LT(e[i - 1].time, e[i].time) << "entries " << i - 1 << " and " << i;
        }
        EXPECT_TRUE(files.insert(e[i].file).second) << e[i].file << " listed twice";
        const fs::path f = caseDir / "VTK" / e[i].file;
        EXPECT_TRUE(fs::exists(f)) << f;
        if (fs::exists(f)) {
            EXPECT_EQ(readVtp(f, dim).time, e[i].time) << f;
        }
        times.push_back(e[i].time);
    }
    return times;
}

std::size_t temporaries(const fs::path& dir) {
    std::size_t n = 0;
    std::error_code ec;
    for (const auto& f : fs::directory_iterator(dir, ec)) n += f.path().extension() == ".tmp";
    return n;
}

// ---- Bit-for-bit restart ----

TEST(Restart, SodContinuesBitForBitAndTheSeriesDropsTheOutputOfAKilledLeg) {
    ThreadGuard threads;
    const long N = 100;
    CaseCopy whole(tutorial("shockTube/sod"), "sod");
    sod(whole);
    // The uninterrupted run checkpoints at step N too, so that it rebuilds its neighbour list
    // there as the continued run does (see ShearLayer2DContinuesBitForBit): the rows' skin
    // candidates add exact zeros, but where they sit decides which vector lane sums each pair.
    whole.write("system/controlDict", control(2 * N, false, fmt::format("checkpointEverySteps: {}\n", N)));
    whole.initialise();
    CaseRun a = runCase(whole.dir());
    ASSERT_EQ(a.sim->steps(), static_cast<std::uint64_t>(2 * N));

    CaseCopy parts(tutorial("shockTube/sod"), "sod");
    sod(parts);
    parts.write("system/controlDict", control(N, false));
    parts.initialise();
    double tN = 0;
    {
        CaseRun b = runCase(parts.dir());
        ASSERT_EQ(b.sim->steps(), static_cast<std::uint64_t>(N));
        tN = b.sim->time();
    }
    const fs::path checkpoint = checkpointPath(parts.dir());
    ASSERT_TRUE(fs::exists(checkpoint));
    const std::string atN = readBytes(checkpoint);
    // A leg past the checkpoint that dies before its next checkpoint: its output after tN is
    // superseded when the run continues from tN.
    parts.write("system/controlDict", control(N + N / 2, true));
    {
        CaseRun b = runCase(parts.dir());
        ASSERT_EQ(b.sim->steps(), static_cast<std::uint64_t>(N + N / 2));
    }
    writeBytes(checkpoint, atN);
    parts.write("system/controlDict", control(2 * N, true));
    CaseRun b = runCase(parts.dir());
    expectIdentical(*a.sim, *b.sim);
    EXPECT_EQ(stateHash(a.sim->particles()), stateHash(b.sim->particles()));

    // The restarted series: the uninterrupted run's times plus the end of the first leg, the
    // output indices continuing (sod_0, sod_1, ... in order).
    std::vector<double> expected = checkSeries(whole.dir(), 1);
    if (std::find(expected.begin(), expected.end(), tN) == expected.end()) expected.push_back(tN);
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(checkSeries(parts.dir(), 1), expected);
    PvdSeries series(parts.dir() / "VTK", "sod");
    for (std::size_t i = 0; i < series.entries().size(); ++i) {
        EXPECT_EQ(series.entries()[i].file, fmt::format("sod_{}.vtp", i));
    }
}

TEST(Restart, ShearLayer2DContinuesBitForBit) {
    ThreadGuard threads;
    const long N = 15;
    const std::string none = "writeControl: none\n";
    CaseCopy whole(tutorial("shockTube/sod"), "shear");
    shearLayer(whole);
    // The uninterrupted run writes its checkpoint at step N too (and so rebuilds its neighbour list
    // there, as a run continued from it does): the list's margin follows the motion during the
    // previous list (neighbours/NeighbourSettings.hpp, reuseSteps), which a continued run starts afresh.
    whole.write("system/controlDict", control(2 * N, false, fmt::format("checkpointEverySteps: {}\n", N), none));
    whole.initialise();
    CaseRun a = runCase(whole.dir());
    ASSERT_EQ(a.sim->steps(), static_cast<std::uint64_t>(2 * N));
    ASSERT_EQ(a.sim->particles().size(), 1024u);

    CaseCopy parts(tutorial("shockTube/sod"), "shear");
    shearLayer(parts);
    parts.write("system/controlDict", control(N, false, "", none));
    parts.initialise();
    runCase(parts.dir());
    parts.write("system/controlDict", control(2 * N, true, "", none));
    CaseRun b = runCase(parts.dir());
    expectIdentical(*a.sim, *b.sim);
}

// Every formulation and integrator keeps all it needs in the particles (or re-derives it).
class RestartModels : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(RestartModels, SodContinuesBitForBit) {
    ThreadGuard threads;
    const auto [formulation, integrator] = GetParam();
    const long N = 25;
    // The uninterrupted run writes its checkpoint at step N too (and so rebuilds its neighbour list
    // there, as a run continued from it does): the list's margin follows the motion during the
    // previous list (neighbours/NeighbourSettings.hpp, reuseSteps), which a continued run starts afresh.
    auto setUp = [&](CaseCopy& c, long steps, bool restart) {
        c.write("system/controlDict", control(steps, restart, steps == 2 * N && !restart
                                                                  ? fmt::format("checkpointEverySteps: {}\n", N)
                                                                  : "",
                                              "writeControl: none\n"));
    };
    CaseCopy whole(tutorial("shockTube/sod"), "sod"), parts(tutorial("shockTube/sod"), "sod");
    for (CaseCopy* c : {&whole, &parts}) {
        sod(*c, 200);
        c->replace("system/sphSchemes", "standardSPH", formulation);
        c->replace("system/sphSchemes", "leapfrog", integrator);
        c->initialise();
    }
    setUp(whole, 2 * N, false);
    CaseRun a = runCase(whole.dir());
    setUp(parts, N, false);
    runCase(parts.dir());
    setUp(parts, 2 * N, true);
    CaseRun b = runCase(parts.dir());
    expectIdentical(*a.sim, *b.sim);
}

TEST_P(RestartModels, SodStateIsIdenticalWithOneAndTwoThreads) {
    ThreadGuard threads;
    const auto [formulation, integrator] = GetParam();
    CaseCopy c(tutorial("shockTube/sod"), "sod");
    sod(c, 200);
    c.replace("system/sphSchemes", "standardSPH", formulation);
    c.replace("system/sphSchemes", "leapfrog", integrator);
    c.initialise();
    std::uint64_t hash[2];
    for (int t : {1, 2}) {
        c.write("system/controlDict",
                control(50, false, fmt::format("threads: {}\n", t), "writeControl: none\n"));
        CaseRun r = runCase(c.dir());
        EXPECT_EQ(r.sim->steps(), 50u);
        hash[t - 1] = stateHash(r.sim->particles());
    }
    EXPECT_EQ(hash[0], hash[1]) << "the state after 50 steps depends on the thread count";
}

INSTANTIATE_TEST_SUITE_P(Models, RestartModels,
                         ::testing::Values(std::make_pair("standardSPH", "rk2"), std::make_pair("disph", "leapfrog"),
                                           std::make_pair("ydisph", "leapfrog"), std::make_pair("volume", "leapfrog")),
                         [](const auto& info) { return std::string(info.param.first) + "_" + info.param.second; });

// ---- Damaged checkpoints ----

// What constructing the case (startFrom: latestTime) throws as InputError, "" if nothing.
std::string refusal(const fs::path& dir) {
    try {
        CaseRun r = openCase(dir);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Restart, DamagedCheckpointsAreRefusedNamingTheFileAndTheReason) {
    ThreadGuard threads;
    CaseCopy c(tutorial("shockTube/sod"), "sod");
    sod(c, 200);
    c.write("system/controlDict", control(5, false, "", "writeControl: none\n"));
    c.initialise();
    CaseRun first = runCase(c.dir());
    const Particles& p = first.sim->particles();
    const fs::path file = checkpointPath(c.dir());
    const std::string good = readBytes(file);
    c.write("system/controlDict", control(10, true, "", "writeControl: none\n"));
    {
        CaseRun r = openCase(c.dir());
        EXPECT_EQ(r.sim->steps(), 5u) << "the intact checkpoint is refused";
    }

    auto patched = [&](std::size_t at, const std::string& bytes) {
        std::string s = good;
        s.replace(at, bytes.size(), bytes);
        return s;
    };
    std::string flipped = good;
    flipped[good.size() / 2] ^= 0x10;
    std::string badChecksum = good;
    badChecksum.back() ^= 0x01;
    const std::vector<std::tuple<const char*, std::string, const char*>> damage = {
        {"empty file", "", "short file"},
        {"half a file", good.substr(0, good.size() / 2), "truncated"},
        {"last byte missing", good.substr(0, good.size() - 1), "truncated"},
        {"inside the header", good.substr(0, 40), "truncated"},
        {"flipped payload bit", flipped, "checksum mismatch"},
        {"flipped checksum bit", badChecksum, "checksum mismatch"},
        {"bad magic", patched(0, "X"), "bad magic"},
        {"future version", patched(8, std::string("\x63\0\0\0", 4)), "version 99"},
        {"huge particle count", patched(22, "\x7f"), "corrupt header"},
        {"trailing bytes", good + "garbage", "trailing data"},
    };
    for (const auto& [what, bytes, reason] : damage) {
        writeBytes(file, bytes);
        std::string m = refusal(c.dir());
        EXPECT_NE(m.find("checkpoint/latest.chk"), std::string::npos) << what << ": " << m;
        EXPECT_NE(m.find(reason), std::string::npos) << what << ": " << m;
        // The reader leaves the particles alone when it refuses.
        Particles q = p;
        EXPECT_THROW(readCheckpoint(file, q, 1), InputError) << what;
        EXPECT_EQ(stateHash(q), stateHash(p)) << what;
    }

    // Intact files that belong to another case.
    auto refused = [&](const Particles& other, const char* what, std::vector<std::string> reasons) {
        CheckpointState s;
        s.time = 0.01;
        writeCheckpoint(file, other, s);
        std::string m = refusal(c.dir());
        EXPECT_NE(m.find("checkpoint/latest.chk"), std::string::npos) << what << ": " << m;
        for (const auto& r : reasons) EXPECT_NE(m.find(r), std::string::npos) << what << ": " << m;
    };
    auto like = [&](int dim, const std::string& skip) {
        Particles q(dim);
        for (const auto& name : p.fieldNames()) {
            if (name == skip) continue;
            if (p.field(name).vector) q.addVector(name); else q.addScalar(name);
        }
        q.resize(p.size());
        return q;
    };
    refused(like(2, ""), "2D particles", {"2-dimensional", "1-dimensional"});
    refused(like(1, "LeapfrogHalfVelocity"), "a missing field", {"missing LeapfrogHalfVelocity"});
    Particles extra = p;
    extra.addScalar("Extra");
    refused(extra, "an extra field", {"not used by this case Extra"});
    Particles badMaterial = p;
    badMaterial.materials()[3] = 7;
    refused(badMaterial, "an unknown material", {"material 7", "defines 1"});

    // And the intact one is still accepted after all that.
    writeBytes(file, good);
    EXPECT_EQ(refusal(c.dir()), "");
}

TEST(Restart, StateHashSeesEveryBitAndNotTheStorageOrder) {
    Particles p(1);
    p.addScalar("A");
    p.resize(3);
    for (std::size_t i = 0; i < 3; ++i) {
        p.ids()[i] = static_cast<std::int64_t>(10 - i);
        p.scalar("A")[i] = 0.1 * i;
    }
    Particles q = p;
    q.permute({2, 0, 1});
    EXPECT_EQ(stateHash(p), stateHash(q));
    Particles r = p;
    r.scalar("A")[1] = std::nextafter(r.scalar("A")[1], 1.0);
    EXPECT_NE(stateHash(p), stateHash(r));
}

// ---- Determinism across thread counts ----

std::pair<std::uint64_t, double> finalState(CaseCopy& c, int threads, long steps) {
    c.write("system/controlDict", control(steps, false, fmt::format("threads: {}\n", threads), "writeControl: none\n"));
    CaseRun r = openCase(c.dir());
    EXPECT_EQ(omp_get_max_threads(), threads);
    r.sim->run();
    EXPECT_EQ(r.sim->steps(), static_cast<std::uint64_t>(steps));
    return {stateHash(r.sim->particles()), r.sim->time()};
}

TEST(Determinism, SodStateIsIdenticalWithOneAndTwoThreads) {
    ThreadGuard threads;
    CaseCopy c(tutorial("shockTube/sod"), "sod");
    sod(c);
    c.initialise();
    auto one = finalState(c, 1, 200);
    auto two = finalState(c, 2, 200);
    EXPECT_EQ(one.first, two.first) << "the state after 200 steps depends on the thread count";
    EXPECT_EQ(one.second, two.second);
}

TEST(Determinism, ShearLayer2DStateIsIdenticalWithOneAndThreeThreads) {
    ThreadGuard threads;
    CaseCopy c(tutorial("shockTube/sod"), "shear");
    shearLayer(c);
    c.initialise();
    auto one = finalState(c, 1, 20);
    auto three = finalState(c, 3, 20);
    EXPECT_EQ(one.first, three.first) << "the state after 20 steps depends on the thread count";
    EXPECT_EQ(one.second, three.second);
}

// ---- Runs killed mid-write ----

TEST(Restart, TemporariesOfAKilledWriteAreIgnoredAndCleanedUp) {
    ThreadGuard threads;
    CaseCopy c(tutorial("shockTube/sod"), "sod");
    sod(c, 200);
    const std::string often = "writeControl: runTime\nwriteInterval: 0.002\n";
    c.write("system/controlDict", control(20, false, "", often));
    c.initialise();
    runCase(c.dir());
    const fs::path vtk = c.dir() / "VTK", checkpoint = checkpointPath(c.dir());
    const std::vector<double> before = checkSeries(c.dir(), 1);
    // Killed while writing the next .vtp, the .pvd and the checkpoint: half-written .tmp files.
    const std::string pvd = readBytes(vtk / "sod.pvd"), chk = readBytes(checkpoint);
    writeBytes(vtk / "sod_99.vtp.tmp", "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=");
    writeBytes(vtk / "sod.pvd.tmp", pvd.substr(0, pvd.size() / 2));
    writeBytes(io::temporaryPath(checkpoint), chk.substr(0, chk.size() / 3));

    // Readers only see the committed files.
    EXPECT_EQ(checkSeries(c.dir(), 1), before);
    c.write("system/controlDict", control(40, true, "", often));
    {
        CaseRun r = openCase(c.dir());
        EXPECT_EQ(r.sim->steps(), 20u);
        r.sim->run();
        EXPECT_EQ(r.sim->steps(), 40u);
    }
    // The next run removed them and left a consistent series and checkpoint.
    EXPECT_EQ(temporaries(vtk), 0u);
    EXPECT_EQ(temporaries(checkpoint.parent_path()), 0u);
    std::vector<double> after = checkSeries(c.dir(), 1);
    ASSERT_GT(after.size(), before.size());
    EXPECT_TRUE(std::equal(before.begin(), before.end(), after.begin()));
    CaseRun again = openCase(c.dir());
    EXPECT_EQ(again.sim->steps(), 40u);
}

TEST(Restart, ARunKilledBeforeItsFirstCheckpointStartsOver) {
    ThreadGuard threads;
    CaseCopy c(tutorial("shockTube/sod"), "sod");
    sod(c, 200);
    c.initialise();
    // Only the half-written temporary of the first checkpoint exists.
    writeBytes(io::temporaryPath(checkpointPath(c.dir())), "SHZKCKPT\x01");
    c.write("system/controlDict", control(5, true, "", "writeControl: none\n"));
    CaseRun r = openCase(c.dir());
    EXPECT_EQ(r.sim->steps(), 0u);
    EXPECT_EQ(r.sim->time(), 0.0);
    r.sim->run();
    EXPECT_EQ(r.sim->steps(), 5u);
    EXPECT_EQ(temporaries(checkpointPath(c.dir()).parent_path()), 0u);
}

// The real thing: sphSolve killed (SIGKILL) at a random moment after its first checkpoint,
// possibly in the middle of writing one. What it leaves is readable, and the run continued from
// it equals the uninterrupted run bit for bit.
TEST(Restart, SolverKilledAtARandomMomentContinuesBitForBit) {
    const fs::path solver = fs::path(SHIZUKU_BINARY_DIR) / "bin" / "sphSolve";
    if (!fs::exists(solver)) GTEST_SKIP() << solver << " is not built";
    ThreadGuard threads;
    const std::string write = "writeControl: runTime\nwriteInterval: 0.004\n";
    const std::string extra = "checkpointInterval: 0.003\nthreads: 2\n";
    CaseCopy killed(tutorial("shockTube/sod"), "sod");
    sod(killed, 900);
    killed.write("system/controlDict", control(0, false, extra, write));
    killed.initialise();

    const fs::path checkpoint = checkpointPath(killed.dir());
    const std::string log = (killed.dir() / "log.sphSolve").string();
    const pid_t pid = spawnSolver(solver, killed.dir());
    ASSERT_NE(pid, 0);
    const auto start = std::chrono::steady_clock::now();
    while (!fs::exists(checkpoint) && std::chrono::steady_clock::now() - start < std::chrono::seconds(120)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    std::random_device rd;
    const int delay = static_cast<int>(rd() % 400);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(fs::exists(checkpoint)) << readBytes(log);
    EXPECT_TRUE(WIFSIGNALED(status)) << "sphSolve finished before it was killed " << delay
                                     << " ms after its first checkpoint; the test is weaker\n"
                                     << readBytes(log);

    checkSeries(killed.dir(), 1);
    std::uint64_t at = 0;
    {
        killed.write("system/controlDict", control(0, true, extra, write));
        CaseRun r = openCase(killed.dir());
        at = r.sim->steps();
    }
    ASSERT_GT(at, 0u);
    const long total = static_cast<long>(at) + 40;
    killed.write("system/controlDict", control(total, true, extra, write));
    CaseRun b = runCase(killed.dir());
    checkSeries(killed.dir(), 1);

    CaseCopy whole(tutorial("shockTube/sod"), "sod");
    sod(whole, 900);
    whole.write("system/controlDict", control(total, false, extra, write));
    whole.initialise();
    CaseRun a = runCase(whole.dir());
    expectIdentical(*a.sim, *b.sim);
    RecordProperty("KilledAtStep", std::to_string(at));
}

} // namespace
} // namespace shizuku::testing
