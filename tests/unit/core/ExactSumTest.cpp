// ExactSum: the exact sum of doubles rounded once (to nearest, ties to even), whatever the order
// of the terms or how they are split; IEEE's infinities, NaN and overflow.
#include "core/ExactSum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

using namespace shizuku;

namespace {

double exact(const std::vector<double>& terms) {
    ExactSum s;
    s.add(terms);
    return s.value();
}
double naive(const std::vector<double>& terms) {
    double s = 0;
    for (const double t : terms) s += t;
    return s;
}
std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }
#define EXPECT_SAME_BITS(a, b) EXPECT_EQ(bits(a), bits(b)) << (a) << " vs " << (b)

constexpr double inf = std::numeric_limits<double>::infinity();
const double tiny = std::numeric_limits<double>::denorm_min(); // 2^-1074

// Terms ±m 2^k with a random 53-bit m and k in [-kMax, kMax].
std::vector<double> randomTerms(std::size_t n, int kMax, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int> exponent(-kMax, kMax);
    std::vector<double> t(n);
    for (double& x : t) {
        const double m = std::ldexp(static_cast<double>(rng() >> 11), -53); // [0, 1) on 53 bits
        x = std::ldexp(rng() & 1 ? -m : m, exponent(rng));
    }
    return t;
}

} // namespace

TEST(ExactSum, CancellationNaiveSummationLoses) {
    std::vector<double> t = {1e100, 1.0, -1e100};
    EXPECT_EQ(naive(t), 0.0); // the 1 is lost in 1e100 + 1
    std::sort(t.begin(), t.end());
    do {
        EXPECT_SAME_BITS(exact(t), 1.0);
    } while (std::next_permutation(t.begin(), t.end()));
}

TEST(ExactSum, ManyTinyTermsAndOneHuge) {
    std::vector<double> t(1 << 20, std::ldexp(1.0, -60));
    t.insert(t.begin(), 1.0);
    EXPECT_EQ(naive(t), 1.0); // every 2^-60 is below half an ulp of 1
    EXPECT_SAME_BITS(exact(t), 1.0 + std::ldexp(1.0, -40));
}

TEST(ExactSum, RoundsToNearestTiesToEven) {
    const double half = std::ldexp(1.0, -53); // half an ulp of 1
    EXPECT_SAME_BITS(exact({1.0, half}), 1.0);                                       // tie: 1 is even
    EXPECT_SAME_BITS(exact({1.0, 3 * half}), 1.0 + std::ldexp(1.0, -51));            // tie: up to the even neighbour
    EXPECT_SAME_BITS(exact({1.0, half, tiny}), 1.0 + std::ldexp(1.0, -52));          // just above the tie
    EXPECT_SAME_BITS(exact({-1.0, -half, -tiny}), -(1.0 + std::ldexp(1.0, -52)));    // the same below zero
    EXPECT_SAME_BITS(exact({1.0, half, -tiny}), 1.0);                                // just below the tie
    EXPECT_EQ(naive({1.0, half, tiny}), 1.0);
}

TEST(ExactSum, Subnormals) {
    EXPECT_SAME_BITS(exact(std::vector<double>(1000, tiny)), std::ldexp(1000.0, -1074));
    const double largestSubnormal = DBL_MIN - tiny;
    EXPECT_SAME_BITS(exact({DBL_MIN, -tiny}), largestSubnormal);
    EXPECT_SAME_BITS(exact({largestSubnormal, tiny}), DBL_MIN); // into the normal range
    EXPECT_SAME_BITS(exact({1.0, tiny, -1.0}), tiny);
    // Carries and borrows across every limb: each (2^1000, -2^1000, 2^-1074) leaves 2^-1074.
    ExactSum s;
    for (int k = 0; k < 100000; ++k) {
        s.add(std::ldexp(1.0, 1000));
        s.add(-std::ldexp(1.0, 1000));
        s.add(tiny);
    }
    EXPECT_SAME_BITS(s.value(), std::ldexp(100000.0, -1074));
}

