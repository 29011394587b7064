#include "core/ExactSum.hpp"

#include <algorithm>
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

void ExactSum::addProducts(std::span<const double> a, std::span<const double> b) {
    if (a.size() != b.size()) throw std::invalid_argument("ExactSum::addProducts: vectors of different lengths");
    for (std::size_t start = 0; start < a.size();) {
        const std::size_t end = std::min<std::size_t>(a.size(), start + normaliseEvery / 2);
        for (std::size_t i = start; i < end; ++i) addProductUncounted(a[i], b[i]);
        pending_ += 2 * static_cast<std::int64_t>(end - start);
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
