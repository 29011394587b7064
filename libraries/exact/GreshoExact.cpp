#include "core/Error.hpp"
#include "core/FieldNames.hpp"
#include "exact/ExactRegistry.hpp"
#include "exact/ExactSolution.hpp"
#include "exact/RadialHelpers.hpp"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace shizuku {

GreshoExact::GreshoExact(double rho, double p0, double gamma, std::array<double, 3> centre)
    : rho_(rho), p0_(p0), gamma_(gamma), centre_(centre) {
    if (!(rho_ > 0 && gamma_ > 1))
        throw std::invalid_argument(fmt::format("GreshoExact: density {} must be positive and gamma {} above 1",
                                                rho_, gamma_));
}

double GreshoExact::azimuthalVelocity(double r) {
    if (r < 0.2) return 5 * r;
    if (r < 0.4) return 2 - 5 * r;
    return 0;
}

double GreshoExact::pressure(double r) const {
    if (r < 0.2) return p0_ + rho_ * 12.5 * r * r;
    if (r < 0.4) return p0_ + rho_ * (4 + 12.5 * r * r - 20 * r + 4 * std::log(5 * r));
    return p0_ + rho_ * (4 * std::log(2.0) - 2);
}

std::vector<std::string> GreshoExact::fields() const {
    return {field::density, field::azimuthalVelocity, field::radialVelocity, field::velocity, field::pressure,
            field::internalEnergy};
}

double GreshoExact::value(const std::string& name, const std::array<double, 3>& x, double) const {
    std::array<double, 3> d;
    const double r = detail::offset(x, centre_, 2, d); // a column along z: r in the x-y plane
    if (name == field::density) return rho_;
    if (name == field::azimuthalVelocity) return azimuthalVelocity(r);
    if (name == field::radialVelocity) return 0;
    if (name == field::velocity) return r > 0 ? -azimuthalVelocity(r) * d[1] / r : 0.0; // v_x = -v_φ sin φ
    if (name == field::pressure) return pressure(r);
    if (name == field::internalEnergy) return pressure(r) / ((gamma_ - 1) * rho_);
    throw std::invalid_argument(fmt::format("GreshoExact: no field '{}'{}; it has {}", name,
                                            didYouMean(name, fields()), joinNames(fields())));
}

namespace {
SHIZUKU_REGISTER(exactRegistry(),
    {"gresho", "Gresho-Chan vortex: steady rotation in centrifugal balance, uniform density",
     {ParamSpec::real("density", 1.0, "uniform density").above(0),
      ParamSpec::real("p0", 5.0, "pressure at the centre").atLeast(0),
      ParamSpec::real("gamma", 5.0 / 3, "adiabatic index (for InternalEnergy)").above(1),
      ParamSpec::reals("centre", {0, 0}, "centre of the vortex")},
     [](const Params& p) -> std::unique_ptr<ExactSolution> {
         return std::make_unique<GreshoExact>(p.real("density"), p.real("p0"), p.real("gamma"),
                                              detail::point(p, "centre"));
     }});
} // namespace

} // namespace shizuku
