// NeighbourSearch: the pair list against a minimum-image brute force on random clouds, the sort
// by cell keeping every field with its particle, periodic images (corners included).
#include "NeighbourTestSupport.hpp"

#include "core/Error.hpp"
#include "neighbours/NeighbourSearch.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <numeric>
#include <set>
#include <tuple>

namespace shizuku::test {
namespace {

enum class Periodic { None, All, FirstOnly };

std::string periodicName(Periodic p) {
    return p == Periodic::None ? "open" : p == Periodic::All ? "periodic" : "periodicX";
}

struct Case {
    int dim;
    Cloud cloud;
    Periodic periodic;
    bool variableH;
};

std::string caseName(const Case& c) {
    return std::to_string(c.dim) + "D_" + (c.cloud == Cloud::Uniform ? "uniform" : "clustered") + "_" +
           periodicName(c.periodic) + (c.variableH ? "_variableH" : "_constantH");
}

Domain caseDomain(const Case& c) {
    std::array<bool, 3> per{false, false, false};
    for (int k = 0; k < c.dim; ++k) {
        per[k] = c.periodic == Periodic::All || (c.periodic == Periodic::FirstOnly && k == 0);
    }
    // Unequal lengths, an off-origin box: catches an axis mix-up or a min taken as 0.
    return makeDomain(c.dim, {-0.3, 0.1, -1.0}, {0.7, 0.9, -0.4}, per);
}

// Largest support: about 30 neighbours at H = Hmax in a uniform cloud.
double caseHmax(int dim) { return dim == 1 ? 0.05 : dim == 2 ? 0.1 : 0.13; }
std::size_t caseCount(int dim, Cloud cloud = Cloud::Uniform) {
    // Blobs are dense (hundreds of neighbours at Hmax): fewer particles keep the brute force quick.
    std::size_t n = dim == 1 ? 300 : dim == 2 ? 800 : 1500;
    return cloud == Cloud::Clustered && dim == 3 ? n / 2 : n;
}

struct Built {
    Particles p;
    NeighbourSearch search;
    NeighbourList list;
    std::vector<double> HById;
    std::vector<double> H; // per slot, ghosts included
};

// Prepares and builds the list; H is looked up by id for every slot (so ghosts get their owner's).
void build(Built& b, const Domain& d, double radius) {
    b.search.prepare(b.p, d, radius);
    b.H.resize(b.p.total());
    for (std::size_t i = 0; i < b.p.total(); ++i) b.H[i] = b.HById[b.p.ids()[i]];
    b.search.buildList(b.p, b.H.data(), b.list);
}

std::vector<Vec> positionsById(const Particles& p) {
    std::vector<Vec> x(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) x[p.ids()[i]] = positionOf(p, i);
    return x;
}

// Every ghost is its owner shifted by -L, 0 or +L per periodic direction (not all 0), and not
// shifted at all along open directions.
void expectGhostsAreImages(const Particles& p, const Domain& d) {
    for (std::size_t g = p.size(); g < p.total(); ++g) {
        std::size_t owner = p.ghostOwner(g);
        ASSERT_LT(owner, p.size());
        EXPECT_EQ(p.ids()[g], p.ids()[owner]);
        EXPECT_EQ(p.materials()[g], p.materials()[owner]);
        Vec xg = positionOf(p, g), xo = positionOf(p, owner);
        bool shifted = false;
        for (int k = 0; k < d.dim; ++k) {
            double diff = xg[k] - xo[k];
            if (!d.periodic[k]) {
                EXPECT_EQ(diff, 0.0) << "ghost " << g << " shifted along open direction " << k;
                continue;
            }
            double m = diff / d.length(k);
            EXPECT_NEAR(m, std::round(m), 1e-12);
            EXPECT_LE(std::abs(std::round(m)), 1.0);
            shifted = shifted || std::round(m) != 0;
        }
        EXPECT_TRUE(shifted) << "ghost " << g << " sits on its owner";
    }
}

class PairListVsBruteForce : public ::testing::TestWithParam<Case> {};

TEST_P(PairListVsBruteForce, SamePairsAndSeparations) {
    const Case c = GetParam();
    const Domain d = caseDomain(c);
    std::mt19937_64 rng(1234 + 17 * c.dim + 3 * static_cast<int>(c.cloud) + 7 * static_cast<int>(c.periodic) +
                        c.variableH);
    const std::size_t n = caseCount(c.dim, c.cloud);
    const double Hmax = caseHmax(c.dim);
    Built b;
    b.p = makeParticles(c.dim, makeCloud(d, n, c.cloud, rng));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    b.HById.resize(n);
    for (std::size_t i = 0; i < n; ++i) b.HById[i] = c.variableH ? Hmax * (0.25 + 0.75 * u(rng)) : Hmax;
    if (c.variableH) { // the extremes of the range, exactly
        b.HById[0] = 0.25 * Hmax;
        b.HById[1] = Hmax;
    }
    // A search radius above max H must not change the list.
    for (double radius : {Hmax, 1.3 * Hmax}) {
        SCOPED_TRACE("radius = " + std::to_string(radius));
        build(b, d, radius);
        ASSERT_EQ(b.p.size(), n);
        expectGhostsAreImages(b.p, d);
        std::vector<Vec> x = positionsById(b.p);
        for (const Vec& xi : x) {
            for (int k = 0; k < c.dim; ++k) {
                if (!d.periodic[k]) continue;
                EXPECT_GE(xi[k], d.min[k]);
                EXPECT_LT(xi[k], d.max[k]);
            }
        }
        PairSet expected = bruteForcePairs(d, x, b.HById);
        PairSet actual = listedPairs(b.p, b.list);
        EXPECT_EQ(comparePairs(expected, actual, 1e-12, caseName(c)), 0u);
        std::size_t pairs = 0;
        for (const auto& [i, row] : expected) pairs += row.size();
        EXPECT_EQ(b.list.pairs(), pairs);
        // The set is worth testing: tens of neighbours per particle.
        EXPECT_GT(pairs, 5 * n);
        // The list is symmetric in the sense the formulations need: (i, j) listed iff (j, i).
        for (const auto& [i, row] : actual) {
            for (const auto& [j, s] : row) {
                auto it = actual.at(j).find(i);
                ASSERT_NE(it, actual.at(j).end());
                for (int k = 0; k < 3; ++k) EXPECT_NEAR(it->second[k], -s[k], 1e-12);
            }
        }
    }
}

std::vector<Case> allCases() {
    std::vector<Case> out;
    for (int dim : {1, 2, 3}) {
        for (Cloud cloud : {Cloud::Uniform, Cloud::Clustered}) {
            for (Periodic per : {Periodic::None, Periodic::All, Periodic::FirstOnly}) {
                if (dim == 1 && per == Periodic::FirstOnly) continue;
                for (bool variable : {false, true}) out.push_back({dim, cloud, per, variable});
            }
        }
    }
    return out;
}

INSTANTIATE_TEST_SUITE_P(Clouds, PairListVsBruteForce, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return caseName(info.param); });

// A list built with a skin, reused after the particles moved and their supports changed (within
// what the skin allows), still gives exactly the brute-force pairs at the new positions; ghosts
// follow their owners. Moving further than the skin allows is detected.
class ReusedListVsBruteForce : public ::testing::TestWithParam<Case> {};

TEST_P(ReusedListVsBruteForce, SamePairsAfterParticlesMoved) {
    const Case c = GetParam();
    const Domain d = caseDomain(c);
    std::mt19937_64 rng(4321 + 17 * c.dim + 3 * static_cast<int>(c.cloud) + 7 * static_cast<int>(c.periodic) +
                        c.variableH);
    const std::size_t n = caseCount(c.dim, c.cloud);
    const double Hmax = caseHmax(c.dim) / 1.25, skin = 0.25;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Built b;
    b.p = makeParticles(c.dim, makeCloud(d, n, c.cloud, rng));
    b.p.addScalar("F");
    for (std::size_t i = 0; i < n; ++i) b.p.scalar("F")[i] = static_cast<double>(i);
    std::vector<double> H0(n), cutoff(n);
    for (std::size_t i = 0; i < n; ++i) H0[i] = c.variableH ? Hmax * (0.25 + 0.75 * u(rng)) : Hmax;
    for (std::size_t i = 0; i < n; ++i) cutoff[i] = (1 + skin) * H0[i]; // ids are the indices here
    b.search.prepare(b.p, d, cutoff);
    const double Hmin = *std::min_element(H0.begin(), H0.end());
    // Supports grow by up to 10 % and particles move by up to 0.07 Hmin: H' + 2 d <= (1 + skin) H.
    b.HById.resize(n);
    for (std::size_t i = 0; i < n; ++i) b.HById[i] = H0[i] * (1 + 0.1 * u(rng));
    const double step = 0.07 * Hmin / std::sqrt(3.0);
    for (int k = 0; k < c.dim; ++k) {
        double* x = b.p.component(field::position, k);
        for (std::size_t i = 0; i < n; ++i) x[i] += step * (2 * u(rng) - 1);
    }
    b.p.scalar("F")[0] = -1; // a field changed after prepare() must reach the ghosts too
    ASSERT_TRUE(b.search.refresh(b.p));
    EXPECT_GT(b.search.slack(), 0.0);
    b.H.resize(b.p.total());
    for (std::size_t i = 0; i < b.p.total(); ++i) b.H[i] = b.HById[b.p.ids()[i]];
    ASSERT_TRUE(b.search.covers(b.p, b.H.data()));
    b.search.buildList(b.p, b.H.data(), b.list);
    expectGhostsAreImages(b.p, d);
    for (std::size_t g = b.p.size(); g < b.p.total(); ++g) {
        EXPECT_EQ(b.p.scalar("F")[g], b.p.scalar("F")[b.p.ghostOwner(g)]) << "ghost " << g << " not refreshed";
    }
    PairSet expected = bruteForcePairs(d, positionsById(b.p), b.HById);
    EXPECT_EQ(comparePairs(expected, listedPairs(b.p, b.list), 1e-12, caseName(c)), 0u);
    std::size_t pairs = 0;
    for (const auto& [i, row] : expected) pairs += row.size();
    EXPECT_EQ(b.list.pairs(), pairs);
    EXPECT_GT(pairs, 3 * n);
    // The candidates are a superset of the pairs: every listed pair is a candidate.
    EXPECT_GE(b.search.candidates().pairs(), pairs);

    // One particle moves by a whole skin: the list no longer covers the supports.
    b.p.component(field::position, 0)[n / 2] += skin * Hmax;
    ASSERT_TRUE(b.search.refresh(b.p));
    EXPECT_FALSE(b.search.covers(b.p, b.H.data()));
    EXPECT_THROW(b.search.buildList(b.p, b.H.data(), b.list), std::logic_error);
    // A rebuild (here with the same supports as cutoffs) restores it.
    std::vector<double> again(n);
    for (std::size_t i = 0; i < n; ++i) again[i] = b.HById[b.p.ids()[i]];
    b.search.prepare(b.p, d, again);
    for (std::size_t i = 0; i < b.p.total(); ++i) b.H[i] = b.HById[b.p.ids()[i]];
    EXPECT_TRUE(b.search.covers(b.p, b.H.data()));
    b.search.buildList(b.p, b.H.data(), b.list);
    PairSet rebuilt = bruteForcePairs(d, positionsById(b.p), b.HById);
    EXPECT_EQ(comparePairs(rebuilt, listedPairs(b.p, b.list), 1e-12, caseName(c) + " rebuilt"), 0u);
}

std::vector<Case> reuseCases() {
    std::vector<Case> out;
    for (int dim : {1, 2, 3}) {
        for (Cloud cloud : {Cloud::Uniform, Cloud::Clustered}) {
            for (Periodic per : {Periodic::None, Periodic::All}) out.push_back({dim, cloud, per, true});
        }
    }
    return out;
}

INSTANTIATE_TEST_SUITE_P(Clouds, ReusedListVsBruteForce, ::testing::ValuesIn(reuseCases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return caseName(info.param); });

// Particles given far outside a periodic box are wrapped first and then paired by minimum image.
TEST(NeighbourSearch, ParticlesOutsideThePeriodicBoxAreWrappedAndPaired) {
    for (int dim : {1, 2, 3}) {
        SCOPED_TRACE("dim " + std::to_string(dim));
        Case c{dim, Cloud::Uniform, Periodic::All, true};
        const Domain d = caseDomain(c);
        std::mt19937_64 rng(99 + dim);
        const std::size_t n = caseCount(dim);
        std::vector<Vec> x = makeCloud(d, n, Cloud::Uniform, rng);
        std::vector<Vec> original = x;
        std::uniform_int_distribution<int> shift(-5, 5);
        for (auto& xi : x) {
            for (int k = 0; k < dim; ++k) xi[k] += shift(rng) * d.length(k);
        }
        for (int k = 0; k < dim; ++k) x[0][k] = d.max[k]; // exactly on the upper face
        Built b;
        b.p = makeParticles(dim, x);
        b.HById.assign(n, caseHmax(dim));
        build(b, d, caseHmax(dim));
        std::vector<Vec> wrapped = positionsById(b.p);
        for (std::size_t i = 0; i < n; ++i) {
            for (int k = 0; k < dim; ++k) {
                EXPECT_GE(wrapped[i][k], d.min[k]);
                EXPECT_LT(wrapped[i][k], d.max[k]);
                double m = (wrapped[i][k] - x[i][k]) / d.length(k);
                EXPECT_NEAR(m, std::round(m), 1e-9);
            }
        }
        for (int k = 0; k < dim; ++k) EXPECT_EQ(wrapped[0][k], d.min[k]);
        // Brute force on the original (in-box) positions: the same pairs.
        original[0] = wrapped[0];
        PairSet expected = bruteForcePairs(d, original, b.HById);
        EXPECT_EQ(comparePairs(expected, listedPairs(b.p, b.list), 1e-9, "wrapped"), 0u);
    }
}

// prepare() reorders the particles by cell: every field, id and material goes with its particle,
// and ghosts carry their owner's values.
TEST(NeighbourSearch, SortByCellMovesEveryFieldWithItsParticle) {
    for (int dim : {1, 2, 3}) {
        SCOPED_TRACE("dim " + std::to_string(dim));
        Case c{dim, Cloud::Clustered, Periodic::All, false};
        const Domain d = caseDomain(c);
        std::mt19937_64 rng(7 + dim);
        const std::size_t n = caseCount(dim);
        std::vector<Vec> x = makeCloud(d, n, Cloud::Clustered, rng);
        Particles p = makeParticles(dim, x);
        p.addScalar("F");
        p.addVector("V");
        auto f = [](std::int64_t id) { return 3.0 * id + 0.25; };
        auto v = [](std::int64_t id, int k) { return -1.0 * id + 1000.0 * k; };
        for (std::size_t i = 0; i < n; ++i) {
            p.scalar("F")[i] = f(p.ids()[i]);
            for (int k = 0; k < 3; ++k) p.component("V", k)[i] = v(p.ids()[i], k);
            p.materials()[i] = static_cast<std::int32_t>(i % 5);
        }
        NeighbourSearch search;
        search.prepare(p, d, caseHmax(dim));
        ASSERT_EQ(p.size(), n);
        EXPECT_GT(p.ghostCount(), 0u);
        // order(): new k held old order()[k]; ids were the old indices.
        ASSERT_EQ(search.order().size(), n);
        std::vector<std::size_t> sortedOrder(search.order().begin(), search.order().end());
        std::sort(sortedOrder.begin(), sortedOrder.end());
        std::vector<std::size_t> identity(n);
        std::iota(identity.begin(), identity.end(), 0);
        EXPECT_EQ(sortedOrder, identity);
        bool moved = false;
        for (std::size_t k = 0; k < n; ++k) {
            EXPECT_EQ(p.ids()[k], static_cast<std::int64_t>(search.order()[k]));
            moved = moved || search.order()[k] != k;
        }
        EXPECT_TRUE(moved) << "a random cloud came out unsorted: the test would prove nothing";
        for (std::size_t i = 0; i < p.total(); ++i) {
            const std::int64_t id = p.ids()[i];
            ASSERT_GE(id, 0);
            ASSERT_LT(id, static_cast<std::int64_t>(n));
            EXPECT_EQ(p.scalar("F")[i], f(id)) << "slot " << i;
            for (int k = 0; k < 3; ++k) EXPECT_EQ(p.component("V", k)[i], v(id, k)) << "slot " << i;
            EXPECT_EQ(p.materials()[i], static_cast<std::int32_t>(id % 5)) << "slot " << i;
            if (i < n) {
                for (int k = 0; k < dim; ++k) EXPECT_EQ(p.component(field::position, k)[i], x[id][k]);
            }
        }
        // Real particles come out in cell order of a grid over them: neighbours close in memory.
        CellGrid g;
        std::array<const double*, 3> xs{};
        for (int k = 0; k < 3; ++k) xs[k] = p.component(field::position, std::min(k, dim - 1));
        g.build(dim, xs, n, caseHmax(dim), 2 * n + 64);
        std::size_t previous = 0;
        for (std::size_t i = 0; i < n; ++i) {
            Vec xi = positionOf(p, i);
            std::size_t cell = g.cellOf(xi.data());
            EXPECT_GE(cell, previous) << "particle " << i << " out of cell order";
            previous = cell;
        }
        // A second prepare on sorted particles keeps them in place.
        search.prepare(p, d, caseHmax(dim));
        for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(search.order()[k], k);
    }
}

TEST(NeighbourSearch, PeriodicBoxShorterThanTwoSupportsIsARunError) {
    Particles p = makeParticles(2, {{0.1, 0.1, 0}, {0.5, 0.5, 0}});
    NeighbourSearch search;
    Domain d = makeDomain(2, {0, 0, 0}, {1, 0.5, 0}, {false, true, false});
    EXPECT_THROW(search.prepare(p, d, 0.26), RunError);
    EXPECT_NO_THROW(search.prepare(p, d, 0.25)); // exactly two supports is enough
    // An open direction may be as short as it likes.
    Domain open = makeDomain(2, {0, 0, 0}, {0.1, 0.1, 0}, {false, false, false});
    EXPECT_NO_THROW(search.prepare(p, open, 0.3));
    try {
        search.prepare(p, d, 0.3);
        FAIL() << "no RunError";
    } catch (const RunError& e) {
        EXPECT_NE(std::string(e.what()).find("direction 1"), std::string::npos) << e.what();
    }
}

// Checks that particle `a` lists particle `b` with separation `sep` (and only once).
void expectNeighbour(const Particles& p, const NeighbourList& list, std::int64_t a, std::int64_t b, Vec sep) {
    PairSet s = listedPairs(p, list);
    auto it = s.at(a).find(b);
    ASSERT_NE(it, s.at(a).end()) << "id " << a << " does not see id " << b;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(it->second[k], sep[k], 1e-12) << "component " << k;
}

TEST(NeighbourSearch, PeriodicImagesCoverCornersIn2D) {
    Domain d = makeDomain(2, {0, 0, 0}, {1, 2, 0}, {true, true, false});
    // 0 near the lower-left corner, 1 near the upper-right one: neighbours only diagonally across
    // both boundaries. 2 and 3 are across one boundary each; 4 is far from everything.
    Particles p = makeParticles(2, {{0.01, 0.02, 0}, {0.98, 1.97, 0}, {0.97, 0.03, 0}, {0.02, 1.99, 0},
                                    {0.5, 1.0, 0}});
    NeighbourSearch search;
    search.prepare(p, d, 0.1);
    std::vector<double> H(p.total(), 0.1);
    NeighbourList list;
    search.buildList(p, H.data(), list);
    expectNeighbour(p, list, 0, 1, {0.03, 0.05, 0});
    expectNeighbour(p, list, 1, 0, {-0.03, -0.05, 0});
    expectNeighbour(p, list, 0, 2, {0.04, -0.01, 0});
    expectNeighbour(p, list, 0, 3, {-0.01, 0.03, 0});
    expectNeighbour(p, list, 2, 3, {-0.05, 0.04, 0}); // the other diagonal
    PairSet s = listedPairs(p, list);
    EXPECT_TRUE(s.at(4).empty());
    for (std::int64_t a = 0; a < 4; ++a) EXPECT_EQ(s.at(a).size(), 3u) << "id " << a;
}

TEST(NeighbourSearch, PeriodicImagesCoverCornersIn3D) {
    Domain d = makeDomain(3, {-1, 0, 2}, {0, 1.5, 3}, {true, true, true});
    // One particle in each of the 8 corners, 0.01..0.03 from the faces: all 28 pairs are
    // neighbours only through the periodic boundaries (12 edges, 12 face diagonals, 4 body diagonals).
    std::vector<Vec> x;
    for (int c = 0; c < 8; ++c) {
        Vec xi{};
        for (int k = 0; k < 3; ++k) {
            double off = 0.01 * (k + 1);
            xi[k] = (c >> k & 1) ? d.max[k] - off : d.min[k] + off;
        }
        x.push_back(xi);
    }
    x.push_back({-0.5, 0.75, 2.5});
    Particles p = makeParticles(3, x);
    NeighbourSearch search;
    search.prepare(p, d, 0.2);
    std::vector<double> H(p.total(), 0.2);
    NeighbourList list;
    search.buildList(p, H.data(), list);
    PairSet s = listedPairs(p, list);
    for (int a = 0; a < 8; ++a) {
        EXPECT_EQ(s.at(a).size(), 7u) << "corner " << a;
        for (int b = 0; b < 8; ++b) {
            if (a == b) continue;
            expectNeighbour(p, list, a, b, minimumImage(d, x[a], x[b]));
        }
    }
    EXPECT_TRUE(s.at(8).empty());
    // Corner particles each have 7 images (2^3 - 1).
    EXPECT_EQ(p.ghostCount(), 8u * 7u);
}

TEST(NeighbourSearch, MixedPeriodicityCornerOnlyThroughThePeriodicDirection) {
    Domain d = makeDomain(2, {0, 0, 0}, {1, 1, 0}, {true, false, false});
    Particles p = makeParticles(2, {{0.01, 0.01, 0}, {0.99, 0.99, 0}, {0.99, 0.02, 0}, {0.01, 0.99, 0}});
    NeighbourSearch search;
    search.prepare(p, d, 0.1);
    std::vector<double> H(p.total(), 0.1);
    NeighbourList list;
    search.buildList(p, H.data(), list);
    PairSet s = listedPairs(p, list);
    EXPECT_EQ(s.at(0).count(1), 0u); // y is open: no diagonal image
    EXPECT_EQ(s.at(0).count(3), 0u);
    expectNeighbour(p, list, 0, 2, {0.02, -0.01, 0});
    expectNeighbour(p, list, 1, 3, {-0.02, 0, 0});
}

// A sparse cloud (vacuum expansion): the grid stays small and the list stays right.
TEST(NeighbourSearch, SparseCloudKeepsTheGridSmall) {
    for (int dim : {1, 2, 3}) {
        SCOPED_TRACE("dim " + std::to_string(dim));
        std::vector<Vec> x{{0, 0, 0}, {1e6, 1e6, 1e6}, {0.5, 0.5, 0.5}, {1e6 - 0.3, 1e6, 1e6}};
        Particles p = makeParticles(dim, x);
        NeighbourSearch search;
        search.prepare(p, makeDomain(dim, {-1, -1, -1}, {1, 1, 1}, {false, false, false}), 1.0);
        EXPECT_LE(search.grid().cellCount(), 2 * p.total() + 64);
        std::vector<double> H(p.total(), 1.0);
        NeighbourList list;
        search.buildList(p, H.data(), list);
        Domain open = makeDomain(dim, {-1, -1, -1}, {1, 1, 1}, {false, false, false});
        std::vector<double> Hid(4, 1.0);
        EXPECT_EQ(comparePairs(bruteForcePairs(open, x, Hid), listedPairs(p, list), 1e-9, "sparse"), 0u);
        EXPECT_EQ(list.pairs(), 4u); // (0, 2) and (1, 3), each listed both ways
    }
}

// A support beyond the prepared radius would lose pairs silently: refused.
TEST(NeighbourSearch, SupportBeyondThePreparedRadiusIsRefused) {
    Particles p = makeParticles(2, {{0, 0, 0}, {0.15, 0, 0}, {0.5, 0.5, 0}});
    NeighbourSearch search;
    search.prepare(p, makeDomain(2, {0, 0, 0}, {1, 1, 0}, {false, false, false}), 0.1);
    NeighbourList list;
    std::vector<double> H(p.total(), 0.1);
    EXPECT_NO_THROW(search.buildList(p, H.data(), list));
    EXPECT_EQ(list.pairs(), 0u);
    H[1] = 0.2;
    EXPECT_THROW(search.buildList(p, H.data(), list), std::logic_error);
}

// The list does not depend on the number of OpenMP threads.
TEST(NeighbourSearch, ListIsIdenticalForOneAndTwoThreads) {
    Case c{3, Cloud::Clustered, Periodic::All, true};
    const Domain d = caseDomain(c);
    std::mt19937_64 rng(5);
    const std::size_t n = 2000;
    std::vector<Vec> x = makeCloud(d, n, Cloud::Clustered, rng);
    std::vector<double> Hid(n);
    std::uniform_real_distribution<double> u(0.25, 1.0);
    for (auto& h : Hid) h = 0.13 * u(rng);
    std::vector<NeighbourList> lists;
    const int saved = omp_get_max_threads();
    for (int threads : {1, 2}) {
        omp_set_num_threads(threads);
        Built b;
        b.p = makeParticles(3, x);
        b.HById = Hid;
        build(b, d, 0.13);
        lists.push_back(b.list);
    }
    omp_set_num_threads(saved);
    EXPECT_EQ(lists[0].offset, lists[1].offset);
    EXPECT_EQ(lists[0].farCount, lists[1].farCount);
    EXPECT_EQ(lists[0].words, lists[1].words);
}

} // namespace
} // namespace shizuku::test

