// Murnaghan (1944) equation of state for condensed matter under compression:
//
//   P(ρ) = (K0/n) [(ρ/ρ0)^n - 1],      c² = dP/dρ = (K0/ρ0) (ρ/ρ0)^(n-1)
//
// It follows from a bulk modulus K = ρ dP/dρ that grows linearly with pressure, K = K0 + n P, so
// K0 is the bulk modulus at ρ0 and n = dK/dP. P does not depend on the internal energy u.
// Units: any consistent set; with SI, rho0 in kg/m³, K0 in Pa, n dimensionless. Water: ρ0 = 1000,
// K0 = 2.2e9, n ≈ 7; rocks and metals: n ≈ 4-6.
#include "eos/EquationOfState.hpp"

#include "core/Error.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <string>

namespace {

class Murnaghan : public shizuku::EquationOfState {
public:
    Murnaghan(double rho0, double K0, double n) : rho0_(rho0), K0_(K0), n_(n) {}

    double pressure(double rho, double) const override { return K0_ / n_ * (std::pow(rho / rho0_, n_) - 1); }

    // P ignores u, so c² is dP/dρ alone; it stays positive for every ρ > 0, also in tension.
    double soundSpeed(double rho, double) const override {
        return std::sqrt(K0_ / rho0_ * std::pow(rho / rho0_, n_ - 1));
    }

    // Closed form instead of the default root finder. P → -K0/n as ρ → 0: no tension below that.
    double densityFromPressure(double p, double u) const override {
        if (!(std::isfinite(p) && p > -K0_ / n_)) {
            throw shizuku::RunError(fmt::format("{}: no density rho > 0 gives pressure p = {:.6g} (u = {:.6g}): "
                                                "the pressure is > -K0/n = {:.6g}",
                                                describe(), p, u, -K0_ / n_));
        }
        return rho0_ * std::pow(1 + n_ * p / K0_, 1 / n_);
    }

    bool dependsOnEnergy() const override { return false; }
    double referenceDensity() const override { return rho0_; }

    std::string describe() const override {
        return fmt::format("murnaghan (rho0 = {:g}, K0 = {:g}, n = {:g})", rho0_, K0_, n_);
    }

private:
    double rho0_, K0_, n_;
};

// Runs when the library is dlopen()ed, before the case's materials are read.
SHIZUKU_REGISTER(shizuku::eosRegistry(),
    {"murnaghan", "Murnaghan solid/liquid: P = (K0/n) ((rho/rho0)^n - 1), K = K0 + n P (plugin)",
     {shizuku::ParamSpec::requiredReal("rho0", "reference density (P = 0 there)", "kg/m^3").above(0),
      shizuku::ParamSpec::requiredReal("K0", "bulk modulus at rho0", "Pa").above(0),
      shizuku::ParamSpec::real("n", 7.0, "dK/dP, the pressure derivative of the bulk modulus (water ~7)")
          .above(0)
          .atMost(20)},
     [](const shizuku::Params& p) {
         return std::make_unique<Murnaghan>(p.real("rho0"), p.real("K0"), p.real("n"));
     }});

} // namespace
