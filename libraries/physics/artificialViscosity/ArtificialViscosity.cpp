#include "physics/artificialViscosity/ArtificialViscosity.hpp"

#include "core/FieldNames.hpp"
#include "sph/PairLoop.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace shizuku {

ArtificialViscosity::ArtificialViscosity(double alpha, double beta, bool balsara,
                                         std::optional<ViscositySwitch> alphaSwitch, bool forceLoop,
                                         bool removeGravity)
    : alpha_(alpha), beta_(beta), balsara_(balsara), switch_(alphaSwitch), forceLoop_(forceLoop),
      removeGravity_(removeGravity) {}

// Automatic: a Cullen & Dehnen switch in a case with self-gravity removes gravity's ∇·g = -4πGρ
// from its shock indicator (ViscositySwitch.hpp says why), with that effect's own G, so that the
// two cannot disagree; removeGravity: false keeps it.
void ArtificialViscosity::bindEffects(const std::vector<const Effect*>& effects) {
    if (!switch_ || switch_->kind() != ViscositySwitch::Kind::cullenDehnen) return;
    double G = 0;
    for (const Effect* e : effects) G += e->selfGravityConstant();
    if (removeGravityEntry_ && G == 0) {
        throw removeGravityEntry_->error("removeGravity", "removeGravity applies where constant/physics lists "
                                                          "selfGravity, and this case has none: remove the key");
    }
    if (removeGravity_) switch_->removeSelfGravity(G);
}

std::string ArtificialViscosity::describe() const {
    std::string a = switch_ ? fmt::format("alpha = {:g}..{:g} ({} switch, decay {:g}{})", switch_->alphaMin(),
                                          switch_->alphaMax(), switch_->name(), switch_->decay(),
                                          switch_->removedGravityG() > 0 ? ", self-gravity's -4 pi G rho removed"
                                                                         : "")
                            : fmt::format("alpha = {:g}", alpha_);
    return fmt::format("artificialViscosity (Monaghan 1997 signal velocity, {}, beta = {:g}, Balsara {}{})", a, beta_,
                       balsara_ ? "on" : "off", fused_ ? ", in the formulation's force loop" : "");
}

void ArtificialViscosity::declareFields(Particles& p) const {
    if (balsara_ || switch_) {
        p.addScalar(field::velocityDivergence, false);
        p.addScalar(field::velocityCurl, false);
    }
    if (balsara_) p.addScalar(field::balsara, true);
    if (switch_) p.addScalar(field::viscosityAlpha, true);
    if (switch_) switch_->declareFields(p);
}

std::vector<std::string> ArtificialViscosity::ghostFields() const {
    std::vector<std::string> g;
    if (balsara_) g.push_back(field::balsara);
    if (switch_) g.push_back(field::viscosityAlpha);
    return g;
}

// The pair terms below are standard SPH's (m_j weights, 1/ρ̄_ij), consistent with a mass-sum
// density: the one the formulation's contract names (density_), MassDensity where it writes one
// (disph, ydisph, whose own Density is not a mass sum; formulations/common/MassDensity.hpp says
// why), else its Density.

// ∇·v and |∇×v| for the Balsara switch and the time-dependent α (their sums from the h solve, or
// from a pass of its own with forceLoop: false); then both switches; then the pair term for the
// formulation's force loop, when it evaluates it.
void ArtificialViscosity::prepare(StepContext& ctx) {
    computeSwitches(ctx);
    if (!fused_ || !ctx.pairTerms) return;
    const Particles& p = ctx.particles;
    ViscosityPairTerm t;
    t.alpha = alpha_;
    t.beta = beta_;
    t.alphaOf = switch_ ? p.scalar(field::viscosityAlpha) : nullptr;
    t.balsara = balsara_ ? p.scalar(field::balsara) : nullptr;
    t.density = p.scalar(density_);
    ctx.pairTerms->viscosity = t;
}

