// Order-free reductions across processes, run under mpirun on 1, 2 and 3 processes:
//   - Collective::sum (core/ExactSum.hpp reduced as integers): 20 000 terms over the whole range of
//     doubles, dealt out unevenly and out of order, sum to the bits of the one-process exact sum;
//   - parallel::bicgstab on a nonsymmetric system whose rows are shared between the processes (a
//     periodic convection-diffusion stencil, rows in contiguous blocks as a curve deals particles):
//     every entry of the solution, the iteration count and the residual are the bits of the same
//     solve on one process, which each process also runs alone.
// The root prints "exact reductions ok" when every check passed on every process.
#include "core/ExactSum.hpp"
#include "parallel/BiCGSTAB.hpp"
#include "parallel/Collective.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/DistributedSearch.hpp"

#include <bit>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

using namespace shizuku;

namespace {

bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// Rows [first, first + count) of A x over N unknowns: (2 + σ) x_i - (1 + κ) x_{i-1} - (1 - κ) x_{i+1},
// with σ varying along the row index (nonsymmetric for κ ≠ 0).
class Stencil final : public parallel::DistributedOperator {
public:
    Stencil(std::size_t total, std::size_t first, std::size_t count, const parallel::Collective* ranks)
        : total_(total), first_(first), count_(count), ranks_(ranks) {}
    std::size_t rows() const override { return count_; }
    void multiply(std::span<const double> x, std::span<double> y) override {
        // The whole iterate on every process: the simplest halo, enough for a test.
        const std::vector<double> mine(x.begin(), x.end());
        const std::vector<double> all = ranks_ ? ranks_->allgather(mine) : mine;
        for (std::size_t k = 0; k < count_; ++k) {
            const std::size_t i = first_ + k;
            const double sigma = 0.01 + 0.5 * std::sin(0.37 * static_cast<double>(i)) * std::sin(0.37 * static_cast<double>(i));
            y[k] = (2 + sigma) * all[i] - (1 + kappa) * all[(i + total_ - 1) % total_] - (1 - kappa) * all[(i + 1) % total_];
        }
    }
    void sumOverProcesses(std::span<ExactSum> sums) const override {
        if (ranks_) ranks_->sum(sums);
    }
    std::vector<double> inverseDiagonal() const {
        std::vector<double> d(count_);
        for (std::size_t k = 0; k < count_; ++k) {
            const double i = static_cast<double>(first_ + k);
            d[k] = 1 / (2 + 0.01 + 0.5 * std::sin(0.37 * i) * std::sin(0.37 * i));
        }
        return d;
    }

private:
    static constexpr double kappa = 0.6;
    std::size_t total_, first_, count_;
    const parallel::Collective* ranks_;
};

// [first, first + count) of n items for rank r of s, in uneven blocks (rank r's share grows with r).
std::pair<std::size_t, std::size_t> block(std::size_t n, int r, int s) {
    const std::size_t weights = static_cast<std::size_t>(s) * (s + 1) / 2;
    std::size_t first = 0;
    for (int q = 0; q < r; ++q) first += n * (q + 1) / weights;
    const std::size_t count = r == s - 1 ? n - first : n * (r + 1) / weights;
    return {first, count};
}

} // namespace

int main(int argc, char** argv) {
    parallel::MpiSession session(argc, argv);
    const parallel::Communicator& comm = parallel::Communicator::world();
    parallel::DistributedSearch search(comm, 0.1);
    const parallel::Collective ranks(static_cast<const parallel::DistributedSearch*>(&search));
    bool ok = true;

    // Terms over the whole exponent range; rank r takes every s-th term from the end backwards.
    std::mt19937_64 rng(2026);
    std::uniform_int_distribution<int> exponent(-1070, 1000);
    std::vector<double> terms(20000);
    for (double& t : terms) t = std::ldexp((rng() & 1 ? -1.0 : 1.0) * static_cast<double>(rng() >> 11), exponent(rng) - 53);
    ExactSum all;
    all.add(terms);
    std::vector<double> mine;
    for (std::size_t k = terms.size(); k-- > 0;) {
        if (static_cast<int>(k % comm.size()) == comm.rank()) mine.push_back(terms[k]);
    }
    double partial = 0; // a reduction of naive partial sums, for comparison
    for (const double t : mine) partial += t;
    const double naive = comm.sum(partial);
    const double exact = ranks.sum(mine);
    if (!sameBits(exact, all.value())) {
        std::printf("rank %d: the distributed exact sum %.17g is not the serial %.17g\n", comm.rank(), exact, all.value());
        ok = false;
    }
    if (comm.root()) std::printf("sum of %zu terms: exact %.17g, naive reduction %.17g\n", terms.size(), exact, naive);

    // The distributed solve against the one-process solve of the same system.
    const std::size_t n = 3001;
    std::vector<double> b(n);
    for (std::size_t i = 0; i < n; ++i) b[i] = std::cos(0.05 * static_cast<double>(i)) + (i % 7 == 0 ? 1.0 : 0.0);
    Stencil serial(n, 0, n, nullptr);
    std::vector<double> xSerial(n);
    const parallel::KrylovSolve s = parallel::bicgstab(serial, serial.inverseDiagonal(), b, 1e-10, 500, xSerial);
    const auto [first, count] = block(n, comm.rank(), comm.size());
    Stencil shared(n, first, count, &ranks);
    std::vector<double> x(count);
    const std::vector<double> bMine(b.begin() + static_cast<std::ptrdiff_t>(first),
                                    b.begin() + static_cast<std::ptrdiff_t>(first + count));
    const parallel::KrylovSolve d = parallel::bicgstab(shared, shared.inverseDiagonal(), bMine, 1e-10, 500, x);
    std::size_t differ = 0;
    for (std::size_t k = 0; k < count; ++k) differ += !sameBits(x[k], xSerial[first + k]);
    if (differ != 0 || d.iterations != s.iterations || !sameBits(d.residual, s.residual)) {
        std::printf("rank %d: %zu of %zu entries differ from the serial solve; %d iterations (serial %d), residual %.17g (serial %.17g)\n",
                    comm.rank(), differ, count, d.iterations, s.iterations, d.residual, s.residual);
        ok = false;
    }
    if (!(s.residual <= 1e-10) || s.iterations < 10) {
        std::printf("the serial solve did not converge as a test of many iterations needs: %d iterations, residual %.3g\n",
                    s.iterations, s.residual);
        ok = false;
    }
    if (comm.root()) std::printf("bicgstab on %zu rows, %d processes: %d iterations, residual %.3e\n", n, comm.size(), d.iterations, d.residual);
    ok = !comm.any(!ok);
    if (comm.root() && ok) std::printf("exact reductions ok\n");
    return ok ? 0 : 1;
}
