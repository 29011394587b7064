// powerLawSphere: the stretched lattice's mass profile against the power law M (r/R)^(3-a), the
// fields every particle carries (rho of the power law at its radius, the given u, P from the EOS),
// the uniform sphere at a = 0, and the shape's input errors.
#include "InitTestSupport.hpp"
#include "core/Error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <utility>
#include <vector>

using namespace shizuku;
using namespace shizuku::test;

namespace {

const double pi = 3.14159265358979323846;

// Evrard's cloud, off the origin: M = 2, R = 1.5, rho ~ 1/r.
const std::string cloud = R"(regions:
  - name: cloud
    shape:
      type: powerLawSphere
      centre: [1, -2, 0.5]
      radius: 1.5
      mass: 2
      exponent: 1
      particles: 6000
      material: gas
      InternalEnergy: 0.05
)";

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
}

std::vector<double> radii(const Particles& p, std::array<double, 3> c) {
    std::vector<double> r;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto x = pos(p, i);
        r.push_back(std::sqrt((x[0] - c[0]) * (x[0] - c[0]) + (x[1] - c[1]) * (x[1] - c[1]) + (x[2] - c[2]) * (x[2] - c[2])));
    }
    return r;
}

// The particles grouped into runs of equal radius (to 1e-9 relative), from the centre outwards:
// the shells of placement: shells, the first the particle at the centre.
std::vector<std::vector<std::size_t>> shellsByRadius(const std::vector<double>& r) {
    std::vector<std::size_t> order(r.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return r[a] < r[b]; });
    std::vector<std::vector<std::size_t>> shells;
    for (std::size_t i : order) {
        if (shells.empty() || r[i] > r[shells.back().front()] * (1 + 1e-9)) shells.emplace_back();
        shells.back().push_back(i);
    }
    return shells;
}

// The largest |fraction of the particles inside s R - s^2| over s = 0.1 ... 0.9: the equal-mass
// sphere's departure from the Evrard profile M(<r) = M (r/R)^2, in units of M.
double worstMassFractionError(std::vector<double> r, double R) {
    std::sort(r.begin(), r.end());
    double worst = 0;
    for (double s : {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9}) {
        const double inside = static_cast<double>(std::lower_bound(r.begin(), r.end(), s * R) - r.begin()) / r.size();
        worst = std::max(worst, std::abs(inside - s * s));
    }
    return worst;
}

void expectError(const std::string& yaml, int dim, const std::string& key, const std::string& text) {
    expectInputError(yaml, dim, key, text);
}

} // namespace

// Equal masses adding up to M; the fraction of the mass inside r follows (r/R)^2 to the
// lattice's discreteness (measured at most 1.5 % of M at 6000 particles; 2.5 % asserted); every
// particle's density is the power law's at its radius and P = (gamma - 1) rho u.
TEST(PowerLawSphere, EvrardCloudFollowsTheOneOverRProfile) {
    std::vector<RegionSummary> summary;
    Particles p = generate(cloud, 3, &summary);
    const std::size_t n = p.size();
    ASSERT_GT(n, 5500u);
    ASSERT_LT(n, 6500u);
    EXPECT_EQ(summary.at(0).particles, n);
    const auto& m = p.scalar(field::mass);
    const auto& rho = p.scalar(field::density);
    const auto& P = p.scalar(field::pressure);
    const auto& u = p.scalar(field::internalEnergy);
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) {
        EXPECT_DOUBLE_EQ(m[i], m[0]);
        total += m[i];
    }
    EXPECT_NEAR(total, 2.0, 1e-12);
    std::vector<double> r = radii(p, {1, -2, 0.5});
    for (std::size_t i = 0; i < n; ++i) {
        ASSERT_GT(r[i], 0);
        ASSERT_LT(r[i], 1.5);
        EXPECT_NEAR(rho[i], 2.0 / (2 * pi * 1.5 * 1.5 * r[i]), 1e-12 * rho[i]);
        EXPECT_DOUBLE_EQ(u[i], 0.05);
        EXPECT_NEAR(P[i], 0.4 * rho[i] * 0.05, 1e-14 * P[i]);
    }
    const double worst = worstMassFractionError(r, 1.5);
    EXPECT_LT(worst, 0.025);
    RecordProperty("worstMassFractionError", std::to_string(worst));
}

