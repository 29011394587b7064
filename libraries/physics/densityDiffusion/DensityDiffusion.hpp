#pragma once
// δ-SPH density diffusion for weakly compressible liquids (Molteni & Colagrossi 2009; Antuono,
// Colagrossi, Marrone & Molteni 2010). It damps the high-frequency density (pressure) noise that
// a stiff EOS makes of particle disorder:
//
//   D_i = δ h c Σ_j ψ_ij · ∇_i W_ij V_j,   ψ_ij = 2 (ρ_j - ρ_i) (x_j - x_i) / |x_ij|² - (G_i + G_j)
//
// G = 0 for Molteni & Colagrossi; Antuono's G_i = L_i Σ_j (ρ_j - ρ_i) ∇_i W_ij V_j is the
// renormalised density gradient (L_i = [Σ_j V_j ∇_i W_ij ⊗ (x_j - x_i)]⁻¹), which makes ψ vanish
// for a linear density field, so a hydrostatic column is left alone. See README.md.
//
// D_i is a density rate, so it needs a formulation whose density evolves in time: one whose
// state contract names an evolved volume V = m/ρ (volume SPH's Volume), to which the effect adds
// dV_i/dt = -(V_i/ρ_i) D_i. Standard SPH recomputes ρ = Σ m W from the positions every step (a
// rate would be discarded) and names none.
//
// Only pairs of the listed materials take part (default: all). Wall particles must be left out:
// their density is set by the walls effect from an extrapolated pressure, and their outer layers,
// beyond the fluid's reach, sit at ρ0, so their gradients G are not the fluid's. Without them a
// fluid particle at a wall has a truncated neighbourhood, as at the free surface, where Antuono's
// correction keeps ψ consistent.
#include "core/Dictionary.hpp"
#include "physics/Effect.hpp"
#include "physics/MaterialSelection.hpp"

#include <optional>
#include <string>
#include <vector>

namespace shizuku {

class DensityDiffusion final : public Effect {
public:
    DensityDiffusion(double delta, bool renormalised, std::vector<std::string> materials, Dictionary where);
    std::string type() const override { return "densityDiffusion"; }
    std::string describe() const override;
    void bind(const StateContract& formulation) override { volume_ = formulation.evolvedVolume; }
    void declareFields(Particles& p) const override;
    std::vector<std::string> ghostFields() const override;
    void checkMaterials(const Materials& materials) const override {
        materials_.check(materials);
    }
    void prepare(StepContext& ctx) override;
    void addRates(StepContext& ctx) override;

private:
    void fillPairData(const StepContext& ctx);
    template <class K, int D> void gradientPass(const StepContext& ctx, double* const (&G)[3]) const;
    template <class K, int D, bool Renormalised>
    void diffusionPass(const StepContext& ctx, const double* const (&G)[3], const double* rho, const double* c,
                       const double* V, double* dV) const;

    double delta_;
    bool renormalised_;
    MaterialSelection materials_;
    Dictionary where_;
    std::optional<EvolvedField> volume_; // the formulation's evolved volume V and dV/dt
    std::vector<double> support_, volumeOverRho_, takesPart_; // per particle, for the pair loop
};

} // namespace shizuku
