#include "simulation/Simulation.hpp"

#include "core/FieldNames.hpp"
#include "core/Log.hpp"
#include "core/Plugins.hpp"
#include "core/Threads.hpp"
#include "io/AtomicFile.hpp"
#include "io/PvdSeries.hpp"
#include "io/VtpReader.hpp"
#include "io/VtpWriter.hpp"
#include "parallel/Gather.hpp"
#include "simulation/EtaEstimate.hpp"
#include "simulation/InitialParticleChecks.hpp"
#include "simulation/StopRequest.hpp"
#include "simulation/Watchdog.hpp"
#include "simulation/functions/RunFunction.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace shizuku {

namespace fs = std::filesystem;

Simulation::Simulation(const Case& c)
    : case_(c), pipeline_(c), particles_(pipeline_.dim()),
      evaluator_(pipeline_, particles_, timers_, clock_, c.dir() / "crash") {
    pipeline_.declareFields(particles_);
    const std::size_t first = readStart();
    // After the fields exist: probes check the names they sample.
    functions_ = RunFunctions::fromCase(c, pipeline_.domain(), particles_);
    distribute(first);
}

Simulation::~Simulation() = default;

const Particles& Simulation::whole(Particles& scratch) const {
    if (!distributed_) return particles_;
    scratch = parallel::gatherOnRoot(distributed_->communicator(), particles_, distributed_->keys());
    return scratch;
}

Totals Simulation::totals() const {
    if (!distributed_) return pipeline_.totals(particles_);
    // On the root over the gathered particles: the serial run's sums, in its order.
    Particles scratch;
    const Particles& all = whole(scratch);
    Totals t;
    if (distributed_->communicator().root()) t = pipeline_.totals(all);
    std::vector<double> v{t.mass, t.momentum[0], t.momentum[1], t.momentum[2], t.kinetic, t.internal, t.potential};
    std::vector<char> bytes = parallel::Communicator::toBytes(v);
    distributed_->communicator().broadcast(bytes);
    v = parallel::Communicator::fromBytes<double>(bytes);
    return {v[0], {v[1], v[2], v[3]}, v[4], v[5], v[6]};
}

void Simulation::readInitialParticles() {
    fs::path file = case_.file(case_.controlDict(), "initialParticles", pipeline_.control().initialParticles);
    if (!fs::exists(file)) {
        throw case_.controlDict().error(
            "initialParticles",
            fmt::format("initial particles '{}' do not exist: run sphInit on the case first", file.string()));
    }
    VtpData data = readVtp(file, pipeline_.dim());
    const Particles& in = data.particles;
    const std::size_t n = in.size();
    particles_.resize(n);
    particles_.ids() = in.ids();
    particles_.materials() = in.materials();
    auto require = [&](const char* name) {
        if (!in.has(name)) {
            throw InputError(file.string(), 0, name, fmt::format("initial particles lack the array '{}'", name));
        }
    };
    require(field::mass);
    require(field::internalEnergy);
    // Fields the initial conditions give and the run evolves; derived fields are recomputed.
    for (const char* name : {field::mass, field::internalEnergy, field::velocity, field::smoothingLength,
                             field::density}) {
        if (!in.has(name)) continue;
        const Field& src = in.field(name);
        Field& dst = particles_.field(name);
        for (int k = 0; k < src.components(); ++k) dst.data[k] = src.data[k];
    }
    for (int k = 0; k < pipeline_.dim(); ++k) particles_.field(field::position).data[k] = in.field(field::position).data[k];
    for (std::size_t i = 0; i < n; ++i) {
        int m = particles_.materials()[i];
        if (m < 0 || static_cast<std::size_t>(m) >= pipeline_.materials().size()) {
            throw InputError(file.string(), 0, "Material",
                             fmt::format("particle {} has material {} but constant/materials defines {} (0..{})",
                                         particles_.ids()[i], m, pipeline_.materials().size(), pipeline_.materials().size() - 1));
        }
    }
    checkInitialParticles(file, particles_, evaluator_.energyLimitedMaterials());
    if (!std::isfinite(data.time) || data.time > pipeline_.control().endTime) {
        throw InputError(file.string(), 0, "TimeValue",
                         fmt::format("the initial particles are at t = {:g}, {} endTime {:g} of system/controlDict: "
                                     "the run would take no step; raise endTime or start from earlier particles",
                                     data.time, std::isfinite(data.time) ? "after" : "not before", pipeline_.control().endTime));
    }
    clock_.time = data.time;
    // A first guess of h where the file has none: η times the local spacing (m/ρ)^(1/D).
    double* h = particles_.scalar(field::smoothingLength);
    const double* m = particles_.scalar(field::mass);
    const double* rho = particles_.scalar(field::density);
    double volume = 1;
    for (int k = 0; k < pipeline_.dim(); ++k) volume *= pipeline_.domain().length(k);
    for (std::size_t i = 0; i < n; ++i) {
        if (h[i] > 0) continue;
        double v = rho[i] > 0 ? m[i] / rho[i] : volume / std::max<std::size_t>(n, 1);
        h[i] = pipeline_.smoothingLength().eta * std::pow(v, 1.0 / pipeline_.dim());
    }
}

