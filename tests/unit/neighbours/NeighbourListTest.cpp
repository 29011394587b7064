// The compact pair list: rows survive encoding exactly (near and far entries, the ±32767 edge,
// index 0 and the largest index; plain and padded to the vector width), and a search whose images lie beyond 16-bit reach lists them.
#include "NeighbourTestSupport.hpp"

#include "neighbours/NeighbourList.hpp"
#include "neighbours/NeighbourSearch.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace shizuku::test {
namespace {

// Rows of chosen and random neighbours for particles up to 100 000 (the other rows empty),
// encoded one after another as the search does, read back exactly.
TEST(NeighbourList, RowsDecodeToTheIndicesEncoded) {
    const std::uint32_t top = std::numeric_limits<std::uint32_t>::max();
    const std::size_t n = 100001;
    std::vector<std::vector<std::uint32_t>> rows(n);
    std::mt19937_64 rng(3);
    std::uniform_int_distribution<std::uint32_t> any(0, top);
    for (std::size_t i : {0UL, 1UL, 32767UL, 32768UL, 40000UL, 100000UL}) {
        for (std::int64_t d : {-32768L, -32767L, -1L, 1L, 32767L, 32768L, 70000L}) {
            const std::int64_t j = static_cast<std::int64_t>(i) + d;
            if (j >= 0) rows[i].push_back(static_cast<std::uint32_t>(j));
        }
        rows[i].push_back(0);
        rows[i].push_back(top);
        for (int k = 0; k < 20; ++k) rows[i].push_back(any(rng));
    }
    NeighbourList list;
    list.offset.assign(n + 1, 0);
    list.farCount.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        list.farCount[i] = appendRow(list.words, i, rows[i].data(), rows[i].size());
        list.offset[i + 1] = list.words.size();
        list.entries += rows[i].size();
    }
    RowReader read(list);
    for (std::size_t i = 0; i < n; ++i) {
        std::vector<std::uint32_t> near, far; // near entries (within ±32767 of i) come first
        for (std::uint32_t j : rows[i]) {
            const std::int64_t d = static_cast<std::int64_t>(j) - static_cast<std::int64_t>(i);
            (d >= -32767 && d <= 32767 ? near : far).push_back(j);
        }
        const std::size_t farCount = far.size();
        near.insert(near.end(), far.begin(), far.end());
        auto got = read(i);
        ASSERT_EQ(std::vector<std::uint32_t>(got.begin(), got.end()), near) << "row " << i;
        // The padded row: the same entries, then the filler up to a multiple of the vector
        // width (an empty row stays empty: no candidate, nothing to pad).
        const std::uint32_t filler = static_cast<std::uint32_t>(i) ^ 0x5a5a5a5au;
        auto padded = read.padded(i, filler);
        ASSERT_EQ(padded.size() % RowReader::simdWidth, 0u) << "row " << i;
        ASSERT_LT(padded.size() - near.size(), RowReader::simdWidth) << "row " << i;
        ASSERT_EQ(std::vector<std::uint32_t>(padded.begin(), padded.begin() + near.size()), near) << "row " << i;
        for (std::size_t k = near.size(); k < padded.size(); ++k) ASSERT_EQ(padded[k], filler) << "row " << i;
        EXPECT_EQ(list.count(i), rows[i].size());
        EXPECT_EQ(list.farCount[i], farCount);
        // A far entry costs two words, a near one one.
        EXPECT_EQ(list.offset[i + 1] - list.offset[i], rows[i].size() + farCount);
    }
}

// A periodic line of 40 000 particles: the images of the first particles sit at indices above
// 40 000, far beyond 16-bit reach of them, and must still be listed (as far entries).
TEST(NeighbourList, FarImagesOfALongPeriodicLineAreListed) {
    const std::size_t n = 40000;
    const double dx = 1.0 / n, H = 2.5 * dx; // neighbours at ±1 and ±2 spacings
    std::vector<Vec> x(n, Vec{0, 0, 0});
    for (std::size_t i = 0; i < n; ++i) x[i][0] = (static_cast<double>(i) + 0.5) * dx;
    Particles p = makeParticles(1, x);
    const Domain d = makeDomain(1, {0, 0, 0}, {1, 0, 0}, {true, false, false});
    NeighbourSearch search;
    search.prepare(p, d, H);
    std::vector<double> Hs(p.total(), H);
    NeighbourList list;
    search.buildList(p, Hs.data(), list);
    std::size_t far = 0;
    for (std::size_t i = 0; i < n; ++i) far += list.farCount[i];
    EXPECT_GT(far, 0u) << "no far entries: the test no longer covers them";
    PairSet listed = listedPairs(p, list);
    ASSERT_EQ(listed.size(), n);
    for (const auto& [id, row] : listed) {
        ASSERT_EQ(row.size(), 4u) << "particle id " << id;
        for (std::int64_t k : {-2, -1, 1, 2}) {
            const std::int64_t j = (id + k + static_cast<std::int64_t>(n)) % static_cast<std::int64_t>(n);
            auto it = row.find(j);
            ASSERT_NE(it, row.end()) << "pair (" << id << ", " << j << ") missing";
            EXPECT_NEAR(it->second[0], -k * dx, 1e-12);
        }
    }
}

} // namespace
} // namespace shizuku::test
