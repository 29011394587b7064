#include "formulations/standardSPH/StandardSPH.hpp"

#include "core/FieldNames.hpp"
#include "formulations/common/EosEvaluation.hpp"
#include "sph/GradH.hpp"
#include "formulations/common/PressureForce.hpp"

#include <spdlog/spdlog.h>

#include <optional>

namespace shizuku {

namespace {
const char* const pOverRho2 = "PressureOverDensity2"; // f_i P_i / ρ_i², precomputed per particle
} // namespace

std::string StandardSPH::describe() const {
    return "standard SPH: rho = sum m W, grad-h momentum and energy equations (Springel & Hernquist 2002)";
}

void StandardSPH::declareFields(Particles& p) const {
    declareCommonFields(p);
    p.addScalar(field::gradHFactor, false);
    p.addScalar(pOverRho2, false);
}

// At a free surface the summation density of a particle whose kernel is half empty is about
// 0.6 ρ0. An EOS with tension turns that into a large negative P that pulls the surface inward.
// Not refused: the same EOS is right in a closed or periodic domain, where no kernel is half empty.
std::string StandardSPH::materialsLimitation(const Materials& materials) const {
    const double surfaceDensity = 0.6; // of ρ0: Σ m W of a particle on a flat free surface
    for (std::size_t m = 0; m < materials.size(); ++m) {
        const EquationOfState& eos = materials.eos(m);
        const std::optional<double> tension = eos.tensionBelowReference(surfaceDensity);
        if (!tension) continue;
        spdlog::warn("system/sphSchemes 'formulation': standardSPH with material '{}' ({}): at a free surface the "
                     "summation density sum m W falls to about {:g} rho0 (half the kernel is empty), where this EOS "
                     "gives P = {:.3g} (tension): the surface is pulled inward by a tension a free liquid surface does "
                     "not have, and the time step falls as it contracts. For a free surface give "
                     "the EOS no tension (tait: noTension: true) or use formulation volume "
                     "(libraries/formulations/standardSPH/README.md, \"Free surfaces\")",
                     materials[m].name, eos.describe(), surfaceDensity, *tension);
    }
    return "";
}

const double* StandardSPH::smoothingWeights(const StepContext& ctx) { return ctx.particles.scalar(field::mass); }

void StandardSPH::computeState(StepContext& ctx) {
    Particles& p = ctx.particles;
    const int D = p.dim();
    const double* s = p.scalar(field::kernelSum);
    const double* dsdh = p.scalar(field::kernelSumDh);
    const double* h = p.scalar(field::smoothingLength);
    double* rho = p.scalar(field::density);
    double* f = p.scalar(field::gradHFactor);
    const std::size_t n = p.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        rho[i] = s[i];
        f[i] = gradHFactor(h[i], s[i], dsdh[i], D); // [1 + (h_i / (D ρ_i)) ∂ρ_i/∂h_i]^-1
    }
    evaluateEos(ctx);
}

// The force reads f P / ρ² built in computeRates, after the effects' prepare(): a boundary may set
// P and ρ there, with f = 1 (such a particle has no h-dynamics of its own).
StateContract StandardSPH::stateContract() const {
    StateContract s;
    s.boundaryOverride = BoundaryStateOverride{
        [](Particles& p, std::span<const std::size_t> indices) {
            double* f = p.scalar(field::gradHFactor);
            for (const std::size_t i : indices) f[i] = 1.0;
        },
        {field::gradHFactor},
        {}};
    return s;
}

std::vector<std::string> StandardSPH::ghostFields() const {
    return {field::density, field::pressure, field::soundSpeed, field::gradHFactor};
}

void StandardSPH::computeRates(StepContext& ctx) {
    Particles& p = ctx.particles;
    // Standard SPH is the pressure-weighted pair force with volume weight x = m and Π = f P / ρ²
    // (common/PressureForce.hpp): dv_i/dt = -Σ m_j (Π_i ∇_i W(h_i) + Π_j ∇_i W(h_j)),
    // du_i/dt = Π_i Σ m_j v_ij·∇_i W(h_i). Π from the state as the effects' prepare() left it
    // (a boundary may override P, ρ and f there: stateContract()), ghosts included: their ρ, P
    // and f are already updated.
    const double* rho = p.scalar(field::density);
    const double* P = p.scalar(field::pressure);
    const double* f = p.scalar(field::gradHFactor);
    double* pi = p.scalar(pOverRho2);
    const std::size_t total = p.total();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < total; ++i) pi[i] = f[i] * P[i] / (rho[i] * rho[i]);
    PressureWeights w;
    w.x = p.scalar(field::mass);
    w.pi = pi;
    addPressureForces(ctx, w, nullptr);
}

namespace {
SHIZUKU_REGISTER(formulationRegistry(),
    {"standardSPH", "density-energy SPH with grad-h terms (doc/science.md §2.1)", {},
     [](const Params&) { return std::make_unique<StandardSPH>(); }});
} // namespace

} // namespace shizuku
