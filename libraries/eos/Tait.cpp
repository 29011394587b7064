#include "eos/Tait.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>

#include <cmath>

namespace shizuku {

Tait::Tait(double rho0, double c0, double gamma, bool noTension)
    : rho0_(rho0), c0_(c0), gamma_(gamma), B_(rho0 * c0 * c0 / gamma), noTension_(noTension) {}

double Tait::pressure(double rho, double) const {
    double p = B_ * (std::pow(rho / rho0_, gamma_) - 1);
    return noTension_ && p < 0 ? 0.0 : p;
}

double Tait::soundSpeed(double rho, double) const { return c0_ * std::sqrt(std::pow(rho / rho0_, gamma_ - 1)); }

double Tait::densityFromPressure(double p, double u) const {
    // P -> -B as ρ -> 0, so p <= -B has no ρ > 0; with noTension nothing below 0 is reachable.
    double lowest = noTension_ ? 0.0 : -B_;
    bool ok = std::isfinite(p) && (noTension_ ? p >= 0 : p > -B_);
    if (!ok) {
        throw RunError(fmt::format("{}: no density rho > 0 gives pressure p = {:.6g} (u = {:.6g}): the model's "
                                   "pressure is {} {:.6g}",
                                   describe(), p, u, noTension_ ? ">=" : ">", lowest));
    }
    return rho0_ * std::pow(p / B_ + 1, 1 / gamma_);
}

std::string Tait::describe() const {
    return fmt::format("tait (rho0 = {:g}, c0 = {:g}, gamma = {:g}{})", rho0_, c0_, gamma_,
                       noTension_ ? ", noTension" : "");
}

SHIZUKU_REGISTER(eosRegistry(),
    {"tait", "Tait/Cole liquid: P = B ((rho/rho0)^gamma - 1), B = rho0 c0^2 / gamma",
     {ParamSpec::requiredReal("rho0", "reference density (P = 0 there)", "kg/m^3").above(0),
      ParamSpec::requiredReal("c0", "sound speed at rho0 (about 10 v_max for weak compressibility)", "m/s")
          .above(0),
      ParamSpec::real("gamma", 7.0, "exponent (7 for water)").above(1),
      ParamSpec::flag("noTension", false, "clamp the pressure at 0 below rho0")},
     [](const Params& p) {
         return std::make_unique<Tait>(p.real("rho0"), p.real("c0"), p.real("gamma"), p.flag("noTension"));
     }});

} // namespace shizuku
