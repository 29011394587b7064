// Simulation's side of restart (members declared in Simulation.hpp): continuing a run from its
// checkpoint, the schedules it stored, and writing checkpoints when due. The file format is
// Checkpoint.hpp's.
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "io/PvdSeries.hpp"
#include "parallel/Communicator.hpp"
#include "simulation/Checkpoint.hpp"
#include "simulation/Simulation.hpp"

#include <cmath>
#include <system_error>

namespace shizuku {

namespace fs = std::filesystem;


std::optional<CheckpointState> Simulation::readCheckpointIfRestarting() {
    const RunControl& control = pipeline_.control();
    if (control.startFrom != "latestTime") return std::nullopt;
    const fs::path file = case_.file(checkpointPath({}).string()); // confined: checkpoint/ may be a link
    std::error_code ec;
    if (!fs::exists(file, ec)) {
        spdlog::warn("startFrom latestTime: there is no checkpoint '{}' yet; starting from {}", file.string(),
                     control.initialParticles);
        return std::nullopt;
    }
    CheckpointState state = readCheckpoint(file, particles_, pipeline_.materials().size());
    try {
        pipeline_.integrator().restoreState(state.integratorState);
    } catch (const std::runtime_error& e) {
        throw InputError(file.string(), 0, "", e.what());
    }
    spdlog::info("Restart from {} at t = {:.17g}, step {}", file.string(), state.time, state.steps);
    return state;
}

void Simulation::resumeFrom(const CheckpointState& state) {
    restart_ = state;
    clock_.time = state.time;
    clock_.steps = state.steps;
    outputIndex_ = static_cast<int>(state.outputIndex);
    initialTotals_ = state.initialTotals;
    // The root restored the integrator when it read the file (readCheckpointIfRestarting); the
    // other processes take the same state, which the root's integrator accepted.
    if (!parallel::Communicator::world().root()) pipeline_.integrator().restoreState(state.integratorState);
    // The stored rates are those of the last evaluation, which the next step's first half-kick
    // uses: evaluating them again (at the corrected rather than the predicted velocity, from a
    // re-solved h) would change the run. So the run is not started again: the formulation and
    // the effects resume from the stored state instead.
    evaluator_.resume(clock_.time);
    started_ = true;
}

void Simulation::restoreSchedule(double& nextWrite, double& nextCheckpoint) const {
    if (!restart_) return;
    const RunControl& control = pipeline_.control();
    // The stored times, unless the interval was changed since (then the new one counts from now).
    auto keep = [&](double stored, double& next, double interval) {
        if (interval > 0 && std::isfinite(stored) && stored > clock_.time &&
            stored <= clock_.time + interval + 1e-9 * (interval + std::abs(clock_.time))) {
            next = stored;
        }
    };
    if (control.writeControl == "runTime") keep(restart_->nextWrite, nextWrite, control.writeInterval);
    keep(restart_->nextCheckpoint, nextCheckpoint, control.checkpointInterval);
}

bool Simulation::continuesSeries() {
    if (!restart_) return false;
    openSeries(); // the root's series (the only one a distributed run keeps)
    return true;
}

bool Simulation::outputWrittenAt(double time) const {
    std::vector<char> written{static_cast<char>(series_ && !series_->entries().empty() &&
                                                series_->entries().back().time == time)};
    if (distributed_) distributed_->communicator().broadcast(written); // the root's series
    return written[0] != 0;
}

void Simulation::checkpointIfDue(double nextWrite, double& nextCheckpoint) {
    const RunControl& control = pipeline_.control();
    bool due = control.checkpointEverySteps > 0 &&
               clock_.steps % static_cast<std::uint64_t>(control.checkpointEverySteps) == 0;
    if (control.checkpointInterval > 0 && clock_.time >= nextCheckpoint * (1 - 1e-12)) {
        due = true;
        while (nextCheckpoint <= clock_.time * (1 + 1e-12)) nextCheckpoint += control.checkpointInterval;
    }
    if (due) saveCheckpoint(nextWrite, nextCheckpoint);
}

void Simulation::saveCheckpoint(double nextWrite, double nextCheckpoint) {
    ScopedStage t(timers_, "checkpoint");
    CheckpointState s;
    s.time = clock_.time;
    s.steps = clock_.steps;
    s.nextWrite = nextWrite;
    s.nextCheckpoint = nextCheckpoint;
    s.outputIndex = outputIndex_;
    s.initialTotals = initialTotals_;
    s.integratorState = pipeline_.integrator().saveState();
    Particles scratch;
    const Particles& all = whole(scratch); // under mpirun: gathered on the root in the serial order
    if (writesFiles()) {
        case_.outputDirectory("checkpoint");
        writeCheckpoint(checkpointPath(case_.dir()), all, s);
    }
    // A run continued from this checkpoint starts with a fresh neighbour list: so does this one.
    evaluator_.rebuildNeighbours();
}

} // namespace shizuku
