#include "kernels/Kernel.hpp"

#include <array>
#include <cmath>

namespace shizuku {

namespace {
// σ² = ∫ r² W dV / D for H = 1, by midpoint quadrature in r (the shapes are smooth polynomials).
template <class K, int D> double computeSupportRatio() {
    const int n = 20000;
    double second = 0.0;
    for (int i = 0; i < n; ++i) {
        double r = (i + 0.5) / n;
        double shell = D == 1 ? 2.0 : (D == 2 ? 2.0 * M_PI * r : 4.0 * M_PI * r * r);
        second += r * r * kernelW<K, D>(r, 1.0) * shell / n;
    }
    double sigma = std::sqrt(second / D);
    return 1.0 / (2.0 * sigma);
}

template <class K> std::array<double, 3> ratios() {
    return {computeSupportRatio<K, 1>(), computeSupportRatio<K, 2>(), computeSupportRatio<K, 3>()};
}

// Indexed by KernelShape, in the order of SHIZUKU_KERNEL_SHAPES.
const std::array<double, 3>& ratioTable(KernelShape s) {
#define SHIZUKU_KERNEL_RATIOS(K) ratios<kernels::K>(),
    static const std::array<std::array<double, 3>, kernelShapeCount> table = {
        SHIZUKU_KERNEL_SHAPES(SHIZUKU_KERNEL_RATIOS)};
#undef SHIZUKU_KERNEL_RATIOS
    return table[static_cast<int>(s)];
}

template <class K> KernelRegistry::Entry entry(KernelShape shape) {
    return {K::name, K::description, {}, [shape](const Params&) { return std::make_unique<Kernel>(shape); }};
}
} // namespace

KernelRegistry& kernelRegistry() {
    static KernelRegistry registry("kernel");
    return registry;
}

// Every shape of SHIZUKU_KERNEL_SHAPES, in the registration form of every family.
#define SHIZUKU_KERNEL_REGISTER(K) SHIZUKU_REGISTER(kernelRegistry(), entry<kernels::K>(KernelShape::K));
SHIZUKU_KERNEL_SHAPES(SHIZUKU_KERNEL_REGISTER)
#undef SHIZUKU_KERNEL_REGISTER

std::string Kernel::name() const {
    switch (shape_) {
#define SHIZUKU_KERNEL_NAME(K)                                                                                \
    case KernelShape::K: return kernels::K::name;
        SHIZUKU_KERNEL_SHAPES(SHIZUKU_KERNEL_NAME)
#undef SHIZUKU_KERNEL_NAME
    }
    return "?";
}

double Kernel::supportRatio(int dim) const { return ratioTable(shape_).at(dim - 1); }

} // namespace shizuku
