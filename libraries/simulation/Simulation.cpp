#include "simulation/Simulation.hpp"

#include "core/FieldNames.hpp"
#include "core/Log.hpp"
#include "core/Plugins.hpp"
#include "core/Threads.hpp"
#include "io/AtomicFile.hpp"
#include "io/PvdSeries.hpp"
#include "io/VtpReader.hpp"
#include "io/VtpWriter.hpp"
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

namespace {
// Clears a pointer when the scope ends, however it ends.
struct ResetOnExit {
    const std::vector<std::uint32_t>*& target;
    ~ResetOnExit() { target = nullptr; }
};
// The most outputs, or checkpoints, a run may schedule up to endTime. An interval far below the
// run's time scale writes a file every step until the disk is full (writeInterval: 1e-20), and one
// below the rounding of t never advances the schedule (checkpointInterval: 1e-20 spun forever).
constexpr double maxScheduled = 100000;
// The most steps a cap on the step (maxDeltaT) may force on a run up to endTime.
constexpr double maxStepsCap = 1e9;

void checkInterval(const Params& p, const char* key, double endTime) {
    const double interval = p.real(key);
    if (interval > 0 && endTime / interval > maxScheduled) {
        throw p.error(key, fmt::format("{:g} schedules {:.3g} of them up to endTime {:g}; at most {:g} are allowed: "
                                       "use 0 (none) or at least {:g}",
                                       interval, endTime / interval, endTime, maxScheduled, endTime / maxScheduled));
    }
}

// A step count is a whole positive number: writeInterval 0.5 with writeControl timeStep was
// `steps % 0`, a division by zero.
void checkStepInterval(const Params& p, const char* key) {
    const double interval = p.real(key);
    if (interval != 0 && !(interval >= 1 && interval == std::floor(interval) && interval <= 1e15)) {
        throw p.error(key, fmt::format("{:g} is no step count: with writeControl timeStep it must be a whole number "
                                       "of steps, at least 1 (or 0: start and end only)",
                                       interval));
    }
}
} // namespace

ParamList RunControl::params() {
    return {
        ParamSpec::requiredReal("endTime", "simulated time at which the run stops").atLeast(0),
        ParamSpec::word("writeControl", "runTime", "when to write output", {"runTime", "timeStep", "none"}),
        ParamSpec::real("writeInterval", 0, "output interval: simulated time (runTime) or steps (timeStep); 0: start and end only")
            .atLeast(0),
        ParamSpec::integer("maxSteps", 0, "stop after this many steps (0: no limit)").atLeast(0),
        ParamSpec::integer("threads", 0, "OpenMP threads (0: OMP_NUM_THREADS or all cores)").atLeast(0).atMost(maxThreads),
        ParamSpec::real("progressInterval", 5, "wall-clock seconds between progress lines").atLeast(0),
        ParamSpec::word("initialParticles", "0/particles.vtp", "initial particles, relative to the case"),
        ParamSpec::words("libs", {}, "plugin libraries to load before the case is read"),
        ParamSpec::word("startFrom", "startTime",
                        "startTime: from initialParticles; latestTime: continue from checkpoint/ (if there is one)",
                        {"startTime", "latestTime"}),
        ParamSpec::real("checkpointInterval", 0, "simulated time between checkpoints (0: none; one is always written at the end)")
            .atLeast(0),
        ParamSpec::integer("checkpointEverySteps", 0, "steps between checkpoints (0: none)").atLeast(0),
    };
}


