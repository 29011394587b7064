#pragma once
// Pairs of the current step, one row per real particle i: its neighbours j, real or ghost, never
// i itself. A pair (i, j) is listed when r_ij < max(H_i, H_j), so the list serves both gather
// (H_i) and scatter (H_j) sums and the symmetric pair forces of every formulation.
//
// Stored compactly, because the list is most of what a particle costs in memory. Particles are
// sorted by cell, so most neighbours of i have an index within ±32767 of i: those are kept as the
// 16-bit difference j - i ("near"); the others (periodic images, rows of a box so large that one
// layer of cells holds more than 32767 particles) as 32-bit indices ("far"), two 16-bit words
// each, after the near ones. A row costs 12 bytes (its offset and far count) plus 2 bytes per near
// and 4 per far neighbour, instead of 8 + 4 per neighbour. Rows are read through a RowReader,
// which decodes a row into a buffer of its own (one reader per thread); decoding is a widening
// add that vectorises, a few nanoseconds per row.
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace shizuku {

struct NeighbourList {
    std::vector<std::uint64_t> offset;   // size n+1: row i is words[offset[i] .. offset[i+1])
    std::vector<std::uint32_t> farCount; // size n: 32-bit entries at the end of row i
    std::vector<std::uint16_t> words;    // near j - i as int16, then far j as two words each
    std::uint64_t entries = 0;           // neighbours over all rows

    std::size_t particles() const { return offset.empty() ? 0 : offset.size() - 1; }
    std::size_t pairs() const { return entries; }
    std::size_t count(std::size_t i) const { return offset[i + 1] - offset[i] - farCount[i]; }
    // Memory held (allocated capacity, not only what is in use).
    std::size_t bytes() const {
        return offset.capacity() * sizeof(std::uint64_t) + farCount.capacity() * sizeof(std::uint32_t) +
               words.capacity() * sizeof(std::uint16_t);
    }
};

// Appends row i (neighbours js[0 .. count)) to `words`, near entries first, each group in the
// order given; returns the number of far entries.
inline std::uint32_t appendRow(std::vector<std::uint16_t>& words, std::size_t i, const std::uint32_t* js,
                               std::size_t count) {
    const auto near = [i](std::uint32_t j) {
        const std::int64_t d = static_cast<std::int64_t>(j) - static_cast<std::int64_t>(i);
        return d >= -32767 && d <= 32767;
    };
    std::uint32_t far = 0;
    for (std::size_t k = 0; k < count; ++k) {
        if (near(js[k])) {
            const auto d = static_cast<std::int16_t>(static_cast<std::int64_t>(js[k]) - static_cast<std::int64_t>(i));
            words.push_back(static_cast<std::uint16_t>(d));
        } else {
            ++far;
        }
    }
    for (std::size_t k = 0; k < count; ++k) {
        if (near(js[k])) continue;
        std::uint16_t w[2];
        std::memcpy(w, &js[k], sizeof w);
        words.push_back(w[0]);
        words.push_back(w[1]);
    }
    return far;
}

// Decodes rows of a list into a buffer it owns: one reader per thread.
class RowReader {
public:
    explicit RowReader(const NeighbourList& list) : list_(list) {}
    // The neighbours of real particle i, valid until the next call.
    std::span<const std::uint32_t> operator()(std::size_t i) { return decode(i, 0); }

    // The same row followed by copies of `filler` up to a multiple of `simdWidth` entries. A
    // vectorised pair loop over it has no scalar remainder: with 20-30 candidates per row the
    // remainder's few candidates, evaluated one at a time with branches in the kernel, cost as
    // much as the vector iterations (measured: half of the 2D force pass's samples). The filler
    // must add exact zeros to whatever the loop sums (i itself does for the pair forces: r = 0).
    std::span<const std::uint32_t> padded(std::size_t i, std::uint32_t filler) {
        const std::span<const std::uint32_t> row = decode(i, simdWidth);
        const std::size_t size = paddedSize(row.size());
        std::uint32_t* out = buffer_.data();
        for (std::size_t k = row.size(); k < size; ++k) out[k] = filler;
        return {out, size};
    }

    // Doubles per AVX-512 register; a multiple of the AVX2 width too.
    static constexpr std::size_t simdWidth = 8;
    static std::size_t paddedSize(std::size_t n) { return (n + simdWidth - 1) / simdWidth * simdWidth; }

private:
    std::span<const std::uint32_t> decode(std::size_t i, std::size_t spare) {
        const std::uint64_t first = list_.offset[i];
        const std::size_t far = list_.farCount[i];
        const std::size_t near = list_.offset[i + 1] - first - 2 * far;
        if (buffer_.size() < near + far + spare) buffer_.resize(near + far + spare);
        std::uint32_t* out = buffer_.data();
        const std::uint16_t* w = list_.words.data() + first;
        const auto base = static_cast<std::uint32_t>(i);
        // j = i + d in 32-bit arithmetic (d sign-extended; wraps exactly like the subtraction).
#pragma omp simd
        for (std::size_t k = 0; k < near; ++k) {
            out[k] = base + static_cast<std::uint32_t>(static_cast<std::int32_t>(static_cast<std::int16_t>(w[k])));
        }
        if (far) std::memcpy(out + near, w + near, far * sizeof(std::uint32_t));
        return {out, near + far};
    }

    const NeighbourList& list_;
    std::vector<std::uint32_t> buffer_;
};

} // namespace shizuku
