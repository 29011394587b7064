#pragma once
// Tillotson EOS for rock, metal and ice (Melosh 1989 convention; doc/science.md §3):
//   η = ρ/ρ0, μ = η - 1, ν = 1/η - 1, w = u/(u0 η²) + 1
//   cold/compressed  Pc = (a + b/w) ρ u + A μ + B μ²                  if η >= 1 or u < u_iv
//   hot/expanded     Pe = a ρ u + [b ρ u / w + A μ e^(-β ν)] e^(-α ν²)  if η < 1 and u > u_cv
//   in between       linear blend in u: P = Pc + (Pe - Pc) (u - u_iv)/(u_cv - u_iv)
// α multiplies ν² and β multiplies ν (some papers swap them). P is continuous everywhere; c² is
// continuous across ρ0 but has kinks at u_iv and u_cv, where the blend weight starts and stops.
//
// c² = ∂P/∂ρ + (P/ρ²) ∂P/∂u with analytic derivatives of each branch (blend weight included),
// then floored at cFloor2 (default A/ρ0, SWIFT's choice: the expanded branch can give c² <= 0).
// An optional pressure floor clamps P from below (DISPH codes use 100 Pa to 1e7 Pa); where it
// binds P is flat, so ∂P = 0 there and only cFloor2 sets the sound speed.
//
// Both inverses use the base class's root finder. P is not monotone everywhere (the tension
// minimum near μ = -A/(2B); a large Bμ² makes cold expanded states stiffer than the blend), so
// where several states share a pressure the one nearest the search start is returned (ρ0 for ρ).
#include "eos/EquationOfState.hpp"

#include <string>
#include <vector>

namespace shizuku {

struct TillotsonParameters {
    double rho0, a, b, A, B, u0, uiv, ucv, alpha, beta;
};

// The named sets of doc/science.md's table (§3) (SI units); nullptr for an unknown name.
const TillotsonParameters* tillotsonMaterial(const std::string& name);
std::vector<std::string> tillotsonMaterialNames();

class Tillotson : public EquationOfState {
public:
    // `label` names the parameter set in describe() ("granite", "custom", ...).
    Tillotson(const TillotsonParameters& params, std::string label, double cFloor2, double pressureFloor);

    enum class Branch { Cold, Blend, Hot };
    Branch branch(double rho, double u) const;

    // P and its partial derivatives ∂P/∂ρ|u and ∂P/∂u|ρ, both floors applied to P.
    struct Derivatives {
        double p, dpdrho, dpdu;
    };
    Derivatives evaluate(double rho, double u) const;

    double pressure(double rho, double u) const override { return evaluate(rho, u).p; }
    double soundSpeed(double rho, double u) const override;
    double referenceDensity() const override { return par_.rho0; }
    std::string describe() const override;

    const TillotsonParameters& parameters() const { return par_; }
    double cFloor2() const { return cFloor2_; }
    double pressureFloor() const { return pressureFloor_; }

private:
    Derivatives cold(double rho, double u) const;
    Derivatives hot(double rho, double u) const;

    TillotsonParameters par_;
    std::string label_;
    double cFloor2_, pressureFloor_;
};

} // namespace shizuku
