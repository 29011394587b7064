#include "simulation/RateEvaluator.hpp"

#include "core/FieldNames.hpp"
#include "core/Log.hpp"
#include "simulation/Watchdog.hpp"

#include <algorithm>
#include <limits>

namespace shizuku {

RateEvaluator::RateEvaluator(Pipeline& pipeline, Particles& particles, StageTimers& timers, const Clock& clock,
                             std::filesystem::path crashDir)
    : pipeline_(pipeline), particles_(particles), timers_(timers), clock_(clock), crashDir_(std::move(crashDir)),
      energyChecked_(energyCheckedMaterials(pipeline.materials())),
      effectsReadMoments_(std::ranges::any_of(pipeline.effects(), [](const auto& e) { return e->readsVelocityMoments(); })) {}

double RateEvaluator::supportRatio() const { return pipeline_.kernel().supportRatio(pipeline_.dim()); }

StepContext RateEvaluator::context(bool partial, bool startup) {
    StepContext ctx{particles_, pairs_, pipeline_.kernel(), pipeline_.materials(), time_, partial ? &active_ : nullptr};
    ctx.startup = startup;
    ctx.frame = &frame_;
    ctx.distribution = dist_;
    return ctx;
}

StepContext RateEvaluator::context() { return context(false, false); }

void RateEvaluator::start(double time) {
    time_ = time;
    computeRates(false, true);
    StepContext ctx = context();
    pipeline_.formulation().start(ctx);
    computeRates(false, false);
}

void RateEvaluator::resume(double time) {
    time_ = time;
    StepContext ctx = context();
    pipeline_.formulation().resume(ctx);
    for (const auto& e : pipeline_.effects()) e->restored(ctx);
}

void RateEvaluator::evaluate(double time, EvaluationSet set) {
    time_ = time;
    computeRates(set == EvaluationSet::active, false);
}

void RateEvaluator::afterStep() {
    StepContext ctx = context();
    pipeline_.formulation().afterUpdate(ctx);
}

double RateEvaluator::effectLimit() {
    double dt = std::numeric_limits<double>::infinity();
    const StepContext ctx = context();
    for (const auto& e : pipeline_.effects()) dt = std::min(dt, e->maxTimestep(ctx));
    return dt;
}

void RateEvaluator::checkStep(double dt) {
    checkTimestep(dt, particles_, pairs_, clock_.steps, clock_.time, crashDir_);
}

// The active particles, and the ones whose state they read: every candidate neighbour of an
// active particle (ghosts stand for their owners). The h solve and kernel sums are computed for
// all of these at the current positions, so an active particle sees its neighbours' h, density
// and pressure exactly as a global step would; the other inactive particles are not read by
// anyone in this evaluation and are left as they are.
void RateEvaluator::collectActive() {
    const std::size_t n = particles_.size();
    const double* mask = particles_.scalar(field::timeStepActive);
    active_.clear();
    for (std::size_t i = 0; i < n; ++i) {
        if (mask[i] != 0) active_.push_back(static_cast<std::uint32_t>(i));
    }
    needed_.assign(particles_.total(), 0.0);
    RowReader rows(pairs_);
    for (std::uint32_t i : active_) {
        needed_[i] = 1;
        for (const std::size_t j : rows(i)) needed_[standInSlot(particles_, j)] = 1;
    }
    // Distributed: a remote neighbour of an active particle is solved by the process that owns it
    // (only the marked ones travel: every remote ghost's entry started at 0).
    if (dist_) dist_->foldIntoOwners(particles_, needed_, true, 0.0);
    solved_.clear();
    for (std::size_t i = 0; i < n; ++i) {
        if (needed_[i]) solved_.push_back(static_cast<std::uint32_t>(i));
    }
}

void RateEvaluator::drift(const SlotDrift& drift, const std::vector<std::string>& written, EvaluationSet next) {
    if (!dist_ || next == EvaluationSet::all) return Evaluator::drift(drift, written, next); // the real particles
    // The remote ghosts get what their owners wrote since the last exchange (the kicks, the bins,
    // the rates), the periodic images first as refresh() sends them; then everyone drifts alike.
    particles_.updateGhosts(particles_.fieldNames());
    dist_->exchange(particles_, particles_.fieldNames());
    drift(0, particles_.size(), true);
    dist_->driftRemoteGhosts(particles_, drift, written);
    haloInStep_ = true;
}

void RateEvaluator::sumAcrossRanks(std::vector<double>& values) const {
    if (!dist_ || values.empty()) return;
    const parallel::Communicator& comm = dist_->communicator();
    const std::vector<double> all = comm.allgather(values);
    for (std::size_t k = 0; k < values.size(); ++k) {
        double sum = 0;
        for (std::size_t r = 0; r < static_cast<std::size_t>(comm.size()); ++r) sum += all[r * values.size() + k];
        values[k] = sum;
    }
}

void RateEvaluator::updateGhosts(const std::vector<std::string>& names) {
    particles_.updateGhosts(names);
    if (dist_) dist_->exchange(particles_, names);
}

void RateEvaluator::solveSmoothingLengths(bool partial, bool startup) {
    const double gamma = supportRatio();
    const SmoothingLengthSettings& hSettings = pipeline_.smoothingLength();
    // Fetched afresh after every prepare(): adding ghosts reallocates the fields.
    auto h = [&] { return particles_.scalar(field::smoothingLength); };
    // Reuse the candidate list while the supports at the start values fit its reach; the solve
    // below caps h there and asks for a rebuild if a particle wants more.
    bool fresh = rebuildNeighbours_;
    if (!fresh) {
        ScopedStage t(timers_, "neighbour search");
        // Distributed: every process reuses its list or none does (a rebuild is collective).
        fresh = anyAcrossRanks(!search_.refresh(particles_));
        if (!fresh) fresh = anyAcrossRanks(!search_.covers(particles_, h(), gamma));
    }
    double grow = 1; // widened when a fresh list turns out too short
    const NeighbourSettings& ns = pipeline_.neighbourSettings();
    // From the motion during the last list (before prepare() resets it); none for a forced build
    // (start, checkpoint): a run continued from the checkpoint has no last list, and must decide alike.
    const double allowance = rebuildNeighbours_ ? 0.0 : search_.motionAllowance(ns.reuseSteps);
    SmoothingLengthReport r;
    for (int attempt = 0;; ++attempt) {
        if (fresh) {
            ScopedStage t(timers_, "neighbour search");
            // Only while the list is built: memory held between steps is what a particle costs.
            // The count now: a distributed run's prepare() may have moved particles away.
            std::vector<double> cutoff(particles_.size());
            const double* hs = h();
            for (std::size_t i = 0; i < cutoff.size(); ++i)
                cutoff[i] = grow * ns.cutoff(gamma * hs[i], allowance, particles_.dim());
            search_.prepare(particles_, pipeline_.domain(), cutoff);
            rebuildNeighbours_ = false;
            ++listBuilds_;
            if (search_.lastSearchUsedTree()) ++treeListBuilds_;
        }
        ScopedStage t(timers_, "smoothing length");
        if (partial) collectActive(); // after prepare(), which may have re-sorted the particles
        const double* w = pipeline_.formulation().smoothingWeights(context(partial, startup));
        // ∇·v and |∇×v| for an effect's switches, summed where the h solve visits the neighbours.
        const bool moments = !partial && effectsReadMoments_;
        const VelocityMoments vm = moments ? VelocityMoments::intoFields(particles_) : VelocityMoments{};
        r = solveSmoothingLength(particles_, search_, pipeline_.kernel(), w, hSettings, h(), particles_.scalar(field::kernelSum),
                                 particles_.scalar(field::kernelSumDh), partial ? &solved_ : nullptr,
                                 moments ? &vm : nullptr);
        maxHIterations_ = std::max(maxHIterations_, r.maxIterations);
        hIterations_ += r.iterations; // this process's: the report sums them
        const std::size_t unconvergedHere = r.unconverged;
        if (dist_) { // counted, and the list widened, by every process together
            r.unconverged = dist_->communicator().sum(std::uint64_t(r.unconverged));
            r.needLargerRadius = anyAcrossRanks(r.needLargerRadius);
        }
        if (r.unconverged > 0) {
            spdlog::warn("smoothing length: {} particles did not converge in {} iterations{}", r.unconverged,
                         hSettings.maxIterations,
                         unconvergedHere ? fmt::format(" (e.g. id {})", particles_.ids()[r.worstParticle]) : "");
        }
        if (!r.needLargerRadius) break;
        if (attempt > 30) throw RunError("smoothing length: support kept growing; particles are isolated (set hMax)");
        // A reused list ran out of reach: rebuild around the capped h. A fresh one did: widen it.
        if (fresh) grow *= 1.5;
        fresh = true;
    }
    updateGhosts({field::smoothingLength, field::kernelSum, field::kernelSumDh});
    frame_.update(particles_, pipeline_.kernel()); // ghosts included: after their h is updated
    pairCount_ += r.neighbours;
    hSolved_ += partial ? solved_.size() : particles_.size();
}

void RateEvaluator::computeRates(bool partial, bool startup) {
    // Between two evaluations of the active particles (or after drift(), which sent every change)
    // the halo sends only what changed: nothing but the passes of a global evaluation (the zeroed
    // rates) writes a remote ghost's fields.
    if (dist_) dist_->sendChanges(pipeline_.integrator().evaluatesSubsets(), partial && (lastPartial_ || haloInStep_));
    lastPartial_ = partial;
    haloInStep_ = false;
    solveSmoothingLengths(partial, startup);
    StepContext ctx = context(partial, startup);
    PairTerms pairTerms; // what the effects hand to the force loop in this evaluation
    ctx.pairTerms = &pairTerms;
    Formulation& formulation = pipeline_.formulation();
    const auto& effects = pipeline_.effects();
    const auto& names = pipeline_.effectNames();
    {
        ScopedStage t(timers_, "state (EOS)");
        formulation.computeState(ctx);
        updateGhosts(formulation.ghostFields());
    }
    {
        ScopedStage t(timers_, "watchdog"); // ρ, P, c, h of the state pass, before any force uses them
        checkParticles(particles_, pairs_, clock_.steps, time_, "the state (EOS) pass", crashDir_, energyChecked_);
    }
    for (std::size_t e = 0; e < effects.size(); ++e) {
        ScopedStage t(timers_, "effect " + names[e]);
        effects[e]->prepare(ctx);
        updateGhosts(effects[e]->ghostFields());
    }
    {
        ScopedStage t(timers_, "forces");
        const std::size_t n = particles_.total();
        std::vector<double*> rates{particles_.component(field::acceleration, 0),
                                   particles_.component(field::acceleration, 1),
                                   particles_.component(field::acceleration, 2),
                                   particles_.scalar(field::energyRate), particles_.scalar(field::signalVelocity)};
        for (const auto& e : pipeline_.evolved()) rates.push_back(particles_.scalar(e.rate));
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
        formulation.computeRates(ctx);
    }
    for (std::size_t e = 0; e < effects.size(); ++e) {
        ScopedStage t(timers_, "effect " + names[e]);
        effects[e]->addRates(ctx);
    }
    for (std::size_t e = 0; e < effects.size(); ++e) {
        ScopedStage t(timers_, "effect " + names[e]);
        effects[e]->constrainRates(ctx);
    }
    ++evaluations_;
    particleUpdates_ += partial ? active_.size() : particles_.size();
    ScopedStage t(timers_, "watchdog");
    checkParticles(particles_, pairs_, clock_.steps, time_, "the rate evaluation", crashDir_, energyChecked_);
}

} // namespace shizuku
