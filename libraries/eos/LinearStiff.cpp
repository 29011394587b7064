#include "eos/LinearStiff.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>

#include <cmath>

namespace shizuku {

double LinearStiff::soundSpeed(double, double) const { return std::sqrt(P0_); }

double LinearStiff::densityFromPressure(double p, double u) const {
    if (!(p >= 0) || !std::isfinite(p)) {
        throw RunError(fmt::format("{}: no density gives pressure p = {:.6g} (u = {:.6g}): the model has no "
                                   "tension, P >= 0",
                                   describe(), p, u));
    }
    return rho0_ + p / P0_;
}

std::string LinearStiff::describe() const { return fmt::format("linear (rho0 = {:g}, P0 = {:g})", rho0_, P0_); }

SHIZUKU_REGISTER(eosRegistry(),
    {"linear", "the note's stiff EOS: P = P0 (rho - rho0) for rho >= rho0, else 0; c = sqrt(P0)",
     {ParamSpec::requiredReal("rho0", "reference density (P = 0 at and below it)", "kg/m^3").above(0),
      ParamSpec::requiredReal("P0", "stiffness dP/drho = c^2; choose >~ 100 g H for 1% compression", "m^2/s^2")
          .above(0)},
     [](const Params& p) { return std::make_unique<LinearStiff>(p.real("rho0"), p.real("P0")); }});

} // namespace shizuku
