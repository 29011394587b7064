#pragma once
// What a model's own loop over the particles needs of the other processes of a distributed run:
// an iteration that reads its neighbours' values (Y-DISPH's EOS reconciliation), a linear solve
// over every particle (its Newton step), an energy ledger (heating, cooling) or an interpolation
// at points (probes). The evaluation's passes get
// this from RateEvaluator; a loop a model runs by itself between them asks here:
//   - the ghosts' copies of the fields it changed: the periodic images (Particles::updateGhosts)
//     and the remote ghosts, sent by their owners (DistributedSearch::exchange);
//   - decisions taken together (max, any), so every process iterates as often as the serial run;
//   - exact sums (core/ExactSum.hpp): every process adds its terms into a long accumulator, the
//     accumulators are added as integers in one reduction of ExactSum::words values and rounded
//     once, so the sum is the same bits whatever the order of the terms and however they are
//     shared: the serial run's, at O(1) communication (a reduction of partial sums in doubles
//     would give other bits on another number of processes);
//   - per-slot arrays along the halo (toRemoteGhosts): a linear solver's iterate (Y-DISPH's
//     Newton step, parallel/BiCGSTAB.hpp).
// Serial (no distribution): every operation is the serial one. No <mpi.h> here (Communicator.hpp).
#include "core/ExactSum.hpp"
#include "core/Particles.hpp"
#include "parallel/Communicator.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace shizuku::parallel {

class DistributedSearch;

class Collective {
public:
    Collective() = default; // a serial run
    // Null: a serial run.
    explicit Collective(DistributedSearch* distribution) : dist_(distribution), halo_(distribution) {}
    // Reductions and gathers only (updateGhosts and refreshRemote are refused: a logic error).
    explicit Collective(const DistributedSearch* distribution) : dist_(distribution) {}
    bool distributed() const { return dist_ != nullptr; }
    bool root() const;
    const Communicator& communicator() const;

    // Particles::updateGhosts(names), then the remote ghosts' copies from their owners.
    void updateGhosts(Particles& p, const std::vector<std::string>& names) const;
    // The remote ghosts' copies only, of whatever their owners' slots hold now (the periodic
    // images are left as they are): after an update of the real particles that the serial run
    // does not copy to its images either (positions between the integrator's advance and the
    // next evaluation), so that a remote ghost holds what the serial run's slot holds.
    void refreshRemote(Particles& p, const std::vector<std::string>& names) const;

    double max(double v) const;
    bool any(bool v) const;

    // The serial run's storage index of the particle that slot s stands for (a ghost's owner's).
    std::uint64_t serialIndex(const Particles& p, std::size_t s) const;
    // The serial run's order of slot s among all slots (images after every real particle).
    std::uint64_t serialOrder(std::size_t s) const;

    // The terms of every process summed exactly and rounded once (ExactSum): the same bits for any
    // order and sharing of the terms, so the serial run's sum; the same value on every process.
    double sum(std::span<const double> terms) const;
    // Each accumulator becomes the sum of its counterparts on every process (one reduction for all).
    void sum(std::span<ExactSum> sums) const;

    // perSlot (one entry per slot, real particles first): each remote ghost's entry becomes its
    // owner's (DistributedSearch::toRemoteGhosts); the periodic images' entries are left alone.
    // Serial: nothing. Refused through a read-only distribution, as updateGhosts is.
    void toRemoteGhosts(const Particles& p, std::vector<double>& perSlot) const;

    // Every process's records on every process, concatenated in rank order.
    template <class T> std::vector<T> allgather(const std::vector<T>& mine) const {
        return dist_ ? communicator().allgather(mine) : mine;
    }
    // Every process's records on the root, concatenated in rank order; nothing elsewhere.
    template <class T> std::vector<T> gatherOnRoot(const std::vector<T>& mine) const {
        if (!dist_) return mine;
        std::vector<T> all;
        for (const auto& bytes : communicator().gather(Communicator::toBytes(mine))) {
            const std::vector<T> part = Communicator::fromBytes<T>(bytes);
            all.insert(all.end(), part.begin(), part.end());
        }
        return all;
    }
    // The root's value on every process.
    double broadcast(double v) const;

private:
    DistributedSearch& halo() const;
    const DistributedSearch* dist_ = nullptr;
    DistributedSearch* halo_ = nullptr;
};

} // namespace shizuku::parallel
