#include "parallel/ScatterShares.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace shizuku::parallel {

namespace {
// Every array of p's real particles, in one order every process agrees on: ids, materials, then
// the fields in name order, each component.
struct Array {
    void* data;
    std::size_t elementBytes;
};
std::vector<Array> arraysOf(Particles& p) {
    std::vector<Array> a{{p.ids().data(), sizeof(std::int64_t)}, {p.materials().data(), sizeof(std::int32_t)}};
    for (const auto& name : p.fieldNames()) {
        Field& f = p.field(name);
        for (int k = 0; k < f.components(); ++k) a.push_back({f.data[k].data(), sizeof(double)});
    }
    return a;
}

// The field table as text ("name:components;..."): the root's and every process's must agree.
std::string fieldTable(const Particles& p) {
    std::string s;
    for (const auto& name : p.fieldNames()) s += fmt::format("{}:{};", name, p.field(name).components());
    return s;
}

template <class Move> void inChunks(std::size_t bytes, std::size_t chunkBytes, Move&& move) {
    for (std::size_t at = 0; at < bytes; at += chunkBytes) move(at, std::min(chunkBytes, bytes - at));
}

// Cuts every array to the first n particles and frees the rest of its memory.
void keepFirst(Particles& p, std::size_t n) {
    p.resize(n);
    p.ids().shrink_to_fit();
    p.materials().shrink_to_fit();
    for (const auto& name : p.fieldNames()) {
        Field& f = p.field(name);
        for (int k = 0; k < f.components(); ++k) f.data[k].shrink_to_fit();
    }
}
} // namespace

Share shareOf(std::size_t n, int rank, int size) {
    const auto r = static_cast<std::size_t>(rank), s = static_cast<std::size_t>(size);
    const std::size_t first = n * r / s;
    return {first, n * (r + 1) / s - first};
}

Share scatterShares(const Communicator& comm, Particles& p, std::size_t chunkBytes) {
    if (!comm.distributed()) return {0, p.size()};
    if (chunkBytes == 0) throw std::logic_error("scatterShares: chunks of 0 bytes");
    // The count and the field table, from the root.
    const std::string mine = fieldTable(p);
    std::vector<char> header(sizeof(std::uint64_t) + mine.size());
    const std::uint64_t total = p.size();
    std::memcpy(header.data(), &total, sizeof total);
    std::memcpy(header.data() + sizeof total, mine.data(), mine.size());
    comm.broadcast(header);
    std::uint64_t n = 0;
    std::memcpy(&n, header.data(), sizeof n);
    const bool same = std::string(header.begin() + sizeof n, header.end()) == mine;
    const bool empty = comm.root() || p.size() == 0; // a process that read the particles itself holds them all
    if (comm.any(!same || !empty)) {
        throw std::logic_error(fmt::format("the start-up's scatter: the field tables differ between the processes, or "
                                           "a process other than the root holds particles (this one: {} particles, {})",
                                           p.size(), mine));
    }
    const Share own = shareOf(n, comm.rank(), comm.size());
    if (comm.root()) {
        const std::vector<Array> arrays = arraysOf(p);
        for (int r = 1; r < comm.size(); ++r) {
            const Share s = shareOf(n, r, comm.size());
            for (const Array& a : arrays) {
                const char* from = static_cast<const char*>(a.data) + s.first * a.elementBytes;
                inChunks(s.count * a.elementBytes, chunkBytes,
                         [&](std::size_t at, std::size_t bytes) { comm.send(r, from + at, bytes); });
            }
        }
        keepFirst(p, own.count); // the root's share is the first
    } else {
        p.resize(own.count); // from none: exactly the share's memory
        for (const Array& a : arraysOf(p)) {
            char* to = static_cast<char*>(a.data);
            inChunks(own.count * a.elementBytes, chunkBytes,
                     [&](std::size_t at, std::size_t bytes) { comm.receive(0, to + at, bytes); });
        }
    }
    return own;
}

} // namespace shizuku::parallel
