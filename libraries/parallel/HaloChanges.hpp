#pragma once
// The values a process last sent to each other process's remote ghosts, so that an exchange can
// send only what changed since (DistributedSearch::exchange with individual time steps): in a
// sub-step h, the kernel sums, the state and the rates change only for the particles evaluated,
// which are few, and every particle drifts, which the receivers apply to their remote ghosts
// themselves (drifted()). A change is a different bit pattern, so the receiver's ghosts end
// bitwise equal to their owners either way (provided it has not written them itself but by that
// drift; DistributedSearch.hpp says when the exchange relies on this).
//
// Message per destination: a bitmask over the slots sent to it (one bit per slot, set where any
// value changed), then for each slot so marked, in slot order, a bitmask over the field
// components (in the order of the names, then of the components) and the changed values. So an
// exchange costs one bit per remote ghost and a few bytes per changed one, whatever the number of
// fields.
#include "core/Particles.hpp"

#include <array>
#include <bit>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace shizuku::parallel {

// Whether two values have the same bits (what "changed" means along the halo: -0 is not 0).
inline bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

class HaloChanges {
public:
    // After a halo build: the receivers hold every field of the slots sent (sendTo[q]: to rank q).
    void reset(const Particles& p, const std::vector<std::vector<std::uint32_t>>& sendTo);
    // After a whole send of `names`: remembers what was sent.
    void remember(const Particles& p, const std::vector<std::string>& names,
                  const std::vector<std::vector<std::uint32_t>>& sendTo);
    // After the receivers drifted their remote ghosts as the owners drifted their particles
    // (DistributedSearch::driftRemoteGhosts): remembers as sent the owners' values of `names`,
    // `position` only for the slots that are real particles (a periodic image's moves with its
    // owner's and is sent). Components never sent since the halo build stay so.
    void drifted(const Particles& p, const std::vector<std::string>& names, const std::string& position,
                 const std::vector<std::vector<std::uint32_t>>& sendTo);
    // The changes of `names` since the last send to rank q, appended to `out`, and remembered.
    void encode(const Particles& p, const std::vector<std::string>& names, int q,
                const std::vector<std::uint32_t>& slots, std::vector<char>& out);
    // Applies a message from a sender of `count` remote ghosts starting at slot `first`.
    static void decode(Particles& p, const std::vector<std::string>& names, std::size_t first, std::size_t count,
                       const std::vector<char>& in);

private:
    // Per field name, per component, per destination: the values sent, in the order of its slots.
    std::map<std::string, std::array<std::vector<std::vector<double>>, 3>> sent_;
};

} // namespace shizuku::parallel
