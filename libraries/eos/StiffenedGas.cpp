#include "eos/StiffenedGas.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>

#include <cmath>

namespace shizuku {

double StiffenedGas::soundSpeed(double rho, double u) const {
    return std::sqrt(gamma_ * (pressure(rho, u) + pInf_) / rho);
}

double StiffenedGas::internalEnergyFromPressure(double rho, double p) const {
    // u >= 0 needs p >= -γ P∞ (the pressure at u = 0).
    if (!(rho > 0) || !std::isfinite(rho) || !std::isfinite(p) || !(p + gamma_ * pInf_ >= 0)) {
        throw RunError(fmt::format("{}: no internal energy u >= 0 gives pressure p = {:.6g} at density rho = {:.6g} "
                                   "(needs rho > 0 and p >= -gamma Pinf = {:.6g})",
                                   describe(), p, rho, -gamma_ * pInf_));
    }
    return (p + gamma_ * pInf_) / ((gamma_ - 1) * rho);
}

double StiffenedGas::densityFromPressure(double p, double u) const {
    double excess = p + gamma_ * pInf_; // = (γ-1) ρ u, so both it and u must be positive
    if (!std::isfinite(p) || !std::isfinite(u) || !(excess > 0) || !(u > 0)) {
        throw RunError(fmt::format("{}: no density rho > 0 gives pressure p = {:.6g} at internal energy u = {:.6g} "
                                   "(needs u > 0 and p > -gamma Pinf = {:.6g})",
                                   describe(), p, u, -gamma_ * pInf_));
    }
    return excess / ((gamma_ - 1) * u);
}

std::string StiffenedGas::describe() const {
    return fmt::format("stiffenedGas (gamma = {:g}, Pinf = {:g})", gamma_, pInf_);
}

SHIZUKU_REGISTER(eosRegistry(),
    {"stiffenedGas", "stiffened gas: P = (gamma-1) rho u - gamma Pinf",
     {ParamSpec::requiredReal("gamma", "adiabatic index (water: about 4.4)").above(1),
      ParamSpec::requiredReal("Pinf", "stiffening pressure (water: about 6e8 Pa)", "Pa").atLeast(0)},
     [](const Params& p) { return std::make_unique<StiffenedGas>(p.real("gamma"), p.real("Pinf")); }});

} // namespace shizuku
