#include "physics/laminarViscosity/LaminarViscosity.hpp"

#include "core/FieldNames.hpp"
#include "sph/PairLoop.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace shizuku {

namespace {
// The velocity each particle shows to the viscous term: its own for fluid, the extrapolated
// no-slip velocity for walls. A particle field so that periodic ghosts carry it.
const char* const viscousVelocity = "ViscousVelocity";
} // namespace

LaminarViscosity::LaminarViscosity(double nu, std::string noSlipMaterial, Dictionary where)
    : nu_(nu), noSlipMaterial_(std::move(noSlipMaterial)), where_(std::move(where)) {}

std::string LaminarViscosity::describe() const {
    return fmt::format("laminarViscosity (Morris et al. 1997, nu = {:g} m^2/s{})", nu_,
                       noSlipMaterial_.empty() ? std::string(", wall particles at their own velocity")
                                               : fmt::format(", no-slip walls of material '{}' (Adami et al. 2012)",
                                                             noSlipMaterial_));
}

void LaminarViscosity::declareFields(Particles& p) const {
    if (!noSlipMaterial_.empty()) p.addVector(viscousVelocity, false);
}

std::vector<std::string> LaminarViscosity::ghostFields() const {
    if (noSlipMaterial_.empty()) return {};
    return {viscousVelocity};
}

void LaminarViscosity::resolve(const StepContext& ctx) {
    if (resolved_) return;
    resolved_ = true;
    if (noSlipMaterial_.empty()) return;
    wallMaterial_ = ctx.materials.index(noSlipMaterial_, where_, "noSlip");
}

// Wall particles: ṽ_w = Σ_f v_f W_wf / Σ_f W_wf (fluid neighbours, W at h_w), shown as −ṽ_w.
void LaminarViscosity::prepare(StepContext& ctx) {
    resolve(ctx);
    if (wallMaterial_ < 0) return;
    Particles& p = ctx.particles;
    const int D = p.dim();
    const auto& mat = p.materials();
    const std::size_t n = p.size();
    double* vv[3];
    const double* v[3];
    for (int k = 0; k < D; ++k) {
        vv[k] = p.component(viscousVelocity, k);
        v[k] = p.component(field::velocity, k);
        std::copy_n(v[k], n, vv[k]);
    }
    const std::vector<double>& invH = ctx.invH();
    const int wall = wallMaterial_;
    withKernel(ctx.kernel, D, [&]<class K, int Dim>() {
        const double* x[3];
        for (int k = 0; k < Dim; ++k) x[k] = p.component(field::position, k);
#pragma omp parallel
        {
            RowReader rows(ctx.pairs);
#pragma omp for schedule(guided, 64)
            for (std::size_t i = 0; i < n; ++i) {
                if (mat[i] != wall) continue;
                double sumW = 0, sumV[3] = {0, 0, 0};
                for (const std::size_t j : rows(i)) {
                    if (mat[j] == wall) continue;
                    double r2 = 0;
                    for (int k = 0; k < Dim; ++k) {
                        const double d = x[k][i] - x[k][j];
                        r2 += d * d;
                    }
                    const double W = kernelW<K, Dim>(std::sqrt(r2), invH[i]);
                    sumW += W;
                    for (int k = 0; k < Dim; ++k) sumV[k] += v[k][j] * W;
                }
                // v_w = 2 v_wall − ṽ_w with v_wall = 0; no fluid in reach: at rest.
                for (int k = 0; k < Dim; ++k) vv[k][i] = sumW > 0 ? -sumV[k] / sumW : 0.0;
            }
        }
    });
}

