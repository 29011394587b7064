// Whole-case throughput: a uniform periodic box (3D 64³ with ~48 neighbours, 2D 256² with ~25),
// a few steps after a warm-up, reporting ns per particle per step (total and per stage),
// neighbour pairs per second, memory per particle and the per-stage split, for 1 and 2 threads
// (their blocks of steps interleaved), as the median of several repetitions.
//   runBoxBenchmark [--dim 3] [--per-side 64] [--formulation standardSPH] [--steps 10] [--repeat 3]
//                   [--threads 1,2] [--pin] [--scaling 22,32,46,64,100] [--core-check]
//                   [--viscosity '{alpha: 1, balsara: true}' [--compare]]
#include "BoxCase.hpp"

#include "simulation/Simulation.hpp"

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <omp.h>
#include <pthread.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <time.h>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

using namespace shizuku;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

// Resident set size of this process in bytes (/proc/self/statm, second field, in pages).
double residentBytes() {
    std::ifstream in("/proc/self/statm");
    double size = 0, resident = 0;
    in >> size >> resident;
    return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

struct Result {
    int threads = 1;
    int cpu = -1;                    // the CPU a one-thread run was pinned to (-1: not pinned)
    std::size_t particles = 0;
    double nsPerStep = 0;            // median over repetitions, ns per particle per step
    double cpuNsPerStep = 0;         // the same in CPU time of the process (all threads): on a
                                     // loaded machine the 1-thread figure to trust
    double pairsPerSecond = 0;       // neighbour pairs (r < H_i) per second of wall time
    double neighbours = 0;           // per particle
    double candidates = 0;           // per particle, in the reused list
    // Memory held between steps per real particle, at allocated capacity:
    double fieldBytes = 0;           // fields of real and ghost particles, ids, ghost bookkeeping
    double listBytes = 0;            // the candidate list
    double searchBytes = 0;          // cell grid, cutoffs, positions at the last build
    double scratchBytes = 0;         // the formulation's per-particle scratch and the evaluation's kernel frame
    double residentBytes = 0;        // growth of the process's resident memory, per particle
    double builds = 0;               // list builds per step
    std::map<std::string, double> stage; // ns per particle per step
};

// One simulation, stepped in blocks of `steps`: each repetition runs one block per thread count
// in turn (1, 2, 1, 2, ...), so that a change of the machine's speed (other processes, other
// virtual machines on the host) hits every thread count alike and the per-repetition ratios
// stay fair. Results do not depend on the thread count, so the counts can share the run.
// A run with `cpu >= 0` pins the (single) master thread to that CPU for its blocks: the two
// vCPUs of this machine do not always run at the same speed, and a one-thread figure means
// little unless one knows which core it ran on.
struct RunSpec {
    int threads = 1;
    int cpu = -1; // only for threads = 1
};

// Pins the calling thread to `cpu` for the lifetime of the object (nothing when cpu < 0).
class PinnedTo {
public:
    explicit PinnedTo(int cpu) : active_(cpu >= 0) {
        if (!active_) return;
        pthread_getaffinity_np(pthread_self(), sizeof saved_, &saved_);
        cpu_set_t one;
        CPU_ZERO(&one);
        CPU_SET(cpu, &one);
        if (pthread_setaffinity_np(pthread_self(), sizeof one, &one) != 0) {
            throw std::runtime_error(fmt::format("cannot pin to CPU {}", cpu));
        }
    }
    ~PinnedTo() {
        if (active_) pthread_setaffinity_np(pthread_self(), sizeof saved_, &saved_);
    }
    PinnedTo(const PinnedTo&) = delete;
    PinnedTo& operator=(const PinnedTo&) = delete;

private:
    bool active_;
    cpu_set_t saved_{};
};

// What the blocks of one run spec add up to.
struct Accumulated {
    std::vector<double> per, cpu; // ns per particle per step, one entry per block
    double wall = 0, pairs = 0, builds = 0;
    std::map<std::string, double> stage; // seconds
};

// One block of `steps` steps of `sim` as `run` says (threads, pinning), added to `acc`.
void timeBlock(Simulation& sim, const RunSpec& run, int steps, Accumulated& acc) {
    const double n = static_cast<double>(sim.particles().size());
    omp_set_num_threads(run.threads);
    const PinnedTo pin(run.cpu);
    const StageTimers before = sim.timers();
    const std::uint64_t pairs0 = sim.pairCount(), builds0 = sim.listBuilds();
    const double t0 = wallSeconds();
    const std::clock_t c0 = std::clock();
    for (int s = 0; s < steps; ++s) sim.step(1e30);
    const double wall = wallSeconds() - t0;
    const double cpuSec = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    acc.wall += wall;
    acc.per.push_back(1e9 * wall / (n * steps));
    acc.cpu.push_back(1e9 * cpuSec / (n * steps));
    acc.pairs += static_cast<double>(sim.pairCount() - pairs0);
    acc.builds += static_cast<double>(sim.listBuilds() - builds0);
    for (const auto& stage : sim.timers().stages()) acc.stage[stage] += sim.timers().seconds(stage) - before.seconds(stage);
}

// The medians and per-step figures of the blocks in `acc`, each of `steps` steps.
Result summarise(const Simulation& sim, const RunSpec& run, const Accumulated& acc, int steps, double rss0) {
    const Particles& p = sim.particles();
    const double n = static_cast<double>(p.size());
    const double allSteps = static_cast<double>(steps) * static_cast<double>(acc.per.size());
    Result r;
    r.threads = run.threads;
    r.cpu = run.cpu;
    r.particles = p.size();
    r.cpuNsPerStep = median(acc.cpu);
    r.nsPerStep = median(acc.per);
    r.pairsPerSecond = acc.pairs / acc.wall;
    r.neighbours = acc.pairs / allSteps / n;
    r.candidates = static_cast<double>(sim.pairs().pairs()) / n;
    r.builds = acc.builds / allSteps;
    r.fieldBytes = static_cast<double>(p.bytes()) / n;
    r.listBytes = static_cast<double>(sim.pairs().bytes()) / n;
    r.searchBytes = static_cast<double>(sim.neighbourSearch().bytes() - sim.pairs().bytes()) / n;
    r.scratchBytes = static_cast<double>(sim.formulation().scratchBytes() + sim.evaluator().kernelFrame().bytes()) / n;
    r.residentBytes = (residentBytes() - rss0) / n; // the run as a whole: all thread counts
    for (const auto& [stage, sec] : acc.stage) r.stage[stage] = 1e9 * sec / (n * allSteps);
    return r;
}

// A simulation of the case in `dir`, warmed up: two rate evaluations and one step.
std::unique_ptr<Simulation> warmedUp(const Case& c, int threads) {
    auto sim = std::make_unique<Simulation>(c);
    omp_set_num_threads(threads);
    sim->initialise();
    sim->step(1e30);
    return sim;
}

// The thread pool is created before any pinning: a worker inherits the affinity of the thread
// that creates it, and workers created while the master is pinned would share its CPU.
void createThreadPool(const std::vector<RunSpec>& runs) {
    int most = 1;
    for (const RunSpec& r : runs) most = std::max(most, r.threads);
#pragma omp parallel num_threads(most)
    {
    }
}

std::vector<Result> measure(const std::filesystem::path& dir, const std::vector<RunSpec>& runs, int steps, int repeat,
                            std::vector<double>* pairedSpeedups = nullptr) {
    createThreadPool(runs);
    const double rss0 = residentBytes();
    Case c(dir);
    const auto sim = warmedUp(c, runs.front().threads);
    const std::size_t nt = runs.size();
    std::vector<Accumulated> acc(nt);
    for (int k = 0; k < repeat; ++k) {
        for (std::size_t t = 0; t < nt; ++t) timeBlock(*sim, runs[t], steps, acc[t]);
        if (pairedSpeedups && nt > 1) pairedSpeedups->push_back(acc[0].per.back() / acc[nt - 1].per.back());
    }
    std::vector<Result> results;
    for (std::size_t t = 0; t < nt; ++t) results.push_back(summarise(*sim, runs[t], acc[t], steps, rss0));
    return results;
}

// Two scenes of the same box in one run (the plain box and the box with an effect), their blocks
// interleaved on one thread count: what the effect costs, as the median of the repetitions' own
// ratios, so that a change of the machine's speed hits both alike.
struct SceneComparison {
    Result plain, with;
    std::vector<double> ratios; // with / plain, per repetition
};
SceneComparison compareScenes(const std::filesystem::path& plainDir, const std::filesystem::path& withDir,
                              const RunSpec& run, int steps, int repeat) {
    createThreadPool({run});
    const double rss0 = residentBytes();
    Case plainCase(plainDir), withCase(withDir);
    const auto plain = warmedUp(plainCase, run.threads);
    const auto with = warmedUp(withCase, run.threads);
    Accumulated a, b;
    SceneComparison out;
    for (int k = 0; k < repeat; ++k) {
        timeBlock(*plain, run, steps, a);
        timeBlock(*with, run, steps, b);
        out.ratios.push_back(b.per.back() / a.per.back());
    }
    out.plain = summarise(*plain, run, a, steps, rss0);
    out.with = summarise(*with, run, b, steps, rss0);
    return out;
}

// The stages the "density + force" counts: h solve (density), EOS, force pass.
double densityForce(const Result& r) {
    double sum = 0;
    for (const auto& [stage, ns] : r.stage) {
        if (stage == "smoothing length" || stage == "state (EOS)" || stage == "forces") sum += ns;
    }
    return sum;
}

void printResult(const Result& r) {
    fmt::print("{:>7} {:>10} {:>10.1f} {:>10.1f} {:>12.4g} {:>8.1f} {:>8.1f} {:>9.3f} {:>8.0f} {:>8.0f} {:>8.0f} {:>8.0f} {:>8.0f} "
               "{:>8.0f}\n",
               r.cpu >= 0 ? fmt::format("1@cpu{}", r.cpu) : fmt::format("{}", r.threads), r.particles, r.nsPerStep,
               r.cpuNsPerStep, r.pairsPerSecond, r.neighbours, r.candidates,
               r.builds, r.fieldBytes, r.listBytes, r.searchBytes, r.scratchBytes,
               r.fieldBytes + r.listBytes + r.searchBytes + r.scratchBytes, r.residentBytes);
    for (const auto& [stage, ns] : r.stage) fmt::print("    {:<22} {:>8.1f} ns/particle/step\n", stage, ns);
    fmt::print("    {:<22} {:>8.1f} ns/particle/step\n", "= density + force", densityForce(r));
}

void printHeader() {
    fmt::print("{:>7} {:>10} {:>10} {:>10} {:>12} {:>8} {:>8} {:>9} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8}\n", "threads",
               "particles", "ns/p/step", "cpu ns", "pairs/s", "nbrs", "cands", "builds/st", "B fields", "B list",
               "B search", "B scratch", "B held", "B rss");
}

// A fixed amount of pure arithmetic (a dependent chain, no memory traffic), all on one thread,
// then split in half over two threads running at once: a speed-up near 2 means two free cores.
// The threads' own CPU time tells whether they got a core the whole time (CPU = wall) or had to
// wait for one (other processes on the machine).
double chain(long iterations, double seed) {
    double a = seed, b = 1.0 + 1e-9 * seed;
    for (long k = 0; k < iterations; ++k) a = a * b + 1e-12;
    return a;
}

// The same with 64 independent chains that the compiler vectorises (8 AVX-512 registers of
// fused multiply-adds in flight): this one needs the floating-point units of a whole core. Two
// vCPUs that are hyperthreads of one physical core run two dependent chains at full speed each
// (a chain leaves the units idle most of the time), but not two of these: there the throughput
// check reports about 1x where the chain check reports 2x.
double throughput(long iterations, double seed) {
    constexpr int lanes = 64;
    double a[lanes], b = 1.0 + 1e-9 * seed;
    for (int l = 0; l < lanes; ++l) a[l] = seed + l;
    for (long k = 0; k < iterations / lanes; ++k) {
#pragma omp simd
        for (int l = 0; l < lanes; ++l) a[l] = a[l] * b + 1e-12;
    }
    double sum = 0;
    for (int l = 0; l < lanes; ++l) sum += a[l];
    return sum;
}

double threadSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Times `work(iterations, seed)` on one thread, then half of it on each of two threads at once.
template <class Work> void coreCheck(const char* what, long total, Work work) {
    // The results are printed: a chain whose value is never used is deleted by the compiler (a
    // `volatile` local inside an OpenMP region did not prevent it: the old check timed an empty
    // loop on two threads).
    volatile double seed = 1.0; // unknown to the compiler: the chain cannot be folded
    std::vector<double> one, two, cpuOne, cpuTwo;
    double checksum = 0;
    for (int rep = 0; rep < 5; ++rep) {
        double t0 = wallSeconds();
        const double c1 = threadSeconds();
        checksum += work(total, seed);
        cpuOne.push_back(threadSeconds() - c1);
        one.push_back(wallSeconds() - t0);
        double cpu[2] = {0, 0}, result[2] = {0, 0};
        t0 = wallSeconds();
#pragma omp parallel num_threads(2)
        {
            const int t = omp_get_thread_num();
            const double c0 = threadSeconds();
            result[t] = work(total / 2, seed + t);
            cpu[t] = threadSeconds() - c0;
        }
        two.push_back(wallSeconds() - t0);
        cpuTwo.push_back(std::max(cpu[0], cpu[1]));
        checksum += result[0] + result[1];
    }
    const double speedup = median(one) / median(two);
    fmt::print("core check ({}): fixed work {:.3f} s on 1 thread (CPU {:.3f} s), {:.3f} s split over 2 threads (CPU "
               "{:.3f} s per thread): speed-up {:.2f}x ({}; medians of 5; checksum {:.6g})\n",
               what, median(one), median(cpuOne), median(two), median(cpuTwo), speedup,
               speedup > 1.8 ? "two free cores" : "the two threads did not get two cores throughout", checksum);
}

void coreCheck() {
    coreCheck("dependent chain", 800000000L, chain);
    coreCheck("vector throughput", 25600000000L, throughput);
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Shizuku whole-case throughput benchmark (uniform periodic box)"};
    int dim = 3, perSide = 64, steps = 10, repeat = 3;
    std::string formulation = "standardSPH", kernel = "cubicSpline";
    double eta = 0;
    bool check = false, pin = false;
    std::vector<int> threads{1, 2}, scaling;
    app.add_option("--dim", dim)->check(CLI::Range(1, 3));
    app.add_option("--per-side", perSide, "particles per unit length");
    app.add_option("--formulation", formulation);
    app.add_option("--kernel", kernel);
    app.add_option("--eta", eta, "default: 1.2348 in 3D (48 neighbours by volume), 1.59 in 2D (25), 1.2 in 1D");
    app.add_option("--steps", steps, "steps per repetition");
    app.add_option("--repeat", repeat, "repetitions (the median is reported)");
    app.add_option("--threads", threads)->delimiter(',');
    app.add_option("--scaling", scaling, "per-side values for a scaling table (one thread)")->delimiter(',');
    app.add_flag("--core-check", check, "first time a fixed-work loop on 1 and 2 threads");
    app.add_flag("--pin", pin, "run the one-thread blocks pinned to each CPU in turn (their speeds can differ)");
    std::string viscosity;
    bool compare = false;
    app.add_flag("--compare", compare,
                 "with --viscosity: the box with and without it in one run, blocks interleaved, on the first of "
                 "--threads; prints the cost ratio");
    app.add_option("--viscosity", viscosity,
                   "an artificialViscosity entry for constant/physics, e.g. '{alpha: 1, balsara: true}' (default: none)");
    CLI11_PARSE(app, argc, argv);
    if (eta == 0) eta = dim == 3 ? 1.2348 : dim == 2 ? 1.59 : 1.2;
    std::string physics;
    if (!viscosity.empty()) {
        if (viscosity.front() != '{' || viscosity.back() != '}') {
            fmt::print(stderr, "--viscosity '{}': give a dictionary such as '{{alpha: 1, balsara: true}}'\n", viscosity);
            return 2;
        }
        physics = "viscosity: {type: artificialViscosity, " + viscosity.substr(1);
    }
    const std::string scene = physics.empty() ? "no effects" : physics;
    spdlog::set_level(spdlog::level::warn);
    if (check) coreCheck();
    if (compare) {
        if (physics.empty()) {
            fmt::print(stderr, "--compare needs --viscosity: the scene to compare with the plain box\n");
            return 2;
        }
        const auto plainDir = bench::writeBoxCase(dim, perSide, formulation, eta, kernel);
        const auto withDir = bench::writeBoxCase(dim, perSide, formulation, eta, kernel, physics);
        fmt::print("{}D box, {} per side, {}, {}, eta {}: plain against {}, {} steps x {} repetitions interleaved, "
                   "{} thread(s)\n",
                   dim, perSide, formulation, kernel, eta, physics, steps, repeat, threads.front());
        const SceneComparison r = compareScenes(plainDir, withDir, RunSpec{threads.front(), -1}, steps, repeat);
        printHeader();
        fmt::print("without the effect:\n");
        printResult(r.plain);
        fmt::print("with it:\n");
        printResult(r.with);
        std::vector<double> ratios = r.ratios;
        std::sort(ratios.begin(), ratios.end());
        fmt::print("with / without: whole step {:.2f}x (median of the {} repetitions' own ratios, range {:.2f}-{:.2f}x)\n",
                   median(ratios), ratios.size(), ratios.front(), ratios.back());
        std::filesystem::remove_all(plainDir.parent_path());
        std::filesystem::remove_all(withDir.parent_path());
        return 0;
    }
    if (!scaling.empty()) {
        fmt::print("scaling: {}D box, {}, {}, eta {}, {}, {} steps x {}, {} thread(s)\n", dim, formulation, kernel, eta,
                   scene, steps, repeat, threads.front());
        printHeader();
        for (int side : scaling) {
            auto dir = bench::writeBoxCase(dim, side, formulation, eta, kernel, physics);
            printResult(measure(dir, {RunSpec{threads.front(), -1}}, steps, repeat).front());
            std::filesystem::remove_all(dir.parent_path());
        }
        return 0;
    }
    auto dir = bench::writeBoxCase(dim, perSide, formulation, eta, kernel, physics);
    fmt::print("{}D box, {} per side, {}, {}, eta {}, {}, {} steps x {} repetitions (median)\n", dim, perSide,
               formulation, kernel, eta, scene, steps, repeat);
    printHeader();
    std::vector<RunSpec> runs;
    const int cpus = static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
    for (int t : threads) {
        if (t == 1 && pin) {
            for (int cpu = 0; cpu < cpus; ++cpu) runs.push_back({1, cpu});
        } else {
            runs.push_back({t, -1});
        }
    }
    std::vector<double> paired;
    const std::vector<Result> results = measure(dir, runs, steps, repeat, &paired);
    for (const Result& r : results) printResult(r);
    const Result& last = results.back();
    if (results.size() > 1 && !pin) {
        std::sort(paired.begin(), paired.end());
        fmt::print("speed-up {} -> {} threads: whole step {:.2f}x (median of the {} repetitions' own ratios, range "
                   "{:.2f}-{:.2f}x; ratio of the medians {:.2f}x), density + force {:.2f}x (summed stage times)\n",
                   results.front().threads, last.threads, median(paired), paired.size(), paired.front(),
                   paired.back(), results.front().nsPerStep / last.nsPerStep,
                   densityForce(results.front()) / densityForce(last));
    }
    if (pin && last.threads > 1) {
        // One thread on each core in turn: the fastest core is the baseline, and the cores'
        // speeds together give the best any split of the work could do, 1 / Σ (1 / t_core).
        double fastest = 1e300, fastestDF = 1e300, rate = 0, rateDF = 0;
        for (const Result& r : results) {
            if (r.cpu < 0) continue;
            fastest = std::min(fastest, r.nsPerStep);
            fastestDF = std::min(fastestDF, densityForce(r));
            rate += 1 / r.nsPerStep;
            rateDF += 1 / densityForce(r);
        }
        fmt::print("{} threads against one on the fastest core: whole step {:.2f}x, density + force {:.2f}x; the "
                   "cores' own speeds allow at most {:.2f}x / {:.2f}x (a core that is slower than the other "
                   "caps what a second thread can add)\n",
                   last.threads, fastest / last.nsPerStep, fastestDF / densityForce(last), fastest * rate,
                   fastestDF * rateDF);
    }
    std::filesystem::remove_all(dir.parent_path());
    return 0;
}
