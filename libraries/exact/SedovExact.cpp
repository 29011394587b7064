#include "core/Error.hpp"
#include "core/FieldNames.hpp"
#include "exact/ExactRegistry.hpp"
#include "exact/ExactSolution.hpp"
#include "exact/RadialHelpers.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace shizuku {

SedovExact::SedovExact(int geometry, double gamma, double energy, double rho0, std::array<double, 3> centre)
    : blast_(geometry, gamma), energy_(energy), rho0_(rho0), centre_(centre) {
    if (!(energy_ > 0 && rho0_ > 0))
        throw std::invalid_argument(
            fmt::format("SedovExact: energy {} and density {} must be positive", energy_, rho0_));
}

std::vector<std::string> SedovExact::fields() const {
    return {field::density, field::pressure, field::radialVelocity, field::velocity, field::internalEnergy};
}

double SedovExact::value(const std::string& name, const std::array<double, 3>& x, double t) const {
    std::array<double, 3> d;
    // r in the blast's own geometry: |x| along x (planar), in the x-y plane, or in space.
    const double r = detail::offset(x, centre_, blast_.geometry(), d);
    const SedovTaylor::State s = blast_.state(r, t, energy_, rho0_);
    if (name == field::density) return s.rho;
    if (name == field::pressure) return s.p;
    if (name == field::radialVelocity) return s.v;
    if (name == field::velocity) return r > 0 ? s.v * d[0] / r : 0.0;
    if (name == field::internalEnergy) return s.rho > 0 ? s.p / ((blast_.gamma() - 1) * s.rho) : 0.0;
    throw std::invalid_argument(fmt::format("SedovExact: no field '{}'{}; it has {}", name,
                                            didYouMean(name, fields()), joinNames(fields())));
}

namespace {
SHIZUKU_REGISTER(exactRegistry(),
    {"sedov",
     "Sedov-Taylor point blast into cold uniform gas (self-similar solution, planar/cylindrical/spherical)",
     {ParamSpec::integer("geometry", 3, "1 planar, 2 cylindrical (a 2D case), 3 spherical").atLeast(1).atMost(3),
      ParamSpec::real("gamma", 5.0 / 3, "adiabatic index").above(1),
      ParamSpec::real("energy", 1.0, "blast energy (per unit length in 2D, per unit area in 1D)").above(0),
      ParamSpec::real("density", 1.0, "undisturbed density rho0").above(0),
      ParamSpec::reals("centre", {0, 0, 0}, "position of the blast")},
     [](const Params& p) -> std::unique_ptr<ExactSolution> {
         return std::make_unique<SedovExact>(static_cast<int>(p.integer("geometry")), p.real("gamma"),
                                             p.real("energy"), p.real("density"), detail::point(p, "centre"));
     }});
} // namespace

} // namespace shizuku
