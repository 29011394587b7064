// The sample sort across processes (parallel/DistributedSort.hpp) and the curve's cuts made with
// it (parallel/Decomposition.hpp), run under mpirun on 1, 2 and 3 processes. Every process makes
// the same whole data set from one seed and keeps its share; checked on every process:
//   - the global rank of each of its elements is the one std::stable_sort gives the
//     concatenation of every process's elements in rank order (equal keys: by process, then by
//     index), for random keys with many duplicates, all keys equal, sorted and reversed input,
//     shares with empty processes, everything on one process, fewer elements than processes and
//     no element at all;
//   - its piece is the stretch [first, first + size) of that order, the pieces tile it, and with
//     equal shares no piece holds more than twice its share (regular sampling's bound, P <= 128);
//   - the owners a distributed Decomposition gives its particles are the ones one process cutting
//     the whole curve gives, as the cuts are made, kept within the threshold and made again.
// The root prints "distributed sort ok" when every check passed on every process.
#include "MpiCheck.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/Decomposition.hpp"
#include "parallel/DistributedSort.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <vector>

using namespace shizuku::parallel;

namespace {

using shizuku::test::Check;

// This process's share [begin, end) of n elements dealt out in proportion to `weights` (one per
// process; a zero weight leaves a process empty).
std::pair<std::size_t, std::size_t> share(std::size_t n, const std::vector<double>& weights, int rank) {
    double total = 0, before = 0;
    for (double w : weights) total += w;
    for (int q = 0; q < rank; ++q) before += weights[q];
    const auto at = [&](double w) { return total > 0 ? static_cast<std::size_t>(n * (w / total) + 0.5) : 0; };
    return {at(before), at(before + weights[rank])};
}

void checkSort(Check& check, const Communicator& comm, const std::string& name, const std::vector<std::uint64_t>& all,
               const std::vector<double>& weights, bool equalShares) {
    const auto [begin, end] = share(all.size(), weights, comm.rank());
    const std::vector<std::uint64_t> mine(all.begin() + begin, all.begin() + end);
    // The serial reference: the global rank of each element of the concatenation.
    std::vector<std::size_t> order(all.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return all[a] < all[b]; });
    std::vector<std::uint64_t> rankOf(all.size());
    for (std::size_t k = 0; k < order.size(); ++k) rankOf[order[k]] = k;

    const DistributedSort<std::uint64_t> sorted(comm, mine);
    const std::vector<std::uint64_t> ranks = sorted.ranks();
    bool same = ranks.size() == mine.size();
    for (std::size_t i = 0; same && i < mine.size(); ++i) same = ranks[i] == rankOf[begin + i];
    check.expect(same, name + ": the global ranks are std::stable_sort's");
    bool piece = sorted.first() + sorted.size() <= all.size();
    for (std::size_t j = 0; piece && j < sorted.size(); ++j) piece = sorted[j] == all[order[sorted.first() + j]];
    check.expect(piece, name + ": the piece is its stretch of the global order");
    const std::uint64_t covered = comm.sum(std::uint64_t{sorted.size()});
    const std::uint64_t next = comm.exscan(std::uint64_t{sorted.size()});
    check.expect(covered == all.size() && next == sorted.first(), name + ": the pieces tile the order in rank order");
    if (equalShares) {
        const std::size_t bound = 2 * ((all.size() + comm.size() - 1) / comm.size()) + comm.size();
        check.expect(sorted.size() <= bound, name + ": a piece of " + std::to_string(sorted.size()) +
                                                 " elements, more than twice the share");
    }
}

std::vector<double> equal(int P) { return std::vector<double>(P, 1.0); }
// Uneven shares, process 1 empty.
std::vector<double> uneven(int P) {
    std::vector<double> w(P);
    for (int q = 0; q < P; ++q) w[q] = q == 1 ? 0.0 : q + 1.0;
    return w;
}
// Everything on the last process.
std::vector<double> lastOnly(int P) {
    std::vector<double> w(P, 0.0);
    w[P - 1] = 1.0;
    return w;
}

