#pragma once
// Every process's elements sorted together, without any process holding more than its share: a
// sample sort. Each process sorts its own elements, contributes a regular sample of s of them
// (s = min(P, 128)); every process sorts the P·s samples and takes every s-th as one of the
// P − 1 splitters; each element goes to the process of its splitter range (one MPI_Alltoallv),
// which merges the sorted runs it receives. Afterwards process r holds a contiguous piece of the
// global order (`piece()`), the pieces in rank order, and the global rank of its first element
// (`first()`, an exclusive scan of the piece sizes). `toOrigins` sends a value per element of the
// piece back to the process and index the element came from (one more MPI_Alltoallv).
//
// The order is the one of std::stable_sort over the concatenation of every process's elements in
// rank order: equal elements (by `Less`) are ordered by their process, then by their index there.
// Because that makes every element distinct, the splitters also cut runs of equal elements, so
// duplicates do not unbalance the pieces.
//
// Costs per process: O(n log n) work and O(n) memory for its own n elements and its piece, plus
// O(P·s) for the samples (at most 128 P elements), independent of N otherwise. With regular
// samples a piece holds at most about N/P + N/s elements (2 N/P while P <= 128) for equal shares
// (Shi & Schaeffer's parallel sorting by regular sampling). One process: a local sort, no MPI.
#include "parallel/Communicator.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace shizuku::parallel {

