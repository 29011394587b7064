#pragma once
// The grad-h factor of a volume estimate ΔV_i = w_i / s_i whose kernel sum s_i = Σ_j w_j W(h_i)
// also sets h_i (h_i^D s_i = η^D w_i): f_i = [1 + (h_i / (D s_i)) ∂s_i/∂h_i]^-1, so that
// ds_i/dt = f_i Σ_j w_j v_ij·∇_i W_ij(h_i) is the exact time derivative of s_i(x(t), h_i(t)).
namespace shizuku {

inline double gradHFactor(double h, double s, double dsdh, int dim) {
    const double denom = 1.0 + h * dsdh / (dim * s);
    // Bounded as in StandardSPH: where h is capped the constraint does not hold and denom may
    // approach 0; a factor of at most 10 keeps such (isolated) particles finite.
    return denom > 0.1 ? 1.0 / denom : 10.0;
}

} // namespace shizuku
