#include "sph/KernelSum.hpp"

#include "sph/PairLoop.hpp"

namespace shizuku {

void kernelSum(const StepContext& ctx, const double* w, double* sum, double* dsumdh) {
    Particles& p = ctx.particles;
    const std::vector<double>& invH = ctx.invH();
    const double gamma = ctx.supportRatio(); // H = γ h, so ∂W/∂h = γ ∂W/∂H
    withKernel(ctx.kernel, p.dim(), [&]<class K, int D>() {
        struct Acc { double s; double ds; };
        forEachPair<K, D, Acc>(
            ctx, invH,
            [&](Acc& acc, const Pair<D>& pr) {
                const double iH = invH[pr.i];
                acc.s += w[pr.j] * kernelW<K, D>(pr.r, iH);
                acc.ds += w[pr.j] * kernelDWdH<K, D>(pr.r, iH);
            },
            [&](std::size_t i, const Acc& acc) {
                sum[i] = acc.s + w[i] * kernelW<K, D>(0.0, invH[i]);
                if (dsumdh) dsumdh[i] = gamma * (acc.ds + w[i] * kernelDWdH<K, D>(0.0, invH[i]));
            });
    });
}

} // namespace shizuku
