#pragma once
// The run-time kernel choice and the inline evaluation used by pair loops.
//
// Pair loops are templates over <Shape, Dim>; `withKernel` turns the run-time choice into that
// compile-time pair once per pass, so the inner loop has no virtual call and no branch on type.
#include "core/Registry.hpp"
#include "kernels/KernelShapes.hpp"

#include <stdexcept>
#include <string>

namespace shizuku {

// One value per entry of SHIZUKU_KERNEL_SHAPES (kernels/KernelShapes.hpp), named as its struct.
enum class KernelShape {
#define SHIZUKU_KERNEL_ENUMERATOR(K) K,
    SHIZUKU_KERNEL_SHAPES(SHIZUKU_KERNEL_ENUMERATOR)
#undef SHIZUKU_KERNEL_ENUMERATOR
};
#define SHIZUKU_KERNEL_COUNT(K) +1
inline constexpr int kernelShapeCount = 0 SHIZUKU_KERNEL_SHAPES(SHIZUKU_KERNEL_COUNT);
#undef SHIZUKU_KERNEL_COUNT

class Kernel {
public:
    explicit Kernel(KernelShape shape) : shape_(shape) {}
    virtual ~Kernel() = default;
    KernelShape shape() const { return shape_; }
    std::string name() const;
    // γ_D = H / h for this shape in D dimensions (h = twice the kernel's standard deviation).
    double supportRatio(int dim) const;

private:
    KernelShape shape_;
};

using KernelRegistry = Registry<Kernel>;
KernelRegistry& kernelRegistry();

// W and dW/dr at distance r for support H given through invH = 1/H.
template <class K, int D> inline double kernelW(double r, double invH) {
    double invHD = invH;
    if constexpr (D >= 2) invHD *= invH;
    if constexpr (D == 3) invHD *= invH;
    return kernels::norm<K, D>() * invHD * kernels::shapeF<K, D>(r * invH);
}
template <class K, int D> inline double kernelDW(double r, double invH) {
    double invHD1 = invH * invH;
    if constexpr (D >= 2) invHD1 *= invH;
    if constexpr (D == 3) invHD1 *= invH;
    return kernels::norm<K, D>() * invHD1 * kernels::shapeDF<K, D>(r * invH);
}
// ∂W/∂H at fixed r.
template <class K, int D> inline double kernelDWdH(double r, double invH) {
    double q = r * invH;
    double invHD1 = invH * invH;
    if constexpr (D >= 2) invHD1 *= invH;
    if constexpr (D == 3) invHD1 *= invH;
    return -kernels::norm<K, D>() * invHD1 * (D * kernels::shapeF<K, D>(q) + q * kernels::shapeDF<K, D>(q));
}

// Calls f.template operator()<Shape, D>() for the run-time kernel and dimension, i.e.
//   withKernel(kernel, dim, [&]<class K, int D>() { ... });
template <class F> decltype(auto) withKernel(const Kernel& kernel, int dim, F&& f) {
    auto byDim = [&]<class K>() -> decltype(auto) {
        switch (dim) {
        case 1: return f.template operator()<K, 1>();
        case 2: return f.template operator()<K, 2>();
        case 3: return f.template operator()<K, 3>();
        }
        throw std::logic_error("dimension must be 1, 2 or 3");
    };
    // One case per shape of SHIZUKU_KERNEL_SHAPES: a switch, as fast as a hand-written one.
    switch (kernel.shape()) {
#define SHIZUKU_KERNEL_CASE(K)                                                                                \
    case KernelShape::K: return byDim.template operator()<kernels::K>();
        SHIZUKU_KERNEL_SHAPES(SHIZUKU_KERNEL_CASE)
#undef SHIZUKU_KERNEL_CASE
    }
    throw std::logic_error("unknown kernel shape");
}

} // namespace shizuku
