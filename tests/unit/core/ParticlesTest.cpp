// Particles: structure-of-arrays storage, permutation, periodic ghosts.
#include "TestUtil.hpp"

#include "core/FieldNames.hpp"
#include "core/Particles.hpp"

#include <gtest/gtest.h>

#include <numeric>

using namespace shizuku;

namespace {
// Distinct values per particle, field and component, so any mix-up shows.
double tag(std::size_t i, int field, int k) { return 1000.0 * field + 10.0 * i + k + 0.5; }

Particles filled(int dim, std::size_t n) {
    Particles p(dim);
    p.addScalar(field::density, true);
    p.addVector(field::velocity);
    p.addScalar(field::mass);
    p.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) {
            p.component(field::position, k)[i] = tag(i, 0, k);
            p.component(field::velocity, k)[i] = tag(i, 1, k);
        }
        p.scalar(field::density)[i] = tag(i, 2, 0);
        p.scalar(field::mass)[i] = tag(i, 3, 0);
        p.ids()[i] = 100 + static_cast<std::int64_t>(i);
        p.materials()[i] = static_cast<std::int32_t>(i % 3);
    }
    return p;
}

std::size_t lengthOf(const Particles& p, const std::string& name, int k = 0) {
    return p.field(name).data[k].size();
}
} // namespace

TEST(Particles, ConstructionAndDimension) {
    Particles p(2);
    EXPECT_EQ(p.dim(), 2);
    EXPECT_EQ(p.size(), 0u);
    EXPECT_TRUE(p.has(field::position)); // every particle set has positions
    EXPECT_TRUE(p.field(field::position).vector);
    EXPECT_THROW(Particles(0), std::invalid_argument);
    EXPECT_THROW(Particles(4), std::invalid_argument);
}

TEST(Particles, FieldsAddedAfterResizeHaveTheRightLength) {
    Particles p(3);
    p.addScalar(field::density);
    p.resize(17);
    p.addScalar(field::pressure);
    p.addVector(field::acceleration);
    EXPECT_EQ(lengthOf(p, field::density), 17u);
    EXPECT_EQ(lengthOf(p, field::pressure), 17u);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(lengthOf(p, field::acceleration, k), 17u);
        EXPECT_EQ(lengthOf(p, field::position, k), 17u);
    }
    EXPECT_EQ(p.ids().size(), 17u);
    EXPECT_EQ(p.materials().size(), 17u);
    for (std::size_t i = 0; i < 17; ++i) EXPECT_EQ(p.scalar(field::pressure)[i], 0.0);
    // Resizing again resizes every field, old and new.
    p.resize(5);
    EXPECT_EQ(lengthOf(p, field::pressure), 5u);
    EXPECT_EQ(lengthOf(p, field::acceleration, 2), 5u);
    EXPECT_EQ(p.ids().size(), 5u);
}

TEST(Particles, FieldsAddedWhileGhostsExistCoverTheGhosts) {
    Particles p = filled(1, 4);
    p.addGhost(0, {1, 0, 0});
    p.addScalar(field::soundSpeed);
    EXPECT_EQ(lengthOf(p, field::soundSpeed), p.total());
    p.clearGhosts();
    EXPECT_EQ(lengthOf(p, field::soundSpeed), 4u);
}

TEST(Particles, AddFieldIsIdempotentAndWriteIsOred) {
    Particles p(1);
    p.resize(3);
    p.addScalar(field::density, false);
    p.scalar(field::density)[1] = 7.0;
    p.addScalar(field::density, true);
    EXPECT_TRUE(p.field(field::density).write);
    p.addScalar(field::density, false);
    EXPECT_TRUE(p.field(field::density).write); // one model asking for output is enough
    EXPECT_EQ(p.scalar(field::density)[1], 7.0); // re-declaring keeps the data
    EXPECT_THROW(p.addVector(field::density), std::logic_error);
    EXPECT_THROW(p.addScalar(field::position), std::logic_error);
}