// Pairs of particles on one ray from the centre (their directions agree to 1e-9): the lattice's
// rows through the centre, which the radial stretch keeps.
std::size_t collinearPairs(const Particles& p, std::array<double, 3> c) {
    const std::vector<double> r = radii(p, c);
    std::vector<std::array<double, 3>> n;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto x = pos(p, i);
        n.push_back({(x[0] - c[0]) / r[i], (x[1] - c[1]) / r[i], (x[2] - c[2]) / r[i]});
    }
    std::sort(n.begin(), n.end());
    std::size_t pairs = 0;
    for (std::size_t i = 1; i < n.size(); ++i) {
        if (std::abs(n[i][0] - n[i - 1][0]) < 1e-9 && std::abs(n[i][1] - n[i - 1][1]) < 1e-9 &&
            std::abs(n[i][2] - n[i - 1][2]) < 1e-9)
            ++pairs;
    }
    return pairs;
}

// jitter moves the lattice points at random before the stretch: the rows through the centre are
// gone (the plain lattice has many pairs on one ray, the jittered one none), the count and the
// equal masses stay, every particle is inside the sphere with the power law's density at its
// radius, the mass profile still follows (r/R)^2 within the lattice's bound, and the same seed
// gives the same particles bit for bit while another seed gives others.
TEST(PowerLawSphere, JitterBreaksTheLatticeRowsAndKeepsTheProfile) {
    const std::string jittered = replaced(cloud, "      particles: 6000\n", "      particles: 6000\n      jitter: 0.3\n");
    Particles plain = generate(cloud, 3);
    Particles p = generate(jittered, 3);
    ASSERT_EQ(p.size(), plain.size());
    EXPECT_GT(collinearPairs(plain, {1, -2, 0.5}), 20u); // 38 at these 6008 points
    EXPECT_EQ(collinearPairs(p, {1, -2, 0.5}), 0u);
    const auto& m = p.scalar(field::mass);
    const auto& rho = p.scalar(field::density);
    std::vector<double> r = radii(p, {1, -2, 0.5});
    double moved = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_DOUBLE_EQ(m[i], plain.scalar(field::mass)[i]);
        ASSERT_GT(r[i], 0);
        ASSERT_LT(r[i], 1.5);
        EXPECT_NEAR(rho[i], 2.0 / (2 * pi * 1.5 * 1.5 * r[i]), 1e-12 * rho[i]);
        const auto a = pos(p, i), b = pos(plain, i);
        moved = std::max(moved, std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]));
    }
    EXPECT_GT(moved, 0);
    const double worst = worstMassFractionError(r, 1.5);
    EXPECT_LT(worst, 0.025);
    RecordProperty("worstMassFractionError", std::to_string(worst));
    Particles again = generate(jittered, 3);
    Particles other = generate(replaced(jittered, "jitter: 0.3\n", "jitter: 0.3\n      seed: 2\n"), 3);
    bool same = true, differs = false;
    for (std::size_t i = 0; i < p.size(); ++i) {
        same = same && pos(again, i) == pos(p, i);
        differs = differs || pos(other, i) != pos(p, i);
    }
    EXPECT_TRUE(same);
    EXPECT_TRUE(differs);
}

