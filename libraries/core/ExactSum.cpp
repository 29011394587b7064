#include "core/ExactSum.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace shizuku {

namespace {
constexpr std::int64_t limbMask = (std::int64_t{1} << ExactSum::limbBits) - 1;
} // namespace

void ExactSum::addNonFinite(std::uint64_t bits) {
    if ((bits & ((std::uint64_t{1} << 52) - 1)) != 0) ++nan_;
    else if (bits >> 63) ++negInf_;
    else ++posInf_;
}

void ExactSum::add(std::span<const double> terms) {
    while (!terms.empty()) {
        const std::size_t chunk = std::min<std::size_t>(terms.size(), normaliseEvery);
        for (std::size_t i = 0; i < chunk; ++i) addUncounted(terms[i]);
        pending_ += static_cast<std::int64_t>(chunk);
        if (pending_ >= normaliseEvery) normalise();
        terms = terms.subspan(chunk);
    }
}

// The pairs a_i b_i in the ordinary range (no infinity or NaN, the exact product a_i·b_i a
// multiple of 2^-1074 below 2^1023) are added as an integer product of the significands (one
// multiplication, no fma): the same exact value as p + e, so the same sum bit for bit. The
// products go first into windows of 8 bits: 128-bit integers of weight 2^(8j - 1074). With the
// position of the product's last bit 8j + s (s < 8), (significand_a · 2^s) · significand_b is
// below 2^113: one signed 64 × 64-bit multiplication and one 128-bit addition a pair. Neighbouring
// pairs mostly hit the same window, so consecutive pairs go to different sets of windows
// (`lanes`): their additions do not wait for each other. The windows are spread into the limbs
// once per block of pairs. The other pairs (rare: an infinity, a NaN, a product near or below the
// subnormal range or near DBL_MAX) take addProductUncounted, whose rounding IEEE defines.
namespace {
constexpr int windowBits = 8;
constexpr int highestPosition = 2097 - 106;                 // the product's bits [position, position + 106)
constexpr int windowCount = highestPosition / windowBits + 1;
constexpr std::size_t lanes = 4;
using Windows = std::array<std::array<__int128, windowCount>, lanes>;
} // namespace

void ExactSum::addProducts(std::span<const double> a, std::span<const double> b) {
    if (a.size() != b.size()) throw std::invalid_argument("ExactSum::addProducts: vectors of different lengths");
    // A pair adds below 2^113 to one window: 2^13 pairs keep every window, and the sum of the
    // lanes, below 2^126.
    constexpr std::size_t block = std::size_t{1} << 13;
    Windows windows;
    // Adds a_i b_i to `window`; false for a pair outside the ordinary range (nothing added).
    auto addOrdinary = [&](std::array<__int128, windowCount>& window, std::size_t i) {
        const auto bitsA = std::bit_cast<std::uint64_t>(a[i]), bitsB = std::bit_cast<std::uint64_t>(b[i]);
        const int biasedA = static_cast<int>((bitsA >> 52) & 0x7ff), biasedB = static_cast<int>((bitsB >> 52) & 0x7ff);
        // x = significand · 2^(max(biased, 1) - 1075): the position of the product's last bit in
        // units of 2^-1074 is max(biasedA, 1) + max(biasedB, 1) - 1076.
        const int position = std::max(biasedA, 1) + std::max(biasedB, 1) - 1076;
        if (biasedA == 0x7ff || biasedB == 0x7ff || static_cast<unsigned>(position) > static_cast<unsigned>(highestPosition)) {
            return false;
        }
        constexpr std::uint64_t fractionMask = (std::uint64_t{1} << 52) - 1;
        const std::uint64_t sigA = (bitsA & fractionMask) | (std::uint64_t{biasedA != 0} << 52);
        const std::uint64_t sigB = (bitsB & fractionMask) | (std::uint64_t{biasedB != 0} << 52);
        const auto p = static_cast<unsigned>(position);
        const std::uint64_t negate = -((bitsA ^ bitsB) >> 63); // all ones for a negative product
        const auto scaledA = static_cast<std::int64_t>(((sigA << (p % windowBits)) ^ negate) - negate);
        window[p / windowBits] += static_cast<__int128>(scaledA) * static_cast<std::int64_t>(sigB);
        return true;
    };
    for (std::size_t start = 0; start < a.size();) {
        const std::size_t end = std::min<std::size_t>(a.size(), start + block);
        for (auto& lane : windows) lane.fill(0);
        std::size_t i = start;
        auto addOne = [&](std::size_t lane, std::size_t k) {
            if (!addOrdinary(windows[lane], k)) {
                addProductUncounted(a[k], b[k]);
                pending_ += 2;
            }
        };
        for (; i + lanes <= end; i += lanes) {
            for (std::size_t lane = 0; lane < lanes; ++lane) addOne(lane, i + lane);
        }
        for (; i < end; ++i) addOne(0, i);
        // Each window's sum over the lanes into the limbs, in 32-bit pieces: its low 64 bits
        // shifted to their place in limbs l..l+2, its high 64 bits (signed) in limbs l+2..l+4.
        for (int j = 0; j < windowCount; ++j) {
            __int128 w = 0;
            for (const auto& lane : windows) w += lane[j];
            if (w == 0) continue;
            const int l = j * windowBits / limbBits, shift = j * windowBits % limbBits;
            const auto low = static_cast<unsigned __int128>(static_cast<std::uint64_t>(w)) << shift;
            const auto high = static_cast<__int128>(static_cast<unsigned __int128>(w >> 64) << shift);
            limb_[l] += static_cast<std::int64_t>(static_cast<std::uint64_t>(low) & 0xffffffffu);
            limb_[l + 1] += static_cast<std::int64_t>(static_cast<std::uint64_t>(low >> 32) & 0xffffffffu);
            limb_[l + 2] += static_cast<std::int64_t>(low >> 64) + static_cast<std::int64_t>(static_cast<std::uint64_t>(high) & 0xffffffffu);
            limb_[l + 3] += static_cast<std::int64_t>(static_cast<std::uint64_t>(high >> 32) & 0xffffffffu);
            limb_[l + 4] += static_cast<std::int64_t>(high >> 64);
        }
        pending_ += 24; // a limb took at most 24 pieces below 2^32 (four windows start in each limb)
        if (pending_ >= normaliseEvery) normalise();
        start = end;
    }
}