Simulation::Simulation(const Case& c) : case_(c) {
    const Dictionary& control = c.controlDict();
    // Plugins first: their models must be known before any model is selected.
    loadPlugins(control, c.dir());
    {
        Params p(control, RunControl::params(), "system/controlDict", {});
        control_.endTime = p.real("endTime");
        control_.writeControl = p.word("writeControl");
        control_.writeInterval = p.real("writeInterval");
        control_.maxSteps = p.integer("maxSteps");
        control_.threads = static_cast<int>(p.integer("threads"));
        control_.progressSeconds = p.real("progressInterval");
        control_.initialParticles = p.word("initialParticles");
        c.file(control, "initialParticles", control_.initialParticles); // inside the case, restart or not
        p.words("libs");
        control_.startFrom = p.word("startFrom");
        control_.checkpointInterval = p.real("checkpointInterval");
        control_.checkpointEverySteps = p.integer("checkpointEverySteps");
        if (control_.writeControl == "timeStep") checkStepInterval(p, "writeInterval");
        if (control_.writeControl == "runTime") checkInterval(p, "writeInterval", control_.endTime);
        checkInterval(p, "checkpointInterval", control_.endTime);
        if (control_.threads > 0) {
            omp_set_num_threads(control_.threads);
            if (std::string w = oversubscriptionWarning(control_.threads); !w.empty()) {
                spdlog::warn("{}: threads: {}", p.dict().file(), w);
            }
        } else if (std::string why = threadCountProblem(omp_get_max_threads()); !why.empty()) {
            throw InputError("the environment", 0, "OMP_NUM_THREADS", why);
        }
    }

    const Dictionary& schemes = c.schemes();
    // The declaration refuses unknown keys (with did-you-mean and the valid ones); each model's
    // sub-dictionary is read by its registry, the settings against their own declarations.
    const Params scheme(schemes, schemesParams(), "system/sphSchemes", {});
    dim_ = c.dimension();
    kernel_ = kernelRegistry().create(schemes.sub("kernel"));
    formulation_ = formulationRegistry().create(schemes.sub("formulation"));
    integrator_ = integratorRegistry().create(schemes.sub("integrator"));
    if (const double cap = integrator_->timeStep().maxDeltaT; cap > 0 && control_.endTime / cap > maxStepsCap) {
        throw schemes.sub("integrator").error(
            "maxDeltaT", fmt::format("{:g} needs at least {:.3g} steps to reach endTime {:g}; at most {:g} are "
                                     "allowed: use 0 (no cap) or at least {:g}",
                                     cap, control_.endTime / cap, control_.endTime, maxStepsCap,
                                     control_.endTime / maxStepsCap));
    }
    {
        Params p(schemes.subOrEmpty("smoothingLength"), SmoothingLengthSettings::params(), "smoothingLength", {});
        hSettings_ = SmoothingLengthSettings::fromParams(p);
    }
    {
        Params p(schemes.subOrEmpty("neighbourSearch"), NeighbourSettings::params(), "neighbourSearch", {});
        neighbourSettings_ = NeighbourSettings::fromParams(p);
    }
    domain_ = Domain::fromDictionary(Params(schemes.sub("domain"), domainParams(), "system/sphSchemes domain", {}).dict(),
                                     dim_);
    materials_ = Materials::fromDictionary(c.materials());

    const Dictionary& physics = c.physics();
    for (const auto& name : physics.keys()) {
        effects_.push_back(effectRegistry().create(physics.sub(name), dim_));
        effectNames_.push_back(name);
        std::string caveat = effects_.back()->domainCaveat(domain_);
        if (!caveat.empty()) {
            spdlog::warn("constant/physics '{}': {}", name, caveat);
            caveats_ += fmt::format("      '{}': {}\n", name, caveat);
        }
    }
    blocks_ = integrator_->blockTimeSteps();
    if (blocks_) {
        // A model that assumes every particle is evaluated at every step would silently do the
        // wrong thing with individual time steps: refuse the combination here.
        const Dictionary integrator = schemes.sub("integrator");
        std::string why = formulation_->individualTimeStepsLimitation();
        if (!why.empty()) {
            throw integrator.error("individualTimeSteps",
                                   fmt::format("formulation '{}' cannot run with individual time steps: {}",
                                               formulation_->name(), why));
        }
        for (std::size_t e = 0; e < effects_.size(); ++e) {
            why = effects_[e]->individualTimeStepsLimitation();
            if (!why.empty()) {
                throw integrator.error("individualTimeSteps",
                                       fmt::format("effect '{}' ({}) of constant/physics cannot run with individual "
                                                   "time steps: {}",
                                                   effectNames_[e], effects_[e]->type(), why));
            }
        }
    }
    c.requireAllRead();

    particles_ = Particles(dim_);
    formulation_->declareFields(particles_);
    const StateContract contract = formulation_->stateContract(); // what effects may rely on
    for (const auto& e : effects_) { e->bind(contract); e->declareFields(particles_); }
    evolved_ = formulation_->evolvedFields();
    integrator_->declareFields(particles_, evolved_);
    if (!readCheckpointIfRestarting()) readInitialParticles();
    functions_ = RunFunctions::fromCase(c, domain_, particles_); // after the fields exist: probes check names
}

