#pragma once
// Ideal gas: P = (γ-1) ρ u, c² = γ (γ-1) u, Γ = γ. Both inverses in closed form.
#include "eos/EquationOfState.hpp"

namespace shizuku {

class IdealGas : public EquationOfState {
public:
    explicit IdealGas(double gamma) : gamma_(gamma) {}
    double gamma() const { return gamma_; }

    double pressure(double rho, double u) const override { return (gamma_ - 1) * rho * u; }
    double pressureDensityDerivative(double, double u) const override { return (gamma_ - 1) * u; }
    // u < 0 is outside the model: the NaN it gives is left for the caller's checks to catch.
    double soundSpeed(double rho, double u) const override;
    // γ exactly, also at u = 0 where ρc²/P would be 0/0.
    double adiabaticIndex(double, double) const override { return gamma_; }
    std::optional<double> constantGamma() const override { return gamma_; }
    double internalEnergyFromPressure(double rho, double p) const override;
    double densityFromPressure(double p, double u) const override;
    std::string describe() const override;

private:
    double gamma_;
};

} // namespace shizuku
