#pragma once
// Equal-mass particles on concentric shells that follow a radial density profile.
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

} // namespace shizuku::hydrostatic
