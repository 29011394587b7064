#pragma once
// Solid walls made of fixed boundary particles (the particles of one material, e.g. `wall`,
// which sphInit lays out with the `boxWalls` shape). See README.md in this folder.
//
// Each step, after the formulation's state and before any force:
//   P_w = [Σ_f P_f W_wf + g · Σ_f ρ_f (x_w - x_f) W_wf] / Σ_f W_wf     (Adami, Hu & Adams 2012,
//                                                                        eq. 27, fixed wall a_w = 0)
//   ρ_w = EOS_w⁻¹(P_w),  c_w = EOS_w(ρ_w)
// over the fluid neighbours f of wall particle w (W at h_w), so that the formulation's own pair
// force pushes the fluid back with the pressure the wall would have. After every rate, the wall
// particles' acceleration and rates are set to zero: they never move.
//
// `boundary: dynamic` keeps only the second part (the dynamic boundary particles of Crespo et al.
// 2007): the formulation evolves the wall particles' state like the fluid's (summation density,
// evolved V or Y), so a wall pushes back once fluid compresses it. It works with every
// formulation, DISPH and Y-DISPH included, at the price of a gap of about a spacing.
#include "core/Dictionary.hpp"
#include "physics/Effect.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace shizuku {

struct WallSettings {
    std::string material;             // the wall material's name in constant/materials
    std::array<double, 3> g{0, 0, 0}; // the body acceleration of the fluid (uniformGravity's g)
    double minPressure = 0;           // floor of P_w: a free surface must not stick to the wall
    bool adami = true;                // false: dynamic boundary (state from the formulation)
};

class Walls final : public Effect {
public:
    Walls(const WallSettings& s, Dictionary where);
    std::string type() const override { return "walls"; }
    std::string describe() const override;
    void bind(const StateContract& formulation) override { override_ = formulation.boundaryOverride; }
    void declareFields(Particles& p) const override;
    std::vector<std::string> ghostFields() const override { return ghostFields_; }
    void checkMaterials(const Materials& materials) const override;
    void prepare(StepContext& ctx) override;
    void addRates(StepContext&) override {}
    void constrainRates(StepContext& ctx) override;

    int material() const { return material_; }

private:
    void resolve(const StepContext& ctx);

    WallSettings settings_;
    Dictionary where_; // the entry in constant/physics, for errors found once materials are known
    int material_ = -1;
    // How the formulation lets a boundary set P and ρ (what else to set, which rates to hold);
    // none: Adami walls are refused.
    std::optional<BoundaryStateOverride> override_;
    std::vector<std::string> ghostFields_;
    std::vector<std::size_t> walls_; // indices of the real wall particles in this step's order
};

} // namespace shizuku
