// Cuts along the curve: equal cost per process, kept within the threshold, made again past it.
#include "parallel/Decomposition.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace shizuku::parallel;

namespace {
const Communicator one; // a single process: assign cuts the whole curve, for any number of ranks
std::vector<CurveKey> keys(std::size_t n) {
    std::vector<CurveKey> k(n);
    for (std::size_t i = 0; i < n; ++i) k[i] = {i, i};
    return k;
}
std::vector<double> loads(const std::vector<int>& owner, const std::vector<double>& cost, int ranks) {
    std::vector<double> l(ranks, 0.0);
    for (std::size_t i = 0; i < owner.size(); ++i) l[owner[i]] += cost[i];
    return l;
}
} // namespace

TEST(Decomposition, EqualCostsGiveEqualContiguousShares) {
    Decomposition d(0.1);
    const std::vector<double> cost(300, 1.0);
    const std::vector<int> o = d.assign(one, keys(300), cost, 3);
    EXPECT_TRUE(std::is_sorted(o.begin(), o.end())); // contiguous along the curve
    EXPECT_EQ(loads(o, cost, 3), (std::vector<double>{100, 100, 100}));
    EXPECT_DOUBLE_EQ(d.imbalance(), 0.0);
}

TEST(Decomposition, CostNotCountWeighsTheShares) {
    Decomposition d(0.1);
    std::vector<double> cost(200, 1.0);
    for (std::size_t i = 0; i < 100; ++i) cost[i] = 3.0; // the first half costs three times more
    const std::vector<int> o = d.assign(one, keys(200), cost, 2);
    EXPECT_EQ(std::count(o.begin(), o.end(), 0), 67); // 67 * 3 = 201 of the 400
    EXPECT_LT(d.imbalance(), 0.02);
}

TEST(Decomposition, CutsAreKeptWithinTheThresholdAndMadeAgainPastIt) {
    Decomposition d(0.1);
    std::vector<double> cost(100, 1.0);
    const std::vector<int> first = d.assign(one, keys(100), cost, 2);
    EXPECT_EQ(d.rebalances(), 1);
    cost[0] = 9.0; // 108 in all: 58 against the mean 54, 7 % over
    EXPECT_EQ(d.assign(one, keys(100), cost, 2), first);
    EXPECT_EQ(d.rebalances(), 1);
    EXPECT_NEAR(d.imbalance(), 58.0 / 54.0 - 1, 1e-12);
    cost[1] = 9.0; // 116: 66 against 58, 14 % over: new cuts
    const std::vector<int> again = d.assign(one, keys(100), cost, 2);
    EXPECT_EQ(d.rebalances(), 2);
    EXPECT_NE(again, first);
    EXPECT_LE(d.imbalance(), 0.1);
}

TEST(Decomposition, FewerParticlesThanProcessesLeavesSomeEmpty) {
    Decomposition d(0.1);
    const std::vector<int> o = d.assign(one, keys(2), {1.0, 1.0}, 4);
    ASSERT_EQ(o.size(), 2u);
    EXPECT_LT(o[0], o[1]);
}
