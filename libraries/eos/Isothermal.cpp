#include "eos/Isothermal.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>

#include <cmath>

namespace shizuku {

double Isothermal::densityFromPressure(double p, double u) const {
    if (!(p > 0) || !std::isfinite(p)) {
        throw RunError(fmt::format("{}: no density rho > 0 gives pressure p = {:.6g} (u = {:.6g}; needs p > 0)",
                                   describe(), p, u));
    }
    return p / (c0_ * c0_);
}

std::string Isothermal::describe() const { return fmt::format("isothermal (c0 = {:g})", c0_); }

SHIZUKU_REGISTER(eosRegistry(),
    {"isothermal", "isothermal gas: P = c0^2 rho (independent of u)",
     {ParamSpec::requiredReal("c0", "isothermal sound speed", "m/s").above(0)},
     [](const Params& p) { return std::make_unique<Isothermal>(p.real("c0")); }});

} // namespace shizuku
