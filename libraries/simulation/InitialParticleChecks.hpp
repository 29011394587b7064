#pragma once
// What initial particles (0/particles.vtp, or another tool's file) must satisfy before a run
// starts. Without these checks a NaN position, a zero mass or an empty file surfaced many steps
// later under another name ("periodic direction 0 is 2 long...", "no positive finite cutoff",
// "time step collapsed to inf").
#include "core/Particles.hpp"

#include <filesystem>
#include <vector>

namespace shizuku {

// Throws InputError(file, 0, field, reason) naming the first particle (its id and index) and the
// field that is wrong: no particles at all; a position or any given field not finite; a mass not
// positive; an internal energy below zero; a density or smoothing length below zero (zero means
// "not given": the run computes them). `energyChecked` (Watchdog.hpp's energyCheckedMaterials)
// limits the internal-energy check to the materials whose EOS reads u; empty: every material.
void checkInitialParticles(const std::filesystem::path& file, const Particles& p,
                           const std::vector<char>& energyChecked = {});

} // namespace shizuku