TEST(Particles, UndeclaredFieldIsALogicError) {
    Particles p(1);
    EXPECT_THROW(p.scalar("Nope"), std::logic_error);
    EXPECT_THROW(p.field("Nope"), std::logic_error);
    const Particles& c = p;
    EXPECT_THROW(c.component("Nope", 0), std::logic_error);
}

TEST(Particles, FieldNamesAndBytesPerParticle) {
    Particles p(3);
    const std::size_t base = sizeof(std::int64_t) + sizeof(std::int32_t) + 3 * sizeof(double); // id, material, x
    EXPECT_EQ(p.bytesPerParticle(), base);
    p.addScalar(field::density);
    EXPECT_EQ(p.bytesPerParticle(), base + sizeof(double));
    p.addVector(field::velocity);
    EXPECT_EQ(p.bytesPerParticle(), base + 4 * sizeof(double));
    p.addScalar(field::density); // already there: no change
    EXPECT_EQ(p.bytesPerParticle(), base + 4 * sizeof(double));
    EXPECT_EQ(p.fieldNames(), (std::vector<std::string>{field::density, field::position, field::velocity}));
}

TEST(Particles, PermuteReordersEveryFieldIdsAndMaterials) {
    const std::size_t n = 6;
    Particles p = filled(3, n);
    std::vector<std::size_t> order = {3, 0, 5, 1, 4, 2};
    p.permute(order);
    ASSERT_EQ(p.size(), n);
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t old = order[k];
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(p.component(field::position, c)[k], tag(old, 0, c));
            EXPECT_EQ(p.component(field::velocity, c)[k], tag(old, 1, c));
        }
        EXPECT_EQ(p.scalar(field::density)[k], tag(old, 2, 0));
        EXPECT_EQ(p.scalar(field::mass)[k], tag(old, 3, 0));
        EXPECT_EQ(p.ids()[k], 100 + static_cast<std::int64_t>(old));
        EXPECT_EQ(p.materials()[k], static_cast<std::int32_t>(old % 3));
    }
}

TEST(Particles, PermuteIdentityAndDropsGhosts) {
    Particles p = filled(2, 4);
    p.addGhost(1, {1, 0, 0});
    std::vector<std::size_t> id(4);
    std::iota(id.begin(), id.end(), 0);
    p.permute(id);
    EXPECT_EQ(p.ghostCount(), 0u);
    EXPECT_EQ(p.total(), 4u);
    EXPECT_EQ(lengthOf(p, field::density), 4u);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(p.scalar(field::density)[i], tag(i, 2, 0));
}

TEST(Particles, PermuteRejectsWhatIsNotAPermutation) {
    Particles p = filled(1, 3);
    EXPECT_THROW(p.permute({0, 1}), std::logic_error);     // wrong size
    EXPECT_THROW(p.permute({0, 1, 3}), std::logic_error);  // out of range
    EXPECT_THROW(p.permute({0, 1, 1}), std::logic_error);  // a particle lost, one doubled
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(p.ids()[i], 100 + static_cast<std::int64_t>(i));
}

TEST(Particles, AddGhostCopiesAllFieldsWithShiftedPosition) {
    Particles p = filled(3, 5);
    std::size_t g = p.addGhost(2, {1.0, -2.0, 0.25});
    EXPECT_EQ(g, 5u);
    EXPECT_EQ(p.size(), 5u);
    EXPECT_EQ(p.ghostCount(), 1u);
    EXPECT_EQ(p.total(), 6u);
    EXPECT_EQ(p.ghostOwner(g), 2u);
    EXPECT_EQ(p.component(field::position, 0)[g], tag(2, 0, 0) + 1.0);
    EXPECT_EQ(p.component(field::position, 1)[g], tag(2, 0, 1) - 2.0);
    EXPECT_EQ(p.component(field::position, 2)[g], tag(2, 0, 2) + 0.25);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(p.component(field::velocity, c)[g], tag(2, 1, c));
    EXPECT_EQ(p.scalar(field::density)[g], tag(2, 2, 0));
    EXPECT_EQ(p.scalar(field::mass)[g], tag(2, 3, 0));
    EXPECT_EQ(p.ids()[g], 102);
    EXPECT_EQ(p.materials()[g], 2);
    for (const auto& name : p.fieldNames()) {
        const Field& f = p.field(name);
        for (int c = 0; c < f.components(); ++c) EXPECT_EQ(f.data[c].size(), 6u) << name;
    }
    // The owner is untouched.
    EXPECT_EQ(p.component(field::position, 0)[2], tag(2, 0, 0));
}

