#pragma once
// The standard SPH mass density ρ̂_i = Σ_j m_j W(r_ij, h_i) (self included), for formulations
// whose own density is not a mass sum (disph: ρ = m q / U; ydisph: ρ = m p / Y).
//
// Why: the artificial viscosity is written in standard SPH form (pair terms m_j Π_ij ∇W with
// Π_ij ∝ 1 / ρ̄_ij, the Balsara ∇·v = -(1/ρ_i) Σ m_j v_ij·∇W), which is consistent only with a
// mass-sum density. DISPH's ρ_i = m_i q_i / U_i of a cold particle next to a hot one is the
// density that puts it in pressure equilibrium with the hot gas: q_i is dominated by the hot
// neighbours' U, so ρ_i is (u_hot / u_cold) times too large (1e2-1e5 at a Sedov front), the
// viscosity between the two is switched off and the pre-shock gas is not stopped (the precursor
// of tests/hard, README "Sedov"). Where the field exists the viscosity uses it.
#include "core/FieldNames.hpp"
#include "core/Params.hpp"
#include "sph/StepContext.hpp"

#include <string>

#include <vector>

namespace shizuku {

// ρ̂ of the real particles into field::massDensity (declared by the formulation; add it to the
// ghost fields).
void computeMassDensity(const StepContext& ctx);

// The formulation key `viscosityDensity`: "mass" (write MassDensity) or `own` (the formulation's
// name: the viscosity uses its Density, `ownDensity` in the description, e.g. "m q / U").
ParamSpec viscosityDensityParam(const std::string& own, const std::string& ownDensity);

} // namespace shizuku
