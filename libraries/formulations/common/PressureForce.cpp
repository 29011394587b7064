#include "formulations/common/PressureForce.hpp"

#include "core/FieldNames.hpp"
#include "sph/PairLoop.hpp"

#include <algorithm>
#include <optional>

namespace shizuku {

namespace {

// The artificial viscosity's per-particle inputs for the fused loop: B_i as an array (1 where the
// effect has none, so that s_ij = (1 + 1)/2 = 1 exactly, as in its own pass), α_i as an array only
// with the time-dependent switch (a constant α needs no gather per candidate).
struct ViscosityArrays {
    const double* rho = nullptr;
    const double* alpha = nullptr; // null: the constant `alphaConst`
    const double* balsara = nullptr;
    double alphaConst = 1;
    double beta = 3;
    std::vector<double> ownBalsara; // the filled-in constant, when needed
    ViscosityArrays(const ViscosityPairTerm& t, std::size_t total)
        : rho(t.density), alpha(t.alphaOf), alphaConst(t.alpha), beta(t.beta) {
        if (t.balsara) {
            balsara = t.balsara;
        } else {
            ownBalsara.assign(total, 1.0);
            balsara = ownBalsara.data();
        }
    }
};

// What the force loop evaluates besides the pressure force: nothing, the artificial viscosity
// with one constant α, or with α per particle (the time-dependent switch); each of the two with
// the viscous m_j read from the volume weight x_j where that is the mass (standard SPH): the loop
// is bound by its gathers, and that one is then the same number.
enum class Viscosity { none, constantAlpha, constantAlphaMassX, alphaPerParticle, alphaPerParticleMassX };

// Cross = whether the pair weight carries the g_i x̃_j term; V = which artificial viscosity pair
// term (sph/PairTerms.hpp) is evaluated in the same loop. Template parameters, so that the common
// cases have nothing extra in their inner loop.
template <class K, int D, bool Cross, Viscosity V>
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
    constexpr bool Visc = V != Viscosity::none;
    constexpr bool AlphaOf = V == Viscosity::alphaPerParticle || V == Viscosity::alphaPerParticleMassX;
    constexpr bool MassX = V == Viscosity::constantAlphaMassX || V == Viscosity::alphaPerParticleMassX;
    const double* rho = Visc ? av->rho : nullptr;
    const double* alpha = AlphaOf ? av->alpha : nullptr;
    const double* balsara = Visc ? av->balsara : nullptr;
    // The signal velocity of a pair within support, c_i + c_j - β' min(w_ij, 0): the pressure
    // force's (β' = 3) and, with the viscosity, the viscous one over approaching pairs (β) in one
    // maximum, β' = max(3, β). A receding pair gives c_i + c_j either way, which the pressure
    // force's maximum holds already, so this is the maximum of both, exactly.
    const double betaSig = Visc ? std::max(3.0, av->beta) : 3.0;
    const double beta = Visc ? av->beta : 0.0;
    const std::size_t nActive = ctx.activeCount(); // all real particles, or the active ones
    // Candidates beyond both supports add exact zeros (f'(q >= 1) = 0); only the signal velocity
    // needs the mask. Scalar accumulators so that the inner loop vectorises. simdlen(8): eight
    // candidates per vector iteration, built from scalar loads; without it GCC takes 16 at a time
    // with AVX-512 gathers, which are slower here (tests/benchmarks/README.md, "The box with the
    // artificial viscosity"). Rows are padded to 8, so every candidate sits in lane s mod 8 and
    // the sums' order depends only on the row, not on addresses; a row with other skin
    // candidates (a list built at another step) sums in another order, to round-off.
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
            const double rhoI = Visc ? rho[i] : 0.0, bI = Visc ? balsara[i] : 0.0;
            const double alphaI = AlphaOf ? alpha[i] : (Visc ? av->alphaConst : 0.0);
            // The viscous force m_i m_j Π_ij ∇̄W_ij / r, added to the pressure's pair force f_ij
            // (which is m_i times an acceleration): kI aSum (B_i + B_j) v_sig min(w, 0) m_j
            // (dW_i + dW_j) / (ρ_i + ρ_j), with the constants -1/8 (from α_ij, s_ij, ∇̄W), m_i and a
            // constant 2α taken out of the sum.
            const double kI = Visc ? -0.125 * m[i] * (AlphaOf ? 1.0 : 2.0 * alphaI) : 0.0;
            const double xPiI = xI * piI;
            double ax = 0, ay = 0, az = 0, S = 0, vs = 0;
            double dU = 0; // the viscosity's heating, times 2 m_i
#pragma omp simd simdlen(8) reduction(+ : ax, ay, az, S, dU) reduction(max : vs)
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
                // With the viscosity one division gives both 1/r and the viscosity's
                // w_ij / (ρ_i + ρ_j) = v_ij·r_ij t: t = 1/(r (ρ_i + ρ_j)), 1/r = (ρ_i + ρ_j) t.
                double invr, t = 0;
                if constexpr (Visc) {
                    const double rhoSum = rhoI + rho[j];
                    t = r2 > 0 ? 1.0 / (r * rhoSum) : 0.0; // 0 for the pad, where every term is zero
                    invr = rhoSum * t;
                } else {
                    invr = r2 > 0 ? 1.0 / r : 0.0;
                }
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
                double fij = xI * ti + tj;
                S += xij * dWi * vd;
                const double w = vd * invr;
                const double wNeg = w < 0 ? w : 0.0; // approaching pairs only (the pad: w = 0)
                const double sig = ci + c[j] - betaSig * wNeg;
                const bool within = ui < 1.0 || uj < 1.0;
                vs = std::max(vs, within ? sig : 0.0);
                if constexpr (Visc) {
                    // Π_ij = -α_ij s_ij v_sig,ij w_ij / (ρ_i + ρ_j) for approaching pairs; with
                    // w_ij replaced by min(w_ij, 0) it is an exact zero for receding ones, so the
                    // loop has no select beyond that one and vectorises. Beyond support both
                    // gradients are exact zeros. (The effect's own pass takes w = v·r / r
                    // instead of v·r (1/r) and divides by ρ_i + ρ_j: round-off differences.)
                    // visc = kI aSum s_ij v_sig min(w_ij, 0) / (ρ_i + ρ_j), the viscous pair force
                    // over m_j (dW_i + dW_j).
                    const double vsig = ci + c[j] - beta * wNeg;
                    const double sw = bI + balsara[j];
                    const double aSum = AlphaOf ? alphaI + alpha[j] : 1.0;
                    const double visc = kI * aSum * sw * vsig * std::min(vd, 0.0) * t;
                    const double mj = MassX ? x[j] : m[j];
                    if constexpr (MassX && !Cross) {
                        // x = m and no cross term (standard SPH): the pressure's and the viscosity's
                        // pair forces share m_j and both gradients, m_j (dW_i (m_i Π_i + visc) +
                        // dW_j (m_i Π_j + visc)): three products fewer per candidate than the two
                        // forces formed apart (ti and tj are then unused, and not computed).
                        fij = mj * (dWi * (xPiI + visc) + dWj * (xI * pi[j] + visc));
                    } else {
                        fij += visc * mj * (dWi + dWj);
                    }
                    dU += visc * mj * (dWi + dWj) * vd;
                }
                ax -= fij * dx;
                ay -= fij * dy;
                az -= fij * dz;
            }
            const double invM = 1.0 / m[i];
            a[0][i] += ax * invM;
            if constexpr (D > 1) a[1][i] += ay * invM;
            if constexpr (D > 2) a[2][i] += az * invM;
            dudt[i] += xI * piI * S * invM;
            vsig[i] = std::max({vsig[i], vs, 2.0 * c[i]});
            if constexpr (Visc) dudt[i] += 0.5 * dU * invM;
            if (divergenceSum) divergenceSum[i] = S;
        }
    }
}

} // namespace

