#pragma once
// Checkpoints: the complete state of a run, so that a restarted run continues bit-for-bit as if
// it had never stopped (README.md in this folder, "Checkpoints and restart").
//
// One binary file, <case>/checkpoint/latest.chk, little-endian:
//
//   char[8]  magic "SHZKCKPT"
//   u32      format version (2; version 1 files, without the integrator state, are read too)
//   u32      dimension
//   u64      real particle count n
//   u64      step count
//   f64      simulated time (the exact double)
//   f64      next output time (writeControl runTime; +inf if none)
//   f64      next checkpoint time (checkpointInterval; +inf if none)
//   i64      index of the next VTK/<case>_<index>.vtp
//   f64[7]   initial totals: mass, momentum x, y, z, kinetic, internal, potential energy
//   u32      integrator state count S (version 2), then f64[S]: what the integrator keeps beside
//            the particle fields (individual time steps: the cycle's start, top step and tick)
//   u32      field count F, then per field: u32 components (1 or 3), u32 name length, name
//   u64      payload size in bytes = n (8 + 4 + 8 Σ components)
//   payload  ids i64[n], materials i32[n], then each field in header order, each component f64[n]
//   u64      FNV-1a (64 bit) of every byte before it
//
// Particles are stored in their storage order, not sorted by id: the cell sort of the next step
// is stable, so the order (and with it every floating-point sum over neighbours) must be the
// one the uninterrupted run would have. Every field is stored, including the integrator's
// scratch fields and the rates of the last evaluation, which the next step's first half-kick uses.
#include "core/Particles.hpp"
#include "simulation/Diagnostics.hpp"

#include <cstdint>
#include <filesystem>
#include <limits>
#include <vector>

namespace shizuku {

// The run's state beside the particle fields.
struct CheckpointState {
    double time = 0;
    std::uint64_t steps = 0;
    double nextWrite = std::numeric_limits<double>::infinity();
    double nextCheckpoint = std::numeric_limits<double>::infinity();
    std::int64_t outputIndex = 0;
    Totals initialTotals;
    std::vector<double> integratorState; // Integrator::saveState()
};

inline constexpr std::uint32_t checkpointVersion = 2;

// <caseDir>/checkpoint/latest.chk
std::filesystem::path checkpointPath(const std::filesystem::path& caseDir);

// Writes p's real particles (every field, all components) and `state` to `file` through
// "<file>.tmp" and a rename (io/AtomicFile.hpp): a crash leaves the previous checkpoint intact.
// The directory must exist (Simulation makes checkpoint/ with Case::outputDirectory, which
// refuses a symbolic link). Throws std::runtime_error naming the file when it cannot be written.
void writeCheckpoint(const std::filesystem::path& file, const Particles& p, const CheckpointState& state);

// Reads `file` into p, whose fields must already be declared (by the models of the case) and
// whose dimension is the case's. p is resized to the stored particle count. A missing, short,
// truncated or corrupted file (bad magic, unknown version, checksum mismatch), another dimension,
// another field set, or a material outside [0, materialCount) throws InputError naming the file
// and the reason; p is left untouched then.
CheckpointState readCheckpoint(const std::filesystem::path& file, Particles& p, std::size_t materialCount);

// FNV-1a, 64 bit, continuing from `hash` (start with fnvOffset).
inline constexpr std::uint64_t fnvOffset = 14695981039346656037ull;
std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t hash = fnvOffset);

// A hash of the state of the real particles, independent of their storage order: FNV-1a over
// id, material and the bytes of every field component, particle by particle in id order,
// fields in name order. Equal hashes: bit-identical states (for determinism checks).
std::uint64_t stateHash(const Particles& p);

// Deletes "*.tmp" files directly in `dir` (left by a run killed mid-write); returns how many.
std::size_t removeStaleTemporaries(const std::filesystem::path& dir);

} // namespace shizuku
