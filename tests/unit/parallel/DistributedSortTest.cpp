// The sample sort on one process (parallel/DistributedSort.hpp; tests/mpi checks it across
// processes): std::stable_sort's order, the piece is everything, values go back by input index.
#include "parallel/DistributedSort.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <random>

using namespace shizuku::parallel;

namespace {
struct Keyed {
    std::uint32_t key, id;
};
struct ByKey {
    bool operator()(const Keyed& a, const Keyed& b) const { return a.key < b.key; }
};
} // namespace

TEST(DistributedSort, OneProcessGivesTheStableSortsRanksWithDuplicates) {
    const Communicator one;
    std::mt19937 rng(3);
    std::vector<Keyed> v(500);
    for (std::uint32_t i = 0; i < v.size(); ++i) v[i] = {static_cast<std::uint32_t>(rng() % 20), i};
    std::vector<std::size_t> order(v.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a].key < v[b].key; });

    const DistributedSort<Keyed, ByKey> sorted(one, v);
    ASSERT_EQ(sorted.size(), v.size());
    EXPECT_EQ(sorted.first(), 0u);
    for (std::size_t k = 0; k < order.size(); ++k) ASSERT_EQ(sorted[k].id, order[k]) << "position " << k;
    const std::vector<std::uint64_t> ranks = sorted.ranks();
    for (std::size_t k = 0; k < order.size(); ++k) ASSERT_EQ(ranks[order[k]], k);
    // A value per piece element comes back to the element's input index.
    std::vector<std::uint32_t> ids(sorted.size());
    for (std::size_t j = 0; j < ids.size(); ++j) ids[j] = sorted[j].id;
    std::vector<std::uint32_t> identity(v.size());
    std::iota(identity.begin(), identity.end(), 0u);
    EXPECT_EQ(sorted.toOrigins(ids), identity);
}

TEST(DistributedSort, NothingToSort) {
    const Communicator one;
    const DistributedSort<std::uint64_t> sorted(one, {});
    EXPECT_EQ(sorted.size(), 0u);
    EXPECT_TRUE(sorted.ranks().empty());
}
