#pragma once
// The Newton step of Y-DISPH's EOS reconciliation.
//
// The note's reconciliation is a fixed point on the pressure, p -> G(p) = K Y(p), where
// Y_i(p_i) = m_i p_i / ρ_EOS(p_i, u_i) is the Y consistent with the EOS at p_i and
// (K Y)_i = Σ_j Y_j W_ij(h_i) re-estimates p. Its Jacobian is K D with D = diag(dY_i/dp_i) and
// dY/dp = (Y/p)(1 - 1/Γ_u), Γ_u = (ρ/p) ∂P/∂ρ|_u. For an error that is smooth over a kernel, K D
// acts like multiplication by 1 - 1/Γ_u, so a stiff EOS (Γ_u of 40 for Tait γ = 7 at 3 %
// compression, 1e5 near a free surface) contracts by only 1 - 1/Γ_u per iteration.
//
// Newton on H(p) = G(p) - p solves (I - K D) δ = H and moves p to p + δ. Smooth errors, which
// the fixed point barely touches, are removed in one step; errors that vary from particle to
// particle, which the fixed point already removes, are removed as before. For the ideal gas
// (Γ_u = 1, D = 0) the step is the fixed point itself.
//
// The system is solved by BiCGSTAB with a diagonal preconditioner (parallel/BiCGSTAB.hpp) over
// this process's rows: its products read the remote ghosts' D δ through the halo, its dot
// products are exact sums reduced over the processes, so a distributed run's solve, iteration
// count and residual are the serial run's bit for bit, at O(N/P + halo) work per process.
#include "sph/StepContext.hpp"

#include <vector>

namespace shizuku {

struct PressureCorrectionSolve {
    int iterations = 0;     // of the linear solver (BiCGSTAB)
    double residual = 0;    // its relative residual |A δ - H| / |H| at the end
};

// Solves (I - K D) δ = rhs over the real particles to the relative residual `tolerance` (at most
// 200 iterations). `dYdp` and `rhs` have one entry per real particle; a ghost neighbour stands for
// its owner (its column is the owner's). `invH` holds 1/H of every particle (real and ghost), as
// kernelSum leaves it. A distributed run (ctx.distribution) solves together: every process calls
// it at the same time with its own particles.
PressureCorrectionSolve solvePressureCorrection(const StepContext& ctx, const std::vector<double>& invH,
                                                const std::vector<double>& dYdp, const std::vector<double>& rhs,
                                                double tolerance, std::vector<double>& delta);

} // namespace shizuku
