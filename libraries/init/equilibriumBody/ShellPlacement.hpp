#pragma once
// Particles on concentric shells that follow a radial density profile: of equal mass
// (placeOnShells), or of a mass that varies with the enclosed mass (placeOnGradedShells, below).
//
// Each layer of the profile gets a whole number of particles n_l = round(M_l / m) of mass
// M_l / n_l (so the layers' masses are exact and a particle never straddles a density jump).
// Within a layer, shells are laid from the inside out: a shell starting at r_a is one local
// spacing s = (m / rho)^(1/3) thick, holds round(its mass / m) particles (the last shell of the
// layer takes what is left), and its particles sit on the sphere that halves the shell's mass,
// spread by a Fibonacci (golden-angle) spiral, each shell turned by its own random rotation (a
// fixed seed: the same body every time) so that the spirals of neighbouring shells do not line
// up. A first shell of one particle sits at the centre.
#include "init/equilibriumBody/HydrostaticProfile.hpp"

#include <array>
#include <functional>
#include <vector>

namespace shizuku::hydrostatic {

struct PlacedShellParticle {
    std::array<double, 3> x; // relative to the body's centre
    double r;                // its radius
    double mass;
    int layer;
};

struct ShellPlan {
    std::vector<PlacedShellParticle> particles;
    std::vector<long> perLayer; // how many particles each layer got
    long shells = 0;
};

// `particleMass` is the target mass m. A layer lighter than m / 2 gets no particle: reported in
// perLayer (0) for the caller to refuse.
ShellPlan placeOnShells(const Profile& profile, double particleMass);

// Particles whose mass varies with the mass enclosed, for a one-layer profile (powerLawSphere's
// lighter envelope): `particleMassAt(M_<)` is the target mass where M_< is enclosed. The centre
// particle, then shells from the inside out, each one local spacing (m / rho)^(1/3) thick for the
// target m at its inner edge, holding round(its mass / m) particles that share its mass exactly
// (the enclosed mass is exact at every shell); the last shell takes what is left when that is less
// than half a shell. A shell's particles are at most twice as heavy or as light as the previous
// shell's: a target that falls faster is reached a few shells later.
ShellPlan placeOnGradedShells(const Profile& profile, const std::function<double(double)>& particleMassAt);

} // namespace shizuku::hydrostatic
