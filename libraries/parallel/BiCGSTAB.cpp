#include "parallel/BiCGSTAB.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace shizuku::parallel {

namespace {

using Vector = std::vector<double>;

// The dot products of several pairs of vectors over every process, in one reduction. Long
// vectors are shared between the threads in chunks, each thread adding into its own
// accumulators: exact sums, so the bits do not depend on the thread count either.
template <std::size_t N>
std::array<double, N> dots(const DistributedOperator& a, const std::array<std::pair<const Vector*, const Vector*>, N>& pairs) {
    constexpr std::size_t chunk = 4096;
    const std::size_t n = pairs[0].first->size();
    const std::size_t chunks = (n + chunk - 1) / chunk;
    std::array<ExactSum, N> sums;
#pragma omp parallel if (chunks > 1)
    {
        std::array<ExactSum, N> mine;
#pragma omp for schedule(static)
        for (std::size_t c = 0; c < chunks; ++c) {
            const std::size_t begin = c * chunk, count = std::min(chunk, n - begin);
            for (std::size_t k = 0; k < N; ++k) {
                mine[k].addProducts(std::span<const double>(pairs[k].first->data() + begin, count),
                                    std::span<const double>(pairs[k].second->data() + begin, count));
            }
        }
#pragma omp critical(shizukuBiCGSTABDots)
        for (std::size_t k = 0; k < N; ++k) sums[k].add(mine[k]);
    }
    a.sumOverProcesses(sums);
    std::array<double, N> values{};
    for (std::size_t k = 0; k < N; ++k) values[k] = sums[k].value();
    return values;
}
double dot(const DistributedOperator& a, const Vector& u, const Vector& v) {
    return dots<1>(a, {{{&u, &v}}})[0];
}

} // namespace

KrylovSolve bicgstab(DistributedOperator& a, std::span<const double> inverseDiagonal, std::span<const double> b,
                     double tolerance, int maxIterations, std::span<double> x) {
    const std::size_t n = a.rows();
    if (b.size() != n || x.size() != n || inverseDiagonal.size() != n) {
        throw std::invalid_argument("bicgstab: the right-hand side, the solution and the preconditioner need one entry per row");
    }
    for (double& xi : x) xi = 0;
    Vector r(b.begin(), b.end()); // b - A x0, x0 = 0
    Vector r0 = r;
    double r0Squared = dot(a, r0, r0);
    const double bSquared = r0Squared;
    if (bSquared == 0) return {0, 0.0};
    Vector v(n, 0.0), p(n, 0.0), y(n), z(n), s(n), t(n);
    const double tolerance2 = tolerance * tolerance * bSquared;
    const double eps = std::numeric_limits<double>::epsilon();
    const double eps2 = eps * eps;
    double rho = 1, alpha = 1, w = 1;
    int i = 0, restarts = 0;
    // |r|² for the test and r0·r for the step: one reduction.
    std::array<double, 2> rr = dots<2>(a, {{{&r, &r}, {&r0, &r}}});
    while (rr[0] > tolerance2 && i < maxIterations) {
        const double rhoOld = rho;
        rho = rr[1];
        if (std::abs(rho) < eps2 * r0Squared) {
            // r became too orthogonal to r0: restart from the true residual.
            a.multiply(x, t);
            for (std::size_t k = 0; k < n; ++k) r[k] = b[k] - t[k];
            r0 = r;
            rho = r0Squared = dot(a, r, r);
            if (restarts++ == 0) i = 0;
        }
        const double beta = (rho / rhoOld) * (alpha / w);
        for (std::size_t k = 0; k < n; ++k) p[k] = r[k] + beta * (p[k] - w * v[k]);
        for (std::size_t k = 0; k < n; ++k) y[k] = inverseDiagonal[k] * p[k];
        a.multiply(y, v);
        alpha = rho / dot(a, r0, v);
        for (std::size_t k = 0; k < n; ++k) s[k] = r[k] - alpha * v[k];
        for (std::size_t k = 0; k < n; ++k) z[k] = inverseDiagonal[k] * s[k];
        a.multiply(z, t);
        const std::array<double, 2> ts = dots<2>(a, {{{&t, &t}, {&t, &s}}});
        w = ts[0] > 0 ? ts[1] / ts[0] : 0.0;
        for (std::size_t k = 0; k < n; ++k) x[k] += alpha * y[k] + w * z[k];
        for (std::size_t k = 0; k < n; ++k) r[k] = s[k] - w * t[k];
        ++i;
        rr = dots<2>(a, {{{&r, &r}, {&r0, &r}}});
    }
    return {i, std::sqrt(rr[0] / bSquared)};
}

} // namespace shizuku::parallel
