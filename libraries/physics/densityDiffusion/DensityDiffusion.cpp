#include "physics/densityDiffusion/DensityDiffusion.hpp"

#include "core/FieldNames.hpp"
#include "core/ResizeExact.hpp"
#include "sph/PairLoop.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace shizuku {

namespace {

const char* const gradientField = "RenormalisedDensityGradient"; // Antuono's G_i

// x = M⁻¹ b for a small matrix; false where M is too close to singular to trust (a particle
// with neighbours on one side only, e.g. a lone droplet): the caller falls back to b.
template <int D> bool solveSmall(const double (&M)[D][D], const double (&b)[D], double (&x)[D]) {
    if constexpr (D == 1) {
        if (!(std::abs(M[0][0]) > 0.1)) return false;
        x[0] = b[0] / M[0][0];
        return true;
    } else if constexpr (D == 2) {
        const double det = M[0][0] * M[1][1] - M[0][1] * M[1][0];
        if (!(std::abs(det) > 0.01)) return false; // M = I on a full lattice: det 1
        x[0] = (M[1][1] * b[0] - M[0][1] * b[1]) / det;
        x[1] = (M[0][0] * b[1] - M[1][0] * b[0]) / det;
        return true;
    } else {
        const double c00 = M[1][1] * M[2][2] - M[1][2] * M[2][1];
        const double c01 = M[1][2] * M[2][0] - M[1][0] * M[2][2];
        const double c02 = M[1][0] * M[2][1] - M[1][1] * M[2][0];
        const double det = M[0][0] * c00 + M[0][1] * c01 + M[0][2] * c02;
        if (!(std::abs(det) > 0.001)) return false;
        const double inv[3][3] = {
            {c00, M[0][2] * M[2][1] - M[0][1] * M[2][2], M[0][1] * M[1][2] - M[0][2] * M[1][1]},
            {c01, M[0][0] * M[2][2] - M[0][2] * M[2][0], M[0][2] * M[1][0] - M[0][0] * M[1][2]},
            {c02, M[0][1] * M[2][0] - M[0][0] * M[2][1], M[0][0] * M[1][1] - M[0][1] * M[1][0]}};
        for (int a = 0; a < 3; ++a) x[a] = (inv[a][0] * b[0] + inv[a][1] * b[1] + inv[a][2] * b[2]) / det;
        return true;
    }
}

} // namespace

DensityDiffusion::DensityDiffusion(double delta, bool renormalised, std::vector<std::string> materials,
                                   Dictionary where)
    : delta_(delta), renormalised_(renormalised), materials_(std::move(materials), where), where_(std::move(where)) {}

std::string DensityDiffusion::describe() const {
    return fmt::format("densityDiffusion (delta-SPH, {}, delta = {:g}, on the evolved volume, materials {})",
                       renormalised_ ? "Antuono et al. 2010 renormalised gradient" : "Molteni & Colagrossi 2009",
                       delta_, materials_.describe());
}

void DensityDiffusion::declareFields(Particles& p) const {
    // An evolved volume (the formulation's contract) is what this effect can act on.
    if (!volume_) {
        throw where_.error("type", "densityDiffusion needs a formulation that evolves the density (volume: dV/dt "
                                   "= V div v); standardSPH recomputes rho = sum m W from the positions every "
                                   "step, so a density rate would have no effect");
    }
    if (renormalised_) p.addVector(gradientField, false);
}

std::vector<std::string> DensityDiffusion::ghostFields() const {
    if (renormalised_) return {gradientField};
    return {};
}

void DensityDiffusion::prepare(StepContext& ctx) {
    if (!renormalised_) return;
    Particles& p = ctx.particles;
    fillPairData(ctx);
    double* G[3] = {p.component(gradientField, 0), p.component(gradientField, 1), p.component(gradientField, 2)};
    withKernel(ctx.kernel, p.dim(), [&]<class K, int D>() { gradientPass<K, D>(ctx, G); });
}