void ExactSum::add(const ExactSum& other) {
    for (int k = 0; k < limbs; ++k) limb_[k] += other.limb_[k];
    posInf_ += other.posInf_;
    negInf_ += other.negInf_;
    nan_ += other.nan_;
    pending_ += other.pending_ + 1;
    if (pending_ >= normaliseEvery) normalise();
}

void ExactSum::normalise() {
    // Every limb but the top one into [0, 2^32), its excess (floor division, so a negative limb
    // borrows) carried into the next; the top limb keeps the sign.
    std::int64_t carry = 0;
    for (int k = 0; k < limbs - 1; ++k) {
        const std::int64_t v = limb_[k] + carry;
        limb_[k] = v & limbMask;
        carry = v >> limbBits; // arithmetic shift: floor(v / 2^32)
    }
    limb_[limbs - 1] += carry;
    pending_ = 0;
}

std::array<std::int64_t, ExactSum::words> ExactSum::toWords() const {
    ExactSum c = *this;
    c.normalise();
    std::array<std::int64_t, words> w{};
    for (int k = 0; k < limbs; ++k) w[k] = c.limb_[k];
    w[limbs] = posInf_;
    w[limbs + 1] = negInf_;
    w[limbs + 2] = nan_;
    return w;
}

ExactSum ExactSum::fromWords(std::span<const std::int64_t> w) {
    if (w.size() != static_cast<std::size_t>(words)) throw std::invalid_argument("ExactSum::fromWords: wrong word count");
    ExactSum s;
    for (int k = 0; k < limbs; ++k) s.limb_[k] = w[k];
    s.posInf_ = w[limbs];
    s.negInf_ = w[limbs + 1];
    s.nan_ = w[limbs + 2];
    s.normalise(); // a sum of up to 2^31 normalised states: each limb below 2^63
    return s;
}

double ExactSum::value() const {
    if (nan_ != 0 || (posInf_ != 0 && negInf_ != 0)) return std::numeric_limits<double>::quiet_NaN();
    if (posInf_ != 0) return std::numeric_limits<double>::infinity();
    if (negInf_ != 0) return -std::numeric_limits<double>::infinity();
    ExactSum c = *this;
    c.normalise();
    const bool negative = c.limb_[limbs - 1] < 0;
    if (negative) {
        for (std::int64_t& l : c.limb_) l = -l;
        c.normalise();
    }
    const auto& l = c.limb_;
    int top = limbs - 1;
    while (top >= 0 && l[top] == 0) --top;
    if (top < 0) return 0.0;
    const double sign = negative ? -1.0 : 1.0;
    if (l[top] > limbMask) return sign * std::numeric_limits<double>::infinity(); // beyond 2^2176 units
    // The 64 bits of the magnitude from bit `start` up.
    auto bitsFrom = [&](int start) {
        const int k = start / limbBits;
        unsigned __int128 window = 0;
        for (int j = 2; j >= 0; --j) {
            window <<= limbBits;
            if (k + j < limbs) window |= static_cast<std::uint64_t>(l[k + j]);
        }
        return static_cast<std::uint64_t>(window >> (start % limbBits));
    };
    const int highest = top * limbBits + 63 - std::countl_zero(static_cast<std::uint64_t>(l[top]));
    if (highest <= 52) return sign * std::ldexp(static_cast<double>(bitsFrom(0)), -1074); // exact (subnormal or near it)
    int shift = highest - 52; // the 53 bits [shift, highest] are the significand
    std::uint64_t significand = bitsFrom(shift);
    const bool half = (bitsFrom(shift - 1) & 1) != 0;
    bool below = false; // any bit under the half bit
    const int under = shift - 1;
    for (int k = 0; k < under / limbBits && !below; ++k) below = l[k] != 0;
    if (!below) below = (l[under / limbBits] & ((std::int64_t{1} << (under % limbBits)) - 1)) != 0;
    if (half && (below || (significand & 1) != 0)) ++significand; // to nearest, ties to even
    if (significand == (std::uint64_t{1} << 53)) {
        significand >>= 1;
        ++shift;
    }
    return sign * std::ldexp(static_cast<double>(significand), shift - 1074); // ±inf past DBL_MAX
}

double exactDot(std::span<const double> a, std::span<const double> b) {
    ExactSum s;
    s.addProducts(a, b);
    return s.value();
}

} // namespace shizuku
