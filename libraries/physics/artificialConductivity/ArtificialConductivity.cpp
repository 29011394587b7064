#include "physics/artificialConductivity/ArtificialConductivity.hpp"

#include "core/Error.hpp"
#include "sph/PairLoop.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace shizuku {

ArtificialConductivity::ArtificialConductivity(double alpha, Signal signal, std::vector<std::string> materials,
                                               Dictionary where)
    : alpha_(alpha), signal_(signal), materials_(std::move(materials), where), where_(std::move(where)) {}

std::string ArtificialConductivity::describe() const {
    return fmt::format("artificialConductivity (alpha_u = {:g}, signal speed {}, materials {})", alpha_,
                       signal_ == Signal::velocity ? "|v_ij . r_ij| / r_ij (Wadsley et al. 2008)"
                                                   : "sqrt(|P_i - P_j| / rho_ij) (Price 2008)",
                       materials_.describe());
}

void ArtificialConductivity::bindEffects(const std::vector<const Effect*>& effects) {
    if (!materials_.all()) return;
    for (const Effect* e : effects) {
        if (e->type() == "walls") {
            throw where_.error("materials", "this case lists walls, whose particles' u is held: give the fluid's "
                                            "materials here (materials: [water]), so that no heat is conducted "
                                            "into the walls and lost");
        }
    }
}

// The pair sum, vectorised over the padded rows (PairLoop.hpp, `candidate`: beyond both supports
// dW = 0 exactly, and the filler i has u_i - u_i = 0). With ∇_i W̄ = g (x_i - x_j), g = (dWi + dWj)/2,
// F̄ = r̂·∇_i W̄ = g r. A pair in which either particle does not take part adds nothing.
template <class K, int D, ArtificialConductivity::Signal S>
void ArtificialConductivity::conductionPass(const StepContext& ctx) const {
    Particles& p = ctx.particles;
    const double* m = p.scalar(field::mass);
    const double* rho = p.scalar(density_);
    const double* u = p.scalar(field::internalEnergy);
    const double* P = p.scalar(field::pressure);
    const double* v[3] = {p.component(field::velocity, 0), p.component(field::velocity, std::min(1, D - 1)),
                          p.component(field::velocity, std::min(2, D - 1))};
    const double* on = takesPart_.data();
    double* dudt = p.scalar(field::energyRate);
    double* vsig = p.scalar(field::signalVelocity);
    const double alpha = alpha_;
    forEachPaddedRow<K, D>(ctx, [&](std::size_t i, std::span<const std::uint32_t> row, const PairFrame& f) {
        if (on[i] == 0) return;
        const std::uint32_t* idx = row.data();
        const std::size_t count = row.size();
        const double xi[3] = {f.x[0][i], f.x[1][i], f.x[2][i]};
        const double vi[3] = {v[0][i], v[1][i], v[2][i]};
        const double invHi = f.iH[i], gni = f.gn[i], ui = u[i], Pi = P[i], rhoI = rho[i];
        double du = 0, vmax = 0;
#pragma omp simd reduction(+ : du) reduction(max : vmax)
        for (std::size_t s = 0; s < count; ++s) {
            const std::uint32_t j = idx[s];
            const Candidate q = candidate<K, D>(f, xi, invHi, gni, j);
            const double rhoBar = 0.5 * (rhoI + rho[j]);
            double vu;
            if constexpr (S == Signal::velocity) {
                const double w = (vi[0] - v[0][j]) * q.dx[0] + (D > 1 ? (vi[1] - v[1][j]) * q.dx[1] : 0.0) +
                                 (D > 2 ? (vi[2] - v[2][j]) * q.dx[2] : 0.0);
                vu = std::abs(w) * q.invr;
            } else {
                vu = std::sqrt(std::abs(Pi - P[j]) / rhoBar);
            }
            const double g = 0.5 * (q.dWi + q.dWj);
            const double pair = on[j] * m[j] * alpha * vu * (ui - u[j]) * g * q.r / rhoBar;
            du += pair;
            // Only a pair within reach (g ≠ 0) signals: the candidate list reaches beyond H.
            vmax = std::max(vmax, g != 0 ? on[j] * vu : 0.0);
        }
        dudt[i] += du;
        vsig[i] = std::max(vsig[i], vmax);
    });
}

void ArtificialConductivity::addRates(StepContext& ctx) {
    materials_.fill(ctx, takesPart_);
    Particles& p = ctx.particles;
    withKernel(ctx.kernel, p.dim(), [&]<class K, int D>() {
        if (signal_ == Signal::velocity) conductionPass<K, D, Signal::velocity>(ctx);
        else conductionPass<K, D, Signal::pressure>(ctx);
    });
}

namespace {

SHIZUKU_REGISTER(effectRegistry(),
    {"artificialConductivity",
     "artificial conductivity: diffusion of u between neighbours where they approach or separate (Wadsley et "
     "al. 2008) or differ in pressure (Price 2008)",
     {ParamSpec::real("alpha", 1.0, "conductivity coefficient alpha_u (Price 2008: 1)").above(0).atMost(10),
      ParamSpec::word("signalVelocity", "velocity",
                      "when to conduct: velocity, v_u = |v_ij . r_ij| / r_ij (zero at rest; for gravity, "
                      "hydrostatic bodies) or pressure, v_u = sqrt(|P_i - P_j| / rho_ij) (also at rest, e.g. a "
                      "contact discontinuity; conducts across any pressure gradient, gravity's too)",
                      {"velocity", "pressure"}),
      ParamSpec::words("materials", {}, "materials whose particles take part (default: all); leave walls out")},
     [](const Params& p, int) -> std::unique_ptr<Effect> {
         return std::make_unique<ArtificialConductivity>(
             p.real("alpha"),
             p.word("signalVelocity") == "pressure" ? ArtificialConductivity::Signal::pressure
                                                    : ArtificialConductivity::Signal::velocity,
             p.words("materials"), p.dict());
     }});

} // namespace
} // namespace shizuku
