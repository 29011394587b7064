#pragma once
// An exact sum of doubles, correctly rounded once at the end: the same bits whatever the order of
// the terms or how they were split between threads or processes.
//
// A sum of doubles added one by one depends on their order (1e100 + 1 - 1e100 is 0 in that order,
// 1 in another), so a reduction over processes or threads gives other bits than a serial loop.
// Here every finite double is added exactly into a fixed-point number spanning the whole range of
// doubles (a "long accumulator", Kulisch): bit k of it weighs 2^(k - 1074), from the smallest
// subnormal to beyond DBL_MAX, in limbs of 32 bits held in 64-bit signed integers. A term's 53-bit
// significand goes into 2-3 limbs; the carries are propagated only every 2^30 terms (a limb can
// take 2^31 pieces of 32 bits) and before the value is read. value() rounds the exact sum to the
// nearest double, ties to even, once: it overflows to ±inf exactly when that rounding does
// (IEEE's overflow in round-to-nearest). An infinity or a NaN among the terms gives what IEEE
// addition gives: NaN for a NaN or for +inf with -inf, else the infinity. An exact zero is +0.
//
// Order-free combination: the sum of two accumulators is the integer sum of their words, so a
// distributed sum adds every process's words() with one integer reduction (MPI_SUM on int64 is
// exact and commutative; parallel::Collective::sum) and reads the value from the result.
// No MPI here: libraries/parallel does the reduction.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <span>

namespace shizuku {

class ExactSum {
public:
    static constexpr int limbBits = 32;
    static constexpr int limbs = 68;             // 2176 bits: 2098 for the doubles, the rest for carries
    static constexpr int words = limbs + 3;      // the limbs, then the counts of +inf, -inf and NaN terms

    void add(double x) {
        addUncounted(x);
        if (++pending_ >= normaliseEvery) normalise();
    }
    // a·b exactly: the rounded product p and its error e = fma(a, b, -p) (a·b = p + e exactly,
    // unless the product is below the normal range, where e is itself rounded). A non-finite p is
    // added alone (it is what IEEE's a·b gives).
    void addProduct(double a, double b) {
        addProductUncounted(a, b);
        pending_ += 2;
        if (pending_ >= normaliseEvery) normalise();
    }
    // The same for every term, or every pair a_i b_i (a and b of one length).
    void add(std::span<const double> terms);
    void addProducts(std::span<const double> a, std::span<const double> b);
    void add(const ExactSum& other);

    // The exact sum rounded to the nearest double, ties to even.
    double value() const;

    // The state as integers, limbs normalised (each below 2^32 in magnitude). Element-wise integer
    // sums of the words of several accumulators (fewer than 2^31 of them) are the words of the
    // sum of all their terms: fromWords() of that sum.
    std::array<std::int64_t, words> toWords() const;
    static ExactSum fromWords(std::span<const std::int64_t> w);

private:
    // A limb holds a normalised value below 2^32 plus up to `pending_` pieces below 2^32 each:
    // well inside int64 while pending_ stays below 2^31.
    static constexpr std::int64_t normaliseEvery = std::int64_t{1} << 30;
    void addNonFinite(std::uint64_t bits);
    // The additions without counting them in pending_: the callers count.
    void addUncounted(double x) {
        const auto bits = std::bit_cast<std::uint64_t>(x);
        const int biased = static_cast<int>((bits >> 52) & 0x7ff);
        if (biased == 0x7ff) return addNonFinite(bits);
        // x = ±significand · 2^(position - 1074), a normal number's significand with its implicit
        // bit (a zero adds nothing): 53 bits shifted into three limbs.
        const std::uint64_t fraction = bits & ((std::uint64_t{1} << 52) - 1);
        const std::uint64_t significand = biased ? fraction | (std::uint64_t{1} << 52) : fraction;
        const int position = biased ? biased - 1 : 0;
        const auto shifted = static_cast<unsigned __int128>(significand) << (position % limbBits);
        const std::int64_t sign = (bits >> 63) ? -1 : 1;
        std::int64_t* l = &limb_[position / limbBits];
        l[0] += sign * static_cast<std::int64_t>(static_cast<std::uint64_t>(shifted) & 0xffffffffu);
        l[1] += sign * static_cast<std::int64_t>(static_cast<std::uint64_t>(shifted >> 32) & 0xffffffffu);
        l[2] += sign * static_cast<std::int64_t>(static_cast<std::uint64_t>(shifted >> 64));
    }
    void addProductUncounted(double a, double b) {
        const double p = a * b;
        addUncounted(p);
        if (std::isfinite(p)) addUncounted(std::fma(a, b, -p)); // fma(a, b, -inf) would add the opposite infinity
    }
    void normalise();
    std::array<std::int64_t, limbs> limb_{};
    std::int64_t posInf_ = 0, negInf_ = 0, nan_ = 0;
    std::int64_t pending_ = 0; // pieces added to some limb since the last normalisation
};

// Σ_i a_i b_i exactly, rounded once: the same bits for any order of the pairs.
double exactDot(std::span<const double> a, std::span<const double> b);

} // namespace shizuku
