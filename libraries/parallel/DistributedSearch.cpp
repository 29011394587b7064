#include "parallel/DistributedSearch.hpp"

#include "core/FieldNames.hpp"
#include "parallel/DistributedSort.hpp"
#include "parallel/HilbertCurve.hpp"
#include "parallel/ParticleRecords.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace shizuku::parallel {

namespace {
constexpr std::uint64_t indexBits = 58;
constexpr std::uint64_t indexMask = (std::uint64_t{1} << indexBits) - 1;

std::array<const double*, 3> positions(const Particles& p) {
    std::array<const double*, 3> x{nullptr, nullptr, nullptr};
    for (int k = 0; k < p.dim(); ++k) x[k] = p.component(field::position, k);
    for (int k = p.dim(); k < 3; ++k) x[k] = x[0];
    return x;
}
// A particle's place in the serial cell sort.
struct CellKey {
    std::uint64_t cell, serial;
    bool operator<(const CellKey& o) const { return cell != o.cell ? cell < o.cell : serial < o.serial; }
};
void point(const std::array<const double*, 3>& x, std::size_t i, int dim, double* out) {
    for (int k = 0; k < 3; ++k) out[k] = k < dim ? x[k][i] : 0.0;
}

// Replaces p's real particles by the records in `in` (ghosts dropped), in key order; returns
// the keys and the extra values, in that order.
void replaceReals(Particles& p, const ParticleRecords& records, const std::vector<std::vector<char>>& in,
                  std::vector<std::uint64_t>& keys, std::vector<double>& extra) {
    std::size_t n = 0;
    for (const auto& b : in) n += b.size() / records.bytes();
    p.resize(n);
    keys.assign(n, 0);
    extra.assign(n, 0.0);
    std::size_t slot = 0;
    for (const auto& b : in) {
        for (std::size_t at = 0; at < b.size(); at += records.bytes(), ++slot) {
            keys[slot] = records.read(b.data() + at, p, slot, extra[slot]);
        }
    }
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
    p.permute(order);
    std::vector<std::uint64_t> k2(n);
    std::vector<double> e2(n);
    for (std::size_t i = 0; i < n; ++i) {
        k2[i] = keys[order[i]];
        e2[i] = extra[order[i]];
    }
    keys.swap(k2);
    extra.swap(e2);
}
} // namespace

std::uint64_t realKey(std::uint64_t serialIndex) { return (serialIndex & indexMask) << 3; }
std::uint64_t serialIndexOf(std::uint64_t key) { return (key >> 3) & indexMask; }

std::uint64_t imageKey(std::uint64_t ownerKey, const std::array<double, 3>& shift, int dim) {
    // Serial images are made one periodic direction at a time, over every slot in order (the
    // real particles, then the images of the earlier directions), +L before -L: so images of a
    // later pass come after those of an earlier one, and within a pass they follow their sources'
    // order. Bit k of the pass mask (above the index) orders the passes; the sides (below it)
    // order a source's images, the first pass's side the most significant.
    std::uint64_t mask = 0, sides = 0;
    for (int k = 0; k < dim; ++k) {
        if (shift[k] == 0) continue;
        mask |= std::uint64_t{1} << k;
        if (shift[k] < 0) sides |= std::uint64_t{1} << (2 - k);
    }
    return (mask << 61) | (serialIndexOf(ownerKey) << 3) | sides;
}

bool isImageKey(std::uint64_t key) { return (key >> 61) != 0; }

DistributedSearch::DistributedSearch(const Communicator& comm, double imbalanceThreshold)
    : comm_(comm), decomposition_(imbalanceThreshold) {}

void DistributedSearch::keepShare(Particles& p, std::size_t first) {
    p.clearGhosts();
    keys_.resize(p.size());
    for (std::size_t i = 0; i < keys_.size(); ++i) keys_[i] = realKey(first + i);
}

CellGrid::Bounds DistributedSearch::uniteBounds(const CellGrid::Bounds& local, int dim) const {
    std::array<double, 6> v{local.lo[0], local.lo[1], local.lo[2], -local.hi[0], -local.hi[1], -local.hi[2]};
    comm_.min(std::span<double>(v.data(), 6)); // one reduction: max(hi) = -min(-hi)
    CellGrid::Bounds b;
    for (int k = 0; k < 3; ++k) {
        b.lo[k] = v[k];
        b.hi[k] = -v[3 + k];
    }
    return b;
}

void DistributedSearch::migrate(Particles& p, std::vector<double>& cutoff, const CellGrid& realsGrid,
                                const NeighbourList& previous) {
    const std::size_t n = p.size();
    const int dim = p.dim();
    const auto x = positions(p);
    const CellGrid::Bounds box = uniteBounds(CellGrid::bounds(dim, x, n), dim);
    // Each particle's cell in the serial grid and its previous serial index (the serial sort's
    // keys: by cell, stable in the previous order), its place on the curve and its cost (the
    // candidates of the last list).
    std::vector<CellKey> byCell(n);
    std::vector<CurveKey> curve(n);
    std::vector<double> cost(n, 1.0);
    const bool measured = previous.particles() == n;
    for (std::size_t i = 0; i < n; ++i) {
        double xi[3];
        point(x, i, dim, xi);
        byCell[i] = {realsGrid.cellOf(xi), serialIndexOf(keys_[i])};
        curve[i].curve = hilbertIndex(xi, box.lo, box.hi, dim);
        if (measured) cost[i] = 1.0 + static_cast<double>(previous.count(i));
    }
    // The new serial index: the rank among every process's particles, sorted together.
    const std::vector<std::uint64_t> newIndex = DistributedSort<CellKey>(comm_, byCell).ranks();
    for (std::size_t i = 0; i < n; ++i) curve[i].serial = newIndex[i];
    const std::vector<int> owner = decomposition_.assign(comm_, curve, cost, comm_.size());
    // Send each particle to its owner, with its new key and cutoff.
    const ParticleRecords records(p);
    std::vector<std::vector<char>> send(comm_.size());
    for (std::size_t i = 0; i < n; ++i) {
        records.append(p, i, realKey(newIndex[i]), cutoff[i], send[owner[i]]);
    }
    for (int q = 0; q < comm_.size(); ++q) {
        if (q != comm_.rank()) bytesSent_ += send[q].size();
    }
    replaceReals(p, records, comm_.exchange(send), keys_, cutoff);
}