namespace shizuku::test {
namespace {

// Regression: the positions of the last build were kept as floats relative to one particle, an
// error of 2^-23 of the box size counted into every displacement. With 10^6 particles in a 1D box
// of length 1 (h about 1.2e-6, skin 0.1 H = 2.4e-7) that floor (2 x 1.2e-7) used up the skin and
// no step could reuse the list. Now the reference is per block of 64 particles, so the floor is
// 2^-23 of a block's extent. Here 2·10^5 particles on [0, 1) (spacing 5e-6), at rest: the slack
// after a refresh must stay below 2^-20 of 64 spacings, and a list whose margin is 1e-3 of the
// support (1e-9 here, far below the old floor of 2.4e-7) must still cover every support.
TEST(NeighbourSearch, ListAtRestIsReusableWhereTheBoxIsMillionsOfSupportsLong) {
    const std::size_t n = 200000;
    const double dx = 1.0 / n, H = 2.4 * dx, cutoff = H * (1 + 1e-3);
    std::vector<Vec> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = {(static_cast<double>(i) + 0.5) * dx, 0, 0};
    Particles p = makeParticles(1, x);
    const Domain d = makeDomain(1, {0, 0, 0}, {1, 0, 0}, {true, false, false});
    NeighbourSearch search;
    search.prepare(p, d, cutoff);
    ASSERT_TRUE(search.refresh(p));
    EXPECT_LE(search.slack(), 0x1p-20 * 64 * dx);
    std::vector<double> h(p.total(), H);
    EXPECT_TRUE(search.covers(p, h.data()));
    // A real motion still counts: one particle moved by 0.6 of the margin, 2 d_max > margin.
    p.component(field::position, 0)[n / 2] += 0.6 * (cutoff - H);
    ASSERT_TRUE(search.refresh(p));
    EXPECT_FALSE(search.covers(p, h.data())) << "2 d_max = 1.2 margins no longer fits";
}

} // namespace
} // namespace shizuku::test

