#pragma once
// Exact solutions as functions of position and time, for the sampling utility and the tests: a
// case names its solution, and errors are measured field by field against `value`.
#include "exact/RiemannSolver.hpp"
#include "exact/SedovTaylor.hpp"

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace shizuku {

// Velocity components about a centre that radial solutions provide and sphSample's radial
// profile measures: along r̂ = (x - c)/|x - c| and along φ̂ = ẑ × r̂ (counter-clockwise in the
// x-y plane, with the cylindrical radius in 3D).
namespace field {
inline constexpr const char* radialVelocity = "RadialVelocity";
inline constexpr const char* azimuthalVelocity = "AzimuthalVelocity";
} // namespace field

class ExactSolution {
public:
    virtual ~ExactSolution() = default;
    // The particle fields (core/FieldNames.hpp names) this solution knows.
    virtual std::vector<std::string> fields() const = 0;
    // Field at position x, time t. Throws std::invalid_argument for a field not in fields().
    virtual double value(const std::string& field, const std::array<double, 3>& x,
                         double t) const = 0;
    // The centre of a radially symmetric solution (sphSample's radial profile measures r from
    // it unless told otherwise); none for the others.
    virtual std::optional<std::array<double, 3>> centre() const { return std::nullopt; }
};

// A shock tube along x: Density, Velocity (x component), Pressure and
// InternalEnergy = p/((γ-1)ρ) (0 in vacuum) of the exact Riemann solution.
//
// Periodic tubes have a second discontinuity: with periodicDomain = [a, b) the initial data are
// the left state on [a, x0) and the right state on [x0, b), so a (right | left) Riemann problem
// sits at a ≡ b. A point takes the solution of the discontinuity nearer to it in the periodic
// sense; this is exact as long as the two wave systems have not met. Positions outside [a, b)
// are wrapped into it.
class RiemannExact : public ExactSolution {
public:
    // Throws std::invalid_argument for invalid states (see RiemannSolver), for b <= a, or for x0
    // outside (a, b).
    RiemannExact(GasState left, GasState right, double gamma, double x0,
                 std::optional<std::pair<double, double>> periodicDomain = std::nullopt);

    std::vector<std::string> fields() const override;
    double value(const std::string& field, const std::array<double, 3>& x,
                 double t) const override;

    // The full state at position x (along the tube), time t >= 0.
    GasState state(double x, double t) const;
    const RiemannSolver& solver() const { return main_; }
    double x0() const { return x0_; }
    const std::optional<std::pair<double, double>>& periodicDomain() const { return domain_; }

private:
    RiemannSolver main_;
    std::optional<RiemannSolver> image_; // the (right | left) problem at a ≡ b
    double x0_;
    std::optional<std::pair<double, double>> domain_;
};

// The Sedov-Taylor blast (see SedovTaylor.hpp) of energy E at `centre`, t = 0, into density ρ0 at
// zero pressure: Density, Pressure, RadialVelocity, Velocity (its x component), InternalEnergy
// (p/((γ-1)ρ), 0 outside the shock and at the centre, where ρ = 0).
class SedovExact : public ExactSolution {
public:
    SedovExact(int geometry, double gamma, double energy, double rho0, std::array<double, 3> centre);
    std::vector<std::string> fields() const override;
    double value(const std::string& field, const std::array<double, 3>& x, double t) const override;
    std::optional<std::array<double, 3>> centre() const override { return centre_; }
    const SedovTaylor& blast() const { return blast_; }

private:
    SedovTaylor blast_;
    double energy_, rho0_;
    std::array<double, 3> centre_;
};

// The Gresho-Chan vortex (Gresho & Chan 1990), steady, about `centre` in the x-y plane, ρ uniform:
//   r < 0.2:        v_φ = 5r,      p = p0 + 12.5 ρ r²
//   0.2 <= r < 0.4: v_φ = 2 - 5r,  p = p0 + ρ (4 + 12.5 r² - 20 r + 4 ln(5r))
//   r >= 0.4:       v_φ = 0,       p = p0 + ρ (4 ln 2 - 2)
// (centrifugal balance dp/dr = ρ v_φ²/r; the usual case is ρ = 1, p0 = 5). Fields: Density,
// AzimuthalVelocity, RadialVelocity (0), Velocity (x component), Pressure, InternalEnergy.
class GreshoExact : public ExactSolution {
public:
    GreshoExact(double rho, double p0, double gamma, std::array<double, 3> centre);
    std::vector<std::string> fields() const override;
    double value(const std::string& field, const std::array<double, 3>& x, double t) const override;
    std::optional<std::array<double, 3>> centre() const override { return centre_; }
    static double azimuthalVelocity(double r);
    double pressure(double r) const;

private:
    double rho_, p0_, gamma_;
    std::array<double, 3> centre_;
};

// The note's column at rest (doc/science.md §1) with the linear EOS P = P0 (ρ - ρ0): at depth
// d below the free surface dP/dd = ρ g gives ρ = ρ0 exp(g d/P0), P = P0 ρ0 (exp(g d/P0) - 1).
// Gravity is the vector g (|g| its strength, down along it); the surface is at height `surface`
// along -ĝ, so d = surface + ĝ·x. Above the surface (d < 0): ρ0 and P = 0. Fields: Density,
// Pressure, Velocity (0).
class HydrostaticColumnExact : public ExactSolution {
public:
    HydrostaticColumnExact(double rho0, double P0, std::array<double, 3> g, double surface);
    std::vector<std::string> fields() const override;
    double value(const std::string& field, const std::array<double, 3>& x, double t) const override;
    double depth(const std::array<double, 3>& x) const;

private:
    double rho0_, P0_, g_;
    std::array<double, 3> down_; // ĝ
    double surface_;
};

} // namespace shizuku
