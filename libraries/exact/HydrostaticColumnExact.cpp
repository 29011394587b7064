#include "core/Error.hpp"
#include "core/FieldNames.hpp"
#include "exact/ExactRegistry.hpp"
#include "exact/ExactSolution.hpp"
#include "exact/RadialHelpers.hpp"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace shizuku {

HydrostaticColumnExact::HydrostaticColumnExact(double rho0, double P0, std::array<double, 3> g, double surface)
    : rho0_(rho0), P0_(P0), surface_(surface) {
    g_ = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    if (!(rho0_ > 0 && P0_ > 0 && g_ > 0))
        throw std::invalid_argument(
            fmt::format("HydrostaticColumnExact: rho0 {}, P0 {} and |g| {} must be positive", rho0_, P0_, g_));
    for (int k = 0; k < 3; ++k) down_[k] = g[k] / g_;
}

double HydrostaticColumnExact::depth(const std::array<double, 3>& x) const {
    return surface_ + down_[0] * x[0] + down_[1] * x[1] + down_[2] * x[2];
}

std::vector<std::string> HydrostaticColumnExact::fields() const {
    return {field::density, field::pressure, field::velocity};
}

double HydrostaticColumnExact::value(const std::string& name, const std::array<double, 3>& x, double) const {
    const double d = std::max(depth(x), 0.0);
    // expm1 keeps P accurate near the surface, where exp(g d/P0) - 1 is a small difference.
    const double compression = std::expm1(g_ * d / P0_);
    if (name == field::density) return rho0_ * (1 + compression);
    if (name == field::pressure) return P0_ * rho0_ * compression;
    if (name == field::velocity) return 0;
    throw std::invalid_argument(fmt::format("HydrostaticColumnExact: no field '{}'{}; it has {}", name,
                                            didYouMean(name, fields()), joinNames(fields())));
}

namespace {
SHIZUKU_REGISTER(exactRegistry(),
    {"hydrostaticColumn",
     "the note's column at rest with the linear EOS P = P0 (rho - rho0): rho = rho0 exp(g d / P0) at depth d",
     {ParamSpec::real("rho0", 1.0, "reference density of the linear EOS").above(0),
      ParamSpec::requiredReal("P0", "stiffness of the linear EOS (P = P0 (rho - rho0))").above(0),
      ParamSpec::requiredReals("g", "gravity vector, as in uniformGravity (e.g. [0, -1])"),
      ParamSpec::requiredReal("surface", "height of the free surface along -g")},
     [](const Params& p) -> std::unique_ptr<ExactSolution> {
         try {
             return std::make_unique<HydrostaticColumnExact>(p.real("rho0"), p.real("P0"), detail::point(p, "g"),
                                                             p.real("surface"));
         } catch (const std::invalid_argument& e) {
             throw p.error("g", e.what());
         }
     }});
} // namespace

} // namespace shizuku