Simulation::~Simulation() = default;

void Simulation::readInitialParticles() {
    fs::path file = case_.file(case_.controlDict(), "initialParticles", control_.initialParticles);
    if (!fs::exists(file)) {
        throw case_.controlDict().error(
            "initialParticles",
            fmt::format("initial particles '{}' do not exist: run sphInit on the case first", file.string()));
    }
    VtpData data = readVtp(file, dim_);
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
    for (int k = 0; k < dim_; ++k) particles_.field(field::position).data[k] = in.field(field::position).data[k];
    for (std::size_t i = 0; i < n; ++i) {
        int m = particles_.materials()[i];
        if (m < 0 || static_cast<std::size_t>(m) >= materials_.size()) {
            throw InputError(file.string(), 0, "Material",
                             fmt::format("particle {} has material {} but constant/materials defines {} (0..{})",
                                         particles_.ids()[i], m, materials_.size(), materials_.size() - 1));
        }
    }
    checkInitialParticles(file, particles_);
    if (!std::isfinite(data.time) || data.time > control_.endTime) {
        throw InputError(file.string(), 0, "TimeValue",
                         fmt::format("the initial particles are at t = {:g}, {} endTime {:g} of system/controlDict: "
                                     "the run would take no step; raise endTime or start from earlier particles",
                                     data.time, std::isfinite(data.time) ? "after" : "not before", control_.endTime));
    }
    time_ = data.time;
    // A first guess of h where the file has none: η times the local spacing (m/ρ)^(1/D).
    double* h = particles_.scalar(field::smoothingLength);
    const double* m = particles_.scalar(field::mass);
    const double* rho = particles_.scalar(field::density);
    double volume = 1;
    for (int k = 0; k < dim_; ++k) volume *= domain_.length(k);
    for (std::size_t i = 0; i < n; ++i) {
        if (h[i] > 0) continue;
        double v = rho[i] > 0 ? m[i] / rho[i] : volume / std::max<std::size_t>(n, 1);
        h[i] = hSettings_.eta * std::pow(v, 1.0 / dim_);
    }
}

StepContext Simulation::context() {
    return StepContext{particles_, pairs_, *kernel_, materials_, time_, activeList_};
}

// The active particles, and the ones whose state they read: every candidate neighbour of an
// active particle (ghosts stand for their owners). The h solve and kernel sums are computed for
// all of these at the current positions, so an active particle sees its neighbours' h, density
// and pressure exactly as a global step would; the other inactive particles are not read by
// anyone in this evaluation and are left as they are.
void Simulation::collectActive() {
    const std::size_t n = particles_.size();
    const double* mask = particles_.scalar(field::timeStepActive);
    active_.clear();
    for (std::size_t i = 0; i < n; ++i) {
        if (mask[i] != 0) active_.push_back(static_cast<std::uint32_t>(i));
    }
    needed_.assign(n, 0);
    RowReader rows(pairs_);
    for (std::uint32_t i : active_) {
        needed_[i] = 1;
        for (const std::size_t j : rows(i)) needed_[j < n ? j : particles_.ghostOwner(j)] = 1;
    }
    solved_.clear();
    for (std::size_t i = 0; i < n; ++i) {
        if (needed_[i]) solved_.push_back(static_cast<std::uint32_t>(i));
    }
}

