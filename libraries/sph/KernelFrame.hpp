#pragma once
// The per-particle kernel constants of one evaluation: computed once, after the smoothing lengths
// are solved (RateEvaluator), and read by every pass of that evaluation (StepContext::frame),
// instead of each pass computing its own copy. Real and ghost particles, in storage order; valid
// until the next h solve (the formulation's afterUpdate still reads them: h does not change
// between evaluations).
#include "core/Particles.hpp"
#include "kernels/Kernel.hpp"

#include <cstddef>
#include <vector>

namespace shizuku {

struct KernelFrame {
    std::vector<double> invH;     // 1/H_i = 1/(γ h_i), so that no pair divides
    std::vector<double> gradNorm; // C_D / H_i^(D+1) of the case's kernel: dW/dr(r, H_i) = gradNorm_i f'(r/H_i)
    // From the current smoothing lengths of every slot of p (ghosts included).
    void update(const Particles& p, const Kernel& kernel);
    std::size_t bytes() const { return (invH.capacity() + gradNorm.capacity()) * sizeof(double); }
};

} // namespace shizuku
