#pragma once
// Time-dependent viscosity coefficient per particle, one of two switches.
//
// morrisMonaghan (Morris & Monaghan 1997, with the source limited as in Rosswog, Davies,
// Thielemann & Piran 2000):
//
//   dα_i/dt = -(α_i - α_min) / τ_i + S_i (α_max - α_i),   τ_i = h_i / (ℓ c_i),   S_i = max(-∇·v_i, 0)
//
// α rises to α_max within a few steps where the flow converges (shocks) and decays back to
// α_min over ℓ^-1 sound-crossing times of h elsewhere, so that shear layers (Kelvin-Helmholtz)
// and sound waves are not damped by a viscosity meant for shocks. The equation is linear in α
// with coefficients frozen over one interval, so it is advanced by its exact solution,
// α → α* + (α - α*) exp(-(1/τ + S) Δt), α* = (α_min/τ + S α_max)/(1/τ + S): unconditionally
// stable, never outside [α_min, α_max].
//
// cullenDehnen (Cullen & Dehnen 2010, MNRAS 408, 669): the source is not the convergence itself
// but its growth, the Lagrangian time derivative of ∇·v, which is large and negative only where
// a shock is about to arrive (∇·v falls from about 0 to -v_shock/h within h/v_shock), not in a
// steady or slowly converging flow:
//
//   A_i = ξ_i max(-d(∇·v_i)/dt, 0),   ξ_i = (∇·v_i)² / ((∇·v_i)² + |∇×v_i|²)   (1 where both vanish)
//   α_loc,i = max(α_min, α_max h_i² A_i / (h_i² A_i + c_i²))
//   α_i → α_loc,i at once where α_i < α_loc,i; else α_i → α_loc,i + (α_i - α_loc,i) exp(-Δt/τ_i)
//
// with the same τ_i = h_i / (ℓ c_i). ξ is the simple shear limiter (a Balsara factor squared)
// rather than Cullen & Dehnen's R-weighted one, and c_i stands for their signal velocity, as in
// Phantom (Price et al. 2018) and SWIFT's SPHENIX (Borrow et al. 2022); h_i is the smoothing
// length (twice the kernel's standard deviation), as theirs, where Cullen & Dehnen's h is the
// support H ≈ 2h, which makes α_loc four times as sensitive. d(∇·v)/dt is the finite
// difference of ∇·v between successive rate evaluations (their section 3.2 allows it), kept per
// particle in the checkpointed field PreviousVelocityDivergence; the first evaluation of a fresh
// run has no previous value and takes the derivative as 0.
//
// Self-gravity (removeGravity, cullenDehnen only): in a gravitational collapse the acceleration
// has the divergence ∇·g = -4πGρ (Poisson's equation for the resolved, kernel-softened field), so
// d(∇·v)/dt = ∇·a_hydro + ∇·g - tr((∇v)²) is negative wherever there is mass, however smooth the
// flow, and α_loc ≈ h² 4πGρ / (h² 4πGρ + c²), the kernel's size against the Jeans length squared.
// Cullen & Dehnen's indicator is meant for compression that steepens into a shock: the pressure
// (and viscous) part of ∇·a and the kinematic -tr((∇v)²), which is what makes converging
// characteristics cross. Gravity is a body force smooth on the scale of the mass distribution,
// not of h; it cannot steepen a flow by itself other than through that kinematic term. So with
// G > 0 the switch takes its source from d(∇·v)/dt - ∇·g = d(∇·v)/dt + 4πGρ_i: the rate of
// ∇·v that the hydrodynamics and the flow's own convergence make, without gravity's kick.
//
// Both advance from the time of the previous rate evaluation to the present one, and not at all
// when the time has not moved (a repeated evaluation). A restarted run starts from the
// checkpoint's α (and, for cullenDehnen, ∇·v) and time (restoredAt), so it equals an
// uninterrupted one bit for bit.
#include "core/Particles.hpp"

#include <limits>
#include <string>

namespace shizuku {

class ViscositySwitch {
public:
    enum class Kind { morrisMonaghan, cullenDehnen };
    // ∇·v at each particle's previous evaluation (cullenDehnen only).
    static constexpr const char* previousDivergence = "PreviousVelocityDivergence";

    ViscositySwitch(double alphaMin, double alphaMax, double decay, Kind kind = Kind::morrisMonaghan)
        : alphaMin_(alphaMin), alphaMax_(alphaMax), decay_(decay), kind_(kind) {}

    // cullenDehnen: remove self-gravity's ∇·g = -4πGρ from the source (G = 0: keep it, the
    // switch as Cullen & Dehnen write it); advance() then needs the density.
    void removeSelfGravity(double G) { gravityG_ = G; }
    double removedGravityG() const { return gravityG_; }

    // The fields the switch keeps besides α (declared by the effect that owns it).
    void declareFields(Particles& p) const;
    // Advances the field `alpha` of the real particles to `time`; `divergence` is ∇·v_i, `curl`
    // |∇×v_i| (cullenDehnen needs it), `density` the mass density ρ_i (cullenDehnen with
    // removeSelfGravity needs it).
    void advance(Particles& p, const char* alpha, const double* divergence, double time,
                 const double* curl = nullptr, const double* density = nullptr);
    // After a restart: α was last advanced to `time` (the checkpoint's).
    void restoredAt(double time) { lastTime_ = time; }

    double alphaMin() const { return alphaMin_; }
    double alphaMax() const { return alphaMax_; }
    double decay() const { return decay_; }
    Kind kind() const { return kind_; }
    std::string name() const { return kind_ == Kind::cullenDehnen ? "Cullen & Dehnen" : "Morris & Monaghan"; }

private:
    void advanceMorrisMonaghan(Particles& p, double* alpha, const double* div, double dt) const;
    void advanceCullenDehnen(Particles& p, double* alpha, const double* div, const double* curl, const double* rho,
                             double dt) const;
    double alphaMin_, alphaMax_, decay_;
    Kind kind_;
    double gravityG_ = 0; // > 0: self-gravity's ∇·g = -4πGρ is removed from the source
    double lastTime_ = std::numeric_limits<double>::quiet_NaN();
};

} // namespace shizuku