void Simulation::solveSmoothingLengths(bool partial) {
    const double gamma = kernel_->supportRatio(dim_);
    const std::size_t n = particles_.size();
    // Fetched afresh after every prepare(): adding ghosts reallocates the fields.
    auto h = [&] { return particles_.scalar(field::smoothingLength); };
    // Reuse the candidate list while the supports at the start values fit its reach; the solve
    // below caps h there and asks for a rebuild if a particle wants more.
    bool fresh = rebuildNeighbours_;
    if (!fresh) {
        ScopedStage t(timers_, "neighbour search");
        fresh = !search_.refresh(particles_);
        if (!fresh) fresh = !search_.covers(particles_, h(), gamma);
    }
    double grow = 1 + neighbourSettings_.skin;
    SmoothingLengthReport r;
    for (int attempt = 0;; ++attempt) {
        if (fresh) {
            ScopedStage t(timers_, "neighbour search");
            // Only while the list is built: memory held between steps is what a particle costs.
            std::vector<double> cutoff(n);
            const double* hs = h();
            for (std::size_t i = 0; i < n; ++i) cutoff[i] = grow * gamma * hs[i];
            search_.prepare(particles_, domain_, cutoff);
            rebuildNeighbours_ = false;
            ++listBuilds_;
        }
        ScopedStage t(timers_, "smoothing length");
        if (partial) collectActive(); // after prepare(), which may have re-sorted the particles
        const double* w = formulation_->smoothingWeights(particles_);
        r = solveSmoothingLength(particles_, search_, *kernel_, w, hSettings_, h(), particles_.scalar(field::kernelSum),
                                 particles_.scalar(field::kernelSumDh), partial ? &solved_ : nullptr);
        maxHIterations_ = std::max(maxHIterations_, r.maxIterations);
        if (r.unconverged > 0) {
            spdlog::warn("smoothing length: {} particles did not converge in {} iterations (e.g. id {})",
                         r.unconverged, hSettings_.maxIterations, particles_.ids()[r.worstParticle]);
        }
        if (!r.needLargerRadius) break;
        if (attempt > 30) throw RunError("smoothing length: support kept growing; particles are isolated (set hMax)");
        // A reused list ran out of reach: rebuild around the capped h. A fresh one did: widen it.
        if (fresh) grow *= 1.5;
        fresh = true;
    }
    particles_.updateGhosts({field::smoothingLength, field::kernelSum, field::kernelSumDh});
    pairCount_ += r.neighbours;
    hSolved_ += partial ? solved_.size() : n;
}

void Simulation::computeRates() {
    // Individual time steps: only the active particles are evaluated, unless all of them are.
    const bool partial = blocks_ && !blocks_->evaluatingAll();
    solveSmoothingLengths(partial);
    activeList_ = partial ? &active_ : nullptr;
    ResetOnExit resetActive{activeList_};
    StepContext ctx = context();
    {
        ScopedStage t(timers_, "state (EOS)");
        formulation_->computeState(ctx);
        particles_.updateGhosts(formulation_->ghostFields());
    }
    {
        ScopedStage t(timers_, "watchdog"); // ρ, P, c, h of the state pass, before any force uses them
        checkParticles(particles_, pairs_, steps_, time_, "the state (EOS) pass", case_.dir() / "crash");
    }
    for (std::size_t e = 0; e < effects_.size(); ++e) {
        ScopedStage t(timers_, "effect " + effectNames_[e]);
        effects_[e]->prepare(ctx);
        particles_.updateGhosts(effects_[e]->ghostFields());
    }
    {
        ScopedStage t(timers_, "forces");
        const std::size_t n = particles_.total();
        std::vector<double*> rates{particles_.component(field::acceleration, 0),
                                   particles_.component(field::acceleration, 1),
                                   particles_.component(field::acceleration, 2),
                                   particles_.scalar(field::energyRate), particles_.scalar(field::signalVelocity)};
        for (const auto& e : evolved_) rates.push_back(particles_.scalar(e.rate));
        if (partial) {
            // The inactive particles keep the rates of their last evaluation.
            for (double* r : rates) {
                for (std::uint32_t i : active_) r[i] = 0.0;
            }
        } else {
#pragma omp parallel
            for (double* r : rates) {
#pragma omp for schedule(static) nowait
                for (std::size_t i = 0; i < n; ++i) r[i] = 0.0;
            }
        }
        formulation_->computeRates(ctx);
    }
    for (std::size_t e = 0; e < effects_.size(); ++e) {
        ScopedStage t(timers_, "effect " + effectNames_[e]);
        effects_[e]->addRates(ctx);
    }
    for (std::size_t e = 0; e < effects_.size(); ++e) {
        ScopedStage t(timers_, "effect " + effectNames_[e]);
        effects_[e]->constrainRates(ctx);
    }
    ++evaluations_;
    particleUpdates_ += partial ? active_.size() : particles_.size();
    ScopedStage t(timers_, "watchdog");
    checkParticles(particles_, pairs_, steps_, time_, "the rate evaluation", case_.dir() / "crash");
}

