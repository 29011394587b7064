#pragma once
// The density a formulation with its own volume variable (Y-DISPH's Y = pV, volume SPH's V)
// starts from. A run evaluates the rates once (StepContext::startup) before Formulation::start();
// for that first evaluation such a formulation has no Y or V yet, so it sets h from the masses
// and takes, per particle, the density of the initial particles where they give one (> 0), else
// the kernel estimate Σ m_j W (KernelSum). Initial particles carry exact per-particle densities
// (a sharp contact stays sharp); a kernel estimate would smear them over 2h.
#include "sph/StepContext.hpp"

namespace shizuku {

// Overwrites Density of the real particles; call before the EOS. Idempotent: a second call
// finds the values it wrote.
void usePrescribedDensity(StepContext& ctx);

} // namespace shizuku
