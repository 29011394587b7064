#pragma once
// The shared mechanics of every pair pass. A pass is written once as a functor over one pair;
// `forEachPair` runs it over the neighbour list of each real particle, OpenMP-parallel over i
// (gather: each i accumulates only into itself, so results do not depend on the thread count).
// With individual time steps only the active particles i are visited (ctx.active; every
// neighbour j still contributes), so that an evaluation costs in proportion to the active set.
//
// ctx.pairs is the step's candidate (Verlet) list, a superset of the pairs within support:
// forEachPair skips candidates with r >= max(H_i, H_j), so a functor sees exactly the pairs
// within support. The functor receives a `Pair` with the separation and the kernel gradients at
// both smoothing lengths; it never divides by r (1/r is 0 for coincident particles).
//
// Pair passes are scheduled `guided`: each thread takes large contiguous blocks of i first, then
// ever smaller ones. Contiguous blocks keep the neighbour data of consecutive i in that core's
// cache (a `dynamic` schedule of small chunks alternates the threads along the particles, so
// both cores stream nearly all the data: measured 1.56x on two threads in 2D against 1.84x
// guided); the small blocks at the end balance cores of unequal speed (the two vCPUs here were
// at times 25-40 % apart, where a `static` split waits for the slower half).
//
// The hottest passes (standard SPH forces, the shared pressure force) have their own loops with
// scalar accumulators that the compiler vectorises (`#pragma omp simd`): there a candidate
// beyond support needs no test, its kernel terms are exactly zero, and only the signal velocity
// is masked. `computeGradientNorm` gives them the per-particle constants and `candidate` the
// geometry of one pair.
#include "core/FieldNames.hpp"
#include "core/ResizeExact.hpp"
#include "sph/StepContext.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace shizuku {

template <int D> struct Pair {
    std::size_t i, j;
    double dx[D];  // x_i - x_j
    double r;
    double dWi;    // dW/dr (r, H_i) / r  -> ∇_i W(h_i) = dWi * dx
    double dWj;    // dW/dr (r, H_j) / r  -> ∇_i W(h_j) = dWj * dx
    double vdotdx; // (v_i - v_j) · (x_i - x_j)
};

// Per-particle 1/H, precomputed once so the inner loop has no division (KernelFrame.hpp holds the
// evaluation's).
inline void computeInverseSupport(const Particles& p, double supportRatio, std::vector<double>& invH) {
    const double* h = p.scalar(field::smoothingLength);
    const std::size_t total = p.total();
    resizeExact(invH, total); // held between steps
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < total; ++i) invH[i] = 1.0 / (supportRatio * h[i]);
}

// Per-particle kernel constants, so that a pair costs no division and no power:
// invH = 1/H and gradNorm = C_D / H^(D+1), with dW/dr (r, H) = gradNorm · f'(r · invH).
// gradNorm is computed exactly as kernelDW does, so gradients agree with it bit for bit.
template <class K, int D>
void computeGradientNorm(const std::vector<double>& invH, std::vector<double>& gradNorm) {
    const std::size_t total = invH.size();
    resizeExact(gradNorm, total);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < total; ++i) {
        double invHD1 = invH[i] * invH[i];
        if constexpr (D >= 2) invHD1 *= invH[i];
        if constexpr (D == 3) invHD1 *= invH[i];
        gradNorm[i] = kernels::norm<K, D>() * invHD1;
    }
}

// A vectorised pair pass: forEachPaddedRow runs body(i, row, frame) for each (active) real
// particle i, OpenMP-parallel in guided blocks (see above), with the row of i padded to the
// vector width with i itself (RowReader::padded); the body sums over it in a `#pragma omp simd`
// loop with scalar accumulators, taking each pair's geometry from `candidate`.
// The frame holds what every pair needs: positions (unused components repeat the last), 1/H
// and C/H^(D+1) of every particle. (The pressure force, the hottest loop, keeps its own copy of
// these lines: written through forEachPaddedRow and `candidate` it measured 5-8 % slower in the
// 2D and 3D boxes.)
struct PairFrame {
    const double* x[3];
    const double* iH;
    const double* gn;
};

