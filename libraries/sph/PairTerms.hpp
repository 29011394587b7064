#pragma once
// Pair terms an effect hands to the formulation's force loop instead of running a pass of its
// own over the neighbours. The force loop already visits every pair with the separation, the
// relative velocity and both kernel gradients in registers; a term evaluated there costs a few
// operations per pair instead of a second walk through the neighbour rows (the artificial
// viscosity's own pass was 58 % of a 3D step, twice the force pass).
//
// The choice is made once, when the pipeline is assembled: the formulation says whether its force
// loop evaluates these terms (Formulation::evaluatesPairTerms), and each effect that has one
// (Effect::usePairTerms) then fills it in at every evaluation, in prepare(), and adds nothing of its
// own in addRates(). A scene without such an effect runs the plain loop: nothing is paid.
#include <optional>

namespace shizuku {

// Monaghan's (1997) signal-velocity artificial viscosity, in standard SPH form:
//   v_sig,ij = c_i + c_j - β w_ij,  w_ij = v_ij·r_ij / r_ij  (only approaching pairs, w_ij < 0)
//   Π_ij     = -α_ij s_ij v_sig,ij w_ij / (ρ_i + ρ_j),  α_ij = (α_i + α_j)/2, s_ij = (B_i + B_j)/2
//   dv_i/dt -= Σ_j m_j Π_ij ∇̄W_ij,  du_i/dt += ½ Σ_j m_j Π_ij v_ij·∇̄W_ij,  ∇̄W = (∇W(h_i) + ∇W(h_j))/2
// and the signal velocity raised to max_j v_sig,ij over approaching pairs within support.
struct ViscosityPairTerm {
    double alpha = 1;                 // α where there is no per-particle α
    double beta = 3;
    const double* alphaOf = nullptr;  // per-particle α_i (the time-dependent switch), or null
    const double* balsara = nullptr;  // per-particle Balsara factor B_i, or null (1)
    const double* density = nullptr;  // ρ_i of Π_ij (a mass-sum density), length p.total()
};

// What the effects of one evaluation contributed (the evaluator clears it before prepare()).
struct PairTerms {
    std::optional<ViscosityPairTerm> viscosity;
};

} // namespace shizuku
