// The selfGravity effect through the effect registry: what it refuses (a periodic domain, a
// dimension other than 3, θ out of range), the forces it adds (only to the active particles under
// individual time steps) and its potential energy ½ Σ m φ against the direct sum.
#include "GravityBodies.hpp"

#include "core/Error.hpp"
#include "core/FieldNames.hpp"
#include "physics/Effect.hpp"

#include <gtest/gtest.h>

#include <string>

namespace shizuku::gravity::testing {
namespace {

std::unique_ptr<Effect> makeEffect(const std::string& entry, int dim = 3) {
    return effectRegistry().create(Dictionary::fromString(entry, "constant/physics"), dim);
}

std::string inputErrorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(SelfGravityEffect, RefusesAPeriodicDomainNamingIt) {
    auto effect = makeEffect("type: selfGravity\nG: 2\n");
    Domain domain;
    domain.dim = 3;
    EXPECT_EQ(effect->domainCaveat(domain), ""); // isolated: nothing to say
    domain.periodic = {false, true, true};
    const std::string message = inputErrorOf([&] { effect->domainCaveat(domain); });
    EXPECT_NE(message.find("constant/physics:1"), std::string::npos) << message;
    EXPECT_NE(message.find("system/sphSchemes 'domain.periodic' makes y, z periodic"), std::string::npos) << message;
    EXPECT_NE(message.find("no periodic images"), std::string::npos) << message;
}

TEST(SelfGravityEffect, RefusesOtherDimensionsAndThetaOutOfRange) {
    const std::string dim2 = inputErrorOf([] { makeEffect("type: selfGravity\n", 2); });
    EXPECT_NE(dim2.find("selfGravity is 3D only (the case is 2D)"), std::string::npos) << dim2;
    const std::string theta = inputErrorOf([] { makeEffect("type: selfGravity\ntheta: 2\n"); });
    EXPECT_NE(theta.find("constant/physics:2"), std::string::npos) << theta;
    EXPECT_NE(theta.find("theta"), std::string::npos) << theta;
    const std::string negativeG = inputErrorOf([] { makeEffect("type: selfGravity\nG: -1\n"); });
    EXPECT_NE(negativeG.find("'G'"), std::string::npos) << negativeG;
}

// A body as the effect sees it: particles with Position, Mass, SmoothingLength and Acceleration.
Particles particlesOf(const Body& b, double supportRatio) {
    Particles p(3);
    p.addScalar(field::mass);
    p.addScalar(field::smoothingLength);
    p.addVector(field::acceleration);
    p.resize(b.size());
    for (std::size_t i = 0; i < b.size(); ++i) {
        p.component(field::position, 0)[i] = b.x[i];
        p.component(field::position, 1)[i] = b.y[i];
        p.component(field::position, 2)[i] = b.z[i];
        p.scalar(field::mass)[i] = b.m[i];
        p.scalar(field::smoothingLength)[i] = b.H[i] / supportRatio;
    }
    return p;
}

TEST(SelfGravityEffect, AddsTreeForcesToTheActiveParticlesAndReportsTheirPotentialEnergy) {
    const Body b = plummerSphere(1500);
    const Kernel kernel(KernelShape::CubicSpline);
    const double G = 3.0;
    Particles p = particlesOf(b, kernel.supportRatio(3));
    NeighbourList pairs;
    Materials materials;
    StepContext ctx{p, pairs, kernel, materials};
    std::vector<std::uint32_t> active;
    for (std::uint32_t i = 0; i < b.size(); i += 3) active.push_back(i);
    ctx.active = &active;
    // Every particle starts with an acceleration of 1 along x: the effect adds to it.
    for (std::size_t i = 0; i < b.size(); ++i) p.component(field::acceleration, 0)[i] = 1.0;
    auto effect = makeEffect("type: selfGravity\nG: 3\ntheta: 0.3\n");
    EXPECT_EQ(effect->individualTimeStepsLimitation(), "");
    effect->addRates(ctx);

    const SoftenedGravity soft(KernelShape::CubicSpline);
    const Octree tree = b.tree();
    const Field3 ref = directField(b, tree, soft);
    for (std::size_t i = 0; i < b.size(); ++i) {
        const double ax = p.component(field::acceleration, 0)[i], az = p.component(field::acceleration, 2)[i];
        if (i % 3 == 0) {
            EXPECT_NEAR(ax, 1.0 + G * ref.ax[i], 1e-2 * G * ref.magnitude(i)) << i;
            EXPECT_NEAR(az, G * ref.az[i], 1e-2 * G * ref.magnitude(i)) << i;
        } else {
            ASSERT_EQ(ax, 1.0) << "inactive particle " << i << " was changed";
            ASSERT_EQ(az, 0.0) << "inactive particle " << i << " was changed";
        }
    }
    double direct = 0;
    for (std::size_t i = 0; i < b.size(); ++i) direct += 0.5 * G * b.m[i] * ref.phi[i];
    EXPECT_NEAR(effect->potentialEnergy(p) / direct, 1.0, 1e-4);
    EXPECT_LT(direct, 0);
}

} // namespace
} // namespace shizuku::gravity::testing