// One candidate j of particle i: the separation x_i - x_j, r, 1/r (0 at r = 0, so that the
// filler i adds exact zeros), q at both supports and the kernel gradients over r,
// ∇_i W(h) = dW * dx, exactly zero beyond each support.
struct Candidate {
    double dx[3];
    double r, invr, ui, uj, dWi, dWj;
};
template <class K, int D>
inline Candidate candidate(const PairFrame& f, const double (&xi)[3], double invHi, double gni, std::uint32_t j) {
    Candidate c;
    c.dx[0] = xi[0] - f.x[0][j];
    c.dx[1] = D > 1 ? xi[1] - f.x[1][j] : 0.0;
    c.dx[2] = D > 2 ? xi[2] - f.x[2][j] : 0.0;
    const double r2 = c.dx[0] * c.dx[0] + c.dx[1] * c.dx[1] + c.dx[2] * c.dx[2];
    c.r = std::sqrt(r2);
    c.invr = r2 > 0 ? 1.0 / c.r : 0.0;
    c.ui = c.r * invHi;
    c.uj = c.r * f.iH[j];
    c.dWi = gni * kernels::shapeDF<K, D>(c.ui) * c.invr;
    c.dWj = f.gn[j] * kernels::shapeDF<K, D>(c.uj) * c.invr;
    return c;
}

template <class K, int D, class Body>
void forEachPaddedRow(const StepContext& ctx, Body&& body) {
    PairFrame frame;
    for (int k = 0; k < 3; ++k) frame.x[k] = ctx.particles.component(field::position, std::min(k, D - 1));
    frame.iH = ctx.invH().data();
    frame.gn = ctx.frame->gradNorm.data();
    const std::size_t count = ctx.activeCount();
#pragma omp parallel
    {
        RowReader rows(ctx.pairs);
#pragma omp for schedule(guided, 256)
        for (std::size_t slot = 0; slot < count; ++slot) {
            const std::size_t i = ctx.activeIndex(slot);
            body(i, rows.padded(i, static_cast<std::uint32_t>(i)), frame);
        }
    }
}

// For each real particle i: a fresh accumulator `Acc acc{}` (a local, so it lives in registers),
// body(acc, pair) for each of its pairs, then end(i, acc) to store the result.
template <class K, int D, class Acc, class Body, class End>
void forEachPair(const StepContext& ctx, const std::vector<double>& invH, Body&& body, End&& end) {
    const Particles& p = ctx.particles;
    const double* x[3];
    const double* v[3];
    for (int k = 0; k < D; ++k) {
        x[k] = p.component(field::position, k);
        v[k] = p.component(field::velocity, k);
    }
    const std::size_t count = ctx.activeCount(); // all real particles, or the active ones
#pragma omp parallel
    {
        RowReader rows(ctx.pairs);
#pragma omp for schedule(guided, 256)
        for (std::size_t slot = 0; slot < count; ++slot) {
            const std::size_t i = ctx.activeIndex(slot);
            Acc acc{};
            const double invHi = invH[i];
            for (const std::size_t j : rows(i)) {
                Pair<D> pr;
                pr.i = i;
                pr.j = j;
                double r2 = 0;
                for (int k = 0; k < D; ++k) {
                    pr.dx[k] = x[k][i] - x[k][j];
                    r2 += pr.dx[k] * pr.dx[k];
                }
                // Beyond both supports: a candidate of the list's skin, not a pair.
                const double shorter = std::min(invHi, invH[j]); // 1 / max(H_i, H_j)
                if (!(r2 * shorter * shorter < 1.0)) continue;
                double vd = 0;
                for (int k = 0; k < D; ++k) vd += (v[k][i] - v[k][j]) * pr.dx[k];
                pr.r = std::sqrt(r2);
                const double invr = pr.r > 0 ? 1.0 / pr.r : 0.0;
                pr.dWi = kernelDW<K, D>(pr.r, invHi) * invr;
                pr.dWj = kernelDW<K, D>(pr.r, invH[j]) * invr;
                pr.vdotdx = vd;
                body(acc, pr);
            }
            end(i, acc);
        }
    }
}

// Monaghan (1997) signal velocity of a pair, v_sig = c_i + c_j - 3 w_ij with w_ij = v_ij·r̂ < 0.
inline double signalVelocity(double ci, double cj, double vdotdx, double r) {
    double w = r > 0 ? vdotdx / r : 0.0;
    return ci + cj - 3.0 * (w < 0 ? w : 0.0);
}

} // namespace shizuku
