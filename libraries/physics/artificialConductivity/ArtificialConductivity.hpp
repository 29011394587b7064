#pragma once
// Artificial conductivity: a diffusion of the specific internal energy u between neighbours,
// so that a jump in u that the hydrodynamics cannot smooth (the u spike a shock leaves on a
// few particles, the contact discontinuity of standard SPH) spreads over the kernel instead of
// pushing those particles through their neighbours with a pressure of their own (Price 2008,
// J. Comput. Phys. 227, 10040; Wadsley, Veeravalli & Couchman 2008):
//
//   du_i/dt += Σ_j m_j α_u v_u,ij (u_i - u_j) F̄_ij / ρ̄_ij,   F̄_ij = r̂_ij·∇_i W̄_ij ≤ 0,
//
// ρ̄_ij = (ρ_i + ρ_j) / 2, W̄ the kernel averaged over h_i and h_j. The pair term is antisymmetric
// in i and j, so Σ m u is conserved to round-off and u never leaves the range of its neighbours
// (heat flows from hot to cold only); it is a diffusion with coefficient about ½ α_u v_u |r_ij|,
// which vanishes where u is smooth on the scale of h. The signal speed v_u says when to conduct:
//
// - velocity (default): v_u = |v_ij · r̂_ij|, the approach or separation speed of the pair
//   (Wadsley et al. 2008; Phantom's choice with gravity, Price et al. 2018): zero in any
//   configuration at rest, so a body in hydrostatic equilibrium (a planet, a stratified
//   atmosphere, whose u and P fall outwards) is left alone;
// - pressure: v_u = sqrt(|P_i - P_j| / ρ̄_ij) (Price 2008): conducts until the pressure is
//   smooth, also where nothing moves (a contact discontinuity at rest, Kelvin-Helmholtz), and
//   therefore also across any pressure gradient that gravity holds up.
//
// It only adds to du/dt (the formulation turns that into its own evolved energy variable, as
// it does for the artificial viscosity's heating) and reads the mass-sum density of the
// formulation's contract, as the viscosity does. Only pairs of the listed materials take part
// (default: all): leave wall particles out, whose u the walls effect holds.
#include "core/Dictionary.hpp"
#include "core/FieldNames.hpp"
#include "physics/Effect.hpp"
#include "physics/MaterialSelection.hpp"

#include <string>
#include <vector>

namespace shizuku {

class ArtificialConductivity final : public Effect {
public:
    enum class Signal { velocity, pressure };
    ArtificialConductivity(double alpha, Signal signal, std::vector<std::string> materials, Dictionary where);
    std::string type() const override { return "artificialConductivity"; }
    std::string describe() const override;
    void bind(const StateContract& formulation) override { density_ = formulation.viscosityDensity; }
    // With walls listed, `materials` must be given: the walls hold their particles' u, so heat
    // conducted into them would leave the energy budget.
    void bindEffects(const std::vector<const Effect*>& effects) override;
    void checkMaterials(const Materials& materials) const override { materials_.check(materials); }
    void addRates(StepContext& ctx) override;
    // No memory between evaluations: an evaluation of the active particles only is exact.
    std::string individualTimeStepsLimitation() const override { return ""; }

private:
    template <class K, int D, Signal S> void conductionPass(const StepContext& ctx) const;

    double alpha_;
    Signal signal_;
    MaterialSelection materials_;
    Dictionary where_;
    std::string density_ = field::density;
    std::vector<double> takesPart_; // per particle (real and ghost), 1 or 0, for the pair loop
};

} // namespace shizuku