void DistributedSearch::addRemote(Particles& p, std::vector<double>& cutoff, const CellGrid& grid,
                                  std::vector<std::uint32_t>& gridOrder) {
    const std::size_t n = p.size(), local = p.total();
    const int dim = p.dim();
    keys_.resize(local);
    for (std::size_t g = n; g < local; ++g) keys_[g] = imageKey(keys_[p.ghostOwner(g)], p.ghostShift(g), dim);
    // The cells this process's rows scan: its particles' cells and one layer around them (as a
    // box of cells: a superset, which costs a few more remote ghosts, never a missed one).
    const auto x = positions(p);
    std::array<int, 6> scan{0, 0, 0, -1, -1, -1}; // lo[3], hi[3]; empty when lo > hi
    for (std::size_t i = 0; i < n; ++i) {
        double xi[3];
        point(x, i, dim, xi);
        const std::array<int, 3> c = grid.coords(xi);
        for (int k = 0; k < 3; ++k) {
            if (i == 0 || c[k] - 1 < scan[k]) scan[k] = std::max(c[k] - 1, 0);
            if (i == 0 || c[k] + 1 > scan[3 + k]) scan[3 + k] = std::min(c[k] + 1, grid.counts()[k] - 1);
        }
    }
    const std::vector<std::array<int, 6>> boxes = comm_.allgather(std::vector<std::array<int, 6>>{scan});
    const ParticleRecords records(p);
    std::vector<std::vector<char>> send(comm_.size());
    sendTo_.assign(comm_.size(), {});
    for (std::size_t s = 0; s < local; ++s) {
        double xs[3];
        point(x, s, dim, xs);
        const std::array<int, 3> c = grid.coords(xs);
        for (int q = 0; q < comm_.size(); ++q) {
            if (q == comm_.rank()) continue;
            const auto& b = boxes[q];
            bool inside = true;
            for (int k = 0; k < 3 && inside; ++k) inside = c[k] >= b[k] && c[k] <= b[3 + k];
            if (!inside) continue;
            sendTo_[q].push_back(static_cast<std::uint32_t>(s));
            records.append(p, s, keys_[s], cutoff[s], send[q]);
        }
    }
    for (int q = 0; q < comm_.size(); ++q) bytesSent_ += send[q].size();
    const std::vector<std::vector<char>> got = comm_.exchange(send);
    recvCount_.assign(comm_.size(), 0);
    recvTotal_ = 0;
    for (int q = 0; q < comm_.size(); ++q) {
        recvCount_[q] = got[q].size() / records.bytes();
        recvTotal_ += recvCount_[q];
    }
    recvFirst_ = p.addRemoteGhosts(recvTotal_);
    cutoff.resize(p.total());
    keys_.resize(p.total());
    std::size_t slot = recvFirst_;
    for (int q = 0; q < comm_.size(); ++q) {
        for (std::size_t at = 0; at < got[q].size(); at += records.bytes(), ++slot) {
            keys_[slot] = records.read(got[q].data() + at, p, slot, cutoff[slot]);
        }
    }
    if (remember_) sent_.reset(p, sendTo_);
    gridOrder.resize(p.total());
    std::iota(gridOrder.begin(), gridOrder.end(), 0);
    std::sort(gridOrder.begin(), gridOrder.end(), [&](std::uint32_t a, std::uint32_t b) { return keys_[a] < keys_[b]; });
}

void DistributedSearch::exchange(Particles& p, const std::vector<std::string>& names) {
    if (names.empty()) return;
    if (changesOnly_) {
        exchangeChanges(p, names);
        return;
    }
    const ParticleRecords records(p, names);
    std::vector<std::vector<char>> send(comm_.size());
    for (int q = 0; q < comm_.size(); ++q) {
        if (q >= static_cast<int>(sendTo_.size())) break;
        send[q].reserve(sendTo_[q].size() * records.bytes());
        for (std::uint32_t s : sendTo_[q]) records.append(p, s, 0, 0.0, send[q]);
        bytesSent_ += send[q].size();
    }
    std::vector<std::size_t> expected(comm_.size(), 0);
    for (int q = 0; q < comm_.size(); ++q) expected[q] = recvCount_.empty() ? 0 : recvCount_[q] * records.bytes();
    const std::vector<std::vector<char>> got = comm_.exchange(send, expected);
    std::size_t slot = recvFirst_;
    double unused = 0;
    for (int q = 0; q < comm_.size(); ++q) {
        for (std::size_t at = 0; at < got[q].size(); at += records.bytes(), ++slot) {
            records.read(got[q].data() + at, p, slot, unused);
        }
    }
    if (remember_) sent_.remember(p, names, sendTo_);
}

} // namespace shizuku::parallel
