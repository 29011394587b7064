#include "formulations/ydisph/PressureCorrection.hpp"

#include "core/FieldNames.hpp"
#include "kernels/Kernel.hpp"
#include "neighbours/NeighbourList.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>

#include <cmath>

namespace shizuku {

namespace {

using Matrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// A = I - K D: row i holds 1 - W_ii D_i on the diagonal and -W_ij(h_i) D_j for each neighbour
// within H_i (periodic images add to their owner's column).
Matrix correctionMatrix(const StepContext& ctx, const std::vector<double>& invH, const std::vector<double>& dYdp) {
    const Particles& p = ctx.particles;
    const std::size_t n = p.size();
    const int dim = p.dim();
    const double* x[3] = {p.component(field::position, 0), p.component(field::position, 1),
                          p.component(field::position, 2)};
    auto owner = [&](std::size_t j) { return j < n ? j : p.ghostOwner(j); };
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(ctx.pairs.pairs() + n);
    withKernel(ctx.kernel, dim, [&]<class K, int D>() {
        RowReader rows(ctx.pairs);
        for (std::size_t i = 0; i < n; ++i) {
            entries.emplace_back(i, i, 1.0 - kernelW<K, D>(0.0, invH[i]) * dYdp[i]);
            for (const std::size_t j : rows(i)) {
                double r2 = 0;
                for (int k = 0; k < D; ++k) r2 += (x[k][i] - x[k][j]) * (x[k][i] - x[k][j]);
                if (!(r2 * invH[i] * invH[i] < 1.0)) continue; // outside H_i: no term in p_i
                const std::size_t o = owner(j);
                entries.emplace_back(i, o, -kernelW<K, D>(std::sqrt(r2), invH[i]) * dYdp[o]);
            }
        }
    });
    Matrix a(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    a.setFromTriplets(entries.begin(), entries.end()); // sums an owner's several images
    return a;
}

} // namespace

PressureCorrectionSolve solvePressureCorrection(const StepContext& ctx, const std::vector<double>& invH,
                                                const std::vector<double>& dYdp, const std::vector<double>& rhs,
                                                double tolerance, std::vector<double>& delta) {
    const Matrix a = correctionMatrix(ctx, invH, dYdp);
    // A is not symmetric (W_ij(h_i) ≠ W_ji(h_j)): BiCGSTAB. A diagonal preconditioner measured
    // cheaper than an incomplete LU here: the factorisation cost more than the iterations it saved
    // (25-30 iterations against 2-6, at 5-10 times the time per solve).
    Eigen::BiCGSTAB<Matrix, Eigen::DiagonalPreconditioner<double>> solver;
    solver.setTolerance(tolerance);
    solver.setMaxIterations(200);
    solver.compute(a);
    const Eigen::Map<const Eigen::VectorXd> b(rhs.data(), static_cast<Eigen::Index>(rhs.size()));
    delta.resize(rhs.size());
    Eigen::Map<Eigen::VectorXd> d(delta.data(), static_cast<Eigen::Index>(delta.size()));
    d = solver.solve(b);
    return {static_cast<int>(solver.iterations()), solver.error()};
}

} // namespace shizuku