void Simulation::checkStartup() const {
    if (std::string why = formulation_->materialsLimitation(materials_); !why.empty()) {
        throw case_.schemes().sub("formulation").error("type", why);
    }
    for (const auto& e : effects_) e->checkMaterials(materials_);
}

void Simulation::initialise() {
    if (initialised_) return;
    computeRates();
    StepContext ctx = context();
    formulation_->initialise(ctx);
    computeRates();
    if (blocks_) blocks_->synchronised(particles_, blockHost()); // the steps of the first cycle
    initialTotals_ = totals();
    initialised_ = true;
}

Totals Simulation::totals() const {
    Totals t = computeTotals(particles_);
    for (const auto& e : effects_) t.potential += e->potentialEnergy(particles_);
    return t;
}

double Simulation::timestep() const {
    double dt = stableTimestep(particles_, integrator_->timeStep(), evolved_);
    StepContext ctx{const_cast<Particles&>(particles_), pairs_, *kernel_, materials_, time_};
    for (const auto& e : effects_) dt = std::min(dt, e->maxTimestep(ctx));
    return dt;
}

BlockStepHost Simulation::blockHost() {
    BlockStepHost host;
    host.rates = [this](double t) {
        time_ = t; // rates of the new state are evaluated at the new time
        computeRates();
    };
    host.effectLimit = [this] {
        double dt = std::numeric_limits<double>::infinity();
        StepContext ctx = context();
        for (const auto& e : effects_) dt = std::min(dt, e->maxTimestep(ctx));
        return dt;
    };
    host.check = [this](double dt) { checkTimestep(dt, particles_, pairs_, steps_, time_, case_.dir() / "crash"); };
    host.pairs = &pairs_;
    host.supportRatio = kernel_->supportRatio(dim_);
    host.criteria = &integrator_->timeStep();
    host.evolved = &evolved_;
    return host;
}

double Simulation::blockStep(double until) {
    const double start = wallSeconds();
    const double ratesBefore = timers_.total();
    const double dt = blocks_->advance(particles_, evolved_, time_, until, blockHost());
    StepContext ctx = context();
    formulation_->afterUpdate(ctx);
    const double inRates = timers_.total() - ratesBefore;
    timers_.add("integration", std::max(0.0, wallSeconds() - start - inRates));
    ++steps_;
    return dt;
}

double Simulation::step(double until) {
    initialise();
    if (blocks_) return chosenDt_ = blockStep(until);
    double dt = timestep();
    checkTimestep(dt, particles_, pairs_, steps_, time_, case_.dir() / "crash");
    chosenDt_ = dt;
    // Land exactly on `until` instead of overshooting it by a sliver.
    if (time_ + dt >= until || time_ + 1.5 * dt > until) dt = std::min(dt, until - time_);
    const double start = wallSeconds();
    const double ratesBefore = timers_.total();
    integrator_->step(particles_, evolved_, dt, [&] {
        time_ += dt; // rates of the new state are evaluated at the new time
        computeRates();
        time_ -= dt;
    });
    StepContext ctx = context();
    formulation_->afterUpdate(ctx);
    const double inRates = timers_.total() - ratesBefore;
    timers_.add("integration", std::max(0.0, wallSeconds() - start - inRates));
    time_ += dt;
    ++steps_;
    return dt;
}