void Simulation::initialise() {
    if (started_) return;
    evaluator_.start(clock_.time);
    pipeline_.integrator().start(evaluator_); // e.g. the steps of the first cycle of individual time steps
    initialTotals_ = totals();
    started_ = true;
}

double Simulation::step(double until) {
    initialise();
    const double start = wallSeconds();
    const double ratesBefore = timers_.total();
    const StepTaken s = pipeline_.integrator().advance(evaluator_, clock_, until);
    evaluator_.afterStep();
    const double inRates = timers_.total() - ratesBefore;
    timers_.add("integration", std::max(0.0, wallSeconds() - start - inRates));
    ++clock_.steps;
    chosenDt_ = s.chosen;
    return s.taken;
}

void Simulation::openSeries() {
    if (series_ || !writesFiles()) return;
    fs::path dir = case_.outputDirectory("VTK");
    series_ = std::make_unique<PvdSeries>(dir, case_.name());
    if (restart_) {
        // Back to the series as it was when the checkpoint was written: its first outputIndex
        // entries, none after its time. What a killed run wrote past the checkpoint this run
        // writes again, at the same times and under the same numbers.
        const auto kept = static_cast<std::size_t>(std::max<std::int64_t>(restart_->outputIndex, 0));
        series_->truncate(kept, restart_->time);
        if (series_->entries().size() != kept) {
            spdlog::warn("{} lists {} outputs up to the checkpoint's time, the checkpoint counts {}: the series "
                         "was changed since (the numbering continues from the checkpoint's)",
                         series_->path().string(), series_->entries().size(), kept);
        }
    } else {
        // Entries from an earlier run at or after this start time are superseded by this run.
        series_->truncateAfter(std::nextafter(clock_.time, -std::numeric_limits<double>::infinity()));
        outputIndex_ = static_cast<int>(series_->entries().size());
    }
    io::writeFileAtomically(dir / (case_.name() + ".setup.yaml"), case_.dump());
}

void Simulation::writeOutput() {
    ScopedStage t(timers_, "output");
    openSeries();
    fs::path dir = case_.dir() / "VTK";
    std::string name = fmt::format("{}_{}.vtp", case_.name(), outputIndex_++);
    Particles scratch;
    const Particles& all = whole(scratch); // under mpirun: gathered on the root, which writes
    if (!writesFiles()) return;
    writeVtp(dir / name, all, clock_.time, {}, pipeline_.materials().names());
    series_->add(clock_.time, name);
}