namespace {

// The pair loop of addRates, vectorised (PairLoop.hpp, `candidate`; the filler i adds zeros, its
// kernel gradient being 0): Morris et al. (1997),
//   a_i += Σ_j m_j ν (ρ_i + ρ_j) / (ρ_i ρ_j) F_ij (w_i - w_j),  F = r·∇W̄ / (r² + 0.01 h̄²),
// with ∇W̄ = g (x_i - x_j), g = (dWi + dWj)/2, so r·∇W̄ = g r²; du_i/dt -= ½ Σ_j (same) |w_i - w_j|².
// With no-slip walls, wall particles are held in place (walls zeroes their rates): their rows are
// skipped.
template <class K, int D, bool NoSlip>
void laminarPass(const StepContext& ctx, double nu, int wall,
                 const double* const (&w)[3]) {
    Particles& p = ctx.particles;
    const double* m = p.scalar(field::mass);
    const double* rho = p.scalar(field::density);
    const double* h = p.scalar(field::smoothingLength);
    const auto& mat = p.materials();
    double* dudt = p.scalar(field::energyRate);
    double* acc[3] = {p.component(field::acceleration, 0), p.component(field::acceleration, 1),
                      p.component(field::acceleration, 2)};
    const double* wv[3] = {w[0], w[std::min(1, D - 1)], w[std::min(2, D - 1)]};
    forEachPaddedRow<K, D>(ctx, [&](std::size_t i, std::span<const std::uint32_t> row, const PairFrame& f) {
        if (NoSlip && mat[i] == wall) return;
        const std::uint32_t* idx = row.data();
        const std::size_t count = row.size();
        const double xi[3] = {f.x[0][i], f.x[1][i], f.x[2][i]}, wi[3] = {wv[0][i], wv[1][i], wv[2][i]};
        const double invHi = f.iH[i], gni = f.gn[i], rhoI = rho[i], hI = h[i];
        double ax = 0, ay = 0, az = 0, du = 0;
#pragma omp simd reduction(+ : ax, ay, az, du)
        for (std::size_t s = 0; s < count; ++s) {
            const std::uint32_t j = idx[s];
            const Candidate q = candidate<K, D>(f, xi, invHi, gni, j);
            const double hbar = 0.5 * (hI + h[j]);
            const double r2 = q.r * q.r;
            const double g = 0.5 * (q.dWi + q.dWj);
            const double F = g * r2 / (r2 + 0.01 * hbar * hbar);
            const double c = m[j] * nu * (rhoI + rho[j]) / (rhoI * rho[j]) * F;
            const double dvx = wi[0] - wv[0][j];
            const double dvy = D > 1 ? wi[1] - wv[1][j] : 0.0;
            const double dvz = D > 2 ? wi[2] - wv[2][j] : 0.0;
            ax += c * dvx;
            ay += c * dvy;
            az += c * dvz;
            du -= 0.5 * c * (dvx * dvx + dvy * dvy + dvz * dvz);
        }
        acc[0][i] += ax;
        if constexpr (D > 1) acc[1][i] += ay;
        if constexpr (D > 2) acc[2][i] += az;
        dudt[i] += du;
    });
}

} // namespace

void LaminarViscosity::addRates(StepContext& ctx) {
    resolve(ctx);
    Particles& p = ctx.particles;
    const bool noSlip = wallMaterial_ >= 0;
    const char* velocityName = noSlip ? viscousVelocity : field::velocity;
    const double* w[3] = {p.component(velocityName, 0), p.component(velocityName, 1), p.component(velocityName, 2)};
    withKernel(ctx.kernel, p.dim(), [&]<class K, int D>() {
        if (noSlip) laminarPass<K, D, true>(ctx, nu_, wallMaterial_, w);
        else laminarPass<K, D, false>(ctx, nu_, wallMaterial_, w);
    });
}

double LaminarViscosity::maxTimestep(const StepContext& ctx) const {
    const Particles& p = ctx.particles;
    const double* h = p.scalar(field::smoothingLength);
    double hMin = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.size(); ++i) hMin = std::min(hMin, h[i]);
    return 0.125 * hMin * hMin / nu_;
}

namespace {

SHIZUKU_REGISTER(effectRegistry(),
    {"laminarViscosity",
     "physical viscosity of a Newtonian fluid, constant nu (Morris, Fox & Zhu 1997), optional no-slip walls",
     {ParamSpec::real("nu", 1.0e-6, "kinematic viscosity (water at 20 C: 1.0e-6)", "m^2/s").above(0).atMost(1e6),
      ParamSpec::word("noSlip", "",
                      "the material of the wall particles (as in walls) whose velocity is extrapolated for "
                      "no-slip wall; not given: every particle, walls too, enters with its own velocity")},
     [](const Params& p, int) -> std::unique_ptr<Effect> {
         return std::make_unique<LaminarViscosity>(p.real("nu"), p.word("noSlip"), p.dict());
     }});

} // namespace
} // namespace shizuku
