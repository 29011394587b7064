#pragma once
// Physical (laminar) viscosity of a Newtonian fluid with constant kinematic viscosity ν, in the
// form of Morris, Fox & Zhu (1997), eq. 8 with μ = ρν:
//
//   a_i += Σ_j m_j ν (ρ_i + ρ_j) / (ρ_i ρ_j) · F_ij · v_ij,
//   F_ij  = r_ij·∇_i W̄_ij / (r_ij² + 0.01 h̄_ij²)   (≤ 0; W̄: kernel gradient averaged over h_i, h_j)
//   du_i/dt += -½ Σ_j m_j ν (ρ_i + ρ_j) / (ρ_i ρ_j) · F_ij · |v_ij|²   (viscous heating, ≥ 0)
//
// Pair-antisymmetric: momentum is conserved to round-off and, with the heating term, so is the
// total energy. With `noSlip: <wall material>` the wall particles of that material enter the
// sum with Adami, Hu & Adams (2012, eq. 23)'s extrapolated velocity v_w = 2 v_wall − ṽ_w,
// ṽ_w = Σ_f v_f W_wf / Σ_f W_wf over fluid neighbours (v_wall = 0: the walls are fixed), so the
// fluid velocity goes to zero at the wall surface, half a spacing outside the last fluid row.
// Without it every particle enters with its own velocity (fixed walls: 0), which places the
// zero of the velocity on the wall particles themselves. See README.md in this folder.
#include "core/Dictionary.hpp"
#include "physics/Effect.hpp"

#include <string>
#include <vector>

namespace shizuku {

class LaminarViscosity final : public Effect {
public:
    LaminarViscosity(double nu, std::string noSlipMaterial, Dictionary where);
    std::string type() const override { return "laminarViscosity"; }
    std::string describe() const override;
    void declareFields(Particles& p) const override;
    std::vector<std::string> ghostFields() const override;
    void checkMaterials(const Materials& materials) const override {
        if (!noSlipMaterial_.empty()) materials.index(noSlipMaterial_, where_, "noSlip");
    }
    void prepare(StepContext& ctx) override;
    void addRates(StepContext& ctx) override;
    // Explicit diffusion: Δt ≤ 0.125 h² / ν (Morris et al. 1997, eq. 16).
    double maxTimestep(const StepContext& ctx) const override;

private:
    void resolve(const StepContext& ctx);

    double nu_;
    std::string noSlipMaterial_; // empty: no wall velocity extrapolation
    Dictionary where_;
    int wallMaterial_ = -1;      // resolved on first use; -1 with no noSlip
    bool resolved_ = false;
};

} // namespace shizuku