// Per particle (real and ghost), so that the pair loops have neither a division nor a test:
// H, m/ρ, and 1 or 0 for a material that takes part or not.
void DensityDiffusion::fillPairData(const StepContext& ctx) {
    const Particles& p = ctx.particles;
    const std::vector<double>& invH = ctx.invH();
    const double* m = p.scalar(field::mass);
    const double* rho = p.scalar(field::density);
    const std::size_t total = p.total();
    resizeExact(support_, total);
    resizeExact(volumeOverRho_, total);
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < total; ++k) {
        support_[k] = 1.0 / invH[k];
        volumeOverRho_[k] = m[k] / rho[k];
    }
    materials_.fill(ctx, takesPart_);
}

// Antuono's G_i = L_i b_i with M_ab = Σ V_j (∇_i W)_a (x_j - x_i)_b (L = M⁻¹) and
// b = Σ V_j (ρ_j - ρ_i) ∇_i W, ∇_i W = dWi (x_i - x_j), vectorised (PairLoop.hpp, `candidate`).
template <class K, int D>
void DensityDiffusion::gradientPass(const StepContext& ctx, double* const (&G)[3]) const {
    const double* rho = ctx.particles.scalar(field::density);
    const double* vr = volumeOverRho_.data();
    const double* part = takesPart_.data();
    forEachPaddedRow<K, D>(ctx, [&](std::size_t i, std::span<const std::uint32_t> row, const PairFrame& f) {
        if (part[i] == 0) { // no pair of i takes part: M = 0, b = 0, and G = b
            for (int a = 0; a < D; ++a) G[a][i] = 0;
            return;
        }
        const std::uint32_t* idx = row.data();
        const std::size_t count = row.size();
        const double xi[3] = {f.x[0][i], f.x[1][i], f.x[2][i]};
        const double invHi = f.iH[i], gni = f.gn[i], rhoI = rho[i];
        double m00 = 0, m01 = 0, m02 = 0, m10 = 0, m11 = 0, m12 = 0, m20 = 0, m21 = 0, m22 = 0;
        double b0 = 0, b1 = 0, b2 = 0;
#pragma omp simd reduction(+ : m00, m01, m02, m10, m11, m12, m20, m21, m22, b0, b1, b2)
        for (std::size_t s = 0; s < count; ++s) {
            const std::uint32_t j = idx[s];
            const Candidate q = candidate<K, D>(f, xi, invHi, gni, j);
            const double w = part[j] * vr[j] * q.dWi;
            const double wd = w * (rho[j] - rhoI);
            const double* dx = q.dx;
            b0 += wd * dx[0];
            m00 -= w * dx[0] * dx[0];
            if constexpr (D > 1) {
                b1 += wd * dx[1];
                m01 -= w * dx[0] * dx[1];
                m10 -= w * dx[1] * dx[0];
                m11 -= w * dx[1] * dx[1];
            }
            if constexpr (D > 2) {
                b2 += wd * dx[2];
                m02 -= w * dx[0] * dx[2];
                m12 -= w * dx[1] * dx[2];
                m20 -= w * dx[2] * dx[0];
                m21 -= w * dx[2] * dx[1];
                m22 -= w * dx[2] * dx[2];
            }
        }
        const double all[3][3] = {{m00, m01, m02}, {m10, m11, m12}, {m20, m21, m22}};
        const double ball[3] = {b0, b1, b2};
        double M[D][D], bv[D], g[D];
        for (int a = 0; a < D; ++a) {
            bv[a] = ball[a];
            for (int c = 0; c < D; ++c) M[a][c] = all[a][c];
        }
        if (!solveSmall<D>(M, bv, g)) {
            for (int a = 0; a < D; ++a) g[a] = bv[a];
        }
        for (int a = 0; a < D; ++a) G[a][i] = g[a];
    });
}

