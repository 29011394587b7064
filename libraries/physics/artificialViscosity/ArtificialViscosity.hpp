#pragma once
// Monaghan (1997) artificial viscosity built on the signal velocity, optionally limited in shear
// flows by the Balsara (1995) switch. Symmetric in i and j, so it conserves momentum and, with its
// heating term, total energy pair by pair. With `alphaMin` the coefficient is per particle and
// time-dependent (ViscositySwitch.hpp); `alpha` is then its maximum.
#include "core/Dictionary.hpp"
#include "core/FieldNames.hpp"
#include "physics/Effect.hpp"
#include "physics/artificialViscosity/ViscositySwitch.hpp"

#include <optional>

namespace shizuku {

class ArtificialViscosity final : public Effect {
public:
    // forceLoop: hand the pair term to the formulation's force loop where it evaluates one
    // (sph/PairTerms.hpp) and take the switches' sums from the h solve; false: a pass of its own
    // for each (the same terms, summed in another order).
    // removeGravity: a cullenDehnen switch takes self-gravity's part out of its source where the
    // case lists selfGravity (ViscositySwitch.hpp; its G comes from that effect, bindEffects).
    ArtificialViscosity(double alpha, double beta, bool balsara, std::optional<ViscositySwitch> alphaSwitch = {},
                        bool forceLoop = true, bool removeGravity = true);
    std::string type() const override { return "artificialViscosity"; }
    std::string describe() const override;
    void bind(const StateContract& formulation) override { density_ = formulation.viscosityDensity; }
    void bindEffects(const std::vector<const Effect*>& effects) override;
    // `removeGravity` was written at this entry: bindEffects refuses it where the case has no
    // selfGravity (it would do nothing).
    void removeGravityGivenAt(Dictionary entry) { removeGravityEntry_ = std::move(entry); }
    void declareFields(Particles& p) const override;
    std::vector<std::string> ghostFields() const override;
    void prepare(StepContext& ctx) override;
    void addRates(StepContext& ctx) override;
    void restored(const StepContext& ctx) override;
    std::string individualTimeStepsLimitation() const override {
        // Cullen & Dehnen difference each particle's div v between evaluations of all of them.
        return switch_ && switch_->kind() == ViscositySwitch::Kind::cullenDehnen
                   ? "its cullenDehnen switch takes d(div v)/dt from successive evaluations of every particle"
                   : "";
    }
    bool usePairTerms() override { return fused_ = forceLoop_; }
    // ∇·v and |∇×v| for the switches from the h solve (forceLoop: false: a pass of its own).
    bool readsVelocityMoments() const override { return forceLoop_ && (balsara_ || switch_); }

private:
    void computeSwitches(StepContext& ctx);
    double alpha_, beta_;
    bool balsara_;
    std::optional<ViscositySwitch> switch_;
    bool forceLoop_ = true; // asked for
    bool removeGravity_ = true;
    std::optional<Dictionary> removeGravityEntry_;
    bool fused_ = false;    // granted: the formulation's force loop evaluates the pair term
    // The density of the pair terms (the formulation's contract): a mass sum Σ m W.
    std::string density_ = field::density;
};

} // namespace shizuku
