#include "sph/KernelFrame.hpp"

#include "sph/PairLoop.hpp"

namespace shizuku {

void KernelFrame::update(const Particles& p, const Kernel& kernel) {
    computeInverseSupport(p, kernel.supportRatio(p.dim()), invH);
    withKernel(kernel, p.dim(), [&]<class K, int D>() { computeGradientNorm<K, D>(invH, gradNorm); });
}

} // namespace shizuku