void DensityDiffusion::addRates(StepContext& ctx) {
    Particles& p = ctx.particles;
    const double* rho = p.scalar(field::density);
    const double* c = p.scalar(field::soundSpeed);
    const double* V = p.scalar(volume_->value);
    double* dV = p.scalar(volume_->rate);
    const double* G[3] = {nullptr, nullptr, nullptr};
    if (renormalised_) {
        for (int k = 0; k < p.dim(); ++k) G[k] = p.component(gradientField, k);
    }
    // Again, not the arrays of prepare(): effects listed after this one (walls) may have set
    // densities in their prepare(), and m/ρ must be the current one (a streaming loop, cheap
    // beside the pair pass).
    fillPairData(ctx);
    withKernel(ctx.kernel, p.dim(), [&]<class K, int D>() {
        if (renormalised_) diffusionPass<K, D, true>(ctx, G, rho, c, V, dV);
        else diffusionPass<K, D, false>(ctx, G, rho, c, V, dV);
    });
}

// The pair loop of addRates, vectorised (PairLoop.hpp, `candidate`): ψ_ij · ∇_i W_ij with the
// pair-mean gradient g (x_i - x_j), g = (dWi + dWj)/2: the first term gives -2 (ρ_j - ρ_i) g,
// the correction -(G_i + G_j) · (x_i - x_j) g. The papers' h is half the kernel support (their
// kernels reach 2h): h_ij = (H_i + H_j) / 4. Pairs with a particle that does not take part add
// zero (i: the row is skipped; j: times 0).
template <class K, int D, bool Renormalised>
void DensityDiffusion::diffusionPass(const StepContext& ctx, const double* const (&G)[3], const double* rho,
                                     const double* c, const double* V, double* dV) const {
    const double* H = support_.data();
    const double* vr = volumeOverRho_.data();
    const double* part = takesPart_.data();
    const double* g3[3] = {G[0], G[D > 1 ? 1 : 0], G[D > 2 ? 2 : 0]};
    forEachPaddedRow<K, D>(ctx, [&](std::size_t i, std::span<const std::uint32_t> row, const PairFrame& f) {
        if (part[i] == 0) return;
        const std::uint32_t* idx = row.data();
        const std::size_t count = row.size();
        const double xi[3] = {f.x[0][i], f.x[1][i], f.x[2][i]};
        const double invHi = f.iH[i], gni = f.gn[i], rhoI = rho[i], cI = c[i], Hi = H[i];
        const double gI[3] = {Renormalised ? g3[0][i] : 0.0, Renormalised && D > 1 ? g3[1][i] : 0.0,
                              Renormalised && D > 2 ? g3[2][i] : 0.0};
        double d = 0;
#pragma omp simd reduction(+ : d)
        for (std::size_t s = 0; s < count; ++s) {
            const std::uint32_t j = idx[s];
            const Candidate q = candidate<K, D>(f, xi, invHi, gni, j);
            const double g = 0.5 * (q.dWi + q.dWj);
            double psi = -2.0 * (rho[j] - rhoI);
            if constexpr (Renormalised) {
                for (int k = 0; k < D; ++k) psi -= (gI[k] + g3[k][j]) * q.dx[k];
            }
            const double h = 0.25 * (Hi + H[j]);
            d += part[j] * (h * 0.5 * (cI + c[j]) * psi * g * vr[j]);
        }
        // dV/dt = d(m/ρ)/dt = -(V/ρ) dρ/dt
        dV[i] -= V[i] / rho[i] * delta_ * d;
    });
}

namespace {
SHIZUKU_REGISTER(effectRegistry(),
    {"densityDiffusion",
     "delta-SPH density diffusion (Molteni & Colagrossi 2009 / Antuono et al. 2010) on an evolved volume",
     {ParamSpec::real("delta", 0.1, "diffusion coefficient delta (0.1 is the usual choice)").atLeast(0).atMost(1),
      ParamSpec::word("variant", "antuono",
                      "antuono: with the renormalised density gradient (hydrostatics untouched); "
                      "molteniColagrossi: without it",
                      {"antuono", "molteniColagrossi"}),
      ParamSpec::words("materials", {}, "materials whose particles take part (default: all); leave walls out")},
     [](const Params& p, int) -> std::unique_ptr<Effect> {
         return std::make_unique<DensityDiffusion>(p.real("delta"), p.word("variant") == "antuono",
                                                   p.words("materials"), p.dict());
     }});
} // namespace

} // namespace shizuku
