#pragma once
// What a formulation tells the effects about its state: the one place an effect learns which
// variable carries the particle volume, whether it may override a particle's P and ρ (Adami
// walls) and what else must then be set, and which density the artificial viscosity reads.
// Each formulation returns it from Formulation::stateContract(); the run hands it to every
// effect once (Effect::bind), before the effects declare their fields. An effect reads this,
// never which fields happen to exist, and never names a formulation's own fields.
#include "core/FieldNames.hpp"
#include "core/Particles.hpp"
#include "sph/StepContext.hpp"

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace shizuku {

// A boundary's override of some particles' state (Adami walls): it sets their Density, Pressure
// and SoundSpeed in its prepare() and then calls `complete`, so that the formulation's force,
// which reads each particle's state after the effects' prepare(), pushes with that state.
struct BoundaryStateOverride {
    // Sets the formulation's own fields that follow from ρ and P for the particles `indices`
    // (real particles; their ρ, P and c are already set): e.g. standard SPH's grad-h factor 1
    // (such a particle has no h-dynamics of its own), volume SPH's V = m / ρ.
    std::function<void(Particles&, std::span<const std::size_t> indices)> complete;
    // The fields `complete` writes: the boundary refreshes their ghosts with ρ, P and c.
    std::vector<std::string> fields;
    // Rates of evolved variables whose value the override replaces each evaluation (VolumeRate):
    // a held particle's are zeroed, so that the integrator does not drift them in between.
    std::vector<std::string> heldRates;
};

struct StateContract {
    // The evolved particle volume V = m / ρ (value and rate), where a density rate dρ/dt = D
    // enters as dV/dt = -(V/ρ) D (δ-SPH). None where no evolved variable is a volume: standard
    // SPH (ρ = Σ m W from the positions), DISPH (V = U / q from a kernel sum) and Y-DISPH, which
    // evolves Y = pV and takes p = Σ Y W from a kernel sum (a density rate there would be
    // dY/dt = (Y/ρ)(Γ - 1) D, which no effect implements).
    std::optional<EvolvedField> evolvedVolume;
    // Present where the force reads each particle's P and ρ (or V) as left after the effects'
    // prepare(); absent where P comes from kernel sums fixed before it (DISPH's q = Σ U W,
    // Y-DISPH's p = Σ Y W), so an override would not reach the force.
    std::optional<BoundaryStateOverride> boundaryOverride;
    // The density of the artificial viscosity's standard-SPH pair terms, which assume a mass
    // sum Σ m W: Density where the formulation's own density is one (or the user chose its
    // own), MassDensity where the formulation writes that sum (formulations/common/MassDensity).
    std::string viscosityDensity = field::density;
};

} // namespace shizuku