// placement: shells puts the particles on concentric shells one local spacing thick (the shell
// placement of equilibriumBody): exactly the requested count, one particle at the centre, the
// enclosed mass at every shell (the shells inside and half its own) that of the power law to
// round-off, the power law's density at every other particle, no two particles on one ray, and
// spacings as wide across the radius as along it (the stretched lattice's are 1.5 times wider
// along it).
TEST(PowerLawSphere, ShellPlacementMatchesTheMassAtEveryShellWithoutRays) {
    const std::array<double, 3> c{1, -2, 0.5};
    Particles p = generate(replaced(cloud, "      particles: 6000\n", "      particles: 6000\n      placement: shells\n"), 3);
    ASSERT_EQ(p.size(), 6000u);
    const auto& m = p.scalar(field::mass);
    const auto& rho = p.scalar(field::density);
    std::vector<double> r = radii(p, c);
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(m[i], 2.0 / 6000, 1e-15);
    const auto shells = shellsByRadius(r);
    ASSERT_GT(shells.size(), 1u);
    const std::size_t centre = shells[0][0];
    ASSERT_LT(r[centre], 1e-12);                // the centre particle
    ASSERT_EQ(shells[0].size(), 1u);            // and only one there
    ASSERT_GT(r[shells[1][0]], 0.01);
    EXPECT_GT(rho[centre], rho[shells[1][0]]);
    EXPECT_EQ(collinearPairs(p, c), 0u);
    // The shells around the centre.
    std::vector<double> shellRadius;
    std::vector<std::size_t> shellCount;
    for (std::size_t s = 1; s < shells.size(); ++s) {
        for (std::size_t i : shells[s]) EXPECT_NEAR(rho[i], 2.0 / (2 * pi * 1.5 * 1.5 * r[i]), 1e-12 * rho[i]);
        shellRadius.push_back(r[shells[s][0]]);
        shellCount.push_back(shells[s].size());
    }
    ASSERT_GT(shellRadius.size(), 10u);
    double inside = 1; // particles, the centre's included
    double worstRatio = 1;
    for (std::size_t s = 0; s < shellRadius.size(); ++s) {
        const double n = static_cast<double>(shellCount[s]);
        const double enclosed = (inside + 0.5 * n) * 2.0 / 6000;
        EXPECT_NEAR(enclosed, 2.0 * (shellRadius[s] / 1.5) * (shellRadius[s] / 1.5), 1e-9) << "shell " << s;
        inside += n;
        if (s == 0 || s + 1 == shellRadius.size()) continue;
        // Along the radius: half the distance to the next shell plus half to the one before;
        // across it: the square root of the area each particle has on its sphere.
        const double along = 0.5 * (shellRadius[s + 1] - shellRadius[s - 1]);
        const double across = std::sqrt(4 * pi * shellRadius[s] * shellRadius[s] / n);
        worstRatio = std::max(worstRatio, std::max(along / across, across / along));
    }
    EXPECT_LT(worstRatio, 1.25);
    RecordProperty("worstSpacingRatio", std::to_string(worstRatio));
}

// envelopeMass: 0.25 with envelopeRefinement: 8: the inner half of the mass in particles of
// M / particles and the outermost shell in particles 8 times lighter (each shell's particles share
// its mass, so to the rounding of its count: 15 % asserted), the masses falling outwards between
// them by at most a factor 2 from one shell to the next (to the rounding: 2.02), the enclosed mass
// at every shell that of the power law to round-off, and no two particles on one ray.
TEST(PowerLawSphere, LighterEnvelopeKeepsTheMassAtEveryShell) {
    const std::array<double, 3> c{1, -2, 0.5};
    Particles p = generate(replaced(cloud, "      particles: 6000\n",
                                    "      particles: 6000\n      placement: shells\n      envelopeMass: 0.25\n"
                                    "      envelopeRefinement: 8\n"),
                           3);
    const auto& m = p.scalar(field::mass);
    std::vector<double> r = radii(p, c);
    const auto shells = shellsByRadius(r);
    ASSERT_GT(shells.size(), 1u);
    ASSERT_LT(r[shells[0][0]], 1e-12);
    EXPECT_EQ(collinearPairs(p, c), 0u);
    const double m0 = 2.0 / 6000;
    double enclosedBefore = 0, previousMass = m[shells[0][0]];
    for (std::size_t i : shells[0]) enclosedBefore += m[i];
    double worstStep = 1;
    for (std::size_t s = 1; s < shells.size(); ++s) {
        const double rs = r[shells[s][0]], ms = m[shells[s][0]];
        double shellMass = 0;
        for (std::size_t i : shells[s]) {
            EXPECT_NEAR(m[i], ms, 1e-15) << "one mass per shell";
            shellMass += m[i];
        }
        const double enclosed = enclosedBefore + 0.5 * shellMass;
        EXPECT_NEAR(enclosed, 2.0 * (rs / 1.5) * (rs / 1.5), 1e-9) << "shell " << s - 1;
        const double q = enclosedBefore / 2.0; // the enclosed mass fraction at the shell's inner edge
        if (q < 0.5) {
            EXPECT_NEAR(ms, m0, 0.15 * m0) << "shell " << s - 1;
        } else {
            EXPECT_LE(ms, previousMass * 1.01) << "shell " << s - 1 << ": the masses fall outwards";
        }
        worstStep = std::max(worstStep, previousMass / ms);
        previousMass = ms;
        enclosedBefore += shellMass;
    }
    EXPECT_NEAR(enclosedBefore, 2.0, 1e-12);
    EXPECT_LT(worstStep, 2.02);
    EXPECT_GT(worstStep, 1.5); // the fall is there
    EXPECT_NEAR(m[shells.back().back()], m0 / 8, 0.15 * m0 / 8);
    RecordProperty("particles", std::to_string(p.size()));
    RecordProperty("worstMassStep", std::to_string(worstStep));
}

