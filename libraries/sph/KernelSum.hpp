#pragma once
// s_i = Σ_j w_j W(r_ij, h_i), self included, and ∂s_i/∂h_i at fixed positions: the sum the
// smoothing-length solve makes (KernelSum, KernelSumDh), but for any weight and over the step's
// pair list. Used where a formulation needs a second kernel sum at the h already solved:
// Y-DISPH's generalised weight Z = p^α V, and its EOS reconciliation after Y changed.
#include "sph/StepContext.hpp"

#include <vector>

namespace shizuku {

// `w` has length p.total() with current ghost values; `sum` (and `dsumdh` unless null) get the
// real particles' values.
void kernelSum(const StepContext& ctx, const double* w, double* sum, double* dsumdh = nullptr);

} // namespace shizuku
