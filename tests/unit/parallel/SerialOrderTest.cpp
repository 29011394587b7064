// The serial run's order that a distributed run reproduces (parallel/DistributedSearch.hpp):
// the keys of the real particles and their periodic images increase in the serial storage
// order, corners included; and a search distributed over one process builds the serial rows.
#include "../neighbours/NeighbourTestSupport.hpp"

#include "neighbours/NeighbourSearch.hpp"
#include "parallel/DistributedSearch.hpp"

#include <gtest/gtest.h>

#include <random>

namespace shizuku::test {
namespace {

std::vector<std::vector<std::uint32_t>> rows(const NeighbourList& list) {
    std::vector<std::vector<std::uint32_t>> r;
    RowReader reader(list);
    for (std::size_t i = 0; i < list.particles(); ++i) {
        auto row = reader(i);
        r.emplace_back(row.begin(), row.end());
    }
    return r;
}

TEST(SerialOrder, ImageKeysFollowTheSerialCreationOrderOfImagesCornersIncluded) {
    for (int dim = 1; dim <= 3; ++dim) {
        const Domain d = makeDomain(dim, {0, 0, 0}, {1, 1, 1}, {true, true, true});
        std::mt19937_64 rng(7 + dim);
        Particles p = makeParticles(dim, makeCloud(d, 400, Cloud::Uniform, rng));
        NeighbourSearch search;
        search.prepare(p, d, 0.2);
        ASSERT_GT(p.ghostCount(), 0u);
        std::uint64_t last = 0;
        for (std::size_t s = 0; s < p.total(); ++s) {
            const std::uint64_t key = s < p.size() ? parallel::realKey(s)
                                                   : parallel::imageKey(parallel::realKey(p.ghostOwner(s)),
                                                                        p.ghostShift(s), dim);
            if (s > 0) {
                ASSERT_GT(key, last) << dim << "D, slot " << s << " of " << p.total();
            }
            last = key;
        }
    }
}

TEST(SerialOrder, ASearchDistributedOverOneProcessBuildsTheSerialRows) {
    const Domain d = makeDomain(2, {0, 0, 0}, {1, 1, 0}, {true, false, false});
    std::mt19937_64 rng(11);
    const std::vector<Vec> x = makeCloud(d, 600, Cloud::Clustered, rng);
    Particles serial = makeParticles(2, x), distributed = makeParticles(2, x);
    parallel::DistributedSearch part(parallel::Communicator::world(), 0.1);
    part.keepShare(distributed, 0);
    NeighbourSearch a, b;
    b.distribute(&part);
    for (int build = 0; build < 2; ++build) { // the second from the order the first left
        a.prepare(serial, d, 0.08);
        b.prepare(distributed, d, 0.08);
        ASSERT_EQ(serial.ids(), distributed.ids());
        ASSERT_EQ(serial.total(), distributed.total());
        EXPECT_EQ(rows(a.candidates()), rows(b.candidates()));
        for (std::size_t i = 0; i < serial.size(); ++i) ASSERT_EQ(parallel::serialIndexOf(part.keys()[i]), i);
        for (Particles* p : {&serial, &distributed}) { // move every particle a little
            for (std::size_t i = 0; i < p->size(); ++i) p->component(field::position, 0)[i] += 0.013 * (i % 3);
        }
    }
}

} // namespace
} // namespace shizuku::test
