// PointInterpolation (libraries/simulation/functions): the Shepard-normalised SPH interpolation
// at points between particles, over the neighbour search's cell grid.
#include "core/FieldNames.hpp"
#include "neighbours/NeighbourSearch.hpp"
#include "simulation/functions/PointInterpolation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace shizuku {
namespace {

constexpr double dx = 0.1;
constexpr double eta = 1.5; // the free-surface tutorials' choice

// A uniform lattice of n^D particles with spacing dx (nodes at (i + 1/2) dx), density 1000,
// h = eta dx, a linear field f = 3 + 2x - y + 0.5z; material 1 for x > split (else 0).
struct Lattice {
    Particles p;
    NeighbourSearch search;
    Kernel kernel{KernelShape::WendlandC2};
    double length;
    Lattice(int dim, int n, double split = 1e300) : p(dim), length(n * dx) {
        p.addScalar(field::mass);
        p.addScalar(field::density);
        p.addScalar(field::smoothingLength);
        p.addScalar("f");
        std::size_t count = 1;
        for (int k = 0; k < dim; ++k) count *= n;
        p.resize(count);
        for (std::size_t i = 0; i < count; ++i) {
            std::size_t rest = i;
            double x[3] = {0, 0, 0};
            for (int k = 0; k < dim; ++k) {
                x[k] = (rest % n + 0.5) * dx;
                rest /= n;
                p.component(field::position, k)[i] = x[k];
            }
            p.ids()[i] = static_cast<std::int64_t>(i);
            p.materials()[i] = x[0] > split ? 1 : 0;
            p.scalar(field::density)[i] = 1000;
            p.scalar(field::mass)[i] = 1000 * std::pow(dx, dim);
            p.scalar(field::smoothingLength)[i] = eta * dx;
            p.scalar("f")[i] = 3 + 2 * x[0] - x[1] + 0.5 * x[2];
        }
        Domain d;
        d.dim = dim;
        for (int k = 0; k < dim; ++k) d.min[k] = 0, d.max[k] = length;
        search.prepare(p, d, 1.1 * kernel.supportRatio(dim) * eta * dx);
    }
    double exact(const std::array<double, 3>& x) const { return 3 + 2 * x[0] - x[1] + 0.5 * x[2]; }
    double at(const std::array<double, 3>& x, std::vector<char> included = {1, 1}) const {
        PointInterpolation interpolation(p, search, kernel, std::move(included));
        double out = 0;
        interpolation.at(x, {p.scalar("f")}, &out);
        return out;
    }
};

// Where the lattice is symmetric about the point (a node, a cell centre, a mid-edge), the
// kernel-weighted centre is the point itself: the linear field is exact to round-off.
TEST(PointInterpolation, LinearFieldIsExactAtSymmetricPointsOfALattice) {
    for (int dim : {2, 3}) {
        Lattice l(dim, dim == 2 ? 20 : 12);
        const double c = 0.5 * l.length; // a lattice cell corner (between nodes)
        for (std::array<double, 3> x : {std::array<double, 3>{c, c, 0}, {c + 0.5 * dx, c + 0.5 * dx, 0},
                                        {c + 0.5 * dx, c, 0}, {c, c - dx, 0}}) {
            if (dim == 3) x[2] = c + (x[0] > c ? 0.5 * dx : 0.0);
            EXPECT_NEAR(l.at(x), l.exact(x), 1e-12) << dim << "D at " << x[0] << ", " << x[1] << ", " << x[2];
        }
    }
}

// Elsewhere inside the lattice the error is b·(x̄ - x), which the lattice sums keep small. The
// bound tested: 5e-3 dx |b| (|b| = |grad f|); largest seen over these 200 points at eta = 1.5:
// 2.2e-3 dx |b| in 2D, 1.2e-3 dx |b| in 3D.
TEST(PointInterpolation, LinearFieldInsideALatticeIsWithinFiveThousandthsOfASpacing) {
    std::mt19937_64 rng(7);
    for (int dim : {2, 3}) {
        Lattice l(dim, dim == 2 ? 20 : 12);
        const double gradient = dim == 2 ? std::sqrt(5.0) : std::sqrt(5.25);
        std::uniform_real_distribution<double> u(0.4 * l.length, 0.6 * l.length);
        double worst = 0;
        for (int s = 0; s < 200; ++s) {
            std::array<double, 3> x{u(rng), u(rng), dim == 3 ? u(rng) : 0.0};
            worst = std::max(worst, std::abs(l.at(x) - l.exact(x)));
        }
        EXPECT_LT(worst, 5e-3 * dx * gradient) << dim << "D";
        std::printf("%dD lattice, eta %.1f: largest linear-field error %.3g dx |grad f|\n", dim, eta,
                    worst / (dx * gradient));
    }
}

// At the edge of the included particles (a free surface; a wall with the wall left out) the sum
// is one-sided: a constant stays exact, the kernel sum falls to about 1/2, and a linear field
// reads its value at the kernel-weighted centre, inside the particles.
TEST(PointInterpolation, AtTheEdgeOfTheParticlesConstantsStayExactAndLinearFieldsAreOneSided) {
    Lattice l(2, 20, 1.0); // material 1 for x > 1: left out below
    PointInterpolation fluid(l.p, l.search, l.kernel, {1, 0});
    const std::array<double, 3> edge{1.0, 1.0, 0};
    std::vector<double> ones(l.p.total(), 1.0);
    double one = 0;
    const double sum = fluid.at(edge, {ones.data()}, &one);
    EXPECT_NEAR(one, 1.0, 1e-14);
    EXPECT_NEAR(sum, 0.5, 0.02);
    const double inside = l.at(edge, {1, 0});
    EXPECT_GT(l.exact(edge) - inside, 0.1 * dx * 2) << "the one-sided value lies inside (f grows with x)";
    EXPECT_NEAR(l.at(edge, {1, 1}), l.exact(edge), 1e-12) << "with both materials the point is symmetric again";
}

TEST(PointInterpolation, NoParticleInReachGivesNaNAndAZeroSum) {
    Lattice l(2, 10);
    PointInterpolation all(l.p, l.search, l.kernel, {1, 1});
    double out = 0;
    EXPECT_EQ(all.at({3.0, 3.0, 0}, {l.p.scalar("f")}, &out), 0.0);
    EXPECT_TRUE(std::isnan(out));
    PointInterpolation none(l.p, l.search, l.kernel, {0, 0});
    EXPECT_EQ(none.at({0.5, 0.5, 0}, {l.p.scalar("f")}, &out), 0.0);
    EXPECT_TRUE(std::isnan(out));
    // Inside a uniform lattice the kernel sum is the partition of unity.
    EXPECT_NEAR(all.at({0.5, 0.5, 0}), 1.0, 0.01);
}

} // namespace
} // namespace shizuku
