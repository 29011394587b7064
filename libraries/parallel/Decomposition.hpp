#pragma once
// Which process owns which particle: the particles in the order of a space-filling curve
// (HilbertCurve.hpp), cut into one contiguous range per process of equal summed cost. The cuts
// are kept while the cost they give each process stays within `threshold` of the mean (a
// rebalance moves particles, and so costs an exchange); past it they are made again.
//
// Distributed: each process passes its own particles, in any order. Checking the kept cuts needs
// only them and a sum of the P loads; new cuts sort the keys across the processes
// (DistributedSort.hpp) and find each cut in the piece of the curve that holds it. O(n log n +
// P·s) per process for its n particles, never the whole curve.
#include "parallel/Communicator.hpp"

#include <cstdint>
#include <tuple>
#include <vector>

namespace shizuku::parallel {

// A particle's place on the curve; ties (equal curve index) are broken by its serial index.
struct CurveKey {
    std::uint64_t curve, serial;
    bool operator<(const CurveKey& o) const { return std::tie(curve, serial) < std::tie(o.curve, o.serial); }
    bool operator==(const CurveKey& o) const = default;
};

class Decomposition {
public:
    explicit Decomposition(double threshold) : threshold_(threshold) {}

    // This process's particles: `keys` (in any order) and the `cost` of each; the owner of each,
    // 0 .. ranks-1, the same on every process as if one process had cut the whole curve. `ranks`
    // is the number of pieces (comm.size() in a run; any number with a one-process `comm`).
    std::vector<int> assign(const Communicator& comm, const std::vector<CurveKey>& keys,
                            const std::vector<double>& cost, int ranks);

    // Largest cost of a process over the mean, minus 1, of the last assign (after any rebalance).
    double imbalance() const { return imbalance_; }
    int rebalances() const { return rebalances_; }
    double threshold() const { return threshold_; }

private:
    std::vector<CurveKey> newCuts(const Communicator& comm, const std::vector<CurveKey>& keys,
                                  const std::vector<double>& cost, int ranks) const;
    double threshold_;
    std::vector<CurveKey> cuts_; // the first key of ranks 1 .. ranks-1
    double imbalance_ = 0;
    int rebalances_ = 0;
};

} // namespace shizuku::parallel