TEST(Particles, ShiftBeyondTheDimensionIsIgnored) {
    Particles p = filled(2, 2);
    std::size_t g = p.addGhost(0, {1.0, 2.0, 5.0});
    EXPECT_EQ(p.component(field::position, 2)[g], tag(0, 0, 2)); // no z shift in 2D
    p.component(field::position, 2)[0] = 42.0;
    p.updateGhosts({field::position});
    EXPECT_EQ(p.component(field::position, 2)[g], 42.0); // ... neither when updating
    EXPECT_EQ(p.component(field::position, 1)[g], tag(0, 0, 1) + 2.0);
}

TEST(Particles, GhostsOfGhostsAccumulateShiftsAndReferToTheRealOwner) {
    Particles p = filled(2, 3);
    std::size_t gx = p.addGhost(1, {10.0, 0, 0});
    std::size_t gxy = p.addGhost(gx, {0, -20.0, 0}); // corner image
    std::size_t gxyx = p.addGhost(gxy, {10.0, 0, 0});
    EXPECT_EQ(p.ghostOwner(gx), 1u);
    EXPECT_EQ(p.ghostOwner(gxy), 1u);
    EXPECT_EQ(p.ghostOwner(gxyx), 1u);
    EXPECT_EQ(p.component(field::position, 0)[gxy], tag(1, 0, 0) + 10.0);
    EXPECT_EQ(p.component(field::position, 1)[gxy], tag(1, 0, 1) - 20.0);
    EXPECT_EQ(p.component(field::position, 0)[gxyx], tag(1, 0, 0) + 20.0);
    EXPECT_EQ(p.ids()[gxyx], 101);
    EXPECT_EQ(p.scalar(field::density)[gxyx], tag(1, 2, 0));

    // Moving the owner moves every image by the accumulated shift.
    p.component(field::position, 0)[1] = 0.5;
    p.component(field::position, 1)[1] = 0.75;
    p.updateGhosts({field::position});
    EXPECT_DOUBLE_EQ(p.component(field::position, 0)[gx], 10.5);
    EXPECT_DOUBLE_EQ(p.component(field::position, 1)[gx], 0.75);
    EXPECT_DOUBLE_EQ(p.component(field::position, 0)[gxy], 10.5);
    EXPECT_DOUBLE_EQ(p.component(field::position, 1)[gxy], -19.25);
    EXPECT_DOUBLE_EQ(p.component(field::position, 0)[gxyx], 20.5);
    EXPECT_DOUBLE_EQ(p.component(field::position, 1)[gxyx], -19.25);
}

TEST(Particles, UpdateGhostsCopiesOwnerValues) {
    Particles p = filled(3, 4);
    std::size_t g0 = p.addGhost(0, {1, 0, 0});
    std::size_t g3 = p.addGhost(3, {0, 0, -1});
    p.scalar(field::density)[0] = -1.0;
    p.scalar(field::density)[3] = -3.0;
    p.scalar(field::mass)[0] = -7.0;
    for (int c = 0; c < 3; ++c) p.component(field::velocity, c)[3] = 50.0 + c;
    p.updateGhosts({field::density, field::velocity});
    EXPECT_EQ(p.scalar(field::density)[g0], -1.0);
    EXPECT_EQ(p.scalar(field::density)[g3], -3.0);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(p.component(field::velocity, c)[g3], 50.0 + c); // no shift
    EXPECT_EQ(p.scalar(field::mass)[g0], tag(0, 3, 0)); // not asked for: unchanged
    EXPECT_THROW(p.updateGhosts({"Nope"}), std::logic_error);
}

