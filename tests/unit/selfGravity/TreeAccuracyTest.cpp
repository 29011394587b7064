// The Barnes–Hut tree (libraries/physics/selfGravity) against the direct sum: the median and
// 99th-percentile relative force error at each θ for a uniform sphere and a Plummer sphere of
// 3000 particles, momentum, the uniform sphere's potential energy, and independence of the
// thread count. The measured values are printed (the README's tables come from this test).
#include "GravityBodies.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cstdio>
#include <cstring>

namespace shizuku::gravity::testing {
namespace {

constexpr std::size_t particles = 3000;
constexpr double defaultTheta = 0.5; // the effect's default (SelfGravity.cpp)

struct Accuracy {
    double median, p99;
};

// Error statistics at θ = 1, 0.7, 0.5, 0.3: they never grow as θ falls, fall by more than a
// factor 4 from θ = 1 to 0.3, and meet the bounds at the default θ. (Where the softening supports
// are large against the cells, as in the Plummer sphere's core at 50 neighbours, a cell within
// softening range is opened whatever θ is, and θ = 1 and 0.7 give nearly the same forces.)
void checkAccuracy(const Body& b, const char* name, double medianBound, double p99Bound) {
    const SoftenedGravity soft(KernelShape::CubicSpline);
    const Octree tree = b.tree();
    const Field3 ref = directField(b, tree, soft);
    std::vector<Accuracy> measured;
    for (double theta : {1.0, 0.7, 0.5, 0.3}) {
        const auto e = relativeErrors(treeField(b, tree, soft, theta), ref);
        const Accuracy a{percentile(e, 0.5), percentile(e, 0.99)};
        std::printf("%s, N = %zu, theta = %.1f: median %.2e, 99th percentile %.2e, max %.2e\n", name, b.size(), theta,
                    a.median, a.p99, e.back());
        if (!measured.empty()) {
            // 1 %: where the softening clearance, not θ, decides (above), the errors are the same
            // but for the few cells that θ changes, which move the percentiles by about 0.1 %.
            EXPECT_LE(a.median, 1.01 * measured.back().median) << name << " theta " << theta;
            EXPECT_LE(a.p99, 1.01 * measured.back().p99) << name << " theta " << theta;
        }
        if (theta == defaultTheta) {
            EXPECT_LT(a.median, medianBound) << name;
            EXPECT_LT(a.p99, p99Bound) << name;
        }
        measured.push_back(a);
    }
    EXPECT_LT(measured.back().median, 0.25 * measured.front().median) << name;
    EXPECT_LT(measured.back().p99, 0.25 * measured.front().p99) << name;
    EXPECT_LT(measured[3].median, 0.5 * measured[2].median) << name << ": theta 0.3 against 0.5";
}

TEST(SelfGravityTree, UniformSphereForceErrorFallsWithTheta) {
    checkAccuracy(uniformSphere(particles), "uniform sphere", 1e-3, 5e-3);
}

TEST(SelfGravityTree, PlummerSphereForceErrorFallsWithTheta) {
    checkAccuracy(plummerSphere(particles), "Plummer sphere", 1e-3, 5e-3);
}

// θ = 0 opens every cell: the direct sum, to round-off.
TEST(SelfGravityTree, ThetaZeroIsTheDirectSum) {
    const Body b = plummerSphere(1000);
    const SoftenedGravity soft(KernelShape::CubicSpline);
    const Octree tree = b.tree();
    const auto e = relativeErrors(treeField(b, tree, soft, 0.0), directField(b, tree, soft));
    EXPECT_LT(e.back(), 1e-12);
}

// |Σ m a| / Σ m |a|: round-off for the direct sum (pairs are symmetric), the measured drift for
// the tree (a cell's multipole acting on a particle is not matched by the particle on the cell).
TEST(SelfGravityTree, MomentumDrift) {
    const SoftenedGravity soft(KernelShape::CubicSpline);
    for (const auto& [name, b] : {std::pair{"uniform sphere", uniformSphere(particles)},
                                  std::pair{"Plummer sphere", plummerSphere(particles)}}) {
        const Octree tree = b.tree();
        auto imbalance = [&](const Field3& f) {
            double px = 0, py = 0, pz = 0, scale = 0;
            for (std::size_t i = 0; i < b.size(); ++i) {
                px += b.m[i] * f.ax[i];
                py += b.m[i] * f.ay[i];
                pz += b.m[i] * f.az[i];
                scale += b.m[i] * f.magnitude(i);
            }
            return std::sqrt(px * px + py * py + pz * pz) / scale;
        };
        const double direct = imbalance(directField(b, tree, soft));
        const double tree05 = imbalance(treeField(b, tree, soft, defaultTheta));
        const double tree07 = imbalance(treeField(b, tree, soft, 0.7));
        std::printf("%s: |sum m a| / sum m|a| = %.2e direct, %.2e tree theta 0.5, %.2e tree theta 0.7\n", name, direct,
                    tree05, tree07);
        EXPECT_LT(direct, 1e-14) << name;
        EXPECT_LT(tree05, 1e-4) << name;
        EXPECT_LT(tree07, 2e-4) << name;
    }
}

// ½ Σ m φ of a uniform sphere of N random particles is -(3/5) G M² / R (1 - 1/N) (the mean of
// 1/r over pairs), less the softening's share; the tree's is the direct sum's to its accuracy.
TEST(SelfGravityTree, UniformSpherePotentialEnergy) {
    const Body b = uniformSphere(particles, 1.0, 20);
    const SoftenedGravity soft(KernelShape::CubicSpline);
    const Octree tree = b.tree();
    auto energy = [&](const Field3& f) {
        double e = 0;
        for (std::size_t i = 0; i < b.size(); ++i) e += 0.5 * b.m[i] * f.phi[i];
        return e;
    };
    const double direct = energy(directField(b, tree, soft));
    const double viaTree = energy(treeField(b, tree, soft, defaultTheta));
    const double exact = -0.6 * (1.0 - 1.0 / particles);
    std::printf("uniform sphere potential energy: direct %.6f, tree %.6f, -3/5 (1 - 1/N) = %.6f\n", direct, viaTree,
                exact);
    EXPECT_NEAR(direct / exact, 1.0, 1e-2);
    EXPECT_NEAR(viaTree / direct, 1.0, 1e-4);
}

// Each particle sums only into itself, in the tree's order: 1 and 2 threads agree bit for bit.
TEST(SelfGravityTree, ForcesDoNotDependOnTheThreadCount) {
    const Body b = plummerSphere(2000);
    const SoftenedGravity soft(KernelShape::CubicSpline);
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    const Field3 one = treeField(b, b.tree(), soft, defaultTheta);
    omp_set_num_threads(2);
    const Field3 two = treeField(b, b.tree(), soft, defaultTheta);
    omp_set_num_threads(threads);
    EXPECT_EQ(std::memcmp(one.ax.data(), two.ax.data(), b.size() * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(one.az.data(), two.az.data(), b.size() * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(one.phi.data(), two.phi.data(), b.size() * sizeof(double)), 0);
}

} // namespace
} // namespace shizuku::gravity::testing