// a = 0 is the lattice sphere itself: uniform density 3M / (4 pi R^3), no stretch.
TEST(PowerLawSphere, ExponentZeroIsTheUniformSphere) {
    Particles p = generate(replaced(cloud, "exponent: 1", "exponent: 0"), 3);
    const double rho0 = 3 * 2.0 / (4 * pi * 1.5 * 1.5 * 1.5);
    const auto& rho = p.scalar(field::density);
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_NEAR(rho[i], rho0, 1e-12 * rho0);
    std::vector<double> r = radii(p, {1, -2, 0.5});
    std::sort(r.begin(), r.end());
    const double half = static_cast<double>(std::lower_bound(r.begin(), r.end(), 1.5 * std::cbrt(0.5)) - r.begin());
    EXPECT_NEAR(half / p.size(), 0.5, 0.01);
}

TEST(PowerLawSphere, RefusesBadInput) {
    expectError(cloud, 2, "regions[0].shape.type", "3D body");
    expectError(replaced(cloud, "exponent: 1", "exponent: 3"), 3, "regions[0].shape.exponent", "");
    expectError(replaced(cloud, "      InternalEnergy: 0.05\n", ""), 3, "regions[0].shape.material", "give InternalEnergy");
    expectError(replaced(cloud, "material: gas", "material: gaz"), 3, "regions[0].shape.material", "gas");
    expectError(replaced(cloud, "    shape:", "    material: gas\n    shape:"), 3, "regions[0].material",
                "remove 'material'");
    expectError(replaced(cloud, "      particles: 6000\n", ""), 3, "regions[0].shape.particles", "");
    expectError(replaced(cloud, "      particles: 6000\n", "      particles: 6000\n      jitter: 1\n"), 3,
                "regions[0].shape.jitter", "");
    expectError(replaced(cloud, "      particles: 6000\n", "      particles: 6000\n      placement: grid\n"), 3,
                "regions[0].shape.placement", "shells");
    expectError(replaced(cloud, "      particles: 6000\n", "      particles: 6000\n      placement: shells\n      jitter: 0.2\n"),
                3, "regions[0].shape.jitter", "placement is shells");
    expectError(replaced(cloud, "      particles: 6000\n", "      particles: 6000\n      seed: 3\n"), 3,
                "regions[0].shape.seed", "give jitter > 0");
    expectError(replaced(cloud, "      particles: 6000\n", "      particles: 6000\n      envelopeMass: 0.2\n"), 3,
                "regions[0].shape.envelopeMass", "go together");
    expectError(replaced(cloud, "      particles: 6000\n",
                         "      particles: 6000\n      envelopeMass: 0.2\n      envelopeRefinement: 4\n"),
                3, "regions[0].shape.envelopeMass", "placement: shells");
    expectError(replaced(cloud, "      particles: 6000\n",
                         "      particles: 6000\n      placement: shells\n      envelopeMass: 0.2\n"
                         "      envelopeRefinement: 1\n"),
                3, "regions[0].shape.envelopeMass", "changes no particle");
    expectError(replaced(cloud, "      particles: 6000\n",
                         "      particles: 6000\n      placement: shells\n      envelopeMass: 0.6\n"
                         "      envelopeRefinement: 4\n"),
                3, "regions[0].shape.envelopeMass", "");
}