TEST(Particles, ClearGhostsRestoresSize) {
    Particles p = filled(3, 4);
    for (std::size_t i = 0; i < 4; ++i) p.addGhost(i, {1, 1, 1});
    EXPECT_EQ(p.total(), 8u);
    p.clearGhosts();
    EXPECT_EQ(p.ghostCount(), 0u);
    EXPECT_EQ(p.total(), 4u);
    EXPECT_EQ(p.size(), 4u);
    for (const auto& name : p.fieldNames()) {
        const Field& f = p.field(name);
        for (int c = 0; c < f.components(); ++c) EXPECT_EQ(f.data[c].size(), 4u) << name;
    }
    EXPECT_EQ(p.ids().size(), 4u);
    EXPECT_EQ(p.materials().size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(p.component(field::position, 0)[i], tag(i, 0, 0));
    // New ghosts after clearing start from the end of the real particles again.
    EXPECT_EQ(p.addGhost(1, {0, 0, 0}), 4u);
    EXPECT_EQ(p.ghostOwner(4), 1u);
}

TEST(Particles, ResizeDropsGhosts) {
    Particles p = filled(1, 3);
    p.addGhost(0, {1, 0, 0});
    p.resize(3);
    EXPECT_EQ(p.ghostCount(), 0u);
    EXPECT_EQ(p.total(), 3u);
    EXPECT_EQ(lengthOf(p, field::density), 3u);
}

TEST(Particles, AddGhostOfAMissingParticleIsALogicError) {
    Particles p = filled(1, 3);
    EXPECT_THROW(p.addGhost(3, {1, 0, 0}), std::logic_error);
    EXPECT_EQ(p.total(), 3u);
}

// A handle resolved once names the same array as the name does, through everything that moves
// the data: fields added later, resizes, ghosts, re-sorts, and in a copy of the particles.
TEST(Particles, HandlesResolvedOnceFollowTheFieldThroughResizeGhostsPermuteAndCopies) {
    Particles p(2);
    p.addScalar("A");
    p.addVector("V");
    const ScalarHandle a = p.scalarHandle("A");
    const VectorHandle v = p.vectorHandle("V");
    p.resize(3);
    for (std::size_t i = 0; i < 3; ++i) {
        p.scalar("A")[i] = 10.0 + i;
        p.component("V", 1)[i] = 20.0 + i;
    }
    p.addScalar("B"); // a later field does not move the earlier ones' handles
    EXPECT_EQ(p.scalar(a), p.scalar("A"));
    EXPECT_EQ(p.component(v, 1), p.component("V", 1));
    p.addGhost(1, {0.5, 0, 0});
    EXPECT_EQ(p.scalar(a)[3], 11.0);
    p.permute({2, 0, 1});
    EXPECT_EQ(p.scalar(a)[0], 12.0);
    EXPECT_EQ(p.component(v, 1)[2], 21.0);
    const Particles copy = p;
    EXPECT_EQ(copy.scalar(a), copy.scalar("A"));
    EXPECT_NE(copy.scalar(a), p.scalar(a));
    EXPECT_THROW(p.vectorHandle("A"), std::logic_error);
    EXPECT_THROW(p.scalarHandle("V"), std::logic_error);
    EXPECT_THROW(p.scalarHandle("Nothing"), std::logic_error);
    const std::vector<std::string> names{"A", "B", "Position", "V"};
    EXPECT_EQ(p.fieldNames(), names) << "names stay in name order (checkpoints and VTK depend on it)";
}
