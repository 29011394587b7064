#include "eos/Polytropic.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>

#include <cmath>

namespace shizuku {

double Polytropic::pressure(double rho, double) const { return K_ * std::pow(rho, gamma_); }

double Polytropic::soundSpeed(double rho, double) const {
    return std::sqrt(gamma_ * K_ * std::pow(rho, gamma_ - 1));
}

double Polytropic::densityFromPressure(double p, double u) const {
    if (!(p > 0) || !std::isfinite(p)) {
        throw RunError(fmt::format("{}: no density rho > 0 gives pressure p = {:.6g} (u = {:.6g}; needs p > 0)",
                                   describe(), p, u));
    }
    return std::pow(p / K_, 1 / gamma_);
}

std::string Polytropic::describe() const { return fmt::format("polytropic (K = {:g}, gamma = {:g})", K_, gamma_); }

SHIZUKU_REGISTER(eosRegistry(),
    {"polytropic", "polytrope: P = K rho^gamma (independent of u)",
     {ParamSpec::requiredReal("K", "polytropic constant", "Pa / (kg/m^3)^gamma").above(0),
      ParamSpec::real("gamma", 5.0 / 3.0, "polytropic exponent").above(1)},
     [](const Params& p) { return std::make_unique<Polytropic>(p.real("K"), p.real("gamma")); }});

} // namespace shizuku