void checkSorts(Check& check, const Communicator& comm) {
    const int P = comm.size();
    std::mt19937_64 rng(20);
    std::vector<std::uint64_t> duplicates(5000);
    for (auto& k : duplicates) k = rng() % 50; // each key about 100 times
    checkSort(check, comm, "random keys with duplicates, equal shares", duplicates, equal(P), true);
    checkSort(check, comm, "random keys with duplicates, uneven shares, an empty process", duplicates, uneven(P), false);
    checkSort(check, comm, "random keys with duplicates, all on one process", duplicates, lastOnly(P), false);
    checkSort(check, comm, "all keys equal", std::vector<std::uint64_t>(999, 7), equal(P), true);
    std::vector<std::uint64_t> rising(3001);
    std::iota(rising.begin(), rising.end(), 0);
    checkSort(check, comm, "sorted input", rising, equal(P), true);
    checkSort(check, comm, "reversed input", std::vector<std::uint64_t>(rising.rbegin(), rising.rend()), equal(P), true);
    checkSort(check, comm, "fewer elements than processes", std::vector<std::uint64_t>(P - 1, 3), equal(P), false);
    checkSort(check, comm, "no element", {}, equal(P), false);
}

// Distributed cuts against one process's cuts of the whole curve: for each round of costs, the
// owners, the imbalance and the rebalance count.
void checkDecomposition(Check& check, const Communicator& comm, const std::string& name, std::size_t n,
                        const std::vector<double>& weights) {
    const int P = comm.size();
    const Communicator one;
    std::mt19937_64 rng(21);
    std::vector<CurveKey> keys(n);
    for (std::size_t i = 0; i < n; ++i) keys[i] = {rng() % 400, i}; // curve indices shared by several
    std::shuffle(keys.begin(), keys.end(), rng);                     // any order on a process
    std::vector<double> cost(n);
    for (double& c : cost) c = 1.0 + static_cast<double>(rng() % 30);
    const auto [begin, end] = share(n, weights, comm.rank());
    Decomposition serial(0.1), distributed(0.1);
    for (int round = 0; round < 4; ++round) {
        if (round == 1 && n > 0) cost[0] += 1; // within the threshold: the cuts are kept
        if (round >= 2) {                      // a part of the curve three times dearer: new cuts
            for (std::size_t i = 0; i < n; ++i) cost[i] *= keys[i].curve < 100u * round ? 3.0 : 1.0;
        }
        const std::vector<int> whole = serial.assign(one, keys, cost, P);
        const std::vector<int> part = distributed.assign(
            comm, std::vector<CurveKey>(keys.begin() + begin, keys.begin() + end),
            std::vector<double>(cost.begin() + begin, cost.begin() + end), P);
        const std::string what = name + ", round " + std::to_string(round) + ": ";
        check.expect(part.size() == end - begin && std::equal(part.begin(), part.end(), whole.begin() + begin),
                     what + "the owners are the whole curve's");
        check.expect(distributed.imbalance() == serial.imbalance(), what + "the imbalance is the whole curve's");
        check.expect(distributed.rebalances() == serial.rebalances(), what + "the rebalances are the whole curve's");
    }
    if (n >= 1000 && P > 1) check.expect(serial.rebalances() >= 2 && serial.rebalances() < 4, name + ": cuts both kept and made again");
}

} // namespace

int main(int argc, char** argv) {
    MpiSession session(argc, argv);
    const Communicator& comm = Communicator::world();
    Check check;
    checkSorts(check, comm);
    checkDecomposition(check, comm, "the curve, equal shares", 3000, equal(comm.size()));
    checkDecomposition(check, comm, "the curve, an empty process", 3000, uneven(comm.size()));
    checkDecomposition(check, comm, "the curve, fewer particles than processes", 2, equal(comm.size()));
    const bool ok = !comm.any(!check.ok);
    if (comm.root() && ok) std::printf("distributed sort ok\n");
    return ok ? 0 : 1;
}