template <class T, class Less = std::less<T>> class DistributedSort {
    static_assert(std::is_trivially_copyable_v<T>, "elements travel between processes as bytes");

public:
    DistributedSort(const Communicator& comm, const std::vector<T>& mine, Less less = Less())
        : comm_(comm), less_(less), inputs_(mine.size()) {
        if (mine.size() > UINT32_MAX) throw std::runtime_error("more than 2^32 elements on one process: use more processes");
        std::vector<Item> items(mine.size());
        for (std::size_t i = 0; i < mine.size(); ++i) {
            items[i] = {mine[i], static_cast<std::uint32_t>(comm.rank()), static_cast<std::uint32_t>(i)};
        }
        const auto before = [this](const Item& a, const Item& b) { return itemLess(a, b); };
        std::sort(items.begin(), items.end(), before);
        if (!comm.distributed()) {
            piece_ = std::move(items);
            receivedFrom_ = {piece_.size()};
            return;
        }
        const std::vector<Item> splitters = chooseSplitters(items);
        // The local run's range for each process, [its splitter, the next one), sent from the
        // sorted run itself; the runs received are the piece, merged.
        std::vector<std::size_t> sendBytes(comm.size()), recvBytes;
        sentTo_.resize(comm.size());
        std::size_t from = 0;
        for (int q = 0; q < comm.size(); ++q) {
            const std::size_t to =
                q + 1 < comm.size()
                    ? std::lower_bound(items.begin() + from, items.end(), splitters[q], before) - items.begin()
                    : items.size();
            sentTo_[q] = to - from;
            sendBytes[q] = sentTo_[q] * sizeof(Item);
            from = to;
        }
        std::vector<char> got = comm.alltoallv(bytesOf(items), sendBytes, recvBytes);
        items = {};
        receivedFrom_.resize(comm.size());
        for (int q = 0; q < comm.size(); ++q) receivedFrom_[q] = recvBytes[q] / sizeof(Item);
        piece_.resize(got.size() / sizeof(Item));
        if (!got.empty()) std::memcpy(static_cast<void*>(piece_.data()), got.data(), got.size());
        got = {};
        mergeRuns();
        first_ = comm.exscan(std::uint64_t{piece_.size()});
    }

    // This process's piece of the global order, and the global rank of its first element.
    std::size_t size() const { return piece_.size(); }
    const T& operator[](std::size_t j) const { return piece_[j].value; }
    std::uint64_t first() const { return first_; }

    // values[j] for element j of the piece, delivered to where that element came from: the
    // result is indexed like this process's input.
    template <class R> std::vector<R> toOrigins(const std::vector<R>& values) const {
        static_assert(std::is_trivially_copyable_v<R>);
        struct Back {
            std::uint32_t index;
            R value;
        };
        std::vector<R> out(inputs_);
        if (!comm_.distributed()) {
            for (std::size_t j = 0; j < piece_.size(); ++j) out[piece_[j].index] = values[j];
            return out;
        }
        // Grouped by the process each element came from, in rank order.
        std::vector<std::size_t> at(comm_.size() + 1, 0), sendBytes(comm_.size()), recvBytes(comm_.size());
        for (int q = 0; q < comm_.size(); ++q) {
            at[q + 1] = at[q] + receivedFrom_[q];
            sendBytes[q] = receivedFrom_[q] * sizeof(Back);
            recvBytes[q] = sentTo_[q] * sizeof(Back); // what went there comes back
        }
        std::vector<Back> back(piece_.size());
        for (std::size_t j = 0; j < piece_.size(); ++j) back[at[piece_[j].rank]++] = {piece_[j].index, values[j]};
        const std::vector<char> got = comm_.alltoallv(bytesOf(back), sendBytes, recvBytes);
        for (std::size_t b = 0; b < got.size(); b += sizeof(Back)) {
            Back r;
            std::memcpy(static_cast<void*>(&r), got.data() + b, sizeof(Back));
            out[r.index] = r.value;
        }
        return out;
    }
    // The global rank of each of this process's elements (indexed like its input).
    std::vector<std::uint64_t> ranks() const {
        std::vector<std::uint64_t> r(piece_.size());
        for (std::size_t j = 0; j < r.size(); ++j) r[j] = first_ + j;
        return toOrigins(r);
    }

private:
    struct Item {
        T value;
        std::uint32_t rank, index; // where it came from: the tie-break and the way back
    };
    template <class E> static std::span<const char> bytesOf(const std::vector<E>& v) {
        return {reinterpret_cast<const char*>(v.data()), v.size() * sizeof(E)};
    }
    bool itemLess(const Item& a, const Item& b) const {
        if (less_(a.value, b.value)) return true;
        if (less_(b.value, a.value)) return false;
        return a.rank != b.rank ? a.rank < b.rank : a.index < b.index;
    }
    // s regular samples of every process's sorted run, gathered and sorted: every s-th of them.
    std::vector<Item> chooseSplitters(const std::vector<Item>& sorted) const {
        const std::size_t P = static_cast<std::size_t>(comm_.size()), s = std::min<std::size_t>(P, 128);
        std::vector<Item> sample;
        if (!sorted.empty()) {
            for (std::size_t k = 0; k < s; ++k) sample.push_back(sorted[k * sorted.size() / s]);
        }
        std::vector<Item> all = Communicator::fromBytes<Item>(comm_.allgather(Communicator::toBytes(sample)));
        std::sort(all.begin(), all.end(), [this](const Item& a, const Item& b) { return itemLess(a, b); });
        std::vector<Item> splitters;
        // With no element anywhere every piece is empty and the splitters are never compared.
        for (std::size_t q = 1; q < P && !all.empty(); ++q) splitters.push_back(all[q * all.size() / P]);
        splitters.resize(P - 1);
        return splitters;
    }
    // The piece is the received runs (each sorted) one after the other: merged pairwise.
    void mergeRuns() {
        std::vector<std::size_t> bounds{0};
        for (std::size_t n : receivedFrom_) bounds.push_back(bounds.back() + n);
        const auto before = [this](const Item& a, const Item& b) { return itemLess(a, b); };
        while (bounds.size() > 2) {
            std::vector<std::size_t> next{0};
            for (std::size_t k = 0; k + 2 < bounds.size(); k += 2) {
                std::inplace_merge(piece_.begin() + bounds[k], piece_.begin() + bounds[k + 1],
                                   piece_.begin() + bounds[k + 2], before);
                next.push_back(bounds[k + 2]);
            }
            if (next.back() != bounds.back()) next.push_back(bounds.back());
            bounds.swap(next);
        }
    }

    const Communicator& comm_;
    Less less_;
    std::size_t inputs_;
    std::vector<Item> piece_;
    std::vector<std::size_t> sentTo_, receivedFrom_; // elements per process, both ways
    std::uint64_t first_ = 0;
};

} // namespace shizuku::parallel
