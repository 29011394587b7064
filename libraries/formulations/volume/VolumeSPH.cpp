#include "formulations/volume/VolumeSPH.hpp"

#include "core/FieldNames.hpp"
#include "core/ResizeExact.hpp"
#include "formulations/common/EosEvaluation.hpp"
#include "sph/GradH.hpp"
#include "formulations/common/ParticleError.hpp"
#include "formulations/common/PrescribedDensity.hpp"
#include "formulations/common/PressureForce.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace shizuku {

namespace {
const char* const who = "volume";
} // namespace

VolumeSPH::VolumeSPH(const VolumeSPHSettings& s) : settings_(s) {}

std::string VolumeSPH::describe() const {
    std::string s = "volume: evolved volume element V, rho = m/V, P from the EOS, dV/dt = V div v";
    if (settings_.normalisedDivergence) s += " (div v normalised by the grad-h kernel sum of V)";
    if (settings_.kernelCorrection) {
        s += fmt::format(", V relaxed toward V / sum V W over {:g} h/c", settings_.relaxationTime);
    }
    return s;
}

void VolumeSPH::declareFields(Particles& p) const {
    declareCommonFields(p);
    p.addScalar(field::volume, true);
    p.addScalar(field::volumeRate, false);
}

std::vector<EvolvedField> VolumeSPH::evolvedFields() const { return {{field::volume, field::volumeRate, true}}; }

// V is the evolved volume (δ-SPH acts on it). The force reads P and V in computeRates, after the
// effects' prepare(): a boundary may set P and ρ there, with V = m / ρ, whose rate it then holds
// at zero (the override replaces V every evaluation).
StateContract VolumeSPH::stateContract() const {
    StateContract s;
    s.evolvedVolume = evolvedFields().front();
    s.boundaryOverride = BoundaryStateOverride{
        [](Particles& p, std::span<const std::size_t> indices) {
            const double* m = p.scalar(field::mass);
            const double* rho = p.scalar(field::density);
            double* V = p.scalar(field::volume);
            for (const std::size_t i : indices) V[i] = m[i] / rho[i];
        },
        {field::volume},
        {field::volumeRate}};
    return s;
}

const double* VolumeSPH::smoothingWeights(const StepContext& ctx) {
    Particles& p = ctx.particles;
    // Before start() there is no V yet: h from the masses (see PrescribedDensity.hpp).
    if (ctx.startup) return p.scalar(field::mass);
    // Σ_j V_j W ≈ 1, so h = η (V_i / Σ V W)^(1/D) follows the particle's own volume.
    const double* V = p.scalar(field::volume);
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!(V[i] > 0) || !std::isfinite(V[i])) {
            throwParticleError(p, i, lastTime_, who,
                               fmt::format("volume V = {:.6g} is not positive (time is that of the last evaluated "
                                           "state)",
                                           V[i]));
        }
    }
    return V;
}

void VolumeSPH::start(StepContext& ctx) {
    Particles& p = ctx.particles;
    lastTime_ = ctx.time;
    const double* m = p.scalar(field::mass);
    const double* rho = p.scalar(field::density);
    double* V = p.scalar(field::volume);
    for (std::size_t i = 0; i < p.size(); ++i) V[i] = m[i] / rho[i];
}

void VolumeSPH::computeState(StepContext& ctx) {
    Particles& p = ctx.particles;
    lastTime_ = ctx.time;
    if (!ctx.startup) {
        const double* m = p.scalar(field::mass);
        const double* V = p.scalar(field::volume);
        double* rho = p.scalar(field::density);
        for (std::size_t i = 0; i < p.size(); ++i) rho[i] = m[i] / V[i];
    } else {
        usePrescribedDensity(ctx);
    }
    evaluateEos(ctx);
}

std::vector<std::string> VolumeSPH::ghostFields() const {
    return {field::density, field::pressure, field::soundSpeed, field::volume};
}

VolumeSPH::Drift VolumeSPH::measureDrift(const Particles& p) const {
    const double* V = p.scalar(field::volume);
    const double* s = p.scalar(field::kernelSum); // Σ_j V_j W_ij
    Drift d;
    for (std::size_t i = 0; i < p.size(); ++i) {
        d.sumV += V[i];
        const double mis = std::abs(1.0 / s[i] - 1.0);
        d.meanMismatch += mis;
        d.maxMismatch = std::max(d.maxMismatch, mis);
    }
    if (p.size()) d.meanMismatch /= p.size();
    return d;
}

