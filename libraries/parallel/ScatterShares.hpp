#pragma once
// The start-up of a distributed run: the root alone reads the initial particles or the
// checkpoint (RootOnly.hpp ends every process alike if that fails), then sends each process its
// contiguous share of the serial run's storage order. So no process but the root ever holds more
// than its share, and the root only until the shares are sent (README.md, "Output and
// checkpoints"). The first neighbour search then deals the particles out along the curve.
#include "core/Particles.hpp"
#include "parallel/Communicator.hpp"

#include <cstddef>

namespace shizuku::parallel {

// Process `rank` of `size` holds serial indices [first, first + count) of n particles.
struct Share {
    std::size_t first = 0, count = 0;
};
Share shareOf(std::size_t n, int rank, int size);

// The largest message of the scatter: a share's array is sent in pieces of at most this many bytes.
inline constexpr std::size_t scatterChunkBytes = std::size_t{64} << 20;

// On the root, p holds every real particle in the serial order; the other processes' p has the
// same fields declared (the same case) and no particles. Afterwards every process holds its
// share (shareOf): ids, materials and every field, each sent as it is stored (one array after
// another, in pieces of at most `chunkBytes`), and the root's arrays are cut to its own share and
// their memory released. Returns this process's share. Serial: p is left as it is.
// Every process must call it together; the field sets are compared first (a mismatch is a
// std::logic_error on every process, not a scatter into the wrong arrays).
Share scatterShares(const Communicator& comm, Particles& p, std::size_t chunkBytes = scatterChunkBytes);

} // namespace shizuku::parallel
