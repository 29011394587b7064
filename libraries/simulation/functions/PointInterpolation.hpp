#pragma once
// SPH interpolation at points that are not particles (probes, gauges), over the cell grid of the
// step's neighbour search (no second search):
//
//   f(x) = Σ_j f_j V_j W(|x - x_j|, H_j) / Σ_j V_j W(|x - x_j|, H_j),    V_j = m_j / ρ_j
//
// Shepard-normalised, each particle with its own support H_j = γ h_j (the scatter form: a point
// has no h of its own). The grid's cells are at least the largest cutoff of the last build, and a
// support still fits its cutoff while the list is reused, so the 3^D cells around x hold every
// particle whose support reaches x. Only particles of the included materials count.
//
// Exactness: the normalisation makes a constant exact everywhere. A linear field f = a + b·x is
// reproduced with the error b·(x̄ - x), x̄ the kernel-weighted centre Σ V W x_j / Σ V W: zero where
// the particles lie symmetrically about x (a lattice node or cell centre of a uniform lattice),
// small inside a uniform lattice (tests/unit/simulation/PointInterpolationTest.cpp), and large
// where x is at the edge of the included particles (a free surface, a wall left out): x̄ then lies
// inside them, about 0.6 dx (0.2 of a support at η = 1.5) from a wall surface.
#include "core/Particles.hpp"
#include "kernels/Kernel.hpp"
#include "neighbours/NeighbourSearch.hpp"

#include <array>
#include <vector>

namespace shizuku {

class PointInterpolation {
public:
    // `included[m]` says whether material m takes part (materials beyond its size do not).
    // The particles, the search and the kernel must outlive the object; the search must have
    // been prepared for these particles.
    PointInterpolation(const Particles& p, const NeighbourSearch& search, const Kernel& kernel,
                       std::vector<char> included);

    // Σ_j V_j W_j at x (1 inside a uniform lattice, about 1/2 on a free surface, 0 away from the
    // particles). With `values` (component arrays, one per output), also writes the normalised
    // values to out[k] (NaN where the sum is 0: no included particle reaches x).
    double at(const std::array<double, 3>& x, const std::vector<const double*>& values = {},
              double* out = nullptr) const;

private:
    const Particles& p_;
    const NeighbourSearch& search_;
    const Kernel& kernel_;
    std::vector<char> included_;
};

} // namespace shizuku
