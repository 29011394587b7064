#pragma once
// The equation-of-state contract. An EOS maps (density ρ, specific internal energy u) to pressure
// and sound speed; the formulations need the effective adiabatic index Γ = ρ c² / p (Y-DISPH) and
// two inverses: u from (ρ, p) to set initial conditions, and ρ from (p, u) for the Y-DISPH
// EOS reconciliation. Plugins derive from this class and register in eosRegistry().
#include "core/Registry.hpp"

#include <memory>
#include <optional>
#include <string>

namespace shizuku {

class EquationOfState {
public:
    virtual ~EquationOfState() = default;

    // Pressure P(ρ, u). Units: whatever the case uses consistently (SI for the Tillotson tables).
    virtual double pressure(double rho, double u) const = 0;
    // Adiabatic sound speed c = sqrt(∂P/∂ρ|_u + (P/ρ²) ∂P/∂u|_ρ), floored where a model says so.
    virtual double soundSpeed(double rho, double u) const = 0;

    // Γ = ρ c² / P; models where P can be 0 return +inf there (Y-DISPH cannot be used then).
    virtual double adiabaticIndex(double rho, double u) const;
    // ∂P/∂ρ at fixed u (not the adiabatic c²): how the Y-DISPH reconciliation's Y = m p / ρ(p, u)
    // responds to p, for its Newton step. Default: a central difference with step 1e-6 ρ, accurate
    // to about 1e-12 relative for a smooth P, which is all a Newton Jacobian needs.
    virtual double pressureDensityDerivative(double rho, double u) const;

    // The u ≥ uMin() with pressure(ρ, u) = p. Default: bracketed root finder on u (RootFinder.hpp),
    // started at uMin + |p - P(ρ, uMin)|/ρ; where P is not monotone, the root nearest that start.
    // Throws RunError naming the values when no such u exists (e.g. isothermal: P does not depend on u).
    // Where P does not depend on u, the default returns uMin() if p = P(ρ) within 1e-12, else throws.
    virtual double internalEnergyFromPressure(double rho, double p) const;
    // The ρ > 0 with pressure(ρ, u) = p. Default: bracketed root finder on ρ started at
    // referenceDensity(); where P is not monotone, the root nearest (in ratio) to it.
    virtual double densityFromPressure(double p, double u) const;

    // Whether P depends on u at all (false for isothermal, polytropic, linear, tait).
    virtual bool dependsOnEnergy() const { return true; }
    // A reference density for brackets and messages (ρ0 where the model has one, else 1).
    virtual double referenceDensity() const { return 1.0; }
    // The lowest specific internal energy the model accepts (the lower end of the u search).
    virtual double uMin() const { return 0.0; }

    // Capabilities: what a formulation may rely on, asked of the model instead of its class (so a
    // plugin EOS with the same property is accepted like the built-in one).
    // The constant γ where P = (γ-1) ρ u holds exactly for every (ρ, u), i.e. an ideal gas; none
    // otherwise (also for a constant Γ = ρc²/P that is not of this form, e.g. polytropic).
    // DISPH needs it: its pressure is (γ-1) q with q = Σ m u W.
    virtual std::optional<double> constantGamma() const { return std::nullopt; }
    // A liquid's properties at a free surface, derived from the contract above (so a plugin EOS
    // has them without declaring anything). Both hold only for a barotropic model (P independent
    // of u), whose pressure at rest is fixed by the density alone.
    // Whether the pressure at the reference density is 0 or below (tait, linear: P(ρ0) = 0): a
    // free surface of such a liquid is a region where P falls to 0.
    bool zeroPressureAtReference() const;
    // The pressure at `fraction` of the reference density where it is negative (the model pulls,
    // e.g. tait without noTension: B (0.6^γ - 1) at 0.6 ρ0), none where it is not.
    std::optional<double> tensionBelowReference(double fraction) const;

    // One line for the start-up log, e.g. "idealGas (gamma = 1.4)".
    virtual std::string describe() const = 0;
};

using EosRegistry = Registry<EquationOfState>;
EosRegistry& eosRegistry();

} // namespace shizuku