std::string Simulation::finalReport() const {
    Totals now = totals();
    double wall = timers_.total();
    std::string s = "Where the time went:\n" + timers_.table(clock_.steps);
    // Particle-updates: particles x evaluations with global steps, the active ones with individual steps.
    double particleSteps = static_cast<double>(std::max<std::uint64_t>(evaluator_.particleUpdates(), 1));
    // Under mpirun the work of every process (a reduction each: every process makes this report).
    const auto across = [&](std::uint64_t v) { return distributed_ ? distributed_->communicator().sum(v) : v; };
    const std::uint64_t hSolved = across(evaluator_.hSolved()), pairs = across(evaluator_.pairCount());
    s += fmt::format("Work: {} particles, {} steps, {} rate evaluations, {} particle-updates, {:.4g} neighbour pairs "
                     "(r < H_i) per particle in the h solve\n",
                     across(particles_.size()), clock_.steps, evaluator_.evaluations(), across(evaluator_.particleUpdates()),
                     hSolved ? static_cast<double>(pairs) / hSolved : 0.0);
    s += fmt::format("      {:.4g} us per particle-update, {:.4g} particle-updates/s, {} bytes/particle\n",
                     1e6 * wall / particleSteps, particleSteps / std::max(wall, 1e-12),
                     particles_.bytesPerParticle());
    const std::uint64_t treeBuilds = evaluator_.treeListBuilds();
    s += fmt::format("      worst smoothing-length iterations {} (mean {:.3g}), pair list built {} times (skin {:g}){}\n",
                     evaluator_.maxHIterations(),
                     hSolved ? static_cast<double>(across(evaluator_.hIterations())) / hSolved : 0.0,
                     evaluator_.listBuilds(), pipeline_.neighbourSettings().skin,
                     treeBuilds ? fmt::format(", {} of them by the k-d tree", treeBuilds) : "");
    if (distributed_) {
        // The halo's cost: remote ghosts per real particle now, bytes sent between processes per
        // particle-update over the run (migration, halo builds and exchanges).
        const double remote = static_cast<double>(across(distributed_->remoteGhosts()));
        const double sent = static_cast<double>(across(distributed_->bytesSent()));
        const double reals = static_cast<double>(std::max<std::uint64_t>(across(particles_.size()), 1));
        s += fmt::format("Distributed: {} processes, {:.4g} remote ghosts per particle, {:.4g} bytes sent per "
                         "particle-update, domains cut {} times (load imbalance {:.3g}, threshold {:g})\n",
                         distributed_->communicator().size(), remote / reals,
                         sent / static_cast<double>(std::max<std::uint64_t>(across(evaluator_.particleUpdates()), 1)),
                         distributed_->decomposition().rebalances(), distributed_->decomposition().imbalance(),
                         distributed_->decomposition().threshold());
    }
    double e0 = initialTotals_.energy();
    s += fmt::format("Conservation: total energy {:.12g} (relative change {:.3e}), momentum (", now.energy(),
                     e0 != 0 ? (now.energy() - e0) / std::abs(e0) : now.energy() - e0);
    for (int k = 0; k < pipeline_.dim(); ++k) s += fmt::format("{}{:.3e}", k ? ", " : "", now.momentum[k]);
    s += ")\n";
    s += pipeline_.caveats();
    if (std::string steps = pipeline_.integrator().statistics(particles_); !steps.empty()) s += steps + "\n";
    std::string stats = pipeline_.formulation().statistics();
    if (!stats.empty()) s += stats + "\n";
    return s;
}

