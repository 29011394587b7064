// solveSmoothingLength: lattice values, the defining equation on random sets, caps, ds/dh and
// thread independence, each against brute-force sums over all particles (minimum image).
#include "NeighbourTestSupport.hpp"

#include "neighbours/NeighbourSearch.hpp"
#include "neighbours/SmoothingLength.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <random>

namespace shizuku::test {
namespace {

const KernelShape allShapes[] = {KernelShape::CubicSpline, KernelShape::QuinticSpline, KernelShape::WendlandC2,
                                 KernelShape::WendlandC4};

// Σ_j w_j W(r_ij, γh) over all real particles j (self included), minimum image, for particle i.
double bruteSum(const Kernel& kernel, const Domain& d, const std::vector<Vec>& x, const std::vector<double>& w,
                std::size_t i, double h) {
    const double invH = 1.0 / (kernel.supportRatio(d.dim) * h);
    return withKernel(kernel, d.dim, [&]<class K, int D>() {
        double s = 0;
        for (std::size_t j = 0; j < x.size(); ++j) {
            double r = std::sqrt(norm2(minimumImage(d, x[i], x[j])));
            s += w[j] * kernelW<K, D>(r, invH);
        }
        return s;
    });
}

struct Solved {
    Particles p;
    NeighbourSearch search;
    std::vector<double> h, sum, dsumdh;
    SmoothingLengthReport report;
    std::vector<Vec> x;      // real positions in the sorted order
    std::vector<double> w;   // real weights in the sorted order
};

// Prepares with `radius`, solves with weights = Mass (ghosts copied by prepare) from start value h0.
void solve(Solved& s, const Domain& d, const Kernel& kernel, const SmoothingLengthSettings& set, double radius,
           double h0) {
    s.search.prepare(s.p, d, radius);
    const std::size_t total = s.p.total();
    s.h.assign(total, 0.0);
    for (std::size_t i = 0; i < s.p.size(); ++i) s.h[i] = h0;
    s.sum.assign(total, -1.0);
    s.dsumdh.assign(total, -1.0);
    s.report = solveSmoothingLength(s.p, s.search, kernel, s.p.scalar(field::mass), set, s.h.data(), s.sum.data(),
                                    s.dsumdh.data());
    s.x.clear();
    s.w.clear();
    for (std::size_t i = 0; i < s.p.size(); ++i) {
        s.x.push_back(positionOf(s.p, i));
        s.w.push_back(s.p.scalar(field::mass)[i]);
    }
}

// A periodic lattice, `n` points per side, spacing dx, density 1 (masses dx^D).
Particles lattice(int dim, int n, double dx) {
    std::vector<Vec> x;
    for (int c = 0; c < (dim > 2 ? n : 1); ++c) {
        for (int b = 0; b < (dim > 1 ? n : 1); ++b) {
            for (int a = 0; a < n; ++a) x.push_back({(a + 0.5) * dx, (b + 0.5) * dx, (c + 0.5) * dx});
        }
    }
    Particles p = makeParticles(dim, x);
    p.addScalar(field::mass);
    for (std::size_t i = 0; i < p.size(); ++i) p.scalar(field::mass)[i] = std::pow(dx, dim);
    return p;
}

// h/(η·dx) - 1 on an infinite lattice of density 1, from an independent implementation (Python:
// kernel shapes written out again, normalisation and γ by quadrature, root by bisection on the
// lattice sum). Lattice sums alias: they are close to the continuum value, not equal to it; the
// cubic spline and the Wendland kernels are off by more than 1e-3 at some η, the quintic never.
struct LatticeReference {
    KernelShape shape;
    int dim;
    double deviation[3]; // for eta = 1.2, 1.5, 2.0
};
const LatticeReference latticeReference[] = {
    {KernelShape::CubicSpline, 1, {-3.2399616325e-05, -3.3760457348e-03, -8.6565011749e-04}},
    {KernelShape::CubicSpline, 2, {-9.4677950664e-04, -2.9006697885e-04, -4.9019741624e-04}},
    {KernelShape::CubicSpline, 3, {-1.4172202756e-03, 6.4729781890e-04, -2.5031489524e-04}},
    {KernelShape::QuinticSpline, 1, {-8.5362256359e-05, -2.8226780913e-07, -2.0861077483e-04}},
    {KernelShape::QuinticSpline, 2, {1.2920177319e-06, -5.1308678041e-05, -6.4388066382e-05}},
    {KernelShape::QuinticSpline, 3, {-1.1493974160e-05, -6.1860309308e-05, -1.4595588699e-05}},
    {KernelShape::WendlandC2, 1, {-1.8034345212e-02, -2.7251375012e-03, -1.4349731184e-03}},
    {KernelShape::WendlandC2, 2, {-1.2297443168e-02, -3.1161544269e-03, -7.6946704130e-04}},
    {KernelShape::WendlandC2, 3, {-6.9044924488e-03, -1.1787959534e-03, -2.3834617766e-04}},
    {KernelShape::WendlandC4, 1, {-5.2005885945e-03, -8.0664240052e-04, -1.5031750639e-04}},
    {KernelShape::WendlandC4, 2, {-4.2583902443e-03, -7.9104182946e-04, -1.0900934028e-04}},
    {KernelShape::WendlandC4, 3, {-2.5887809168e-03, -3.6849344500e-04, -3.7425447023e-05}},
};

TEST(SmoothingLength, UniformLatticeGivesEtaTimesSpacing) {
    const double dx = 0.1;
    const double etas[3] = {1.2, 1.5, 2.0};
    for (const LatticeReference& ref : latticeReference) {
        Kernel kernel(ref.shape);
        const int dim = ref.dim;
        for (int e = 0; e < 3; ++e) {
            const double eta = etas[e];
            SCOPED_TRACE(kernel.name() + " " + std::to_string(dim) + "D eta " + std::to_string(eta));
            const double gamma = kernel.supportRatio(dim);
            const double radius = 1.3 * gamma * eta * dx;
            const int n = std::max(dim == 3 ? 8 : 16, static_cast<int>(std::ceil(2 * radius / dx)) + 1);
            Domain d = makeDomain(dim, {0, 0, 0}, {n * dx, n * dx, n * dx}, {true, true, true});
            Solved s;
            s.p = lattice(dim, n, dx);
            SmoothingLengthSettings set;
            set.eta = eta;
            solve(s, d, kernel, set, radius, 0.0); // no start value: the solver picks one
            EXPECT_FALSE(s.report.needLargerRadius);
            EXPECT_EQ(s.report.capped, 0u);
            EXPECT_EQ(s.report.unconverged, 0u);
            double worstRef = 0, worstSum = 0, worstEta = 0;
            for (std::size_t i = 0; i < s.p.size(); ++i) {
                const double deviation = s.h[i] / (eta * dx) - 1;
                worstEta = std::max(worstEta, std::abs(deviation));
                worstRef = std::max(worstRef, std::abs(deviation - ref.deviation[e]));
                double b = bruteSum(kernel, d, s.x, s.w, i, s.h[i]);
                worstSum = std::max(worstSum, std::abs(s.sum[i] - b) / b);
            }
            EXPECT_LT(worstEta, 2e-2) << "h is not eta times the spacing";
            if (ref.shape == KernelShape::QuinticSpline) {
                EXPECT_LT(worstEta, 1e-3);
            }
            EXPECT_LT(worstRef, 1e-8) << "h/(eta dx) - 1 differs from the reference " << ref.deviation[e];
            EXPECT_LT(worstSum, 1e-12);
            // Every lattice particle sees the same neighbourhood: the same h to the tolerance.
            for (std::size_t i = 1; i < s.p.size(); ++i) EXPECT_NEAR(s.h[i], s.h[0], 1e-9 * s.h[0]);
        }
    }
}

// Random periodic set with random weights: h satisfies s (h/η)^D = w, the sum is the brute-force one.
TEST(SmoothingLength, RandomSetSatisfiesTheDefiningEquation) {
    for (KernelShape shape : allShapes) {
        Kernel kernel(shape);
        for (int dim : {1, 2, 3}) {
            SCOPED_TRACE(kernel.name() + " " + std::to_string(dim) + "D");
            const std::size_t n = dim == 1 ? 200 : dim == 2 ? 800 : 2000;
            Domain d = makeDomain(dim, {-0.5, 0, 1}, {0.5, 1, 2}, {true, true, true});
            std::mt19937_64 rng(100 + dim);
            Solved s;
            s.p = makeParticles(dim, makeCloud(d, n, Cloud::Uniform, rng));
            s.p.addScalar(field::mass);
            std::uniform_real_distribution<double> u(0.5, 1.5);
            for (std::size_t i = 0; i < n; ++i) s.p.scalar(field::mass)[i] = u(rng) / n;
            SmoothingLengthSettings set;
            const double gamma = kernel.supportRatio(dim);
            const double spacing = std::pow(1.0 / n, 1.0 / dim);
            double radius = 1.5 * gamma * set.eta * spacing;
            for (int attempt = 0;; ++attempt) {
                ASSERT_LT(attempt, 10);
                solve(s, d, kernel, set, radius, set.eta * spacing);
                if (!s.report.needLargerRadius) break;
                radius *= 1.3;
            }
            ASSERT_LE(2 * radius, 1.0) << "box too small for the test";
            EXPECT_EQ(s.report.capped, 0u);
            EXPECT_EQ(s.report.unconverged, 0u);
            EXPECT_GT(s.report.maxIterations, 0);
            double worstEq = 0, worstSum = 0;
            for (std::size_t i = 0; i < n; ++i) {
                double lhs = s.sum[i] * std::pow(s.h[i] / set.eta, dim);
                worstEq = std::max(worstEq, std::abs(lhs - s.w[i]) / s.w[i]);
                double b = bruteSum(kernel, d, s.x, s.w, i, s.h[i]);
                worstSum = std::max(worstSum, std::abs(s.sum[i] - b) / b);
                EXPECT_LT(gamma * s.h[i], radius * (1 + 1e-12));
            }
            EXPECT_LT(worstEq, 1e-9);
            EXPECT_LT(worstSum, 1e-12);
            // The ghost slots are not written (h of ghosts is the caller's business).
            for (std::size_t g = n; g < s.p.total(); ++g) EXPECT_EQ(s.sum[g], -1.0);
        }
    }
}

// ds/dh at fixed positions against a central difference of the brute-force sum.
TEST(SmoothingLength, DsumDhMatchesFiniteDifference) {
    for (KernelShape shape : allShapes) {
        Kernel kernel(shape);
        for (int dim : {1, 2, 3}) {
            SCOPED_TRACE(kernel.name() + " " + std::to_string(dim) + "D");
            const std::size_t n = dim == 1 ? 200 : dim == 2 ? 600 : 1500;
            Domain d = makeDomain(dim, {0, 0, 0}, {1, 1, 1}, {true, true, true});
            std::mt19937_64 rng(7 * dim);
            Solved s;
            s.p = makeParticles(dim, makeCloud(d, n, Cloud::Clustered, rng));
            s.p.addScalar(field::mass);
            for (std::size_t i = 0; i < n; ++i) s.p.scalar(field::mass)[i] = 1.0 / n;
            SmoothingLengthSettings set;
            set.hMax = 0.15 / kernel.supportRatio(dim); // voids are capped: there ds/dh counts as 0
            solve(s, d, kernel, set, 0.3, 0.0);
            double worst = 0;
            std::size_t capped = 0;
            for (std::size_t i = 0; i < n; i += 7) {
                const double h = s.h[i], dh = 1e-5 * h;
                if (h == set.hMax) {
                    // A capped h does not move with the particles: no grad-h correction.
                    EXPECT_EQ(s.dsumdh[i], 0.0) << "capped particle " << i;
                    ++capped;
                    continue;
                }
                double fd = (bruteSum(kernel, d, s.x, s.w, i, h + dh) - bruteSum(kernel, d, s.x, s.w, i, h - dh)) /
                            (2 * dh);
                double scale = dim * s.sum[i] / h; // natural size of ds/dh
                worst = std::max(worst, std::abs(s.dsumdh[i] - fd) / scale);
            }
            EXPECT_LT(worst, 1e-6);
            EXPECT_LT(capped, n / 7 / 2) << "most particles must be free for the comparison to mean something";
        }
    }
}

// One particle far from a small cluster in an open domain: with hMax it is capped there; without,
// the solver asks for a larger search radius. Also with a loose tolerance.
TEST(SmoothingLength, IsolatedParticleIsCappedOrAsksForALargerRadius) {
    Kernel kernel(KernelShape::CubicSpline);
    for (int dim : {1, 2, 3}) {
        for (double tolerance : {1e-10, 1e-6, 1e-3}) {
            SCOPED_TRACE(std::to_string(dim) + "D tolerance " + std::to_string(tolerance));
            const double dx = 0.1, gamma = kernel.supportRatio(dim);
            Particles cluster = lattice(dim, 8, dx);
            std::vector<Vec> x;
            for (std::size_t i = 0; i < cluster.size(); ++i) x.push_back(positionOf(cluster, i));
            x.push_back({100, 100, 100}); // the loner, id n-1
            const std::size_t n = x.size();
            Domain d = makeDomain(dim, {0, 0, 0}, {1, 1, 1}, {false, false, false});
            const double radius = 2.5 * gamma * 1.2 * dx;
            for (bool withCap : {true, false}) {
                SCOPED_TRACE(withCap ? "hMax" : "no hMax");
                Solved s;
                s.p = makeParticles(dim, x);
                s.p.addScalar(field::mass);
                for (std::size_t i = 0; i < n; ++i) s.p.scalar(field::mass)[i] = std::pow(dx, dim);
                SmoothingLengthSettings set;
                set.tolerance = tolerance;
                const double hMax = 2 * 1.2 * dx;
                if (withCap) set.hMax = hMax; // gamma·hMax < radius: the cap is reachable
                solve(s, d, kernel, set, radius, 1.2 * dx);
                std::size_t loner = 0;
                while (s.p.ids()[loner] != static_cast<std::int64_t>(n - 1)) ++loner;
                EXPECT_EQ(s.report.unconverged, 0u);
                if (withCap) {
                    EXPECT_GE(s.report.capped, 1u);
                    EXPECT_FALSE(s.report.needLargerRadius);
                    EXPECT_DOUBLE_EQ(s.h[loner], hMax);
                } else {
                    EXPECT_TRUE(s.report.needLargerRadius);
                    EXPECT_DOUBLE_EQ(s.h[loner], radius / gamma);
                }
                // Only the loner (and perhaps lattice corners with the loose caps) is affected; the
                // sum of the loner is its self term.
                EXPECT_NEAR(s.sum[loner], bruteSum(kernel, d, s.x, s.w, loner, s.h[loner]), 1e-12 * s.sum[loner]);
            }
        }
    }
}

// hMin holds a particle whose solution lies below it, also with a loose tolerance and a start
// from above (the iteration then stops a relative `tolerance` above hMin: still a cap).
TEST(SmoothingLength, HMinIsALowerCap) {
    Kernel kernel(KernelShape::CubicSpline);
    const int dim = 2;
    const double dx = 0.1;
    Domain d = makeDomain(dim, {0, 0, 0}, {1.6, 1.6, 0}, {true, true, false});
    for (double tolerance : {1e-10, 1e-6, 1e-4}) {
        for (double start : {0.0, 0.12, 0.5}) {
            SCOPED_TRACE("tolerance " + std::to_string(tolerance) + ", start " + std::to_string(start));
            Solved s;
            s.p = lattice(dim, 16, dx);
            SmoothingLengthSettings set;
            set.tolerance = tolerance;
            set.hMin = 1.5 * 1.2 * dx; // above the lattice solution 1.2·dx
            solve(s, d, kernel, set, 0.6, start);
            EXPECT_EQ(s.report.capped, s.p.size());
            EXPECT_EQ(s.report.unconverged, 0u);
            EXPECT_FALSE(s.report.needLargerRadius);
            for (std::size_t i = 0; i < s.p.size(); ++i) EXPECT_DOUBLE_EQ(s.h[i], set.hMin);
        }
    }
}

// hMin = hMax: one h for every particle, here above the lattice's own solution, with the sums
// evaluated at that h (the square test's set-up: tutorials/contact/squareTest).
TEST(SmoothingLength, EqualBoundsGiveEveryParticleThatH) {
    Kernel kernel(KernelShape::WendlandC2);
    const int dim = 2;
    Domain d = makeDomain(dim, {0, 0, 0}, {1.6, 1.6, 0}, {true, true, false});
    Solved s;
    s.p = lattice(dim, 16, 0.1);
    SmoothingLengthSettings set;
    set.hMin = set.hMax = 0.15; // the lattice's own solution is 1.2 dx = 0.12
    solve(s, d, kernel, set, 0.6, 0.0);
    EXPECT_EQ(s.report.capped, s.p.size());
    EXPECT_FALSE(s.report.needLargerRadius);
    for (std::size_t i = 0; i < s.p.size(); ++i) {
        EXPECT_EQ(s.h[i], 0.15);
        EXPECT_NEAR(s.sum[i], 1.0, 2e-2); // Σ m W with m = dx² and h = 1.5 dx: ≈ 1 (lattice error)
        EXPECT_EQ(s.dsumdh[i], 0.0);      // a fixed h: grad-h factor exactly 1
    }
}

// hMin beyond what the search radius covers: the solver asks for a larger radius and never
// returns an h whose support the gather did not see.
TEST(SmoothingLength, HMinBeyondTheSearchRadiusAsksForALargerOne) {
    Kernel kernel(KernelShape::CubicSpline);
    Domain d = makeDomain(2, {0, 0, 0}, {1.6, 1.6, 0}, {true, true, false});
    Solved s;
    s.p = lattice(2, 16, 0.1);
    SmoothingLengthSettings set;
    const double radius = 0.5, hSearch = radius / kernel.supportRatio(2);
    set.hMin = 1.5 * hSearch;
    solve(s, d, kernel, set, radius, 0.0);
    EXPECT_TRUE(s.report.needLargerRadius);
    for (std::size_t i = 0; i < s.p.size(); ++i) EXPECT_LE(s.h[i], hSearch);
}

// Newton from the converged h: its step rounds to zero and that is convergence. (It used to count
// as "left the bracket" and bisect from the far end back to the root: ~30 wasted iterations, 39 in
// the Sod case instead of 6.)
TEST(SmoothingLength, ResolvingFromTheSolutionTakesOneOrTwoIterations) {
    for (KernelShape shape : allShapes) {
        Kernel kernel(shape);
        for (int dim : {1, 2, 3}) {
            SCOPED_TRACE(kernel.name() + " " + std::to_string(dim) + "D");
            Domain d = makeDomain(dim, {0, 0, 0}, {1, 1, 1}, {true, true, true});
            std::mt19937_64 rng(31 + dim);
            Solved s;
            const std::size_t n = dim == 1 ? 200 : dim == 2 ? 800 : 2000;
            s.p = makeParticles(dim, makeCloud(d, n, Cloud::Uniform, rng));
            s.p.addScalar(field::mass);
            for (std::size_t i = 0; i < n; ++i) s.p.scalar(field::mass)[i] = 1.0 / n;
            SmoothingLengthSettings set;
            const double radius = 0.45;
            solve(s, d, kernel, set, radius, 0.0);
            ASSERT_FALSE(s.report.needLargerRadius);
            ASSERT_EQ(s.report.unconverged, 0u);
            EXPECT_LE(s.report.maxIterations, 20); // from h = hHi/2, far from most roots
            std::vector<double> first(s.h.begin(), s.h.begin() + n);
            // Again from the solution (the particles are already sorted: same order).
            std::vector<double> sum(s.p.total()), dsumdh(s.p.total());
            SmoothingLengthReport again = solveSmoothingLength(s.p, s.search, kernel, s.p.scalar(field::mass), set,
                                                               s.h.data(), sum.data(), dsumdh.data());
            EXPECT_LE(again.maxIterations, 2);
            EXPECT_EQ(again.unconverged, 0u);
            for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(s.h[i], first[i], 1e-10 * first[i]);
        }
    }
}

// Regression: the velocity moments (and s, ds/dh) of a solved particle came from whichever
// evaluation happened to be the last: folded into the loop of an evaluation after a small Newton
// step, or from a loop of their own when the first evaluation converged, as when a run continues
// from a checkpoint's h. Two copies of the loop round differently, so a restarted run was not the
// uninterrupted one bit for bit. The same h must give the same bits by either path.
TEST(SmoothingLength, MomentsAndSumsDoNotDependOnWhichEvaluationGaveThem) {
    for (int dim : {1, 2, 3}) {
        SCOPED_TRACE(std::to_string(dim) + "D");
        Kernel kernel(KernelShape::CubicSpline);
        Domain d = makeDomain(dim, {0, 0, 0}, {1, 1, 1}, {true, true, true});
        std::mt19937_64 rng(5 + dim);
        const std::size_t n = dim == 1 ? 200 : dim == 2 ? 800 : 2000;
        Solved s;
        s.p = makeParticles(dim, makeCloud(d, n, Cloud::Uniform, rng));
        s.p.addScalar(field::mass);
        s.p.addVector(field::velocity);
        std::uniform_real_distribution<double> u(-1, 1);
        for (std::size_t i = 0; i < n; ++i) {
            s.p.scalar(field::mass)[i] = (1 + 0.5 * u(rng)) / n;
            for (int k = 0; k < dim; ++k) s.p.component(field::velocity, k)[i] = u(rng);
        }
        SmoothingLengthSettings set;
        s.search.prepare(s.p, d, 0.45); // copies mass and velocity into the ghosts
        const std::size_t total = s.p.total();
        auto solveFrom = [&](std::vector<double>& h, std::vector<double>& sum, std::vector<double>& dsdh,
                             std::vector<double>& div, std::vector<double>& curl) {
            sum.assign(total, 0.0);
            dsdh.assign(total, 0.0);
            div.assign(total, 0.0);
            curl.assign(total, 0.0);
            VelocityMoments m;
            m.mass = s.p.scalar(field::mass);
            for (int k = 0; k < dim; ++k) m.velocity[k] = s.p.component(field::velocity, k);
            m.divergence = div.data();
            m.curl = curl.data();
            return solveSmoothingLength(s.p, s.search, kernel, s.p.scalar(field::mass), set, h.data(), sum.data(),
                                        dsdh.data(), nullptr, &m);
        };
        std::vector<double> h1(total, 0.0), sum1, dsdh1, div1, curl1;
        const SmoothingLengthReport first = solveFrom(h1, sum1, dsdh1, div1, curl1); // many evaluations
        ASSERT_EQ(first.unconverged, 0u);
        ASSERT_GE(first.iterations, 3 * n); // every particle far from its root at the start
        std::vector<double> h2 = h1, sum2, dsdh2, div2, curl2;
        const SmoothingLengthReport again = solveFrom(h2, sum2, dsdh2, div2, curl2); // mostly one evaluation
        ASSERT_EQ(again.unconverged, 0u);
        std::size_t same = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (std::memcmp(&h1[i], &h2[i], sizeof(double)) != 0) continue; // another h: other sums
            ++same;
            EXPECT_EQ(std::memcmp(&sum1[i], &sum2[i], sizeof(double)), 0) << i;
            EXPECT_EQ(std::memcmp(&dsdh1[i], &dsdh2[i], sizeof(double)), 0) << i;
            EXPECT_EQ(std::memcmp(&div1[i], &div2[i], sizeof(double)), 0) << i;
            EXPECT_EQ(std::memcmp(&curl1[i], &curl2[i], sizeof(double)), 0) << i;
        }
        EXPECT_GE(same, n / 2); // kept at its h by the first evaluation: the other path
    }
}

// The start value changes the path, not the answer.
TEST(SmoothingLength, ResultDoesNotDependOnTheStartValue) {
    Kernel kernel(KernelShape::WendlandC2);
    const int dim = 3;
    Domain d = makeDomain(dim, {0, 0, 0}, {1, 1, 1}, {true, true, true});
    std::mt19937_64 rng(77);
    std::vector<Vec> x = makeCloud(d, 1500, Cloud::Uniform, rng);
    std::vector<std::vector<double>> results;
    for (double h0 : {0.0, 0.02, 0.1, 10.0}) {
        Solved s;
        s.p = makeParticles(dim, x);
        s.p.addScalar(field::mass);
        for (std::size_t i = 0; i < x.size(); ++i) s.p.scalar(field::mass)[i] = 1.0 / x.size();
        SmoothingLengthSettings set;
        solve(s, d, kernel, set, 0.45, h0);
        ASSERT_FALSE(s.report.needLargerRadius);
        ASSERT_EQ(s.report.unconverged, 0u);
        results.push_back(std::vector<double>(s.h.begin(), s.h.begin() + s.p.size()));
    }
    for (std::size_t r = 1; r < results.size(); ++r) {
        for (std::size_t i = 0; i < results[0].size(); ++i) EXPECT_NEAR(results[r][i], results[0][i], 1e-9 * results[0][i]);
    }
}

TEST(SmoothingLength, IdenticalForOneAndTwoThreads) {
    for (int dim : {1, 2, 3}) {
        SCOPED_TRACE(std::to_string(dim) + "D");
        Kernel kernel(KernelShape::QuinticSpline);
        Domain d = makeDomain(dim, {0, 0, 0}, {1, 1, 1}, {true, false, true});
        std::mt19937_64 rng(5 + dim);
        std::vector<Vec> x = makeCloud(d, dim == 1 ? 300 : 1500, Cloud::Clustered, rng);
        std::vector<Solved> runs(2);
        const int saved = omp_get_max_threads();
        for (int threads : {1, 2}) {
            omp_set_num_threads(threads);
            Solved& s = runs[threads - 1];
            s.p = makeParticles(dim, x);
            s.p.addScalar(field::mass);
            for (std::size_t i = 0; i < x.size(); ++i) s.p.scalar(field::mass)[i] = (1.0 + (i % 3)) / x.size();
            SmoothingLengthSettings set;
            set.hMax = 0.4 / kernel.supportRatio(dim);
            solve(s, d, kernel, set, 0.45, 0.0);
        }
        omp_set_num_threads(saved);
        ASSERT_EQ(runs[0].h.size(), runs[1].h.size());
        EXPECT_EQ(std::memcmp(runs[0].h.data(), runs[1].h.data(), runs[0].h.size() * sizeof(double)), 0);
        EXPECT_EQ(std::memcmp(runs[0].sum.data(), runs[1].sum.data(), runs[0].sum.size() * sizeof(double)), 0);
        EXPECT_EQ(std::memcmp(runs[0].dsumdh.data(), runs[1].dsumdh.data(), runs[0].dsumdh.size() * sizeof(double)),
                  0);
        EXPECT_EQ(runs[0].report.capped, runs[1].report.capped);
        EXPECT_EQ(runs[0].report.maxIterations, runs[1].report.maxIterations);
        EXPECT_EQ(runs[0].report.unconverged, runs[1].report.unconverged);
        EXPECT_EQ(runs[0].report.needLargerRadius, runs[1].report.needLargerRadius);
    }
}

// Below η_min = (C f(0))^(1/D) / γ the self term alone exceeds w: no h solves the equation for any
// particle. That is a RunError naming η, not 60 iterations towards h = 0 and an "unconverged".
TEST(SmoothingLength, EtaTooSmallForTheKernelIsARunError) {
    for (KernelShape shape : allShapes) {
        Kernel kernel(shape);
        for (int dim : {1, 2, 3}) {
            SCOPED_TRACE(kernel.name() + " " + std::to_string(dim) + "D");
            const double etaMin = withKernel(kernel, dim, [&]<class K, int D>() {
                return std::pow(kernels::norm<K, D>() * kernels::shapeF<K, D>(0.0), 1.0 / D) / kernel.supportRatio(D);
            });
            EXPECT_GT(etaMin, 0.7);
            EXPECT_LT(etaMin, 0.85);
            const double dx = 0.1;
            const int n = dim == 3 ? 8 : 16;
            Domain d = makeDomain(dim, {0, 0, 0}, {n * dx, n * dx, n * dx}, {true, true, true});
            SmoothingLengthSettings set;
            set.eta = 0.99 * etaMin;
            Solved s;
            s.p = lattice(dim, n, dx);
            try {
                solve(s, d, kernel, set, 0.35, 0.0);
                ADD_FAILURE() << "no RunError for eta = " << set.eta;
            } catch (const RunError& e) {
                EXPECT_NE(std::string(e.what()).find("eta"), std::string::npos) << e.what();
            }
            // Just above it a lattice has a solution again.
            set.eta = 1.02 * etaMin;
            s.p = lattice(dim, n, dx);
            solve(s, d, kernel, set, 0.35, 0.0);
            EXPECT_EQ(s.report.unconverged, 0u);
            EXPECT_FALSE(s.report.needLargerRadius);
            EXPECT_GT(s.h[0], 0.5 * etaMin * dx);
        }
    }
}

TEST(SmoothingLengthSettings, FromParams) {
    auto read = [](const std::string& yaml) {
        Dictionary d = Dictionary::fromString(yaml, "system/sphSchemes");
        return SmoothingLengthSettings::fromParams(
            Params(d, SmoothingLengthSettings::params(), "smoothingLength", {}));
    };
    SmoothingLengthSettings def = read("{}");
    EXPECT_EQ(def.eta, 1.2);
    EXPECT_TRUE(std::isinf(def.hMax)); // 0: none
    SmoothingLengthSettings s = read("eta: 1.5\nhMax: 2\nhMin: 0.5\n");
    EXPECT_EQ(s.eta, 1.5);
    EXPECT_EQ(s.hMax, 2);
    EXPECT_EQ(s.hMin, 0.5);
    EXPECT_THROW(read("hMax: 1\nhMin: 2\n"), InputError);
    SmoothingLengthSettings fixed = read("hMin: 0.5\nhMax: 0.5\n"); // one h for every particle
    EXPECT_EQ(fixed.hMin, 0.5);
    EXPECT_EQ(fixed.hMax, 0.5);
    EXPECT_THROW(read("eta: 0.4\n"), InputError);
}

} // namespace
} // namespace shizuku::test
