#pragma once
// Stops a run the moment it goes bad. After each pass of a rate evaluation (the state pass: ρ, P,
// c, h; the rate pass: accelerations, dU/dt and the evolved variables' rates) and on every time
// step, any non-finite value in any field, or an impossible one (ρ ≤ 0, h ≤ 0, u < 0 where the EOS reads u, c < 0,
// Δt ≤ 0 or too small to advance t), raises a RunError naming the step, the time, the particle (id, position), its fields
// and its neighbour count. Before throwing it writes a full-precision dump into `crashDir` (if not
// empty), never into VTK/, so the output series stays as it was:
//   crashDir/crash_<step>.vtp         every field of every real particle (lossless binary)
//   crashDir/crash_<step>_particle_<id>.txt   the particle and each neighbour, every field in %.17g
// The message lists the dump's files.
#include "core/Particles.hpp"
#include "eos/Materials.hpp"
#include "neighbours/NeighbourList.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace shizuku {

// Per material (its index): whether u < 0 is impossible for it, i.e. whether its EOS reads u
// (EquationOfState::dependsOnEnergy). For a barotropic EOS (tait, linear, isothermal, polytropic)
// P ignores u, and u is only the account of the work -P dV and the heat a particle has received
// since the start, above whatever level it started at: u < 0 is then no impossible state.
std::vector<char> energyCheckedMaterials(const Materials& materials);

// `energyChecked` (from energyCheckedMaterials) limits the u < 0 check to those materials; empty:
// every material, as for a run that does not pass it.
void checkParticles(const Particles& p, const NeighbourList& pairs, std::uint64_t step, double time,
                    const char* stage, const std::filesystem::path& crashDir = {},
                    const std::vector<char>& energyChecked = {});

// The time step the integrator proposes: non-finite, ≤ 0 or too small to advance t stops the run,
// naming the particle with the shortest time scale (h/v_sig, sqrt(h/|a|) or u/|du/dt|) and which.
void checkTimestep(double dt, const Particles& p, const NeighbourList& pairs, std::uint64_t step, double time,
                   const std::filesystem::path& crashDir = {});

} // namespace shizuku
