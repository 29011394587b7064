#pragma once
// A case assembled into a running pipeline:
//   particles -> neighbour search -> smoothing length -> formulation state (EOS)
//     -> formulation rates + effects' rates -> integrator -> output when due
// Only the models the case names are built (effects not listed in constant/physics do not exist).
#include "core/Particles.hpp"
#include "core/Timers.hpp"
#include "eos/Materials.hpp"
#include "formulations/Formulation.hpp"
#include "integrators/BlockTimeSteps.hpp"
#include "integrators/Integrator.hpp"
#include "kernels/Kernel.hpp"
#include "neighbours/NeighbourSearch.hpp"
#include "neighbours/NeighbourSettings.hpp"
#include "neighbours/SmoothingLength.hpp"
#include "physics/Effect.hpp"
#include "simulation/Case.hpp"
#include "simulation/Checkpoint.hpp"
#include "simulation/Diagnostics.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace shizuku {

class PvdSeries;
class RunFunctions;

struct RunControl {
    double endTime = 0;
    std::string writeControl = "runTime"; // runTime | timeStep | none
    double writeInterval = 0;             // simulated time, or steps for timeStep
    long maxSteps = 0;                    // 0: unlimited
    int threads = 0;                      // 0: OpenMP default
    double progressSeconds = 5;           // wall seconds between progress lines
    std::string initialParticles = "0/particles.vtp";
    std::string startFrom = "startTime";  // startTime | latestTime (continue from checkpoint/)
    double checkpointInterval = 0;        // simulated time between checkpoints (0: none)
    long checkpointEverySteps = 0;        // steps between checkpoints (0: none); always one at the end
    static ParamList params();
};

class Simulation {
public:
    // Assembles the case: loads plugins, builds every model it names, reads the initial
    // particles. Every dictionary key must have been read (typos are InputErrors).
    explicit Simulation(const Case& c);
    ~Simulation();

    // The start-up checks that need the assembled case and the run makes before its first
    // evaluation (formulation x EOS, the materials effects name). The constructor has made the others (walls x formulation,
    // individual time steps x models, the domain caveats such as periodic box x gravity); run()
    // calls this, and sphSolve -validate calls it instead of running: one set of checks, one
    // message. InputError naming system/sphSchemes' formulation.
    void checkStartup() const;
    // Computes the initial rates; called once before stepping (run() does it).
    void initialise();
    // One step of the integrator with the stable time step clipped to `until`.
    double step(double until);
    // To endTime, writing output when due; logs progress and the final report. False when it
    // stopped early on request (StopRequest.hpp: a signal or the case's `stop` file), after
    // writing an output and a checkpoint at the time reached.
    bool run();

    void computeRates();

    double time() const { return time_; }
    std::uint64_t steps() const { return steps_; }
    Particles& particles() { return particles_; }
    const Particles& particles() const { return particles_; }
    // The step's candidate pairs: a superset of the pairs within support (see NeighbourSearch).
    const NeighbourList& pairs() const { return pairs_; }
    const NeighbourSearch& neighbourSearch() const { return search_; }
    const StageTimers& timers() const { return timers_; }
    const RunControl& control() const { return control_; }
    Formulation& formulation() { return *formulation_; }
    const Integrator& integrator() const { return *integrator_; }
    const Kernel& kernel() const { return *kernel_; }
    const Materials& materials() const { return materials_; }
    const std::vector<std::unique_ptr<Effect>>& effects() const { return effects_; }
    std::string pipeline() const;      // the start-up description
    std::string finalReport() const;   // timings per stage and work done
    // Conserved totals, the effects' potential energies included.
    Totals totals() const;
    const Totals& initialTotals() const { return initialTotals_; }
    std::uint64_t pairCount() const { return pairCount_; }
    // Particles whose rates were computed, summed over the evaluations (particles x evaluations
    // with global steps; the active ones only with individual time steps).
    std::uint64_t particleUpdates() const { return particleUpdates_; }
    std::uint64_t listBuilds() const { return listBuilds_; } // prepare() calls so far
    double timestep() const;
    // Writes VTK/<case>_<index>.vtp and updates VTK/<case>.pvd.
    void writeOutput();

private:
    void readInitialParticles();
    void solveSmoothingLengths(bool partial);
    StepContext context();
    void openSeries();

    // Individual time steps (the integrator's blockTimeSteps(); null with global steps).
    double blockStep(double until);
    BlockStepHost blockHost();
    void collectActive();
    BlockTimeSteps* blocks_ = nullptr;
    std::vector<std::uint32_t> active_;                   // the active real particles, in index order
    std::vector<std::uint32_t> solved_;                   // active_ and the particles they read (h solve)
    std::vector<char> needed_;                            // scratch of collectActive()
    const std::vector<std::uint32_t>* activeList_ = nullptr; // &active_ during a partial evaluation

    // Restart (defined in Checkpoint.cpp). restart_ holds what the checkpoint said when the run
    // continues one (startFrom: latestTime); the particles and time_ were read from it.
    bool readCheckpointIfRestarting();
    void restoreSchedule(double& nextWrite, double& nextCheckpoint) const;
    // Opens the series of a run continued from a checkpoint (cut back to what it listed then)
    // and says true: such a run writes no output at its start, the run before it did.
    bool continuesSeries();
    bool outputWrittenAt(double time) const; // the series' last entry is at `time`
    void checkpointIfDue(double nextWrite, double& nextCheckpoint);
    void saveCheckpoint(double nextWrite, double nextCheckpoint);
    std::optional<CheckpointState> restart_;

    const Case& case_;
    RunControl control_;
    int dim_ = 1;
    std::unique_ptr<Kernel> kernel_;
    std::unique_ptr<Formulation> formulation_;
    std::unique_ptr<Integrator> integrator_;
    std::vector<std::unique_ptr<Effect>> effects_;
    std::vector<std::string> effectNames_;
    std::string caveats_; // the effects' domainCaveat()s, for the final report
    Materials materials_;
    Domain domain_;
    SmoothingLengthSettings hSettings_;
    Particles particles_;
    NeighbourSettings neighbourSettings_;
    NeighbourSearch search_;
    const NeighbourList& pairs_ = search_.candidates(); // what every pass iterates over
    // Set after a checkpoint is written: a run continued from it starts with a fresh list, and
    // so must this one for the two to stay identical bit for bit.
    bool rebuildNeighbours_ = true;
    std::uint64_t listBuilds_ = 0;
    StageTimers timers_;
    std::vector<EvolvedField> evolved_;
    std::unique_ptr<PvdSeries> series_;
    std::unique_ptr<RunFunctions> functions_; // system/functions (probes); null when none listed
    double time_ = 0;
    double chosenDt_ = 0; // the last step's dt as the criteria chose it, before landing on an output
    std::uint64_t steps_ = 0;
    std::uint64_t pairCount_ = 0; // summed over rate evaluations
    std::uint64_t evaluations_ = 0;
    std::uint64_t particleUpdates_ = 0;
    std::uint64_t hSolved_ = 0; // particles whose h was solved, summed over the evaluations
    int outputIndex_ = 0;
    int maxHIterations_ = 0;
    Totals initialTotals_;
    bool initialised_ = false;
};

} // namespace shizuku
