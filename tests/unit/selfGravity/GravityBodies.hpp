#pragma once
// Test bodies for the selfGravity tree (tests and benchmarks): a uniform sphere and a Plummer
// sphere of N equal-mass particles (total mass 1), each particle with a kernel support H that
// holds about `neighbours` particles at the body's local density, and helpers to run the tree
// and the direct sum on them.
#include "physics/selfGravity/Octree.hpp"
#include "physics/selfGravity/Softening.hpp"
#include "physics/selfGravity/TreeWalk.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace shizuku::gravity::testing {

struct Body {
    std::vector<double> x, y, z, m, H;
    std::size_t size() const { return x.size(); }
    GravityTargets targets() const { return {x.data(), y.data(), z.data(), H.data(), x.size()}; }
    Octree tree() const {
        Octree t;
        t.build(x.data(), y.data(), z.data(), m.data(), H.data(), x.size());
        return t;
    }
};

// A random direction times r, appended to the body with mass m and support H.
inline void place(Body& b, std::mt19937_64& rng, double r, double m, double H) {
    std::normal_distribution<double> g(0, 1);
    std::array<double, 3> d{g(rng), g(rng), g(rng)};
    const double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    b.x.push_back(r * d[0] / l);
    b.y.push_back(r * d[1] / l);
    b.z.push_back(r * d[2] / l);
    b.m.push_back(m);
    b.H.push_back(H);
}

// The support whose sphere holds `neighbours` particles of mass m at density rho.
inline double supportFor(double neighbours, double m, double rho) {
    return std::cbrt(neighbours * m / (4.0 / 3.0 * M_PI * rho));
}

// Uniform sphere of radius R, mass 1, random positions.
inline Body uniformSphere(std::size_t n, double R = 1, double neighbours = 50, unsigned seed = 1) {
    Body b;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    const double m = 1.0 / n, rho = 1.0 / (4.0 / 3.0 * M_PI * R * R * R);
    for (std::size_t i = 0; i < n; ++i) place(b, rng, R * std::cbrt(u(rng)), m, supportFor(neighbours, m, rho));
    return b;
}

// Plummer sphere of scale radius a and mass 1, truncated at 99 % of its mass (r < 8.6 a); the
// support follows the local density ρ(r) = 3/(4π a³) (1 + r²/a²)^(-5/2).
inline Body plummerSphere(std::size_t n, double a = 1, double neighbours = 50, unsigned seed = 2) {
    Body b;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 0.99);
    const double m = 1.0 / n;
    for (std::size_t i = 0; i < n; ++i) {
        const double X = std::max(u(rng), 1e-12);
        const double r = a / std::sqrt(std::pow(X, -2.0 / 3.0) - 1.0);
        const double rho = 3.0 / (4.0 * M_PI * a * a * a) * std::pow(1 + r * r / (a * a), -2.5);
        place(b, rng, r, m, supportFor(neighbours, m, rho));
    }
    return b;
}

struct Field3 {
    std::vector<double> ax, ay, az, phi;
    explicit Field3(std::size_t n) : ax(n, 0.0), ay(n, 0.0), az(n, 0.0), phi(n, 0.0) {}
    double magnitude(std::size_t i) const { return std::sqrt(ax[i] * ax[i] + ay[i] * ay[i] + az[i] * az[i]); }
};

inline Field3 treeField(const Body& b, const Octree& tree, const SoftenedGravity& soft, double theta) {
    Field3 f(b.size());
    treeGravity(tree, soft, theta, 1.0, b.targets(), f.ax.data(), f.ay.data(), f.az.data(), f.phi.data());
    return f;
}
inline Field3 directField(const Body& b, const Octree& tree, const SoftenedGravity& soft) {
    Field3 f(b.size());
    directGravity(tree, soft, 1.0, b.targets(), f.ax.data(), f.ay.data(), f.az.data(), f.phi.data());
    return f;
}

// |a - a_ref| / |a_ref| per particle, sorted.
inline std::vector<double> relativeErrors(const Field3& a, const Field3& ref) {
    std::vector<double> e(a.ax.size());
    for (std::size_t i = 0; i < e.size(); ++i) {
        const double dx = a.ax[i] - ref.ax[i], dy = a.ay[i] - ref.ay[i], dz = a.az[i] - ref.az[i];
        e[i] = std::sqrt(dx * dx + dy * dy + dz * dz) / ref.magnitude(i);
    }
    std::sort(e.begin(), e.end());
    return e;
}
inline double percentile(const std::vector<double>& sorted, double fraction) {
    return sorted[static_cast<std::size_t>(fraction * (sorted.size() - 1))];
}

} // namespace shizuku::gravity::testing
