// parallel::bicgstab on one process: it solves a nonsymmetric sparse system to its tolerance,
// as Eigen's BiCGSTAB (the iteration it reproduces, with exact dot products) does, keeps its
// iteration cap and reports the true relative residual. tests/mpi/ExactSumMpi.cpp checks the
// same solve shared between processes against this one, bit for bit.
#include "parallel/BiCGSTAB.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <omp.h>
#include <vector>

using namespace shizuku;

namespace {

using Matrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

// A 2D convection-diffusion stencil on an m × m grid (nonsymmetric, diagonally dominant).
Matrix convectionDiffusion(int m) {
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < m; ++i) {
        for (int j = 0; j < m; ++j) {
            const int row = i * m + j;
            t.emplace_back(row, row, 4.2 + 0.3 * std::sin(row));
            if (i > 0) t.emplace_back(row, row - m, -1.5);
            if (i < m - 1) t.emplace_back(row, row + m, -0.5);
            if (j > 0) t.emplace_back(row, row - 1, -1.3);
            if (j < m - 1) t.emplace_back(row, row + 1, -0.7);
        }
    }
    Matrix a(m * m, m * m);
    a.setFromTriplets(t.begin(), t.end());
    return a;
}

class Rows final : public parallel::DistributedOperator {
public:
    explicit Rows(const Matrix& a) : a_(a) {}
    std::size_t rows() const override { return static_cast<std::size_t>(a_.rows()); }
    void multiply(std::span<const double> x, std::span<double> y) override {
        const Eigen::Map<const Eigen::VectorXd> xv(x.data(), a_.cols());
        Eigen::Map<Eigen::VectorXd>(y.data(), a_.rows()) = a_ * xv;
    }
    void sumOverProcesses(std::span<ExactSum>) const override {} // one process
    std::vector<double> inverseDiagonal() const {
        std::vector<double> d(rows());
        for (Eigen::Index i = 0; i < a_.rows(); ++i) d[static_cast<std::size_t>(i)] = 1 / a_.coeff(i, i);
        return d;
    }

private:
    const Matrix& a_;
};

std::vector<double> rightHandSide(std::size_t n) {
    std::vector<double> b(n);
    for (std::size_t i = 0; i < n; ++i) b[i] = std::cos(0.1 * static_cast<double>(i)) + 1e-3 * static_cast<double>(i % 5);
    return b;
}

double norm(const std::vector<double>& v) {
    double s = 0;
    for (const double x : v) s += x * x;
    return std::sqrt(s);
}

// |b - A x| / |b| with A x made by Eigen.
double relativeResidual(Rows& a, const std::vector<double>& x, const std::vector<double>& b) {
    std::vector<double> r(b.size());
    a.multiply(x, r);
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = b[i] - r[i];
    return norm(r) / norm(b);
}

struct Solved {
    parallel::KrylovSolve solve;
    std::vector<double> x, b;
    double trueResidual; // |b - A x| / |b|, recomputed
};
// The 30 × 30 stencil's system solved by parallel::bicgstab.
Solved solveStencil(const Matrix& a, double tolerance, int maxIterations) {
    Rows rows(a);
    Solved s{{}, std::vector<double>(900), rightHandSide(900), 0.0};
    s.solve = parallel::bicgstab(rows, rows.inverseDiagonal(), s.b, tolerance, maxIterations, s.x);
    s.trueResidual = relativeResidual(rows, s.x, s.b);
    return s;
}

} // namespace

TEST(BiCGSTAB, SolvesANonsymmetricSystemAsEigenDoes) {
    const Matrix a = convectionDiffusion(30);
    const Solved solved = solveStencil(a, 1e-10, 200);
    const parallel::KrylovSolve& s = solved.solve;
    const std::vector<double>& x = solved.x;
    EXPECT_GT(s.iterations, 5);
    EXPECT_LE(s.residual, 1e-10);
    // The reported residual is the recursive one; the true one agrees with it to round-off.
    EXPECT_NEAR(solved.trueResidual, s.residual, 1e-12);

    Eigen::BiCGSTAB<Matrix, Eigen::DiagonalPreconditioner<double>> eigen;
    eigen.setTolerance(1e-10);
    eigen.setMaxIterations(200);
    eigen.compute(a);
    const Eigen::VectorXd xe = eigen.solve(Eigen::Map<const Eigen::VectorXd>(solved.b.data(), 900));
    // The same iteration with other round-off in its dot products.
    EXPECT_LE(std::abs(static_cast<int>(eigen.iterations()) - s.iterations), 1);
    std::vector<double> difference(900), eigenX(xe.data(), xe.data() + 900);
    for (std::size_t i = 0; i < 900; ++i) difference[i] = x[i] - eigenX[i];
    EXPECT_LT(norm(difference) / norm(eigenX), 1e-9);
}

TEST(BiCGSTAB, TheSameBitsWithOneAndTwoThreads) {
    // 4900 rows: the dot products are shared between the threads in chunks of 4096.
    const Matrix a = convectionDiffusion(70);
    const std::vector<double> b = rightHandSide(4900);
    Rows rows(a);
    auto solve = [&](int threads) {
        omp_set_num_threads(threads);
        std::vector<double> x(4900);
        const parallel::KrylovSolve s = parallel::bicgstab(rows, rows.inverseDiagonal(), b, 1e-10, 300, x);
        return std::make_pair(s, x);
    };
    const auto [one, xOne] = solve(1);
    const auto [two, xTwo] = solve(2);
    omp_set_num_threads(1);
    EXPECT_GT(one.iterations, 5);
    EXPECT_EQ(one.iterations, two.iterations);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(one.residual), std::bit_cast<std::uint64_t>(two.residual));
    std::size_t differ = 0;
    for (std::size_t i = 0; i < xOne.size(); ++i) differ += std::bit_cast<std::uint64_t>(xOne[i]) != std::bit_cast<std::uint64_t>(xTwo[i]);
    EXPECT_EQ(differ, 0u);
}

TEST(BiCGSTAB, StopsAtItsIterationCap) {
    const Solved solved = solveStencil(convectionDiffusion(30), 1e-14, 3);
    EXPECT_EQ(solved.solve.iterations, 3);
    EXPECT_GT(solved.solve.residual, 1e-6);
    EXPECT_NEAR(solved.trueResidual, solved.solve.residual, 1e-12);
}

TEST(BiCGSTAB, ZeroRightHandSideGivesZero) {
    const Matrix a = convectionDiffusion(5);
    Rows rows(a);
    std::vector<double> x(25, 7.0), b(25, 0.0);
    const parallel::KrylovSolve s = parallel::bicgstab(rows, rows.inverseDiagonal(), b, 1e-6, 200, x);
    EXPECT_EQ(s.iterations, 0);
    EXPECT_EQ(s.residual, 0.0);
    for (const double v : x) EXPECT_EQ(v, 0.0);
}

TEST(BiCGSTAB, RefusesVectorsOfAnotherLength) {
    const Matrix a = convectionDiffusion(5);
    Rows rows(a);
    std::vector<double> x(24), b(25, 1.0);
    EXPECT_THROW(parallel::bicgstab(rows, rows.inverseDiagonal(), b, 1e-6, 200, x), std::invalid_argument);
}