TEST(ExactSum, RandomTermsMatchQuadPrecision) {
    // With exponents in [-20, 20] every partial sum of 2000 terms fits __float128's 113 bits, so
    // its sum is exact and one conversion rounds it correctly.
    for (unsigned seed = 1; seed <= 5; ++seed) {
        const std::vector<double> t = randomTerms(2000, 20, seed);
        __float128 q = 0;
        for (const double x : t) q += x;
        EXPECT_SAME_BITS(exact(t), static_cast<double>(q));
    }
}

TEST(ExactSum, EveryOrderAndSplitGivesTheSameBits) {
    // Exponents over the whole range: naive sums differ between orders, the exact one does not.
    std::vector<double> t = randomTerms(3000, 1000, 7);
    const std::vector<double> small = randomTerms(3000, 30, 8);
    t.insert(t.end(), small.begin(), small.end());
    const double reference = exact(t);
    std::mt19937_64 rng(9);
    bool naiveDiffered = false;
    for (int trial = 0; trial < 20; ++trial) {
        std::shuffle(t.begin(), t.end(), rng);
        naiveDiffered = naiveDiffered || bits(naive(t)) != bits(reference);
        EXPECT_SAME_BITS(exact(t), reference);
        // Random chunks, each its own accumulator, combined as integer words (a reduction over
        // processes) and by add().
        std::vector<std::int64_t> words(ExactSum::words, 0);
        ExactSum merged;
        for (std::size_t start = 0; start < t.size();) {
            const std::size_t end = std::min(t.size(), start + 1 + rng() % 700);
            ExactSum chunk;
            for (std::size_t i = start; i < end; ++i) chunk.add(t[i]);
            const auto w = chunk.toWords();
            for (int k = 0; k < ExactSum::words; ++k) words[k] += w[k];
            merged.add(chunk);
            start = end;
        }
        EXPECT_SAME_BITS(ExactSum::fromWords(words).value(), reference);
        EXPECT_SAME_BITS(merged.value(), reference);
    }
    EXPECT_TRUE(naiveDiffered);
    // Terms and their negatives cancel exactly, whatever else is in the sum.
    std::vector<double> withNegatives(t.begin(), t.begin() + 1000);
    for (std::size_t i = 0; i < 1000; ++i) withNegatives.push_back(-t[i]);
    withNegatives.insert(withNegatives.end(), small.begin(), small.end());
    std::shuffle(withNegatives.begin(), withNegatives.end(), rng);
    EXPECT_SAME_BITS(exact(withNegatives), exact(small));
}

TEST(ExactSum, InfinitiesAndNaNAsIEEE) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_SAME_BITS(exact({1.0, inf, -1e300}), inf);
    EXPECT_SAME_BITS(exact({-inf, 1.0}), -inf);
    EXPECT_TRUE(std::isnan(exact({inf, -inf})));
    EXPECT_TRUE(std::isnan(exact({1.0, nan})));
    EXPECT_TRUE(std::isnan(exact({inf, nan})));
    // And through the words of a reduction.
    ExactSum a, b;
    a.add(inf);
    b.add(-inf);
    std::vector<std::int64_t> w(ExactSum::words);
    for (int k = 0; k < ExactSum::words; ++k) w[k] = a.toWords()[k] + b.toWords()[k];
    EXPECT_TRUE(std::isnan(ExactSum::fromWords(w).value()));
}

TEST(ExactSum, OverflowsExactlyWhenTheRoundedSumExceedsDblMax) {
    const double halfUlpOfMax = std::ldexp(1.0, 970); // DBL_MAX = 2^1024 - 2^971
    EXPECT_SAME_BITS(exact({DBL_MAX, DBL_MAX}), inf);
    EXPECT_SAME_BITS(exact({DBL_MAX, DBL_MAX, -DBL_MAX}), DBL_MAX);
    EXPECT_SAME_BITS(exact({DBL_MAX, halfUlpOfMax}), inf); // the tie rounds to the even 2^1024
    EXPECT_SAME_BITS(exact({DBL_MAX, halfUlpOfMax, -tiny}), DBL_MAX);
    EXPECT_SAME_BITS(exact({-DBL_MAX, -halfUlpOfMax}), -inf);
}

TEST(ExactSum, ExactZeroIsPositive) {
    EXPECT_SAME_BITS(exact({}), 0.0);
    EXPECT_SAME_BITS(exact({-0.0}), 0.0);
    EXPECT_SAME_BITS(exact({1e-300, 5.0, -5.0, -1e-300}), 0.0);
}