void VolumeSPH::computeRates(StepContext& ctx) {
    if (ctx.startup) return; // the start-up evaluation only provides the state start() needs
    Particles& p = ctx.particles;
    const std::size_t n = p.size();
    const double* V = p.scalar(field::volume);
    const double* s = p.scalar(field::kernelSum); // Σ_j V_j W_ij(h_i)
    const double* h = p.scalar(field::smoothingLength);
    const double* c = p.scalar(field::soundSpeed);
    const double* P = p.scalar(field::pressure);
    PressureWeights w;
    w.x = V;
    w.pi = P; // A_ij = P_i V_i V_j = Y_i V_j (the note's eq. 15, shared)
    if (settings_.normalisedDivergence) {
        // Read here, not in computeState: a boundary may override P and V in its prepare()
        // (stateContract()).
        const std::size_t all = p.total();
        const double* dsdh = p.scalar(field::kernelSumDh);
        resizeExact(phi_, all);
        resizeExact(pressureFactor_, all);
        for (std::size_t i = 0; i < all; ++i) {
            phi_[i] = gradHFactor(h[i], s[i], dsdh[i], p.dim()) / s[i];
            pressureFactor_[i] = P[i] * phi_[i];
        }
        w.pi = pressureFactor_.data();
    }
    resizeExact(divSum_, n);
    addPressureForces(ctx, w, divSum_.data());
    // dV_i/dt = V_i (∇·v)_i with (∇·v)_i = -φ_i S_i: the same sum as dU_i/dt = P_i φ_i V_i S_i,
    // so dU_i = -P_i dV_i holds exactly for the semi-discrete rates.
    double* dV = p.scalar(field::volumeRate);
    for (std::size_t a = 0; a < ctx.activeCount(); ++a) { // every particle, or the active ones
        const std::size_t i = ctx.activeIndex(a);
        dV[i] -= V[i] * divSum_[i] * (settings_.normalisedDivergence ? phi_[i] : 1.0);
        // Kernel correction: relax toward V^K = V / Σ V W over τ = relaxationTime h / c. It
        // changes V only (not U): energy stays conserved, the pressure follows the new V.
        if (settings_.kernelCorrection && c[i] > 0) {
            dV[i] += (V[i] / s[i] - V[i]) * c[i] / (settings_.relaxationTime * h[i]);
        }
    }
    last_ = measureDrift(p);
    if (!haveInitial_) {
        initial_ = last_;
        haveInitial_ = true;
    }
}

std::string VolumeSPH::statistics() const {
    return fmt::format("Volume drift: sum V {:.9g} -> {:.9g} (relative change {:.3e}); |V^K/V - 1| with V^K = V / sum V W: "
                       "mean {:.3e}, max {:.3e} (initially {:.3e}, {:.3e})",
                       initial_.sumV, last_.sumV, initial_.sumV > 0 ? last_.sumV / initial_.sumV - 1 : 0.0,
                       last_.meanMismatch, last_.maxMismatch, initial_.meanMismatch, initial_.maxMismatch);
}

namespace {
SHIZUKU_REGISTER(formulationRegistry(),
    {"volume", "the note's volume-element SPH: evolved V, any EOS, P = 0 allowed (doc/science.md §2.4)",
     {ParamSpec::word("divergence", "note",
                      "note: div v = -sum V_j v_ij.grad W (the note's eq. 9, sign corrected); normalised: times f_i / sum V W, "
                      "exact for linear velocity fields",
                      {"note", "normalised"}),
      ParamSpec::word("correction", "none", "none, or kernel: relax V toward the kernel estimate V / sum V W",
                      {"none", "kernel"}),
      ParamSpec::real("relaxationTime", 10, "kernel correction time scale in units of h / c").atLeast(1)},
     [](const Params& p) {
         VolumeSPHSettings s;
         s.normalisedDivergence = p.word("divergence") == "normalised";
         s.kernelCorrection = p.word("correction") == "kernel";
         s.relaxationTime = p.real("relaxationTime");
         return std::make_unique<VolumeSPH>(s);
     }});
} // namespace

} // namespace shizuku
