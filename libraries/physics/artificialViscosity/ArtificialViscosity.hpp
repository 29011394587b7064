#pragma once
// Monaghan (1997) artificial viscosity built on the signal velocity, optionally limited in shear
// flows by the Balsara (1995) switch. Symmetric in i and j, so it conserves momentum and, with its
// heating term, total energy pair by pair. With `alphaMin` the coefficient is per particle and
// time-dependent (ViscositySwitch.hpp); `alpha` is then its maximum.
#include "core/FieldNames.hpp"
#include "physics/Effect.hpp"
#include "physics/artificialViscosity/ViscositySwitch.hpp"

#include <optional>

namespace shizuku {

class ArtificialViscosity final : public Effect {
public:
    ArtificialViscosity(double alpha, double beta, bool balsara, std::optional<ViscositySwitch> alphaSwitch = {});
    std::string type() const override { return "artificialViscosity"; }
    std::string describe() const override;
    void bind(const StateContract& formulation) override { density_ = formulation.viscosityDensity; }
    void declareFields(Particles& p) const override;
    std::vector<std::string> ghostFields() const override;
    void prepare(StepContext& ctx) override;
    void addRates(StepContext& ctx) override;
    void restored(const StepContext& ctx) override;
    std::string individualTimeStepsLimitation() const override { return ""; }

private:
    double alpha_, beta_;
    bool balsara_;
    std::optional<ViscositySwitch> switch_;
    // The density of the pair terms (the formulation's contract): a mass sum Σ m W.
    std::string density_ = field::density;
    std::vector<double> invH_;
};

} // namespace shizuku
