// The candidate search with the cell grid and with the k-d tree of the cutoffs
// (libraries/neighbours/README.md, "Two searches"), per particle, on two clouds: a jittered
// periodic lattice with one cutoff (the grid's case) and Evrard's rho ~ 1/r sphere at t = 0, with
// cutoffs for 50 neighbours plus a 10 % skin (the grid's cells must hold the largest, the
// surface's). Counter `grid tests/particle`: what the automatic choice compares with
// NeighbourSearch::treeThreshold. Run with OMP_NUM_THREADS=1 for the per-thread figures.
#include "JitteredLattice.hpp"

#include "core/FieldNames.hpp"
#include "core/Particles.hpp"
#include "neighbours/Domain.hpp"
#include "neighbours/NeighbourSearch.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace shizuku;

namespace {

constexpr double pi = 3.14159265358979323846;

struct Cloud {
    Particles p{3};
    Domain domain;
    std::vector<double> cutoff;
};

// The benchmarks' jittered lattice (a unit periodic box, side^3 points each moved by up to 0.1
// spacing); cutoff 1.1 * 2 * h, h = 1.2348 spacing.
Cloud box(int side) {
    bench::Lattice l(side);
    Cloud c;
    c.p = std::move(l.p);
    c.domain = l.domain;
    c.cutoff.assign(l.h.size(), 1.1 * 2 * l.h[0]);
    return c;
}

// n points with M(<r) = r^2 in the unit sphere (Evrard's rho = 1 / (2 pi r)), isotropic; the
// cutoff 1.1 H with H the support holding 50 neighbours at the local density.
Cloud evrard(std::size_t n) {
    Cloud c;
    c.p.resize(n);
    c.domain.dim = 3;
    for (int k = 0; k < 3; ++k) {
        c.domain.min[k] = -4;
        c.domain.max[k] = 4;
    }
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    c.cutoff.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double r = std::max(std::sqrt(u(rng)), 1e-3), z = 2 * u(rng) - 1, phi = 2 * pi * u(rng), s = std::sqrt(1 - z * z);
        const double x[3] = {r * s * std::cos(phi), r * s * std::sin(phi), r * z};
        for (int k = 0; k < 3; ++k) c.p.component(field::position, k)[i] = x[k];
        c.p.ids()[i] = static_cast<std::int64_t>(i);
        const double rho = static_cast<double>(n) / (2 * pi * r); // particles per volume
        c.cutoff[i] = 1.1 * std::cbrt(50.0 / (rho * 4.0 / 3.0 * pi));
    }
    return c;
}

// Arguments: cloud (0: box of side 25 / 40, 1: Evrard), N in thousands (16 or 64), search (0 grid,
// 1 tree).
void BM_CandidateSearch(benchmark::State& state) {
    const std::size_t n = static_cast<std::size_t>(state.range(1)) * 1000;
    Cloud c = state.range(0) == 0 ? box(static_cast<int>(std::lround(std::cbrt(static_cast<double>(n))))) : evrard(n);
    NeighbourSearch search;
    search.setCandidateSearch(state.range(2) == 1 ? CandidateSearch::tree : CandidateSearch::grid);
    for (auto _ : state) search.prepare(c.p, c.domain, c.cutoff);
    state.SetItemsProcessed(state.iterations() * c.p.size());
    state.counters["ns/particle"] = benchmark::Counter(1e-9 * static_cast<double>(c.p.size()) * state.iterations(),
                                                       benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["candidates/particle"] = static_cast<double>(search.candidates().pairs()) / c.p.size();
    NeighbourSearch automatic;
    automatic.prepare(c.p, c.domain, c.cutoff);
    state.counters["grid tests/particle"] = automatic.gridTestsPerParticle();
}
BENCHMARK(BM_CandidateSearch)
    ->ArgsProduct({{0, 1}, {16, 64}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

} // namespace