void ArtificialViscosity::computeSwitches(StepContext& ctx) {
    if (!balsara_ && !switch_) return;
    Particles& p = ctx.particles;
    const double* m = p.scalar(field::mass);
    const double* rho = p.scalar(density_);
    const double* c = p.scalar(field::soundSpeed);
    const double* h = p.scalar(field::smoothingLength);
    double* div = p.scalar(field::velocityDivergence);
    double* curl = p.scalar(field::velocityCurl);
    double* B = balsara_ ? p.scalar(field::balsara) : nullptr;
    const double* v[3] = {p.component(field::velocity, 0), p.component(field::velocity, 1),
                          p.component(field::velocity, 2)};
    auto finish = [&](std::size_t i, double divSum, double curlNorm) {
        const double inv = 1.0 / rho[i];
        div[i] = divSum * inv;
        curl[i] = curlNorm * inv;
        if (B) {
            const double d = std::abs(div[i]);
            // Cold gas at rest (c = 0, no divergence, no curl) would give 0/0 = NaN, which
            // the watchdog rightly refuses; there is nothing to limit there: the switch is 1.
            const double den = d + curl[i] + 1e-4 * c[i] / h[i];
            B[i] = den > 0 ? d / den : 1.0;
        }
    };
    if (readsVelocityMoments() && !ctx.active) {
        // The h solve left ρ∇·v and ρ|∇×v| in the two fields (Effect::readsVelocityMoments).
        const std::size_t n = p.size();
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) finish(i, div[i], curl[i]);
    } else {
        // One vectorised pass over the padded rows (sph/PairLoop.hpp): candidates beyond H_i have
        // dW = 0 exactly and the pad (i itself) has v_ij = 0, so neither adds anything.
        withKernel(ctx.kernel, p.dim(), [&]<class K, int D>() {
            forEachPaddedRow<K, D>(ctx, [&](std::size_t i, std::span<const std::uint32_t> row, const PairFrame& f) {
                const double xi[3] = {f.x[0][i], f.x[1][i], f.x[2][i]};
                const double vi[3] = {v[0][i], D > 1 ? v[1][i] : 0.0, D > 2 ? v[2][i] : 0.0};
                const double invHi = f.iH[i], gni = f.gn[i];
                const std::uint32_t* idx = row.data();
                const std::size_t count = row.size();
                // ∇·v_i = -(1/ρ_i) Σ m_j v_ij·∇W,  ∇×v_i = -(1/ρ_i) Σ m_j v_ij×∇W
                double sd = 0, cx = 0, cy = 0, cz = 0;
#pragma omp simd reduction(+ : sd, cx, cy, cz)
                for (std::size_t s = 0; s < count; ++s) {
                    const std::uint32_t j = idx[s];
                    const Candidate q = candidate<K, D>(f, xi, invHi, gni, j);
                    const double w = m[j] * q.dWi;
                    const double vx = vi[0] - v[0][j];
                    const double vy = D > 1 ? vi[1] - v[1][j] : 0.0;
                    const double vz = D > 2 ? vi[2] - v[2][j] : 0.0;
                    sd -= w * (vx * q.dx[0] + vy * q.dx[1] + vz * q.dx[2]);
                    if constexpr (D >= 2) cz -= w * (vx * q.dx[1] - vy * q.dx[0]);
                    if constexpr (D == 3) {
                        cx -= w * (vy * q.dx[2] - vz * q.dx[1]);
                        cy -= w * (vz * q.dx[0] - vx * q.dx[2]);
                    }
                }
                finish(i, sd, std::sqrt(cx * cx + cy * cy + cz * cz));
            });
        });
    }
    if (switch_) switch_->advance(p, field::viscosityAlpha, div, ctx.time, curl, rho);
}

void ArtificialViscosity::restored(const StepContext& ctx) {
    if (switch_) switch_->restoredAt(ctx.time);
}

void ArtificialViscosity::addRates(StepContext& ctx) {
    if (fused_ && ctx.pairTerms) return; // the formulation's force loop added them
    Particles& p = ctx.particles;
    const std::vector<double>& invH = ctx.invH();
    const double* m = p.scalar(field::mass);
    const double* rho = p.scalar(density_);
    const double* c = p.scalar(field::soundSpeed);
    const double* B = balsara_ ? p.scalar(field::balsara) : nullptr;
    const double* A = switch_ ? p.scalar(field::viscosityAlpha) : nullptr;
    double* dudt = p.scalar(field::energyRate);
    double* vsig = p.scalar(field::signalVelocity);
    double* a[3] = {p.component(field::acceleration, 0), p.component(field::acceleration, 1),
                    p.component(field::acceleration, 2)};
    const double alpha = alpha_, beta = beta_;
    withKernel(ctx.kernel, p.dim(), [&]<class K, int D>() {
        struct Acc { double a[D]; double du; double vs; };
        forEachPair<K, D, Acc>(
            ctx, invH,
            [&](Acc& acc, const Pair<D>& pr) {
                if (pr.vdotdx >= 0 || pr.r <= 0) return; // only approaching pairs
                const double w = pr.vdotdx / pr.r;
                const double vs = c[pr.i] + c[pr.j] - beta * w;
                const double sw = B ? 0.5 * (B[pr.i] + B[pr.j]) : 1.0;
                const double aij = A ? 0.5 * (A[pr.i] + A[pr.j]) : alpha; // symmetric in i, j
                // Π_ij = -(α/2) v_sig w_ij / ρ̄_ij  (≥ 0 for approaching pairs)
                const double Pi = -0.5 * aij * sw * vs * w * 2.0 / (rho[pr.i] + rho[pr.j]);
                const double g = 0.5 * (pr.dWi + pr.dWj); // mean kernel gradient / r
                const double mPig = m[pr.j] * Pi * g;
                for (int k = 0; k < D; ++k) acc.a[k] -= mPig * pr.dx[k];
                acc.du += 0.5 * mPig * pr.vdotdx;
                acc.vs = std::max(acc.vs, vs);
            },
            [&](std::size_t i, const Acc& acc) {
                for (int k = 0; k < D; ++k) a[k][i] += acc.a[k];
                dudt[i] += acc.du;
                vsig[i] = std::max(vsig[i], acc.vs);
            });
    });
}

