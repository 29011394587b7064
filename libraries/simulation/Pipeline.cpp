#include "simulation/Pipeline.hpp"

#include "core/Log.hpp"
#include "core/Plugins.hpp"
#include "core/Threads.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <cmath>

namespace shizuku {

namespace {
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
        ParamSpec::real("rebalanceThreshold", 0.1,
                        "under mpirun: the processes' domains are cut again when the largest load exceeds the "
                        "mean by more than this fraction (libraries/parallel/README.md)")
            .above(0),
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


Pipeline::Pipeline(const Case& c) : case_(c) {
    readControl();
    buildModels();
    checkIndividualTimeSteps();
    // The pair terms the formulation's force loop evaluates for the effects (sph/PairTerms.hpp):
    // chosen here, once, so that a scene without such an effect runs the plain loop.
    if (formulation_->evaluatesPairTerms()) {
        for (const auto& e : effects_) e->usePairTerms();
    }
    c.requireAllRead();
}

Pipeline::~Pipeline() = default;

void Pipeline::readControl() {
    const Case& c = case_;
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
        control_.rebalanceThreshold = p.real("rebalanceThreshold");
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
}

void Pipeline::buildModels() {
    const Case& c = case_;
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
}

// A model that assumes every particle is evaluated at every step would silently do the wrong
// thing with individual time steps: the combination is refused here.
void Pipeline::checkIndividualTimeSteps() const {
    if (!integrator_->evaluatesSubsets()) return;
    const Dictionary integrator = case_.schemes().sub("integrator");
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

void Pipeline::declareFields(Particles& p) {
    formulation_->declareFields(p);
    // Effects learn what the formulation promises about its state before they declare theirs.
    const StateContract contract = formulation_->stateContract();
    std::vector<const Effect*> all;
    for (const auto& e : effects_) all.push_back(e.get());
    for (const auto& e : effects_) {
        e->bindEffects(all);
        e->bind(contract);
        e->declareFields(p);
    }
    evolved_ = formulation_->evolvedFields();
    integrator_->declareFields(p, evolved_);
}

void Pipeline::checkStartup() const {
    if (std::string why = formulation_->materialsLimitation(materials_); !why.empty()) {
        throw case_.schemes().sub("formulation").error("type", why);
    }
    for (const auto& e : effects_) e->checkMaterials(materials_);
}

Totals Pipeline::totals(const Particles& p) const {
    Totals t = computeTotals(p);
    for (const auto& e : effects_) t.potential += e->potentialEnergy(p);
    return t;
}

std::string Pipeline::describe(const Particles& p) const {
    std::string s = fmt::format("Case {} ({}D, {} particles, {})\n", case_.name(), dim_, p.size(),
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

} // namespace shizuku