TEST(ExactSum, DotProductOfExactProducts) {
    // (1e8 + 1)(1e8 - 1) - 1e8 · 1e8 = -1; the rounded products (1e16 - 1 rounds to 1e16) cancel to 0.
    const std::vector<double> a = {1e8 + 1, 1e8}, b = {1e8 - 1, -1e8};
    ExactSum rounded;
    rounded.add(a[0] * b[0]);
    rounded.add(a[1] * b[1]);
    EXPECT_SAME_BITS(rounded.value(), 0.0);
    EXPECT_SAME_BITS(exactDot(a, b), -1.0);
    // Against __float128 on random vectors: with 24-bit w_i (binades 2^-20 to 2^3) and 53-bit v_i
    // (2^-56 to 2^3), every product and every partial sum of 500 fits its 113 bits exactly.
    const std::vector<double> u = randomTerms(500, 3, 11), v = randomTerms(500, 3, 12);
    std::vector<double> w(500, 0.0);
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = std::ldexp(std::round(std::ldexp(u[i], 20)), -20);
    __float128 qw = 0;
    for (std::size_t i = 0; i < w.size(); ++i) qw += static_cast<__float128>(w[i]) * v[i];
    EXPECT_SAME_BITS(exactDot(w, v), static_cast<double>(qw));
    // An overflowing product is IEEE's: inf, and inf - inf is NaN.
    EXPECT_SAME_BITS(exactDot(std::vector<double>{1e300}, std::vector<double>{1e300}), inf);
    EXPECT_TRUE(std::isnan(exactDot(std::vector<double>{1e300, -1e300}, std::vector<double>{1e300, 1e300})));
}

TEST(ExactSum, ProductsOfEveryRangeGiveTheWordsOfTheirExactPairs) {
    // addProducts takes ordinary pairs as integer products of the significands and the others
    // (near the subnormal range, below it, near DBL_MAX) as p + e: both must give the words of
    // the pairs added one by one as p + e (addProduct), on products straddling every range
    // (positions of the last bit from 2^-1154 to 2^918: every product below DBL_MAX).
    std::mt19937_64 rng(2024);
    std::uniform_int_distribution<int> exponent(0, 2046), position(-80, 1992), coin(0, 1);
    std::uniform_int_distribution<std::uint64_t> fraction(0, (std::uint64_t{1} << 52) - 1);
    auto make = [&](int biased) {
        const std::uint64_t sign = static_cast<std::uint64_t>(coin(rng)) << 63;
        return std::bit_cast<double>(sign | (static_cast<std::uint64_t>(biased) << 52) | fraction(rng));
    };
    std::vector<double> a, b;
    for (int i = 0; i < 20000; ++i) {
        const int biasedA = exponent(rng);
        const int biasedB = std::clamp(position(rng) + 1076 - std::max(biasedA, 1), 0, 2046);
        a.push_back(make(biasedA));
        b.push_back(make(biasedB));
    }
    for (const double z : {0.0, -0.0, 5e-324, -DBL_MIN}) { // zeros, the smallest subnormal and normal
        a.push_back(z);
        b.push_back(1.5);
        a.push_back(z);
        b.push_back(-DBL_MAX);
    }
    ExactSum batched, oneByOne;
    batched.addProducts(a, b);
    for (std::size_t i = 0; i < a.size(); ++i) oneByOne.addProduct(a[i], b[i]);
    EXPECT_EQ(batched.toWords(), oneByOne.toWords());
    EXPECT_SAME_BITS(batched.value(), oneByOne.value());
    // Cancelling halves: the same pairs with one factor negated leave exactly zero.
    std::vector<double> minusB(b.size());
    for (std::size_t i = 0; i < b.size(); ++i) minusB[i] = -b[i];
    batched.addProducts(a, minusB);
    EXPECT_SAME_BITS(batched.value(), 0.0);
}

TEST(ExactSum, RefusesWordsOfAnotherSize) {
    EXPECT_THROW(ExactSum::fromWords(std::vector<std::int64_t>(3, 0)), std::invalid_argument);
}
