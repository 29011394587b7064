// The n = 1 polytrope at rest: the self-gravitating sphere with P = K ρ², whose Lane-Emden
// equation has the closed solution θ(ξ) = sin ξ / ξ. With radius R = π a, a² = K / (2π G):
//   ρ(r) = ρ_c sin(π r / R) / (π r / R),   P = K ρ²,   K = 2 G R² / π,   M = 4 R³ ρ_c / π.
// Outside R: vacuum. For the self-gravity tutorials (tutorials/planets) and studies over the
// tree's opening angle.
#include "core/Error.hpp"
#include "core/FieldNames.hpp"
#include "exact/ExactRegistry.hpp"
#include "exact/ExactSolution.hpp"
#include "exact/RadialHelpers.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace shizuku {

namespace {

class PolytropeExact final : public ExactSolution {
public:
    PolytropeExact(double mass, double radius, double G, std::array<double, 3> centre)
        : radius_(radius), centre_(centre), K_(2 * G * radius * radius / M_PI),
          rhoC_(M_PI * mass / (4 * radius * radius * radius)) {}
    std::vector<std::string> fields() const override { return {field::density, field::pressure, field::velocity}; }
    double value(const std::string& name, const std::array<double, 3>& x, double) const override {
        std::array<double, 3> d{};
        const double r = detail::offset(x, centre_, 3, d);
        const double xi = M_PI * r / radius_;
        const double rho = r >= radius_ ? 0.0 : xi > 1e-8 ? rhoC_ * std::sin(xi) / xi : rhoC_;
        if (name == field::density) return rho;
        if (name == field::pressure) return K_ * rho * rho;
        if (name == field::velocity) return 0;
        throw std::invalid_argument(fmt::format("polytrope: no field '{}'{}; it has {}", name,
                                                didYouMean(name, fields()), joinNames(fields())));
    }
    std::optional<std::array<double, 3>> centre() const override { return centre_; }

private:
    double radius_;
    std::array<double, 3> centre_;
    double K_, rhoC_;
};

SHIZUKU_REGISTER(exactRegistry(),
    {"polytrope",
     "the n = 1 polytrope at rest (P = K rho^2, self-gravitating): rho = rho_c sin(xi)/xi, xi = pi r / R, "
     "K = 2 G R^2 / pi, rho_c = pi M / (4 R^3); vacuum outside R",
     {ParamSpec::real("mass", 1.0, "total mass M").above(0),
      ParamSpec::real("radius", 1.0, "radius R of the surface").above(0),
      ParamSpec::real("G", 1.0, "gravitational constant, as in selfGravity").above(0),
      ParamSpec::reals("centre", {0, 0, 0}, "position of the centre")},
     [](const Params& p) -> std::unique_ptr<ExactSolution> {
         return std::make_unique<PolytropeExact>(p.real("mass"), p.real("radius"), p.real("G"),
                                                 detail::point(p, "centre"));
     }});

} // namespace
} // namespace shizuku
