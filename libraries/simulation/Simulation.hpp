#pragma once
// A run of a case: the Pipeline of its models, the particles, the clock, the RateEvaluator that
// makes the rates, and the loop that calls the integrator's advance() to endTime, writing output
// and checkpoints when due, reporting progress and, at the end, where the time went.
//   Pipeline (assembled once) -> RateEvaluator (rates of a state) -> Integrator::advance (a step)
// Only the models the case names are built (effects not listed in constant/physics do not exist).
#include "core/Particles.hpp"
#include "core/Timers.hpp"
#include "parallel/DistributedSearch.hpp"
#include "simulation/Checkpoint.hpp"
#include "simulation/Diagnostics.hpp"
#include "simulation/Pipeline.hpp"
#include "simulation/RateEvaluator.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace shizuku {

class PvdSeries;
class RunFunctions;

class Simulation {
public:
    // Assembles the case (Pipeline), declares the fields and reads the initial particles, or the
    // checkpoint of a run it continues (startFrom: latestTime).
    explicit Simulation(const Case& c);
    ~Simulation();

    // The start-up checks of Pipeline::checkStartup (run() and sphSolve -validate make them).
    void checkStartup() const { pipeline_.checkStartup(); }
    // Starts the run: the start-up evaluations (RateEvaluator::start) and the integrator's
    // start; nothing for a run continued from a checkpoint, or one already started. run() and
    // step() call it.
    void initialise();
    // One advance() of the integrator, not past `until`; returns the time advanced.
    double step(double until);
    // To endTime, writing output when due; logs progress and the final report. False when it
    // stopped early on request (StopRequest.hpp: a signal or the case's `stop` file), after
    // writing an output and a checkpoint at the time reached.
    bool run();
    // Evaluates the rates of the current state, every particle (for tests and benchmarks).
    void computeRates() { evaluator_.evaluate(clock_.time); }

    double time() const { return clock_.time; }
    std::uint64_t steps() const { return clock_.steps; }
    Particles& particles() { return particles_; }
    const Particles& particles() const { return particles_; }
    // The step's candidate pairs: a superset of the pairs within support (see NeighbourSearch).
    const NeighbourList& pairs() const { return evaluator_.pairs(); }
    const NeighbourSearch& neighbourSearch() const { return evaluator_.neighbourSearch(); }
    const RateEvaluator& evaluator() const { return evaluator_; }
    const StageTimers& timers() const { return timers_; }
    const RunControl& control() const { return pipeline_.control(); }
    Formulation& formulation() { return pipeline_.formulation(); }
    const Formulation& formulation() const { return pipeline_.formulation(); }
    const Integrator& integrator() const { return pipeline_.integrator(); }
    const Kernel& kernel() const { return pipeline_.kernel(); }
    const Materials& materials() const { return pipeline_.materials(); }
    const std::vector<std::unique_ptr<Effect>>& effects() const { return pipeline_.effects(); }
    std::string pipeline() const { return pipeline_.describe(particles_); } // the start-up description
    std::string finalReport() const; // timings per stage and work done
    // Conserved totals, the effects' potential energies included.
    // Under mpirun: the totals over every process (summed on the root in the serial run's order).
    Totals totals() const;
    const Totals& initialTotals() const { return initialTotals_; }
    std::uint64_t pairCount() const { return evaluator_.pairCount(); }
    std::uint64_t particleUpdates() const { return evaluator_.particleUpdates(); }
    std::uint64_t listBuilds() const { return evaluator_.listBuilds(); } // neighbour lists built so far
    // Writes VTK/<case>_<index>.vtp and updates VTK/<case>.pvd.
    void writeOutput();
    // Under mpirun: this process's part of the run (null: serial). Every process runs the same
    // loop; the root gathers the particles for output and checkpoints and alone writes files.
    const parallel::DistributedSearch* distributed() const { return distributed_.get(); }

private:
    // Start-up (SimulationStartup.cpp): the root alone reads the checkpoint (startFrom:
    // latestTime) or else the initial particles; under mpirun each process then receives its
    // share and the run state. Returns the serial index of this process's first particle.
    std::size_t readStart();
    void readInitialParticles();
    void shareRunState(std::optional<CheckpointState>& restart); // the root's clock and checkpoint state
    void distribute(std::size_t first); // under mpirun: the search over this process's share
    bool writesFiles() const { return !distributed_ || distributed_->communicator().root(); }
    // The real particles as the serial run stores them: on the root of a distributed run every
    // process's, gathered in the serial order; elsewhere none; serial: the particles themselves.
    const Particles& whole(Particles& scratch) const;
    void openSeries();

    // Restart (SimulationRestart.cpp). restart_ holds what the checkpoint said when the run
    // continues one (startFrom: latestTime); the particles and the clock were read from it.
    // The root (or the serial run) reads the checkpoint into the particles and checks that the
    // integrator takes its state; every process then resumes from that state.
    std::optional<CheckpointState> readCheckpointIfRestarting();
    void resumeFrom(const CheckpointState& state);
    void restoreSchedule(double& nextWrite, double& nextCheckpoint) const;
    // Opens the series of a run continued from a checkpoint (cut back to what it listed then)
    // and says true: such a run writes no output at its start, the run before it did.
    bool continuesSeries();
    bool outputWrittenAt(double time) const; // the series' last entry is at `time`
    void checkpointIfDue(double nextWrite, double& nextCheckpoint);
    void saveCheckpoint(double nextWrite, double nextCheckpoint);
    std::optional<CheckpointState> restart_;

    const Case& case_;
    Pipeline pipeline_;
    Particles particles_;
    Clock clock_;
    StageTimers timers_;
    RateEvaluator evaluator_;
    std::unique_ptr<parallel::DistributedSearch> distributed_;
    std::unique_ptr<PvdSeries> series_;
    std::unique_ptr<RunFunctions> functions_; // system/functions (probes); null when none listed
    double chosenDt_ = 0; // the last step's dt as the criteria chose it, before landing on an output
    int outputIndex_ = 0;
    Totals initialTotals_;
    bool started_ = false; // the start-up evaluations were made (or the run continues a checkpoint)
};

} // namespace shizuku
