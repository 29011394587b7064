#pragma once
// Pressure and sound speed of every real particle from its density and energy, each through the
// EOS of its material. Shared by the formulations that take ρ as primary (standard, volume).
#include "sph/StepContext.hpp"

namespace shizuku {
void evaluateEos(StepContext& ctx);
} // namespace shizuku
