#pragma once
// A process's part of a distributed run's neighbour search (neighbours/SearchDistribution.hpp):
// migration of particles to their owners, the halo of remote particles, and the exchange of
// their fields between the passes.
//
// The serial run's order. Every particle carries a key: its index in the serial run's storage
// (the order of the serial cell sort, which is stable, so the key of the last sort orders the
// next one), and for a periodic image the serial run's creation order of images (which pass,
// whose image, which side). Each process stores its particles in key order, and the cell grid
// enters every slot (real, image, remote) into its cell in key order over the serial run's grid
// box and cell count. So each candidate row lists the same neighbours in the same order as the
// serial run's, and every sum over neighbours is the serial run's arithmetic: the results are
// the serial ones bit for bit (as long as each row's index differences fit the list's 16-bit
// near entries in both runs, i.e. fewer than 32768 slots; beyond that rows are split into near
// and far entries differently and sums agree to round-off).
//
// Ownership (Decomposition.hpp) follows a Hilbert curve over the particles' box, cut by the
// measured cost (candidate count + 1 per particle), and is independent of the keys.
#include "neighbours/SearchDistribution.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/Decomposition.hpp"
#include "parallel/HaloChanges.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace shizuku::parallel {

class DistributedSearch final : public SearchDistribution {
public:
    DistributedSearch(const Communicator& comm, double imbalanceThreshold);

    // p holds this process's contiguous share of the serial run's storage order, from serial
    // index `first` (scatterShares, ScatterShares.hpp: the root read the file and sent it):
    // takes their keys; the next prepare() migrates.
    void keepShare(Particles& p, std::size_t first);
    // After Particles::updateGhosts(names): the owners send those fields to their remote ghosts.
    void exchange(Particles& p, const std::vector<std::string>& names);
    // Individual time steps: `remember` keeps what each exchange sent (HaloChanges.hpp), and with
    // `changesOnly` the exchanges send only the values that changed since. Exact as long as no
    // process writes its remote ghosts' fields in between: the rate evaluation zeroes every
    // slot's rates in a global evaluation only, so the evaluator asks for changes only between
    // two evaluations of the active particles.
    void sendChanges(bool remember, bool changesOnly) {
        remember_ = remember;
        changesOnly_ = remember && changesOnly;
    }

    // Individual time steps, right after an exchange of every field: applies `drift` (slots
    // [first, last), with positions or without) to the remote ghosts, as every process applied it
    // to its own particles, and remembers the owners' drifted values of `written` as sent, so
    // that the next exchanges send them only where something else changed them. A remote ghost
    // that is a periodic image is drifted without its position (the owner's image is its
    // particle's drifted position plus the shift), which the next exchange sends.
    void driftRemoteGhosts(Particles& p, const std::function<void(std::size_t, std::size_t, bool)>& drift,
                           const std::vector<std::string>& written);

    // Per-slot values (indexed like p's slots) along the halo, for individual time steps
    // (RemoteGhostValues.cpp): each remote ghost's entry becomes its owner's; or each remote
    // ghost's entry goes back to its owner, which keeps the larger (or smaller) of the two, and the
    // real particles whose entry changed are returned (in index order). Only the entries that moved
    // from their start travel: the start is `start` for every remote ghost when given, else the
    // owner's entry of the last toRemoteGhosts (then, as the limiter does, toRemoteGhosts comes
    // first in the same halo, and between folds the owners' entries move only the fold's way).
    void toRemoteGhosts(const Particles& p, std::vector<double>& perSlot);
    std::vector<std::uint32_t> foldIntoOwners(const Particles& p, std::vector<double>& perSlot, bool larger,
                                              std::optional<double> start = std::nullopt);

    // The serial order of every slot (real particles first; see above), for gathering output.
    const std::vector<std::uint64_t>& keys() const { return keys_; }
    const Communicator& communicator() const { return comm_; }
    const Decomposition& decomposition() const { return decomposition_; }
    // Halo statistics, this process: remote ghosts now, bytes sent in all.
    std::size_t remoteGhosts() const { return recvTotal_; }
    std::uint64_t bytesSent() const { return bytesSent_; }

    double maxAcrossRanks(double value) const override { return comm_.max(value); }
    std::size_t sumAcrossRanks(std::size_t value) const override { return comm_.sum(std::uint64_t{value}); }
    bool anyAcrossRanks(bool value) const override { return comm_.any(value); }
    CellGrid::Bounds uniteBounds(const CellGrid::Bounds& local, int dim) const override;
    void migrate(Particles& p, std::vector<double>& cutoff, const CellGrid& realsGrid,
                 const NeighbourList& previous) override;
    void addRemote(Particles& p, std::vector<double>& cutoff, const CellGrid& grid,
                   std::vector<std::uint32_t>& gridOrder) override;
    void refreshRemote(Particles& p) override { exchange(p, p.fieldNames()); }

private:
    void exchangeChanges(Particles& p, const std::vector<std::string>& names); // HaloChanges.cpp
    const Communicator& comm_;
    Decomposition decomposition_;
    std::vector<std::uint64_t> keys_;                 // per slot
    std::vector<std::vector<std::uint32_t>> sendTo_;  // per rank: the local slots it receives
    std::vector<std::size_t> recvCount_;              // per rank: remote ghosts from it, in rank order
    std::size_t recvFirst_ = 0, recvTotal_ = 0;
    std::uint64_t bytesSent_ = 0;
    bool remember_ = false, changesOnly_ = false;
    HaloChanges sent_; // what the remote ghosts hold, while remember_
    // RemoteGhostValues.cpp: per rank, the entries toRemoteGhosts last sent along its route and
    // received along the route from it; per remote ghost, where its entry started for the folds.
    std::vector<std::vector<double>> valuesSent_, valuesReceived_;
    std::vector<double> foldStart_;
};

// Keys (see above): a real particle's is its serial index times 8; an image's adds which
// passes made it (bit k: the image across periodic direction k) above and which sides below.
std::uint64_t realKey(std::uint64_t serialIndex);
std::uint64_t serialIndexOf(std::uint64_t key);
std::uint64_t imageKey(std::uint64_t ownerKey, const std::array<double, 3>& shift, int dim);
bool isImageKey(std::uint64_t key);

} // namespace shizuku::parallel