bool Simulation::run() {
    const RunControl& control = pipeline_.control();
    spdlog::info("{}", pipeline());
    checkStartup();
    initialise();
    const bool byTime = control.writeControl == "runTime" && control.writeInterval > 0;
    const bool bySteps = control.writeControl == "timeStep" && control.writeInterval > 0;
    const bool writes = control.writeControl != "none";
    if (writesFiles()) {
        for (const char* sub : {"VTK", "checkpoint"}) removeStaleTemporaries(case_.outputDirectory(sub)); // of a killed run
    }
    if (writes && !continuesSeries()) writeOutput();
    double nextWrite = byTime ? clock_.time + control.writeInterval : std::numeric_limits<double>::infinity();
    double nextCheckpoint = control.checkpointInterval > 0 ? clock_.time + control.checkpointInterval
                                                            : std::numeric_limits<double>::infinity();
    restoreSchedule(nextWrite, nextCheckpoint);
    if (functions_) functions_->start(*this, restart_.has_value());
    const double wall0 = wallSeconds();
    double lastProgress = wall0;
    std::uint64_t stepsAtStart = clock_.steps;
    EtaEstimate eta(control.endTime, wall0);
    std::string stopReason;
    const auto unfinished = [&] {
        return clock_.time < control.endTime * (1 - 1e-14) &&
               (control.maxSteps == 0 || clock_.steps < static_cast<std::uint64_t>(control.maxSteps));
    };
    while (unfinished()) {
        double until = std::min(control.endTime, nextWrite);
        double dt = step(until);
        bool wrote = false;
        if (byTime && clock_.time >= nextWrite * (1 - 1e-12)) {
            writeOutput();
            wrote = true;
            while (nextWrite <= clock_.time * (1 + 1e-12)) nextWrite += control.writeInterval;
        } else if (bySteps && clock_.steps % static_cast<std::uint64_t>(control.writeInterval) == 0) {
            writeOutput();
            wrote = true;
        }
        if (functions_) { // before the checkpoint, so that its rows are on disk with it
            ScopedStage t(timers_, "functions");
            functions_->execute(*this);
        }
        checkpointIfDue(nextWrite, nextCheckpoint);
        double now = wallSeconds();
        if (now - lastProgress >= control.progressSeconds || wrote) {
            double rate = (clock_.steps - stepsAtStart) / std::max(now - wall0, 1e-9);
            const auto left = eta.update(clock_.time, now, clock_.steps - stepsAtStart);
            // The time step the criteria chose; a step shortened to land on an output says so.
            std::string step = fmt::format("dt = {:.4e}", chosenDt_);
            if (dt < chosenDt_) step += fmt::format(" (this step {:.3g}, shortened to land on the output time)", dt);
            const std::string steps = pipeline_.integrator().progress(particles_); // e.g. the bins
            spdlog::info("step {:>7}  t = {:<12.6g} {:<16} {:8.1f} steps/s  ETA {}{}{}", clock_.steps, clock_.time, step, rate,
                         left ? fmt::format("{:.0f} s", *left) : std::string("--"),
                         steps.empty() ? steps : "  " + steps, wrote ? "  [output]" : "");
            lastProgress = now;
        }
        stopReason = writesFiles() ? stopRequested(case_.dir()) : std::string(); // read (and the stop file removed) even in the last step
        if (distributed_) { // the root's decision, so that every process leaves the loop at the same step
            std::vector<char> why(stopReason.begin(), stopReason.end());
            distributed_->communicator().broadcast(why);
            stopReason.assign(why.begin(), why.end());
        }
        if (!stopReason.empty() && !unfinished()) {
            spdlog::info("Stop requested in the last step ({}): the run is complete.", stopReason);
            stopReason.clear();
        }
        if (!stopReason.empty()) break;
    }
    if (writes && !outputWrittenAt(clock_.time)) writeOutput(); // the end, unless its output time was just written
    saveCheckpoint(nextWrite, nextCheckpoint); // always one at the end, to continue the run from
    spdlog::info("End at t = {:.9g} after {} steps.\n{}", clock_.time, clock_.steps, finalReport());
    if (series_) spdlog::info("ParaView: {}", fs::absolute(series_->path()).lexically_normal().string());
    if (stopReason.empty()) return true;
    spdlog::warn("Stopped early at t = {:.9g} (endTime {:g}): {}. Output and checkpoint written; set startFrom: "
                 "latestTime in system/controlDict to continue.",
                 clock_.time, control.endTime, stopReason);
    return false;
}

} // namespace shizuku
