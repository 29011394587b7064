#include "formulations/common/PressureForce.hpp"

#include "core/FieldNames.hpp"
#include "sph/PairLoop.hpp"

#include <algorithm>
#include <optional>

namespace shizuku {

namespace {

// The artificial viscosity's per-particle inputs for the fused loop: α_i and B_i as arrays (1 and
// α where the effect has none, so that α_ij = (α + α)/2 = α and s_ij = 1 exactly, as in its own pass).
struct ViscosityArrays {
    const double* rho = nullptr;
    const double* alpha = nullptr;
    const double* balsara = nullptr;
    double beta = 3;
    std::vector<double> ownAlpha, ownBalsara; // the filled-in constants, when needed
    ViscosityArrays(const ViscosityPairTerm& t, std::size_t total) : rho(t.density), beta(t.beta) {
        if (t.alphaOf) {
            alpha = t.alphaOf;
        } else {
            ownAlpha.assign(total, t.alpha);
            alpha = ownAlpha.data();
        }
        if (t.balsara) {
            balsara = t.balsara;
        } else {
            ownBalsara.assign(total, 1.0);
            balsara = ownBalsara.data();
        }
    }
};

// Cross = whether the pair weight carries the g_i x̃_j term; Visc = whether the artificial
// viscosity's pair term (sph/PairTerms.hpp) is evaluated in the same loop. Template flags, so that
// the common cases have nothing extra in their inner loop.
template <class K, int D, bool Cross, bool Visc>
void pressurePass(const StepContext& ctx, const PressureWeights& w, double* divergenceSum,
                  const ViscosityArrays* av) {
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
    const double* gn = ctx.frame->gradNorm.data();
    const double* iH = ctx.invH().data();
    const double* xp[3];
    const double* v[3];
    for (int k = 0; k < 3; ++k) {
        xp[k] = p.component(field::position, std::min(k, D - 1));
        v[k] = p.component(field::velocity, std::min(k, D - 1));
    }
    const double* rho = Visc ? av->rho : nullptr;
    const double* alpha = Visc ? av->alpha : nullptr;
    const double* balsara = Visc ? av->balsara : nullptr;
    const double beta = Visc ? av->beta : 0.0;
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
            const double rhoI = Visc ? rho[i] : 0.0, alphaI = Visc ? alpha[i] : 0.0, bI = Visc ? balsara[i] : 0.0;
            double ax = 0, ay = 0, az = 0, S = 0, vs = 0;
            double vx = 0, vy = 0, vz = 0, dU = 0, vsV = 0; // the viscosity's, kept apart as its own pass did
#pragma omp simd reduction(+ : ax, ay, az, S, vx, vy, vz, dU) reduction(max : vs, vsV)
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
                const bool within = ui < 1.0 || uj < 1.0;
                vs = std::max(vs, within ? sig : 0.0);
                if constexpr (Visc) {
                    // Only approaching pairs; beyond support the gradients are exact zeros. The
                    // expressions are the effect's own (w = v·r / r, not v·r times 1/r), so that
                    // each pair term is the same number; only the order of the sum differs.
                    // Every division is made for every candidate and the result selected, so that
                    // the loop has no control flow and vectorises (the pad has r = 0 and v·r = 0).
                    const bool approaching = (vd < 0) & (r2 > 0);
                    const double wr = vd / (r2 > 0 ? r : 1.0);
                    const double vsig = ci + c[j] - beta * wr;
                    const double sw = 0.5 * (bI + balsara[j]);
                    const double aij = 0.5 * (alphaI + alpha[j]);
                    const double PiAny = -0.5 * aij * sw * vsig * wr * 2.0 / (rhoI + rho[j]);
                    const double Pi = approaching ? PiAny : 0.0;
                    const double mPig = m[j] * Pi * (0.5 * (dWi + dWj));
                    vx -= mPig * dx;
                    vy -= mPig * dy;
                    vz -= mPig * dz;
                    dU += 0.5 * mPig * vd;
                    const double vsApproaching = approaching ? vsig : 0.0; // two selects: one with `&`
                    vsV = std::max(vsV, within ? vsApproaching : 0.0);               // did not vectorise
                }
            }
            const double invM = 1.0 / m[i];
            a[0][i] += ax * invM;
            if constexpr (D > 1) a[1][i] += ay * invM;
            if constexpr (D > 2) a[2][i] += az * invM;
            dudt[i] += xI * piI * S * invM;
            vsig[i] = std::max({vsig[i], vs, 2.0 * c[i]});
            if constexpr (Visc) {
                a[0][i] += vx;
                if constexpr (D > 1) a[1][i] += vy;
                if constexpr (D > 2) a[2][i] += vz;
                dudt[i] += dU;
                vsig[i] = std::max(vsig[i], vsV);
            }
            if (divergenceSum) divergenceSum[i] = S;
        }
    }
}

} // namespace

void addPressureForces(const StepContext& ctx, const PressureWeights& w, double* divergenceSum) {
    std::optional<ViscosityArrays> av;
    if (ctx.pairTerms && ctx.pairTerms->viscosity) av.emplace(*ctx.pairTerms->viscosity, ctx.particles.total());
    const ViscosityArrays* v = av ? &*av : nullptr;
    withKernel(ctx.kernel, ctx.particles.dim(), [&]<class K, int D>() {
        if (w.g) {
            if (v) pressurePass<K, D, true, true>(ctx, w, divergenceSum, v);
            else pressurePass<K, D, true, false>(ctx, w, divergenceSum, v);
        } else {
            if (v) pressurePass<K, D, false, true>(ctx, w, divergenceSum, v);
            else pressurePass<K, D, false, false>(ctx, w, divergenceSum, v);
        }
    });
}

} // namespace shizuku
