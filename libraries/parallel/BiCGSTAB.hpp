#pragma once
// BiCGSTAB (van der Vorst 1992) with a diagonal preconditioner, over a linear system whose rows
// are shared between the processes of a distributed run, with the same bits on any number of
// processes.
//
// The solver sees only this process's rows: a product y = A x of its rows (the operator fetches
// the other processes' entries of x its rows read: a halo refresh of the iterate), and sums over
// every process. Every dot product and norm is exact: each product a_i·b_i is added exactly
// (ExactSum::addProducts: the integer product of the significands), the sum is reduced across the
// processes as integers and rounded once. So a dot product does not depend on how the rows are
// shared or in which order they are added, the vector updates are element by element, and a
// product A x is each row's own sum: given the same rows in the same order, every iterate, the
// iteration count and the residual are the same bits on one process or many, and with any
// number of threads (long vectors' dot products are shared between them in chunks, each into
// its own exact accumulator).
//
// The iteration is Eigen's (Eigen/src/IterativeLinearSolvers/BiCGSTAB.h, which this replaces):
// x0 = 0, stop when |r|² <= tol² |b|² or after maxIterations, a restart with r0 = r when
// r0·r becomes too small, and the reported residual |r| / |b|.
#include "core/ExactSum.hpp"

#include <cstddef>
#include <span>

namespace shizuku::parallel {

// This process's rows of A.
class DistributedOperator {
public:
    virtual ~DistributedOperator() = default;
    virtual std::size_t rows() const = 0;
    // y = A x on this process's rows; x: this process's unknowns, one per row.
    virtual void multiply(std::span<const double> x, std::span<double> y) = 0;
    // Each accumulator becomes the sum of its counterparts over every process (nothing on one).
    virtual void sumOverProcesses(std::span<ExactSum> sums) const = 0;
};

struct KrylovSolve {
    int iterations = 0;
    double residual = 0; // |b - A x| / |b| at the end (0 for b = 0, where x = 0)
};

// Solves A x = b (b, x: this process's rows) to |b - A x| <= tolerance |b|, with the
// preconditioner M^-1 = diag(inverseDiagonal).
KrylovSolve bicgstab(DistributedOperator& a, std::span<const double> inverseDiagonal, std::span<const double> b,
                     double tolerance, int maxIterations, std::span<double> x);

} // namespace shizuku::parallel