void Simulation::openSeries() {
    if (series_) return;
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
        series_->truncateAfter(std::nextafter(time_, -std::numeric_limits<double>::infinity()));
        outputIndex_ = static_cast<int>(series_->entries().size());
    }
    io::writeFileAtomically(dir / (case_.name() + ".setup.yaml"), case_.dump());
}

void Simulation::writeOutput() {
    ScopedStage t(timers_, "output");
    openSeries();
    fs::path dir = case_.dir() / "VTK";
    std::string name = fmt::format("{}_{}.vtp", case_.name(), outputIndex_++);
    writeVtp(dir / name, particles_, time_, {}, materials_.names());
    series_->add(time_, name);
}

std::string Simulation::pipeline() const {
    std::string s = fmt::format("Case {} ({}D, {} particles, {})\n", case_.name(), dim_, particles_.size(),
                                threadCountText(omp_get_max_threads()));
    s += fmt::format("  formulation  {}\n", formulation_->describe());
    s += fmt::format("  kernel       {} (H/h = {:.6f}), eta = {:g}\n", kernel_->name(), kernel_->supportRatio(dim_),
                     hSettings_.eta);
    for (std::size_t m = 0; m < materials_.size(); ++m) {
        s += fmt::format("  material {}   {}: {}\n", m, materials_[m].name, materials_[m].eos->describe());
    }
    if (effects_.empty()) s += "  effects      none\n";
    for (std::size_t e = 0; e < effects_.size(); ++e) {
        s += fmt::format("  effect       {}: {}\n", effectNames_[e], effects_[e]->describe());
    }
    const TimeStepSettings& ts = integrator_->timeStep();
    s += fmt::format("  integrator   {} (cfl {:g}, acceleration factor {:g})\n", integrator_->describe(), ts.cfl,
                     ts.acceleration);
    std::string per;
    for (int k = 0; k < dim_; ++k) {
        per += fmt::format("{}[{:g}, {:g}]{}", k ? " x " : "", domain_.min[k], domain_.max[k],
                           domain_.periodic[k] ? " periodic" : "");
    }
    s += fmt::format("  domain       {}\n", per);
    for (const auto& lib : loadedPlugins()) s += fmt::format("  plugin       {}\n", lib);
    return s;
}

std::string Simulation::finalReport() const {
    Totals now = totals();
    double wall = timers_.total();
    std::string s = "Where the time went:\n" + timers_.table(steps_);
    // Particle-updates: particles x evaluations with global steps, the active ones with individual steps.
    double particleSteps = static_cast<double>(std::max<std::uint64_t>(particleUpdates_, 1));
    s += fmt::format("Work: {} particles, {} steps, {} rate evaluations, {} particle-updates, {:.4g} neighbour pairs "
                     "(r < H_i) per particle in the h solve\n",
                     particles_.size(), steps_, evaluations_, particleUpdates_,
                     hSolved_ ? static_cast<double>(pairCount_) / hSolved_ : 0.0);
    s += fmt::format("      {:.4g} us per particle-update, {:.4g} particle-updates/s, {} bytes/particle\n",
                     1e6 * wall / particleSteps, particleSteps / std::max(wall, 1e-12),
                     particles_.bytesPerParticle());
    s += fmt::format("      worst smoothing-length iterations {}, pair list built {} times (skin {:g})\n",
                     maxHIterations_, listBuilds_, neighbourSettings_.skin);
    double e0 = initialTotals_.energy();
    s += fmt::format("Conservation: total energy {:.12g} (relative change {:.3e}), momentum (", now.energy(),
                     e0 != 0 ? (now.energy() - e0) / std::abs(e0) : now.energy() - e0);
    for (int k = 0; k < dim_; ++k) s += fmt::format("{}{:.3e}", k ? ", " : "", now.momentum[k]);
    s += ")\n";
    s += caveats_;
    if (blocks_) s += blocks_->statistics(particles_) + "\n";
    std::string stats = formulation_->statistics();
    if (!stats.empty()) s += stats + "\n";
    return s;
}

