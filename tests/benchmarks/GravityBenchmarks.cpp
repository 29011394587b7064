// The selfGravity tree's cost per particle (libraries/physics/selfGravity/README.md has the
// table): the walk (forces and potential of every particle) and the build, for a uniform sphere
// of N particles with 50 neighbours per softening support, at the default θ = 0.5 and at θ = 0.3,
// 0.7. Run with OMP_NUM_THREADS=1 for the per-thread figures.
#include "../unit/selfGravity/GravityBodies.hpp"

#include <benchmark/benchmark.h>

using namespace shizuku::gravity;
using namespace shizuku::gravity::testing;

namespace {

// Arguments: N, θ in hundredths.
void BM_SelfGravityTreeWalk(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const double theta = state.range(1) / 100.0;
    const Body b = uniformSphere(n);
    const Octree tree = b.tree();
    const SoftenedGravity soft(shizuku::KernelShape::CubicSpline);
    Field3 f(n);
    WalkCounts counts;
    for (auto _ : state) {
        counts = treeGravity(tree, soft, theta, 1.0, b.targets(), f.ax.data(), f.ay.data(), f.az.data(), f.phi.data());
        benchmark::DoNotOptimize(f.ax.data());
    }
    state.SetItemsProcessed(state.iterations() * n);
    state.counters["ns/particle"] = benchmark::Counter(1e-9 * static_cast<double>(n) * state.iterations(),
                                                       benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.counters["multipoles/particle"] = counts.cellsPerTarget;
    state.counters["pairs/particle"] = counts.particlesPerTarget;
}
BENCHMARK(BM_SelfGravityTreeWalk)
    ->Args({10000, 50})
    ->Args({100000, 50})
    ->Args({1000000, 50})
    ->Args({100000, 30})
    ->Args({100000, 70})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_SelfGravityTreeBuild(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const Body b = uniformSphere(n);
    Octree tree;
    for (auto _ : state) {
        tree.build(b.x.data(), b.y.data(), b.z.data(), b.m.data(), b.H.data(), n);
        benchmark::DoNotOptimize(tree.cells().data());
    }
    state.SetItemsProcessed(state.iterations() * n);
    state.counters["cells"] = static_cast<double>(tree.cells().size());
}
BENCHMARK(BM_SelfGravityTreeBuild)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

} // namespace
