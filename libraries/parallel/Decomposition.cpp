#include "parallel/Decomposition.hpp"

#include "parallel/DistributedSort.hpp"

#include <algorithm>

namespace shizuku::parallel {

namespace {
// The owner of a key: the number of cuts at or before it.
std::vector<int> owners(const std::vector<CurveKey>& keys, const std::vector<CurveKey>& cuts) {
    std::vector<int> o(keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
        o[i] = static_cast<int>(std::upper_bound(cuts.begin(), cuts.end(), keys[i]) - cuts.begin());
    }
    return o;
}
// The loads of the ranks over every process, and the largest over the mean, minus 1; `count`
// the particles of every process (summed with the loads: one reduction).
double imbalanceOf(const Communicator& comm, const std::vector<int>& owner, const std::vector<double>& cost, int ranks,
                   std::uint64_t* count = nullptr) {
    std::vector<double> load(ranks + 1, 0.0);
    for (std::size_t i = 0; i < owner.size(); ++i) load[owner[i]] += cost[i];
    load[ranks] = static_cast<double>(owner.size());
    comm.sum(load);
    if (count) *count = static_cast<std::uint64_t>(load[ranks]);
    load.pop_back();
    double total = 0;
    for (double l : load) total += l;
    const double mean = total / ranks;
    return mean > 0 ? *std::max_element(load.begin(), load.end()) / mean - 1 : 0.0;
}
struct Placed {
    CurveKey key;
    double cost;
};
struct ByKey {
    bool operator()(const Placed& a, const Placed& b) const { return a.key < b.key; }
};
} // namespace

std::vector<int> Decomposition::assign(const Communicator& comm, const std::vector<CurveKey>& keys,
                                       const std::vector<double>& cost, int ranks) {
    if (static_cast<int>(cuts_.size()) == ranks - 1) {
        std::vector<int> o = owners(keys, cuts_);
        std::uint64_t particles = 0;
        imbalance_ = imbalanceOf(comm, o, cost, ranks, &particles);
        if (imbalance_ <= threshold_ && particles > 0) return o;
    }
    cuts_ = newCuts(comm, keys, cost, ranks);
    ++rebalances_;
    std::vector<int> o = owners(keys, cuts_);
    imbalance_ = imbalanceOf(comm, o, cost, ranks);
    return o;
}

// Rank r takes the particles whose cost prefix along the curve (at their middle) falls in
// [r, r+1) * total / ranks: cut r is the first particle whose middle reaches (r+1) * total / ranks.
// The middles grow along the curve, so the cuts a piece of it holds are those past the ones of
// the pieces before it (the largest count of reached cuts among them) up to the ones its last
// particle reaches. The costs are whole numbers (1 + a candidate count), so their sums are exact
// in any grouping and the cuts are the ones of one sum along the whole curve.
std::vector<CurveKey> Decomposition::newCuts(const Communicator& comm, const std::vector<CurveKey>& keys,
                                             const std::vector<double>& cost, int ranks) const {
    std::vector<Placed> mine(keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) mine[i] = {keys[i], cost[i]};
    const DistributedSort<Placed, ByKey> curve(comm, mine);
    double pieceCost = 0;
    for (std::size_t j = 0; j < curve.size(); ++j) pieceCost += curve[j].cost;
    const double total = comm.sum(pieceCost);
    const double before = comm.exscan(pieceCost);
    // Walks the piece with r cuts already made before it: each cut it holds to `cut`; returns
    // the count of cuts made after its last particle.
    const auto walk = [&](int r, auto&& cut) {
        double prefix = before;
        for (std::size_t j = 0; j < curve.size(); ++j) {
            const double middle = prefix + 0.5 * curve[j].cost;
            while (r < ranks - 1 && middle >= (r + 1) * total / ranks) {
                cut(curve[j].key);
                ++r;
            }
            prefix += curve[j].cost;
        }
        return r;
    };
    const std::uint64_t reached = walk(0, [](const CurveKey&) {}); // 0 for an empty piece
    const std::vector<std::uint64_t> reachedBy = comm.allgather(std::vector<std::uint64_t>{reached});
    std::uint64_t made = 0;
    for (int q = 0; q < comm.rank(); ++q) made = std::max(made, reachedBy[q]);
    std::vector<CurveKey> found;
    walk(static_cast<int>(made), [&](const CurveKey& k) { found.push_back(k); });
    std::vector<CurveKey> cuts = comm.allgather(found); // each piece's cuts, in curve order
    cuts.resize(ranks - 1, CurveKey{~0ull, ~0ull}); // fewer particles than ranks
    return cuts;
}

} // namespace shizuku::parallel
