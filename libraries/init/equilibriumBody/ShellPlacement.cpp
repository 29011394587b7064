#include "init/equilibriumBody/ShellPlacement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

namespace shizuku::hydrostatic {

namespace {

constexpr double pi = 3.14159265358979323846;

// A uniform double in [0, 1) from the engine's bits (std::uniform_real_distribution is not the
// same on every standard library; this is).
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// A uniformly random rotation (Shoemake's unit quaternion from three uniforms), as a matrix.
std::array<std::array<double, 3>, 3> randomRotation(std::mt19937_64& rng) {
    const double u1 = uniform(rng), u2 = 2 * pi * uniform(rng), u3 = 2 * pi * uniform(rng);
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    const double w = a * std::sin(u2), x = a * std::cos(u2), y = b * std::sin(u3), z = b * std::cos(u3);
    return {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
             {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
             {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
}

// n points spread evenly over the unit sphere: the golden-angle spiral, equal areas in z.
void addShell(ShellPlan& plan, long n, double radius, double mass, int layer, std::mt19937_64& rng) {
    if (n == 1 && radius == 0) {
        plan.particles.push_back({{0, 0, 0}, 0, mass, layer});
        return;
    }
    const auto R = randomRotation(rng);
    const double golden = pi * (3 - std::sqrt(5.0));
    for (long i = 0; i < n; ++i) {
        const double z = 1 - (2.0 * i + 1) / n, rho = std::sqrt(std::max(0.0, 1 - z * z)), phi = golden * i;
        const std::array<double, 3> d{rho * std::cos(phi), rho * std::sin(phi), z};
        std::array<double, 3> x{};
        for (int a = 0; a < 3; ++a) x[a] = radius * (R[a][0] * d[0] + R[a][1] * d[1] + R[a][2] * d[2]);
        plan.particles.push_back({x, radius, mass, layer});
    }
}

// A shell starting at rA is one local spacing (m / rho)^(1/3) thick for particles of mass m, the
// density taken half a spacing out (iterated once).
double shellThickness(const Profile& profile, double m, double rA, double rOut) {
    const double s = std::cbrt(m / profile.densityAt(rA));
    return std::cbrt(m / profile.densityAt(std::min(rA + 0.5 * s, rOut)));
}

} // namespace

ShellPlan placeOnShells(const Profile& profile, double particleMass) {
    ShellPlan plan;
    std::mt19937_64 rng(20121); // fixed: sphInit builds the same body every time
    for (std::size_t l = 0; l < profile.layers.size(); ++l) {
        const int li = static_cast<int>(l);
        const double mIn = profile.layers[l].m.front(), mOut = profile.layers[l].m.back();
        const long n = std::lround((mOut - mIn) / particleMass);
        plan.perLayer.push_back(n);
        if (n == 0) continue;
        const double m = (mOut - mIn) / n; // this layer's particle mass: its mass is exact
        const double rOut = profile.layerOuterRadius(li);
        long left = n;
        double mA = mIn, rA = profile.layerInnerRadius(li);
        if (l == 0) { // the centre: one particle, then shells around it
            addShell(plan, 1, 0, m, li, rng);
            --left;
            mA += m;
            rA = profile.radiusOfMass(mA);
            ++plan.shells;
        }
        while (left > 0) {
            const double s = shellThickness(profile, m, rA, rOut);
            long k = left;
            if (rA + s < rOut) k = std::clamp(std::lround((profile.massAt(rA + s) - mA) / m), 1L, left);
            if (left - k < k / 2) k = left; // no thin shell of stragglers at the layer's edge
            const double mB = mA + k * m;
            addShell(plan, k, profile.radiusOfMass(mA + 0.5 * k * m), m, li, rng);
            left -= k;
            mA = mB;
            rA = left > 0 ? profile.radiusOfMass(mB) : rOut;
            ++plan.shells;
        }
    }
    return plan;
}

ShellPlan placeOnGradedShells(const Profile& profile, const std::function<double(double)>& particleMassAt) {
    ShellPlan plan;
    std::mt19937_64 rng(20121); // the same seed as placeOnShells: sphInit builds the same body every time
    const double mIn = profile.layers.front().m.front(), mOut = profile.layers.front().m.back();
    const double rOut = profile.layerOuterRadius(0);
    const double m0 = particleMassAt(mIn);
    addShell(plan, 1, 0, m0, 0, rng);
    long count = 1;
    double mA = mIn + m0, rA = profile.radiusOfMass(mA);
    ++plan.shells;
    double previous = m0;
    while (mA < mOut) {
        // At most a factor 2 between neighbouring shells' particles: a steeper target is followed
        // over more shells (SPH's sums tolerate neighbours of unequal mass, not of very unequal).
        const double m = std::clamp(particleMassAt(mA), 0.5 * previous, 2.0 * previous);
        const double s = shellThickness(profile, m, rA, rOut);
        double mB = rA + s < rOut ? profile.massAt(rA + s) : mOut;
        if (mOut - mB < 0.5 * (mB - mA)) mB = mOut; // no thin shell of stragglers at the surface
        const long k = std::max(1L, std::lround((mB - mA) / m));
        previous = (mB - mA) / static_cast<double>(k);
        addShell(plan, k, profile.radiusOfMass(0.5 * (mA + mB)), previous, 0, rng);
        count += k;
        mA = mB;
        rA = mB < mOut ? profile.radiusOfMass(mB) : rOut;
        ++plan.shells;
    }
    plan.perLayer.push_back(count);
    return plan;
}

} // namespace shizuku::hydrostatic
