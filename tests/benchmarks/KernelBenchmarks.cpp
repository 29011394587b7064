// Micro-benchmarks (Google Benchmark): kernel evaluation, neighbour search, smoothing length
// and the formulation passes on a uniform periodic box.
#include "BoxCase.hpp"
#include "JitteredLattice.hpp"

#include "core/FieldNames.hpp"
#include "kernels/Kernel.hpp"
#include "neighbours/NeighbourSearch.hpp"
#include "neighbours/SmoothingLength.hpp"
#include "simulation/Simulation.hpp"

#include <random>

#include <spdlog/spdlog.h>

#include <benchmark/benchmark.h>

using namespace shizuku;
using shizuku::bench::Lattice;

namespace {

template <class K, int D> void BM_KernelGradient(benchmark::State& state) {
    std::vector<double> r(4096);
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = (i + 0.5) / r.size();
    double sum = 0;
    for (auto _ : state) {
        for (double x : r) sum += kernelDW<K, D>(x, 1.0);
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(state.iterations() * r.size());
}
BENCHMARK(BM_KernelGradient<kernels::CubicSpline, 3>);
BENCHMARK(BM_KernelGradient<kernels::QuinticSpline, 3>);
BENCHMARK(BM_KernelGradient<kernels::WendlandC2, 3>);
BENCHMARK(BM_KernelGradient<kernels::WendlandC4, 3>);

// Neighbour search from scratch (wrap, sort, images, grid, candidate list with a 10 % skin),
// per particle; what a list rebuild costs.
void BM_NeighbourRebuild(benchmark::State& state) {
    Lattice l(static_cast<int>(state.range(0)));
    const double gamma = Kernel(KernelShape::CubicSpline).supportRatio(3);
    std::vector<double> cutoff(l.h.size(), 1.1 * gamma * l.h[0]);
    NeighbourSearch search;
    for (auto _ : state) search.prepare(l.p, l.domain, cutoff);
    state.SetItemsProcessed(state.iterations() * l.p.size());
    state.counters["candidates/particle"] = static_cast<double>(search.candidates().pairs()) / l.p.size();
}
BENCHMARK(BM_NeighbourRebuild)->Arg(32)->Unit(benchmark::kMillisecond);

// The density pass: the Newton solve for h (start value: the solution of the previous call,
// as in a run) over the candidate list.
void BM_SmoothingLength(benchmark::State& state) {
    Lattice l(static_cast<int>(state.range(0)));
    Kernel kernel(KernelShape::CubicSpline);
    const double gamma = kernel.supportRatio(3);
    std::vector<double> cutoff(l.h.size(), 1.1 * gamma * l.h[0]);
    NeighbourSearch search;
    search.prepare(l.p, l.domain, cutoff);
    SmoothingLengthSettings set;
    set.eta = 1.2348;
    const std::size_t total = l.p.total();
    std::vector<double> h(total, l.h[0]), s(total), ds(total);
    SmoothingLengthReport r = solveSmoothingLength(l.p, search, kernel, l.p.scalar(field::mass), set, h.data(),
                                                   s.data(), ds.data());
    // Perturb by 1e-3, as a step changes h: the solve then takes its usual iterations.
    for (auto _ : state) {
        state.PauseTiming();
        for (std::size_t i = 0; i < l.p.size(); ++i) h[i] *= 1.001;
        state.ResumeTiming();
        r = solveSmoothingLength(l.p, search, kernel, l.p.scalar(field::mass), set, h.data(), s.data(), ds.data());
    }
    state.SetItemsProcessed(state.iterations() * l.p.size());
    state.counters["iterations"] = r.maxIterations;
    state.counters["neighbours"] = static_cast<double>(r.neighbours) / l.p.size();
}
BENCHMARK(BM_SmoothingLength)->Arg(32)->Unit(benchmark::kMillisecond);

// One full rate evaluation of a 3D box of 32³ particles, per stage through the run's own timers.
void BM_RateEvaluation(benchmark::State& state, const char* formulation, int dim, int perSide) {
    spdlog::set_level(spdlog::level::warn);
    auto dir = bench::writeBoxCase(dim, perSide, formulation, dim == 3 ? 1.2348 : 1.2);
    Case c(dir);
    Simulation sim(c);
    sim.initialise();
    for (auto _ : state) sim.computeRates();
    state.SetItemsProcessed(state.iterations() * sim.particles().size());
    for (const auto& stage : sim.timers().stages()) {
        state.counters[stage] = benchmark::Counter(sim.timers().seconds(stage) / (state.iterations() + 2) /
                                                   sim.particles().size() * 1e9);
    }
    std::filesystem::remove_all(dir.parent_path());
}
// Counters: ns per particle per evaluation of each stage ("smoothing length" is the density
// pass, "forces" the formulation's force pass).
BENCHMARK_CAPTURE(BM_RateEvaluation, standardSPH_3D_32, "standardSPH", 3, 32)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RateEvaluation, disph_3D_32, "disph", 3, 32)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RateEvaluation, ydisph_3D_32, "ydisph", 3, 32)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RateEvaluation, volume_3D_32, "volume", 3, 32)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RateEvaluation, standardSPH_2D_128, "standardSPH", 2, 128)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RateEvaluation, disph_2D_128, "disph", 2, 128)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
