#pragma once
// The gravity of a particle smeared with the SPH kernel (3D): inside the kernel support H the
// mass enclosed by radius r is M·m(q), q = r/H, with m(q) = 4π C ∫_0^q s² f(s) ds (the kernel's
// W = C/H³ f(q)), and the potential is the smeared one; beyond H both are exactly Newtonian.
//
// For a unit mass at separation vector d (|d| = r) and support H:
//   acceleration = -G g(r, H) d,   potential = -G p(r, H)
//   g = 1/r³, p = 1/r                      for r >= H
//   g = F(q)/H³, p = P(q)/H                for r <  H,   F = m(q)/q³, P = m(q)/q + ψ(q),
//   ψ(q) = 4π C ∫_q^1 s f(s) ds.
// F and P are tabulated once per kernel shape on 768 intervals of q (the breakpoints 1/3, 1/2 and
// 2/3 of the splines are nodes), integrated with 8-point Gauss–Legendre per interval (exact for
// these piecewise polynomials), and interpolated with cubic Hermite polynomials using the exact
// derivatives P' = -q F and F' = (4π C f - 3F)/q: the cubic spline's matches its closed form to
// about 4e-12 relative (tests/unit/selfGravity/SofteningTest.cpp).
#include "kernels/Kernel.hpp"

#include <cmath>
#include <vector>

namespace shizuku::gravity {

class SoftenedGravity {
public:
    explicit SoftenedGravity(KernelShape shape);
    KernelShape shape() const { return shape_; }

    // g and p above for a unit mass at squared distance r2 with support H.
    void evaluate(double r2, double H, double& g, double& p) const {
        if (r2 >= H * H) {
            const double invR = 1.0 / std::sqrt(r2);
            p = invR;
            g = invR * invR * invR;
            return;
        }
        const double invH = 1.0 / H;
        const double q = std::sqrt(r2) * invH;
        double f, fp;
        interpolate(q, f, fp);
        g = f * invH * invH * invH;
        p = fp * invH;
    }
    // ∂p/∂H at fixed r: -(P - q² F)/H² inside the support, 0 beyond (the h-dependence of the
    // softened potential, for the correction terms of AdaptiveSoftening.hpp).
    double potentialDH(double r2, double H) const {
        if (r2 >= H * H) return 0.0;
        const double invH = 1.0 / H;
        const double q = std::sqrt(r2) * invH;
        double f, fp;
        interpolate(q, f, fp);
        return -(fp - q * q * f) * invH * invH;
    }
    // The tabulated F(q) and P(q), q in [0, 1] (for tests and the README).
    double forceShape(double q) const { double f, p; interpolate(q, f, p); return f; }
    double potentialShape(double q) const { double f, p; interpolate(q, f, p); return p; }
    // m(1): the kernel's mass within its support, 1 for a normalised kernel.
    double enclosedAtSupport() const { return enclosedAtSupport_; }

private:
    void interpolate(double q, double& force, double& potential) const;
    static constexpr int intervals = 768;
    KernelShape shape_;
    // Per node k (q = k / intervals): F, dF/dq, P, dP/dq.
    std::vector<double> table_;
    double enclosedAtSupport_ = 0;
};

} // namespace shizuku::gravity
