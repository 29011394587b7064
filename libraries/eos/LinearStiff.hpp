#pragma once
// The note's stiff linearised EOS (doc/science.md §1):
//   P = P0 (ρ - ρ0) for ρ >= ρ0,   P = 0 below (no tension: the fluid lets go instead).
// P0 has units of pressure per density, i.e. it is c². The sound speed is sqrt(P0) everywhere,
// also below ρ0 where P is flat: a flat branch would give c = 0 and an infinite time step for
// exactly the surface particles that need a finite one. Independent of u.
#include "eos/EquationOfState.hpp"

namespace shizuku {

class LinearStiff : public EquationOfState {
public:
    LinearStiff(double rho0, double P0) : rho0_(rho0), P0_(P0) {}
    double pressure(double rho, double) const override { return rho >= rho0_ ? P0_ * (rho - rho0_) : 0.0; }
    double soundSpeed(double, double) const override;
    // ρ0 + p/P0 for p > 0. For p = 0 the answer is ρ0: every ρ <= ρ0 gives P = 0 and ρ0 is the edge
    // of that branch (the density a surface particle at rest relaxes to).
    double densityFromPressure(double p, double u) const override;
    bool dependsOnEnergy() const override { return false; }
    double referenceDensity() const override { return rho0_; }
    std::string describe() const override;

private:
    double rho0_, P0_;
};

} // namespace shizuku
