#pragma once
// The rates of a state, as the integrators ask for them (sph/Evaluator.hpp):
//   neighbour search -> smoothing length -> formulation state (EOS) -> effects' preparation
//     -> formulation rates -> effects' rates -> effects' constraints
// with the watchdog after the state and after the rates. For individual time steps it evaluates
// the active particles only, with h and the kernel sums solved for them and the neighbours they
// read. It owns the neighbour search and the counters of the work done; the models are the
// Pipeline's, the particles and the clock the run's.
#include "core/Timers.hpp"
#include "neighbours/NeighbourSearch.hpp"
#include "parallel/DistributedSearch.hpp"
#include "simulation/Pipeline.hpp"
#include "sph/Evaluator.hpp"
#include "sph/KernelFrame.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace shizuku {

class RateEvaluator final : public Evaluator {
public:
    // `clock` gives the step count in the watchdog's messages; crash reports go to `crashDir`.
    RateEvaluator(Pipeline& pipeline, Particles& particles, StageTimers& timers, const Clock& clock,
                  std::filesystem::path crashDir);

    void evaluate(double time, EvaluationSet set = EvaluationSet::all) override;
    double effectLimit() override;
    void checkStep(double dt) override;
    double minAcrossRanks(double value) const override {
        return dist_ ? dist_->communicator().min(value) : value;
    }
    double maxAcrossRanks(double value) const override { return dist_ ? dist_->maxAcrossRanks(value) : value; }
    bool anyAcrossRanks(bool v) const override { return dist_ ? dist_->anyAcrossRanks(v) : v; }
    void sumAcrossRanks(std::vector<double>& values) const override;
    void toRemoteGhosts(std::vector<double>& perSlot) override {
        if (dist_) dist_->toRemoteGhosts(particles_, perSlot);
    }
    std::vector<std::uint32_t> foldIntoOwners(std::vector<double>& perSlot, bool larger) override {
        return dist_ ? dist_->foldIntoOwners(particles_, perSlot, larger) : std::vector<std::uint32_t>{};
    }
    void drift(const SlotDrift& drift, const std::vector<std::string>& written, EvaluationSet next) override;
    Particles& particles() override { return particles_; }
    const NeighbourList& pairs() const override { return pairs_; }
    double supportRatio() const override;
    const std::vector<EvolvedField>& evolved() const override { return pipeline_.evolved(); }
    const std::vector<char>& energyLimitedMaterials() const override { return energyChecked_; }

    // The start of a run at `time`: the start-up evaluation (StepContext::startup), the
    // formulation's start(), and an evaluation of the state it made.
    void start(double time);
    // A run continued from a checkpoint at `time`: the formulation's resume() and the effects'
    // restored(); nothing is evaluated (the stored rates are the ones the next step uses).
    void resume(double time);
    // After an integrator's advance(): the formulation's afterUpdate() on the new state.
    void afterStep();
    // The next evaluation builds a fresh neighbour list (after a checkpoint: a run continued
    // from it starts with a fresh list, and so must this one for the two to stay identical).
    void rebuildNeighbours() { rebuildNeighbours_ = true; }

    const NeighbourSearch& neighbourSearch() const { return search_; }
    // A distributed run: this process's part of the search, the halo exchanged after every
    // update of the ghosts, and every decision on the neighbour list taken by all processes
    // together (libraries/parallel). Not owned; null: serial.
    void distribute(parallel::DistributedSearch* d) {
        dist_ = d;
        search_.distribute(d);
    }
    // The kernel constants every pass of an evaluation reads (1/H, gradient norms).
    const KernelFrame& kernelFrame() const { return frame_; }
    // A context for a pass over the current state, at the time last evaluated.
    StepContext context();

    // Work done, summed over the evaluations.
    std::uint64_t evaluations() const { return evaluations_; }
    std::uint64_t pairCount() const { return pairCount_; }
    // Particles whose rates were computed (particles x evaluations with global steps).
    std::uint64_t particleUpdates() const { return particleUpdates_; }
    std::uint64_t hSolved() const { return hSolved_; } // particles whose h was solved
    std::uint64_t listBuilds() const { return listBuilds_; }
    // Of those, the lists whose candidates the k-d tree found (neighbours/NeighbourSearch.hpp).
    std::uint64_t treeListBuilds() const { return treeListBuilds_; }
    int maxHIterations() const { return maxHIterations_; }
    std::uint64_t hIterations() const { return hIterations_; } // Σ iterations over hSolved()

private:
    void computeRates(bool partial, bool startup);
    void solveSmoothingLengths(bool partial, bool startup);
    void collectActive();
    StepContext context(bool partial, bool startup);
    // Particles::updateGhosts, and in a distributed run the remote ghosts' fields from their owners.
    void updateGhosts(const std::vector<std::string>& names);

    Pipeline& pipeline_;
    Particles& particles_;
    StageTimers& timers_;
    const Clock& clock_;
    std::filesystem::path crashDir_;
    NeighbourSearch search_;
    parallel::DistributedSearch* dist_ = nullptr;
    const NeighbourList& pairs_ = search_.candidates(); // what every pass iterates over
    KernelFrame frame_; // made after each h solve
    std::vector<char> energyChecked_; // per material: its EOS reads u (Watchdog.hpp's energyCheckedMaterials)
    bool effectsReadMoments_; // an effect reads the h solve's velocity moments (fixed when assembled)
    bool rebuildNeighbours_ = true;
    bool lastPartial_ = false; // the last evaluation was of the active particles only
    bool haloInStep_ = false;  // drift() left every remote ghost with its owner's values since
    double time_ = 0; // of the state last evaluated
    std::vector<std::uint32_t> active_; // the active real particles, in index order
    std::vector<std::uint32_t> solved_; // active_ and the particles they read (h solve)
    std::vector<double> needed_;        // scratch of collectActive(), per slot (remote ghosts: for their owners)
    std::uint64_t evaluations_ = 0, pairCount_ = 0, particleUpdates_ = 0, hSolved_ = 0, listBuilds_ = 0;
    std::uint64_t treeListBuilds_ = 0;
    int maxHIterations_ = 0;
    std::uint64_t hIterations_ = 0;
};

} // namespace shizuku