namespace {
SHIZUKU_REGISTER(effectRegistry(),
    {"artificialViscosity",
     "Monaghan (1997) signal-velocity artificial viscosity with optional Balsara switch",
     {ParamSpec::real("alpha", 1.0, "viscosity coefficient (its maximum with a switch)").atLeast(0).atMost(10),
      ParamSpec::real("beta", 3.0, "coefficient of the approach speed in v_sig = c_i + c_j - beta w_ij")
          .atLeast(0).atMost(10),
      ParamSpec::flag("balsara", true, "limit viscosity in shear flows (Balsara 1995)"),
      ParamSpec::real("alphaMin", 0.1, "given: time-dependent alpha per particle (Morris & Monaghan 1997) "
                                       "between alphaMin and alpha")
          .atLeast(0).atMost(10),
      ParamSpec::real("decay", 0.1, "with a switch: alpha decays to alphaMin over h / (decay c)").above(0).atMost(1),
      ParamSpec::word("switch", "morrisMonaghan",
                      "given (or alphaMin given): the time-dependent alpha's source, the convergence -div v "
                      "(morrisMonaghan) or its growth -d(div v)/dt (cullenDehnen, Cullen & Dehnen 2010)",
                      {"morrisMonaghan", "cullenDehnen"}),
      ParamSpec::flag("removeGravity", true,
                      "switch cullenDehnen with selfGravity listed: take self-gravity's div g = -4 pi G rho out of "
                      "d(div v)/dt, so that a smooth collapse is not taken for a shock; false: keep it"),
      ParamSpec::flag("forceLoop", true,
                      "evaluate the pair term inside the formulation's force loop where it can, and the switches' sums "
                      "(div v, curl v) in the smoothing-length solve; false: a pass of its own for each (the same "
                      "terms, summed in another order)")},
     [](const Params& p, int) {
         // With alpha = beta = 0 every pair term is zero but the pair pass still runs (a fifth of
         // a dam-break step): refuse it rather than spend time on nothing.
         if (p.real("alpha") == 0 && p.real("beta") == 0) {
             throw p.error("alpha", "alpha = beta = 0 adds no viscosity but still costs a pair pass: remove this "
                                    "entry from constant/physics to run without artificial viscosity");
         }
         std::optional<ViscositySwitch> sw;
         if (p.given("alphaMin") || p.given("switch")) {
             if (p.real("alphaMin") > p.real("alpha")) {
                 throw p.error("alphaMin", fmt::format("alphaMin = {:g} exceeds alpha = {:g}, the maximum it rises to",
                                                       p.real("alphaMin"), p.real("alpha")));
             }
             sw.emplace(p.real("alphaMin"), p.real("alpha"), p.real("decay"),
                        p.word("switch") == "cullenDehnen" ? ViscositySwitch::Kind::cullenDehnen
                                                           : ViscositySwitch::Kind::morrisMonaghan);
         } else if (p.given("decay")) {
             throw p.error("decay", "decay applies to the time-dependent alpha only: give alphaMin as well (or a switch)");
         }
         if (p.given("removeGravity") && p.word("switch") != "cullenDehnen") {
             throw p.error("removeGravity", "removeGravity applies to the Cullen & Dehnen switch only: give "
                                            "switch: cullenDehnen as well");
         }
         auto effect = std::make_unique<ArtificialViscosity>(p.real("alpha"), p.real("beta"), p.flag("balsara"), sw,
                                                             p.flag("forceLoop"), p.flag("removeGravity"));
         if (p.given("removeGravity")) effect->removeGravityGivenAt(p.dict());
         return effect;
     }});
} // namespace

} // namespace shizuku
