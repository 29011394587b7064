// Per-slot values along the halo, both ways (DistributedSearch.hpp): what individual time steps
// exchange besides the particles' fields. The limiter's bins and limits are scratch arrays of the
// integrator, and the particles an active one reads are found on the process that reads them but
// evaluated on the one that owns them, so these travel as arrays of doubles indexed by slot, along
// the routes of the last halo build (sendTo_: the local slots each process receives, in order;
// the remote ghosts from each process follow recvFirst_ in rank order).
//
// Only the entries that can matter travel, each message a bitmask over the entries of the route
// and the values whose bit is set: toRemoteGhosts sends the entries whose bits differ from the
// ones it sent last along the same route (whatever the array: the receiver keeps what it got
// along each route, by position, and the two lists match as long as the route's length does);
// foldIntoOwners sends the entries that moved from where they started (the owner's entry of the
// last toRemoteGhosts, or the given start), which are the only ones that can change an owner's.
#include "parallel/DistributedSearch.hpp"

#include <algorithm>
#include <cstring>

namespace shizuku::parallel {

namespace {
// The real particle a local slot stands for (a periodic image stands for its owner).
std::size_t realOf(const Particles& p, std::size_t s) { return s < p.size() ? s : p.ghostOwner(s); }


// Appends to `out` a bitmask over values[0..m) (set where a value's bits differ from known's, or
// everywhere when `known` is null) and the values so marked; `known` then holds `values`.
void encodeChanges(const double* values, double* known, std::size_t m, std::vector<char>& out) {
    const std::size_t mask = out.size();
    out.resize(mask + (m + 7) / 8, 0);
    for (std::size_t k = 0; k < m; ++k) {
        if (known && sameBits(values[k], known[k])) continue;
        out[mask + k / 8] = static_cast<char>(out[mask + k / 8] | (1 << (k % 8)));
        const char* b = reinterpret_cast<const char*>(&values[k]);
        out.insert(out.end(), b, b + sizeof(double));
        if (known) known[k] = values[k];
    }
}

// Calls f(k, value) for each entry of a message of encodeChanges over m values.
template <class F>
void decodeChanges(const std::vector<char>& in, std::size_t m, F&& f) {
    if (m == 0) return;
    const char* mask = in.data();
    const char* at = mask + (m + 7) / 8;
    for (std::size_t k = 0; k < m; ++k) {
        if (!(mask[k / 8] & (1 << (k % 8)))) continue;
        double v;
        std::memcpy(&v, at, sizeof v);
        at += sizeof v;
        f(k, v);
    }
}
} // namespace

void DistributedSearch::toRemoteGhosts(const Particles& p, std::vector<double>& perSlot) {
    std::vector<std::vector<char>> send(comm_.size());
    valuesSent_.resize(comm_.size());
    std::vector<double> values;
    for (int q = 0; q < comm_.size() && q < static_cast<int>(sendTo_.size()); ++q) {
        if (sendTo_[q].empty()) continue;
        values.clear();
        for (std::uint32_t s : sendTo_[q]) values.push_back(perSlot[realOf(p, s)]);
        std::vector<double>& known = valuesSent_[q];
        const bool sameRoute = known.size() == values.size(); // else a route of another length: send all
        known.resize(values.size());
        if (!sameRoute) std::copy(values.begin(), values.end(), known.begin());
        encodeChanges(values.data(), sameRoute ? known.data() : nullptr, values.size(), send[q]);
        bytesSent_ += send[q].size();
    }
    const std::vector<std::vector<char>> got = comm_.exchange(send);
    valuesReceived_.resize(comm_.size());
    std::size_t first = recvFirst_;
    for (int q = 0; q < comm_.size(); ++q) {
        const std::size_t count = q < static_cast<int>(recvCount_.size()) ? recvCount_[q] : 0;
        if (count == 0) continue; // as the sender: an empty route keeps what it had
        std::vector<double>& kept = valuesReceived_[q];
        kept.resize(count); // a new length: the sender sent every entry
        decodeChanges(got[q], count, [&](std::size_t k, double v) { kept[k] = v; });
        std::copy(kept.begin(), kept.end(), perSlot.begin() + static_cast<std::ptrdiff_t>(first));
        first += count;
    }
    foldStart_.assign(perSlot.begin() + static_cast<std::ptrdiff_t>(recvFirst_),
                      perSlot.begin() + static_cast<std::ptrdiff_t>(recvFirst_ + recvTotal_));
}

std::vector<std::uint32_t> DistributedSearch::foldIntoOwners(const Particles& p, std::vector<double>& perSlot,
                                                             bool larger, std::optional<double> start) {
    if (start) foldStart_.assign(recvTotal_, *start);
    const bool known = foldStart_.size() == recvTotal_; // else every entry travels
    std::vector<std::vector<char>> send(comm_.size());
    std::size_t first = recvFirst_;
    for (int q = 0; q < comm_.size(); ++q) {
        const std::size_t count = q < static_cast<int>(recvCount_.size()) ? recvCount_[q] : 0;
        if (count == 0) continue;
        encodeChanges(perSlot.data() + first, known ? foldStart_.data() + (first - recvFirst_) : nullptr, count, send[q]);
        first += count;
        bytesSent_ += send[q].size();
    }
    const std::vector<std::vector<char>> got = comm_.exchange(send);
    std::vector<std::uint32_t> changed;
    for (int q = 0; q < comm_.size() && q < static_cast<int>(sendTo_.size()); ++q) {
        decodeChanges(got[q], sendTo_[q].size(), [&](std::size_t k, double v) {
            const std::size_t o = realOf(p, sendTo_[q][k]);
            if (larger ? v > perSlot[o] : v < perSlot[o]) {
                perSlot[o] = v;
                changed.push_back(static_cast<std::uint32_t>(o));
            }
        });
    }
    std::sort(changed.begin(), changed.end());
    changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
    return changed;
}

} // namespace shizuku::parallel
