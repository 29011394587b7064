#pragma once
// Smoothing-kernel shapes, written in q = r/H with compact support H (Dehnen & Aly 2012 form):
//   W(r, H) = C_D / H^D · f(q),   q = r/H ∈ [0, 1].
// The smoothing length h is the kernel's own scale: H = γ_D h, with γ_D chosen so that h is twice
// the kernel's standard deviation (SWIFT's convention), so η means the same resolution for every
// kernel. Each shape is a struct with static inline functions so pair loops inline and vectorise.
//
// A new shape is a struct here (name, description, norm1..3, f/df or fD/dfD) and one entry in
// SHIZUKU_KERNEL_SHAPES at the bottom: the KernelShape enum, the dispatch to the templated pair
// loops (withKernel), the names, support ratios and registrations are generated from that list.
#include <cmath>

namespace shizuku::kernels {

namespace detail {
inline double cube(double x) { return x * x * x; }
inline double pos(double x) { return x > 0 ? x : 0.0; }
inline double pow4(double x) { double y = x * x; return y * y; }
inline double pow5(double x) { return pow4(x) * x; }
} // namespace detail

// M4 cubic spline, f(q) = (1-q)³ - 4(1/2-q)³ (positive parts), so f(0) = 1/2.
struct CubicSpline {
    static constexpr const char* name = "cubicSpline";
    static constexpr const char* description = "M4 cubic spline (Monaghan & Lattanzio 1985)";
    static constexpr double norm1 = 8.0 / 3.0, norm2 = 80.0 / (7.0 * M_PI), norm3 = 16.0 / M_PI;
    static inline double f(double q) {
        using namespace detail;
        double a = pos(1.0 - q), b = pos(0.5 - q);
        return cube(a) - 4.0 * cube(b);
    }
    static inline double df(double q) {
        using namespace detail;
        double a = pos(1.0 - q), b = pos(0.5 - q);
        return -3.0 * a * a + 12.0 * b * b;
    }
};

// M6 quintic spline.
struct QuinticSpline {
    static constexpr const char* name = "quinticSpline";
    static constexpr const char* description = "M6 quintic spline";
    static constexpr double norm1 = 243.0 / 40.0, norm2 = 15309.0 / (478.0 * M_PI),
                            norm3 = 2187.0 / (40.0 * M_PI);
    static inline double f(double q) {
        using namespace detail;
        double a = pos(1.0 - q), b = pos(2.0 / 3.0 - q), c = pos(1.0 / 3.0 - q);
        return pow5(a) - 6.0 * pow5(b) + 15.0 * pow5(c);
    }
    static inline double df(double q) {
        using namespace detail;
        double a = pos(1.0 - q), b = pos(2.0 / 3.0 - q), c = pos(1.0 / 3.0 - q);
        return -5.0 * pow4(a) + 30.0 * pow4(b) - 75.0 * pow4(c);
    }
};

// Wendland C2. In 1D the C2 function of one dimension, (1-q)^3 (1+3q); in 2D/3D (1-q)^4 (1+4q).
struct WendlandC2 {
    static constexpr const char* name = "wendlandC2";
    static constexpr const char* description = "Wendland C2: no pairing instability (Dehnen & Aly 2012)";
    static constexpr double norm1 = 5.0 / 4.0, norm2 = 7.0 / M_PI, norm3 = 21.0 / (2.0 * M_PI);
    template <int D> static inline double fD(double q) {
        using namespace detail;
        double a = pos(1.0 - q);
        if constexpr (D == 1) return cube(a) * (1.0 + 3.0 * q);
        else return pow4(a) * (1.0 + 4.0 * q);
    }
    template <int D> static inline double dfD(double q) {
        using namespace detail;
        double a = pos(1.0 - q);
        if constexpr (D == 1) return -12.0 * q * a * a;
        else return -20.0 * q * cube(a);
    }
};

// Wendland C4. 1D: (1-q)^5 (1+5q+8q²); 2D/3D: (1-q)^6 (1+6q+35q²/3).
struct WendlandC4 {
    static constexpr const char* name = "wendlandC4";
    static constexpr const char* description = "Wendland C4: no pairing instability, smoother";
    static constexpr double norm1 = 3.0 / 2.0, norm2 = 9.0 / M_PI, norm3 = 495.0 / (32.0 * M_PI);
    template <int D> static inline double fD(double q) {
        using namespace detail;
        double a = pos(1.0 - q);
        if constexpr (D == 1) return pow5(a) * (1.0 + 5.0 * q + 8.0 * q * q);
        else return pow5(a) * a * (1.0 + 6.0 * q + 35.0 / 3.0 * q * q);
    }
    template <int D> static inline double dfD(double q) {
        using namespace detail;
        double a = pos(1.0 - q);
        if constexpr (D == 1) return -14.0 * q * (1.0 + 4.0 * q) * pow4(a);
        else return -56.0 / 3.0 * q * (1.0 + 5.0 * q) * pow5(a);
    }
};

// Uniform access: f and df for dimension D, whether or not a shape depends on D.
template <class K, int D> inline double shapeF(double q) {
    if constexpr (requires { K::f(q); }) return K::f(q);
    else return K::template fD<D>(q);
}
template <class K, int D> inline double shapeDF(double q) {
    if constexpr (requires { K::df(q); }) return K::df(q);
    else return K::template dfD<D>(q);
}
template <class K, int D> constexpr double norm() {
    if constexpr (D == 1) return K::norm1;
    else if constexpr (D == 2) return K::norm2;
    else return K::norm3;
}

} // namespace shizuku::kernels

// The one list of kernel shapes, by struct name in shizuku::kernels (see the top of this file).
// X(Shape) is expanded once per shape, in this order (KernelShape's values follow it).
#define SHIZUKU_KERNEL_SHAPES(X) X(CubicSpline) X(QuinticSpline) X(WendlandC2) X(WendlandC4)