namespace shizuku::test {
namespace {

// The candidates of both searches for the same particles and cutoffs, and whether the automatic
// choice took the tree.
struct BothSearches {
    NeighbourList grid, tree;
    bool automaticTookTree = false;
    double gridTests = 0; // per particle, as the automatic choice counted them
};

BothSearches searchBothWays(int dim, const Domain& d, const std::vector<Vec>& x, const std::vector<double>& cutoff) {
    BothSearches out;
    for (CandidateSearch how : {CandidateSearch::grid, CandidateSearch::tree, CandidateSearch::automatic}) {
        Particles p = makeParticles(dim, x);
        NeighbourSearch search;
        search.setCandidateSearch(how);
        search.prepare(p, d, cutoff);
        EXPECT_EQ(search.lastSearchUsedTree(), how == CandidateSearch::tree || (how == CandidateSearch::automatic &&
                                                                               search.lastSearchUsedTree()));
        if (how == CandidateSearch::grid) out.grid = search.candidates();
        if (how == CandidateSearch::tree) out.tree = search.candidates();
        if (how == CandidateSearch::automatic) {
            out.automaticTookTree = search.lastSearchUsedTree();
            out.gridTests = search.gridTestsPerParticle();
        }
    }
    return out;
}

void expectSameLists(const NeighbourList& a, const NeighbourList& b) {
    EXPECT_GT(a.entries, 0u);
    EXPECT_EQ(a.entries, b.entries);
    EXPECT_EQ(a.offset, b.offset);
    EXPECT_EQ(a.farCount, b.farCount);
    EXPECT_EQ(a.words, b.words);
}

// The k-d tree finds the grid's candidates, row for row in the grid's order (so that every pass
// sums in the same order and a run gives the same bits whichever search built its list), on
// every cloud of the brute-force test: 1D to 3D, uniform and clustered, open and periodic (the
// ghosts are searched too), constant and variable cutoffs.
class TreeVsGridSearch : public ::testing::TestWithParam<Case> {};

TEST_P(TreeVsGridSearch, SameCandidatesInTheSameOrder) {
    const Case c = GetParam();
    const Domain d = caseDomain(c);
    std::mt19937_64 rng(99 + 17 * c.dim + 3 * static_cast<int>(c.cloud) + 7 * static_cast<int>(c.periodic));
    const std::size_t n = caseCount(c.dim, c.cloud);
    const std::vector<Vec> x = makeCloud(d, n, c.cloud, rng);
    std::uniform_real_distribution<double> u(0.25, 1.0);
    std::vector<double> cutoff(n, caseHmax(c.dim));
    if (c.variableH) {
        for (double& h : cutoff) h *= u(rng);
    }
    const BothSearches both = searchBothWays(c.dim, d, x, cutoff);
    expectSameLists(both.grid, both.tree);
}

INSTANTIATE_TEST_SUITE_P(Clouds, TreeVsGridSearch, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return caseName(info.param); });

// A centrally condensed cloud, M(<r) = sqrt(r) in the unit sphere (rho ~ r^-2.5, as a collapsing
// cloud's core), with cutoffs for 60 neighbours at the local density: 0.008 at r = 0.01, 0.4 at
// the surface. The grid's cells must be 0.4 wide, so the 27 around a particle of the core hold
// most of the cloud (thousands of tests per particle, above NeighbourSearch::treeThreshold).
// The automatic choice takes the tree there, which gives the same list; in a uniform box (about
// 200 tests per particle here) it keeps the grid.
TEST(NeighbourSearch, CentrallyCondensedCloudIsSearchedWithTheTree) {
    const Domain d = makeDomain(3, {-2, -2, -2}, {2, 2, 2}, {false, false, false});
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double pi = 3.14159265358979323846;
    const std::size_t n = 6000;
    std::vector<Vec> x(n);
    std::vector<double> cutoff(n);
    for (std::size_t i = 0; i < n; ++i) {
        // M(<r) = sqrt(r): r = uniform^2; an isotropic direction.
        const double q = u(rng), r = std::max(q * q, 1e-4), z = 2 * u(rng) - 1, phi = 2 * pi * u(rng);
        const double s = std::sqrt(1 - z * z);
        x[i] = {r * s * std::cos(phi), r * s * std::sin(phi), r * z};
        const double perVolume = n * 0.5 / std::sqrt(r) / (4 * pi * r * r); // n dM/dV
        cutoff[i] = std::cbrt(60.0 / (perVolume * 4.0 / 3.0 * pi));
    }
    const BothSearches both = searchBothWays(3, d, x, cutoff);
    expectSameLists(both.grid, both.tree);
    EXPECT_TRUE(both.automaticTookTree);
    RecordProperty("condensedGridTestsPerParticle", std::to_string(both.gridTests));

    const Domain box = makeDomain(3, {0, 0, 0}, {1, 1, 1}, {true, true, true});
    std::vector<Vec> uniform = makeCloud(box, n, Cloud::Uniform, rng);
    const BothSearches inBox = searchBothWays(3, box, uniform, std::vector<double>(n, 0.1));
    expectSameLists(inBox.grid, inBox.tree);
    EXPECT_FALSE(inBox.automaticTookTree);
    RecordProperty("boxGridTestsPerParticle", std::to_string(inBox.gridTests));
}

} // namespace
} // namespace shizuku::test
