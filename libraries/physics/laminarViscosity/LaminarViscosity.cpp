#include "physics/laminarViscosity/LaminarViscosity.hpp"

#include "core/FieldNames.hpp"
#include "formulations/common/PairLoop.hpp"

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
    computeInverseSupport(p, ctx.supportRatio(), invH_);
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
                    const double W = kernelW<K, Dim>(std::sqrt(r2), invH_[i]);
                    sumW += W;
                    for (int k = 0; k < Dim; ++k) sumV[k] += v[k][j] * W;
                }
                // v_w = 2 v_wall − ṽ_w with v_wall = 0; no fluid in reach: at rest.
                for (int k = 0; k < Dim; ++k) vv[k][i] = sumW > 0 ? -sumV[k] / sumW : 0.0;
            }
        }
    });
}

void LaminarViscosity::addRates(StepContext& ctx) {
    resolve(ctx);
    Particles& p = ctx.particles;
    computeInverseSupport(p, ctx.supportRatio(), invH_);
    const double* m = p.scalar(field::mass);
    const double* rho = p.scalar(field::density);
    const double* h = p.scalar(field::smoothingLength);
    const auto& mat = p.materials();
    const bool noSlip = wallMaterial_ >= 0;
    const char* velocityName = noSlip ? viscousVelocity : field::velocity;
    const double* w[3] = {p.component(velocityName, 0), p.component(velocityName, 1), p.component(velocityName, 2)};
    double* dudt = p.scalar(field::energyRate);
    double* a[3] = {p.component(field::acceleration, 0), p.component(field::acceleration, 1),
                    p.component(field::acceleration, 2)};
    const double nu = nu_;
    const int wall = wallMaterial_;
    withKernel(ctx.kernel, p.dim(), [&]<class K, int D>() {
        struct Acc { double a[D]; double du; };
        forEachPair<K, D, Acc>(
            ctx, invH_,
            [&](Acc& acc, const Pair<D>& pr) {
                // Wall particles are held in place (walls zeroes their rates): skip their sums.
                if (noSlip && mat[pr.i] == wall) return;
                const double hbar = 0.5 * (h[pr.i] + h[pr.j]);
                const double r2 = pr.r * pr.r;
                const double g = 0.5 * (pr.dWi + pr.dWj); // ∇W̄ = g · dx, so r·∇W̄ = g r²
                const double F = g * r2 / (r2 + 0.01 * hbar * hbar);
                const double c = m[pr.j] * nu * (rho[pr.i] + rho[pr.j]) / (rho[pr.i] * rho[pr.j]) * F;
                double v2 = 0;
                for (int k = 0; k < D; ++k) {
                    const double dv = w[k][pr.i] - w[k][pr.j];
                    acc.a[k] += c * dv;
                    v2 += dv * dv;
                }
                acc.du -= 0.5 * c * v2;
            },
            [&](std::size_t i, const Acc& acc) {
                for (int k = 0; k < D; ++k) a[k][i] += acc.a[k];
                dudt[i] += acc.du;
            });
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

const bool registered = effectRegistry().add(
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
