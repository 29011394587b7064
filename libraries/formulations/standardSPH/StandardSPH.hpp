#pragma once
// Standard (density-energy) SPH with grad-h terms (Springel & Hernquist 2002).
// See README.md in this folder for the equations and their limits.
#include "formulations/Formulation.hpp"

namespace shizuku {

class StandardSPH final : public Formulation {
public:
    std::string name() const override { return "standardSPH"; }
    std::string describe() const override;
    void declareFields(Particles& p) const override;
    // Accepts every EOS; warns (at start-up and with -validate) for a barotropic EOS with tension
    // below its reference density: at a free surface it stops the run (README, "Free surfaces").
    std::string materialsLimitation(const Materials& materials) const override;
    const double* smoothingWeights(const StepContext& ctx) override;
    bool evaluatesPairTerms() const override { return true; } // through addPressureForces
    void computeState(StepContext& ctx) override;
    std::vector<std::string> ghostFields() const override;
    void computeRates(StepContext& ctx) override;
    StateContract stateContract() const override;
    std::string individualTimeStepsLimitation() const override { return ""; }

private:
};

} // namespace shizuku
