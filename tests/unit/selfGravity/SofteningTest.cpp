// The kernel-softened interaction (libraries/physics/selfGravity/Softening.hpp): the tabulated
// force and potential of the cubic spline against the closed forms of Price & Monaghan (2007),
// Newtonian beyond the support, every kernel normalised; and two particles through the tree.
#include "GravityBodies.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace shizuku::gravity::testing {
namespace {

// Price & Monaghan (2007), appendix: the M4 spline of support 2h softened, u = r/h.
// Force per unit mass and G: M(<r)/r²; potential φ (negative).
double priceMonaghanForce(double r, double h) {
    const double u = r / h;
    if (u < 1) return (4.0 / 3.0 * u - 1.2 * u * u * u + 0.5 * u * u * u * u) / (h * h);
    if (u < 2) {
        return (8.0 / 3.0 * u - 3 * u * u + 1.2 * u * u * u - u * u * u * u / 6.0 - 1.0 / (15 * u * u)) / (h * h);
    }
    return 1.0 / (r * r);
}
double priceMonaghanPotential(double r, double h) {
    const double u = r / h, u2 = u * u;
    if (u < 1) return (2.0 / 3.0 * u2 - 0.3 * u2 * u2 + 0.1 * u2 * u2 * u - 1.4) / h;
    if (u < 2) return (4.0 / 3.0 * u2 - u2 * u + 0.3 * u2 * u2 - u2 * u2 * u / 30.0 - 1.6 + 1.0 / (15 * u)) / h;
    return -1.0 / r;
}

TEST(SelfGravitySoftening, CubicSplineMatchesTheClosedForm) {
    const SoftenedGravity soft(KernelShape::CubicSpline);
    const double H = 0.8, h = H / 2; // the closed forms use h = H/2
    for (int k = 1; k <= 400; ++k) {
        const double r = 1.2 * H * k / 400.0;
        double g, p;
        soft.evaluate(r * r, H, g, p);
        const double force = g * r; // |a| / (G m) = g r
        EXPECT_NEAR(force, priceMonaghanForce(r, h), 1e-11 * priceMonaghanForce(r, h)) << "r/H = " << r / H;
        EXPECT_NEAR(-p, priceMonaghanPotential(r, h), 1e-11 * std::abs(priceMonaghanPotential(r, h)))
            << "r/H = " << r / H;
    }
    // At r = 0: no force, the finite central potential -7/(5h).
    double g, p;
    soft.evaluate(0, H, g, p);
    EXPECT_NEAR(p, 1.4 / h, 1e-12);
}

TEST(SelfGravitySoftening, EveryKernelIsNewtonianBeyondItsSupportAndContinuousAtIt) {
    for (KernelShape shape : {KernelShape::CubicSpline, KernelShape::QuinticSpline, KernelShape::WendlandC2,
                              KernelShape::WendlandC4}) {
        const SoftenedGravity soft(shape);
        SCOPED_TRACE(Kernel(shape).name());
        EXPECT_NEAR(soft.enclosedAtSupport(), 1.0, 1e-13); // the whole mass within H
        const double H = 1.3;
        for (double r : {H, 1.0001 * H, 1.5 * H, 7.0 * H}) {
            double g, p;
            soft.evaluate(r * r, H, g, p);
            EXPECT_DOUBLE_EQ(g, 1.0 / (r * r * r));
            EXPECT_DOUBLE_EQ(p, 1.0 / r);
        }
        // Just inside the support the smeared values meet the Newtonian ones.
        const double r = H * (1 - 1e-9);
        double g, p;
        soft.evaluate(r * r, H, g, p);
        EXPECT_NEAR(g * r * r * r, 1.0, 1e-8);
        EXPECT_NEAR(p * r, 1.0, 1e-8);
        // The softened force is weaker than Newton's inside, and vanishes at the centre.
        soft.evaluate(0.25 * H * 0.25 * H, H, g, p);
        EXPECT_LT(g, 1.0 / std::pow(0.25 * H, 3));
        EXPECT_GT(g, 0);
    }
}

// Two particles through the tree: the pair takes the mean of the softened interactions at H_1
// and H_2 (Price & Monaghan 2007), forces are equal and opposite, and Newtonian beyond both.
TEST(SelfGravitySoftening, TwoParticlesFeelTheSymmetrisedSoftenedForce) {
    const SoftenedGravity soft(KernelShape::CubicSpline);
    const double G = 2.5, H1 = 0.4, H2 = 1.0;
    for (double r : {0.1, 0.35, 0.7, 0.99, 1.5, 4.0}) {
        Body b;
        b.x = {0.3, 0.3 + r};
        b.y = {-0.2, -0.2};
        b.z = {0.1, 0.1};
        b.m = {2.0, 3.0};
        b.H = {H1, H2};
        const Octree tree = b.tree();
        Field3 f(2);
        treeGravity(tree, soft, 0.5, G, b.targets(), f.ax.data(), f.ay.data(), f.az.data(), f.phi.data());
        // Per unit mass of the other particle; the closed forms use h = H/2.
        const double unit = G * 0.5 * (priceMonaghanForce(r, H1 / 2) + priceMonaghanForce(r, H2 / 2));
        const double potential = G * 0.5 * (priceMonaghanPotential(r, H1 / 2) + priceMonaghanPotential(r, H2 / 2));
        EXPECT_NEAR(f.ax[0], 3.0 * unit, 1e-10 * unit) << "r = " << r;
        EXPECT_NEAR(f.ax[1], -2.0 * unit, 1e-10 * unit) << "r = " << r;
        EXPECT_NEAR(2.0 * f.ax[0] + 3.0 * f.ax[1], 0.0, 1e-14 * unit);
        EXPECT_EQ(f.ay[0], 0.0);
        EXPECT_NEAR(f.phi[0], 3.0 * potential, 1e-10 * std::abs(potential));
        EXPECT_NEAR(f.phi[1], 2.0 * potential, 1e-10 * std::abs(potential));
        if (r >= std::max(H1, H2)) {
            EXPECT_NEAR(f.ax[0], G * 3.0 / (r * r), 1e-14 * G * 3.0 / (r * r));
        } else {
            EXPECT_LT(f.ax[0], G * 3.0 / (r * r)); // softened: weaker than Newton's
        }
    }
}

} // namespace
} // namespace shizuku::gravity::testing
