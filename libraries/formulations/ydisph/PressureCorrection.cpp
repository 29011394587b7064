#include "formulations/ydisph/PressureCorrection.hpp"

#include "core/FieldNames.hpp"
#include "kernels/Kernel.hpp"
#include "neighbours/NeighbourList.hpp"
#include "parallel/BiCGSTAB.hpp"
#include "parallel/Collective.hpp"

#include <cmath>
#include <cstdint>
#include <span>

namespace shizuku {

namespace {

// BiCGSTAB's iteration cap. A diagonal preconditioner measured cheaper than an incomplete LU
// here: the factorisation cost more than the iterations it saved (25-30 iterations against 2-6,
// at 5-10 times the time per solve), and it would not split between processes.
constexpr int maxLinearIterations = 200;

// This process's rows of A = I - K D, without forming A:
//   (A x)_i = x_i - Σ_j W_ij(h_i) (D x)_j
// over particle i itself and then its neighbours within H_i, in row order. The row order is the
// serial run's on any number of processes (parallel/README.md), so each row's sum is the serial
// run's bits. A periodic image stands for its owner (its column is the owner's); a remote ghost
// holds its owner's (D x) from the halo, refreshed at every product.
class CorrectionOperator final : public parallel::DistributedOperator {
public:
    CorrectionOperator(const StepContext& ctx, const parallel::Collective& ranks, const std::vector<double>& invH,
                       const std::vector<double>& dYdp)
        : p_(ctx.particles), ranks_(ranks), dYdp_(dYdp), n_(ctx.particles.size()), dx_(ctx.particles.total(), 0.0) {
        const Particles& p = p_;
        const int dim = p.dim();
        const double* x[3] = {p.component(field::position, 0), p.component(field::position, 1),
                              p.component(field::position, 2)};
        start_.reserve(n_ + 1);
        column_.reserve(ctx.pairs.pairs() + n_);
        weight_.reserve(ctx.pairs.pairs() + n_);
        withKernel(ctx.kernel, dim, [&]<class K, int D>() {
            RowReader rows(ctx.pairs);
            for (std::size_t i = 0; i < n_; ++i) {
                start_.push_back(column_.size());
                column_.push_back(static_cast<std::uint32_t>(i));
                weight_.push_back(kernelW<K, D>(0.0, invH[i]));
                for (const std::size_t j : rows(i)) {
                    double r2 = 0;
                    for (int k = 0; k < D; ++k) r2 += (x[k][i] - x[k][j]) * (x[k][i] - x[k][j]);
                    if (!(r2 * invH[i] * invH[i] < 1.0)) continue; // outside H_i: no term in p_i
                    column_.push_back(static_cast<std::uint32_t>(standsFor(j)));
                    weight_.push_back(kernelW<K, D>(std::sqrt(r2), invH[i]));
                }
            }
            start_.push_back(column_.size());
        });
        // The preconditioner: 1 / A_ii, A_ii = 1 - Σ W_ii D_i over i itself and its own images.
        inverseDiagonal_.resize(n_);
        for (std::size_t i = 0; i < n_; ++i) {
            double a = 1;
            for (std::size_t k = start_[i]; k < start_[i + 1]; ++k) {
                if (column_[k] == i) a -= weight_[k] * dYdp[i];
            }
            inverseDiagonal_[i] = a != 0 ? 1 / a : 1;
        }
    }

    std::size_t rows() const override { return n_; }
    const std::vector<double>& inverseDiagonal() const { return inverseDiagonal_; }

    // Each row's sum is its own, so threads (for many rows) change no bit.
    void multiply(std::span<const double> x, std::span<double> y) override {
        for (std::size_t i = 0; i < n_; ++i) dx_[i] = dYdp_[i] * x[i];
        ranks_.toRemoteGhosts(p_, dx_);
#pragma omp parallel for schedule(static) if (n_ > 4096)
        for (std::size_t i = 0; i < n_; ++i) {
            double sum = x[i];
            for (std::size_t k = start_[i]; k < start_[i + 1]; ++k) sum -= weight_[k] * dx_[column_[k]];
            y[i] = sum;
        }
    }

    void sumOverProcesses(std::span<ExactSum> sums) const override { ranks_.sum(sums); }

private:
    // The slot whose (D x) slot j reads: a real particle's own, a periodic image's owner's, a
    // remote ghost's own (its owner's value, sent by the halo).
    std::size_t standsFor(std::size_t j) const {
        if (j < n_) return j;
        const std::size_t owner = p_.ghostOwner(j);
        return owner == Particles::remoteOwner ? j : owner;
    }

    const Particles& p_;
    const parallel::Collective& ranks_;
    const std::vector<double>& dYdp_;
    std::size_t n_;
    std::vector<std::size_t> start_;    // row i's terms: [start_[i], start_[i + 1])
    std::vector<std::uint32_t> column_; // per term: the slot of dx_ it reads (above)
    std::vector<double> weight_;        // per term: W_ij(h_i)
    std::vector<double> inverseDiagonal_;
    std::vector<double> dx_; // D x per slot: the real particles' own, the remote ghosts' from the halo
};

} // namespace

PressureCorrectionSolve solvePressureCorrection(const StepContext& ctx, const std::vector<double>& invH,
                                                const std::vector<double>& dYdp, const std::vector<double>& rhs,
                                                double tolerance, std::vector<double>& delta) {
    const parallel::Collective ranks(ctx.distribution);
    CorrectionOperator a(ctx, ranks, invH, dYdp);
    delta.resize(ctx.particles.size());
    const parallel::KrylovSolve s = parallel::bicgstab(a, a.inverseDiagonal(), rhs, tolerance, maxLinearIterations, delta);
    return {s.iterations, s.residual};
}

} // namespace shizuku
