#pragma once
// Builds the initial particles of a case from system/initDict:
//
//   regions:
//     - shape: {type: box, min: [-1], max: [0]}
//       spacing: 0.001          # lattice spacing, or
//       particleMass: 5.5e-4    # equal-mass particles: spacing = (m/ρ)^(1/D) at the region's centre
//       material: gas
//       fields:
//         Density: 1                        # numbers or expressions of x, y, z
//         Pressure: 1                       # u from the material's EOS, or give InternalEnergy
//         Velocity: [0, "0.1*sin(2*pi*x)"]
//
// Regions are filled in order; a lattice point inside an earlier region is skipped, so put
// inclusions (a core, a bubble) before the region that surrounds them.
#include "core/Dictionary.hpp"
#include "core/Params.hpp"
#include "core/Particles.hpp"
#include "eos/Materials.hpp"

#include <string>
#include <vector>

namespace shizuku {

struct RegionSummary {
    std::string name;
    std::size_t particles;
    double spacing;   // smallest lattice spacing used
    double massMin, massMax;
};

// The declared keys of system/initDict (`sphSolve -help initDict`): `regions`, a list of regions,
// each with its shape (-help region NAME), material, spacing or particleMass, lattice and fields.
ParamList initDictParams();

Particles generateParticles(const Dictionary& initDict, int dim, const Materials& materials,
                            std::vector<RegionSummary>* summary = nullptr);

} // namespace shizuku
