#include "eos/IdealGas.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>

#include <cmath>

namespace shizuku {

double IdealGas::soundSpeed(double, double u) const { return std::sqrt(gamma_ * (gamma_ - 1) * u); }

double IdealGas::internalEnergyFromPressure(double rho, double p) const {
    if (!(rho > 0) || !(p >= 0) || !std::isfinite(rho) || !std::isfinite(p)) {
        throw RunError(fmt::format("{}: no internal energy u >= 0 gives pressure p = {:.6g} at density rho = {:.6g} "
                                   "(needs rho > 0 and p >= 0)",
                                   describe(), p, rho));
    }
    return p / ((gamma_ - 1) * rho);
}

double IdealGas::densityFromPressure(double p, double u) const {
    // p = 0 would need ρ = 0, and u = 0 gives P = 0 for every ρ: neither has a unique ρ > 0.
    if (!(p > 0) || !(u > 0) || !std::isfinite(p) || !std::isfinite(u)) {
        throw RunError(fmt::format("{}: no density rho > 0 gives pressure p = {:.6g} at internal energy u = {:.6g} "
                                   "(needs p > 0 and u > 0)",
                                   describe(), p, u));
    }
    return p / ((gamma_ - 1) * u);
}

std::string IdealGas::describe() const { return fmt::format("idealGas (gamma = {:g})", gamma_); }

SHIZUKU_REGISTER(eosRegistry(),
    {"idealGas", "ideal gas: P = (gamma-1) rho u",
     {ParamSpec::real("gamma", 5.0 / 3.0, "adiabatic index (5/3 monatomic, 7/5 diatomic)").above(1)},
     [](const Params& p) { return std::make_unique<IdealGas>(p.real("gamma")); }});

} // namespace shizuku