void addPressureForces(const StepContext& ctx, const PressureWeights& w, double* divergenceSum) {
    std::optional<ViscosityArrays> av;
    if (ctx.pairTerms && ctx.pairTerms->viscosity) av.emplace(*ctx.pairTerms->viscosity, ctx.particles.total());
    const ViscosityArrays* v = av ? &*av : nullptr;
    const bool massX = w.x == ctx.particles.scalar(field::mass);
    const Viscosity mode = !v            ? Viscosity::none
                           : v->alpha    ? (massX ? Viscosity::alphaPerParticleMassX : Viscosity::alphaPerParticle)
                           : massX       ? Viscosity::constantAlphaMassX
                                         : Viscosity::constantAlpha;
    withKernel(ctx.kernel, ctx.particles.dim(), [&]<class K, int D>() {
        auto run = [&]<bool Cross>() {
            switch (mode) {
            case Viscosity::none: return pressurePass<K, D, Cross, Viscosity::none>(ctx, w, divergenceSum, v);
            case Viscosity::constantAlpha:
                return pressurePass<K, D, Cross, Viscosity::constantAlpha>(ctx, w, divergenceSum, v);
            case Viscosity::constantAlphaMassX:
                return pressurePass<K, D, Cross, Viscosity::constantAlphaMassX>(ctx, w, divergenceSum, v);
            case Viscosity::alphaPerParticle:
                return pressurePass<K, D, Cross, Viscosity::alphaPerParticle>(ctx, w, divergenceSum, v);
            case Viscosity::alphaPerParticleMassX:
                return pressurePass<K, D, Cross, Viscosity::alphaPerParticleMassX>(ctx, w, divergenceSum, v);
            }
        };
        if (w.g) run.template operator()<true>();
        else run.template operator()<false>();
    });
}

} // namespace shizuku