bool Simulation::run() {
    spdlog::info("{}", pipeline());
    checkStartup();
    initialise();
    const bool byTime = control_.writeControl == "runTime" && control_.writeInterval > 0;
    const bool bySteps = control_.writeControl == "timeStep" && control_.writeInterval > 0;
    const bool writes = control_.writeControl != "none";
    for (const char* sub : {"VTK", "checkpoint"}) removeStaleTemporaries(case_.outputDirectory(sub)); // of a killed run
    if (writes && !continuesSeries()) writeOutput();
    double nextWrite = byTime ? time_ + control_.writeInterval : std::numeric_limits<double>::infinity();
    double nextCheckpoint = control_.checkpointInterval > 0 ? time_ + control_.checkpointInterval
                                                            : std::numeric_limits<double>::infinity();
    restoreSchedule(nextWrite, nextCheckpoint);
    if (functions_) functions_->start(*this, restart_.has_value());
    const double wall0 = wallSeconds();
    double lastProgress = wall0;
    std::uint64_t stepsAtStart = steps_;
    EtaEstimate eta(control_.endTime, wall0);
    std::string stopReason;
    const auto unfinished = [&] {
        return time_ < control_.endTime * (1 - 1e-14) &&
               (control_.maxSteps == 0 || steps_ < static_cast<std::uint64_t>(control_.maxSteps));
    };
    while (unfinished()) {
        double until = std::min(control_.endTime, nextWrite);
        double dt = step(until);
        bool wrote = false;
        if (byTime && time_ >= nextWrite * (1 - 1e-12)) {
            writeOutput();
            wrote = true;
            while (nextWrite <= time_ * (1 + 1e-12)) nextWrite += control_.writeInterval;
        } else if (bySteps && steps_ % static_cast<std::uint64_t>(control_.writeInterval) == 0) {
            writeOutput();
            wrote = true;
        }
        if (functions_) { // before the checkpoint, so that its rows are on disk with it
            ScopedStage t(timers_, "functions");
            functions_->execute(*this);
        }
        checkpointIfDue(nextWrite, nextCheckpoint);
        double now = wallSeconds();
        if (now - lastProgress >= control_.progressSeconds || wrote) {
            double rate = (steps_ - stepsAtStart) / std::max(now - wall0, 1e-9);
            const auto left = eta.update(time_, now, steps_ - stepsAtStart);
            // The time step the criteria chose; a step shortened to land on an output says so.
            std::string step = fmt::format("dt = {:.4e}", chosenDt_);
            if (dt < chosenDt_) step += fmt::format(" (this step {:.3g}, shortened to land on the output time)", dt);
            spdlog::info("step {:>7}  t = {:<12.6g} {:<16} {:8.1f} steps/s  ETA {}{}{}", steps_, time_, step, rate,
                         left ? fmt::format("{:.0f} s", *left) : std::string("--"),
                         blocks_ ? "  " + blocks_->progress(particles_) : std::string(), wrote ? "  [output]" : "");
            lastProgress = now;
        }
        stopReason = stopRequested(case_.dir()); // read (and the stop file removed) even in the last step
        if (!stopReason.empty() && !unfinished()) {
            spdlog::info("Stop requested in the last step ({}): the run is complete.", stopReason);
            stopReason.clear();
        }
        if (!stopReason.empty()) break;
    }
    if (writes && !outputWrittenAt(time_)) writeOutput(); // the end, unless its output time was just written
    saveCheckpoint(nextWrite, nextCheckpoint); // always one at the end, to continue the run from
    spdlog::info("End at t = {:.9g} after {} steps.\n{}", time_, steps_, finalReport());
    if (series_) spdlog::info("ParaView: {}", fs::absolute(series_->path()).lexically_normal().string());
    if (stopReason.empty()) return true;
    spdlog::warn("Stopped early at t = {:.9g} (endTime {:g}): {}. Output and checkpoint written; set startFrom: "
                 "latestTime in system/controlDict to continue.",
                 time_, control_.endTime, stopReason);
    return false;
}

} // namespace shizuku
