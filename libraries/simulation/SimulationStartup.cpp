// Simulation's start-up (members declared in Simulation.hpp): what the run starts from, read by
// one process and shared. Under mpirun the root alone reads the checkpoint or the initial
// particles, with every check of a serial run; an error there ends every process with the same
// message (parallel/RootOnly.hpp). Then every process receives the run state (the clock, and a
// checkpoint's schedule, totals and integrator state) and its contiguous share of the particles
// (parallel/ScatterShares.hpp): no process but the root ever holds more than its share.
#include "core/Log.hpp"
#include "parallel/RootOnly.hpp"
#include "parallel/ScatterShares.hpp"
#include "simulation/Simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstdint>

namespace shizuku {

std::size_t Simulation::readStart() {
    const parallel::Communicator& comm = parallel::Communicator::world();
    std::optional<CheckpointState> restart;
    parallel::onRootAlone(comm, [&] {
        restart = readCheckpointIfRestarting();
        if (!restart) readInitialParticles();
    });
    shareRunState(restart);
    const parallel::Share share = parallel::scatterShares(comm, particles_);
    if (restart) resumeFrom(*restart);
    return share.first;
}

void Simulation::shareRunState(std::optional<CheckpointState>& restart) {
    const parallel::Communicator& comm = parallel::Communicator::world();
    if (!comm.distributed()) return;
    // As doubles, integers by their bits: every process gets the root's values exactly. The
    // clock of initial particles (their file's time), or the whole state of a checkpoint.
    const auto bits = [](std::uint64_t v) { return std::bit_cast<double>(v); };
    std::vector<double> v{restart ? 1.0 : 0.0, clock_.time};
    if (restart) {
        const CheckpointState& s = *restart;
        const Totals& t = s.initialTotals;
        v.insert(v.end(), {s.time, bits(s.steps), s.nextWrite, s.nextCheckpoint,
                           bits(static_cast<std::uint64_t>(s.outputIndex)), t.mass, t.momentum[0], t.momentum[1],
                           t.momentum[2], t.kinetic, t.internal, t.potential});
        v.insert(v.end(), s.integratorState.begin(), s.integratorState.end());
    }
    std::vector<char> bytes = parallel::Communicator::toBytes(v);
    comm.broadcast(bytes);
    if (comm.root()) return;
    v = parallel::Communicator::fromBytes<double>(bytes);
    clock_.time = v[1];
    if (v[0] == 0.0) return;
    const auto integer = [](double d) { return std::bit_cast<std::uint64_t>(d); };
    CheckpointState s;
    s.time = v[2];
    s.steps = integer(v[3]);
    s.nextWrite = v[4];
    s.nextCheckpoint = v[5];
    s.outputIndex = static_cast<std::int64_t>(integer(v[6]));
    s.initialTotals = {v[7], {v[8], v[9], v[10]}, v[11], v[12], v[13]};
    s.integratorState.assign(v.begin() + 14, v.end());
    restart = std::move(s);
}

void Simulation::distribute(std::size_t first) {
    const parallel::Communicator& comm = parallel::Communicator::world();
    if (!comm.distributed()) return;
    distributed_ = std::make_unique<parallel::DistributedSearch>(comm, pipeline_.control().rebalanceThreshold);
    // Each process holds its share of the serial order (readStart): the first neighbour search
    // deals them out along the curve.
    distributed_->keepShare(particles_, first);
    evaluator_.distribute(distributed_.get());
    // What each process holds now: its share's particles, and the particles its arrays have room
    // for (their memory; tests/mpi/check_mpi_startup.sh checks that both are the share).
    const std::vector<std::uint64_t> held = comm.allgather(std::vector<std::uint64_t>{
        particles_.size(), particles_.bytes() / std::max<std::size_t>(particles_.bytesPerParticle(), 1)});
    std::string shares;
    for (std::size_t r = 0; r < held.size(); r += 2) shares += fmt::format("{}{} ({})", r ? ", " : "", held[r], held[r + 1]);
    spdlog::info("Distributed run: {} processes (libraries/parallel/README.md); start-up read by the first, each "
                 "process's share of the particles (and the particles its memory holds): {}",
                 comm.size(), shares);
}

} // namespace shizuku
