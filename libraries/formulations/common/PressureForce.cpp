#include "formulations/common/PressureForce.hpp"

#include "core/FieldNames.hpp"
#include "sph/PairLoop.hpp"

#include <algorithm>

namespace shizuku {

namespace {

// Cross = whether the pair weight carries the g_i x̃_j term; a template flag so that the common
// case (no cross term) has nothing extra in its inner loop.
template <class K, int D, bool Cross>
void pressurePass(const StepContext& ctx, const PressureWeights& w, const std::vector<double>& invH,
                  double* divergenceSum) {
    Particles& p = ctx.particles;
    const double* m = p.scalar(field::mass);
    const double* c = p.scalar(field::soundSpeed);
    const double* x = w.x;
    const double* pi = w.pi;
    const double* g = w.g;
    const double* xt = w.xTilde;
    double* dudt = p.scalar(field::energyRate);
    double* vsig = p.scalar(field::signalVelocity);
    double* a[3] = {p.component(field::acceleration, 0), p.component(field::acceleration, 1),
                    p.component(field::acceleration, 2)};
    std::vector<double> gradNorm;
    computeGradientNorm<K, D>(invH, gradNorm);
    const double* gn = gradNorm.data();
    const double* iH = invH.data();
    const double* xp[3];
    const double* v[3];
    for (int k = 0; k < 3; ++k) {
        xp[k] = p.component(field::position, std::min(k, D - 1));
        v[k] = p.component(field::velocity, std::min(k, D - 1));
    }
    const std::size_t nActive = ctx.activeCount(); // all real particles, or the active ones
    // Candidates beyond both supports add exact zeros (f'(q >= 1) = 0); only the signal velocity
    // needs the mask. Scalar accumulators so that the inner loop vectorises.
#pragma omp parallel
    {
        RowReader rows(ctx.pairs);
#pragma omp for schedule(guided, 256) // contiguous blocks, balanced at the end (PairLoop.hpp)
        for (std::size_t slot = 0; slot < nActive; ++slot) {
            const std::size_t i = ctx.activeIndex(slot);
            // Padded with i itself: r = 0 gives 1/r = 0, so every term of the pad is an exact
            // zero (its signal velocity, 2 c_i, is the floor applied below anyway).
            const std::span<const std::uint32_t> row = rows.padded(i, static_cast<std::uint32_t>(i));
            const std::uint32_t* idx = row.data();
            const std::size_t count = row.size();
            const double xi[3] = {xp[0][i], xp[1][i], xp[2][i]}, vi[3] = {v[0][i], v[1][i], v[2][i]};
            const double invHi = iH[i], gni = gn[i], ci = c[i], xI = x[i], piI = pi[i];
            const double gI = Cross ? g[i] : 0.0, xtI = Cross ? xt[i] : 0.0;
            double ax = 0, ay = 0, az = 0, S = 0, vs = 0;
#pragma omp simd reduction(+ : ax, ay, az, S) reduction(max : vs)
            for (std::size_t s = 0; s < count; ++s) {
                const std::uint32_t j = idx[s];
                const double dx = xi[0] - xp[0][j];
                const double dy = D > 1 ? xi[1] - xp[1][j] : 0.0;
                const double dz = D > 2 ? xi[2] - xp[2][j] : 0.0;
                const double r2 = dx * dx + dy * dy + dz * dz;
                double vd = (vi[0] - v[0][j]) * dx;
                if constexpr (D > 1) vd += (vi[1] - v[1][j]) * dy;
                if constexpr (D > 2) vd += (vi[2] - v[2][j]) * dz;
                const double r = std::sqrt(r2);
                const double invr = r2 > 0 ? 1.0 / r : 0.0;
                const double ui = r * invHi, uj = r * iH[j];
                const double dWi = gni * kernels::shapeDF<K, D>(ui) * invr;
                const double dWj = gn[j] * kernels::shapeDF<K, D>(uj) * invr;
                double xij = x[j], xji = xI; // x_j f_ij and x_i f_ji
                if constexpr (Cross) {
                    xij -= gI * xt[j];
                    xji -= g[j] * xtI;
                }
                const double ti = piI * xij * dWi;           // A_ij / x_i, times 1/r
                const double tj = x[j] * pi[j] * xji * dWj;  // A_ji, times 1/r
                const double fij = xI * ti + tj;
                ax -= fij * dx;
                ay -= fij * dy;
                az -= fij * dz;
                S += xij * dWi * vd;
                const double w = vd * invr;
                const double sig = ci + c[j] - 3.0 * (w < 0 ? w : 0.0);
                vs = std::max(vs, (ui < 1.0 || uj < 1.0) ? sig : 0.0);
            }
            const double invM = 1.0 / m[i];
            a[0][i] += ax * invM;
            if constexpr (D > 1) a[1][i] += ay * invM;
            if constexpr (D > 2) a[2][i] += az * invM;
            dudt[i] += xI * piI * S * invM;
            vsig[i] = std::max({vsig[i], vs, 2.0 * c[i]});
            if (divergenceSum) divergenceSum[i] = S;
        }
    }
}

} // namespace

void addPressureForces(const StepContext& ctx, const PressureWeights& w, std::vector<double>& invH,
                       double* divergenceSum) {
    computeInverseSupport(ctx.particles, ctx.supportRatio(), invH);
    withKernel(ctx.kernel, ctx.particles.dim(), [&]<class K, int D>() {
        if (w.g) pressurePass<K, D, true>(ctx, w, invH, divergenceSum);
        else pressurePass<K, D, false>(ctx, w, invH, divergenceSum);
    });
}

} // namespace shizuku
