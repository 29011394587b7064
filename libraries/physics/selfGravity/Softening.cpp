#include "physics/selfGravity/Softening.hpp"

#include <array>

namespace shizuku::gravity {

namespace {

// 8-point Gauss–Legendre on [-1, 1]: exact for polynomials up to degree 15.
constexpr std::array<double, 4> gaussX = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                          0.9602898564975363};
constexpr std::array<double, 4> gaussW = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                          0.1012285362903763};

template <class Integrand> double integrate(double a, double b, Integrand g) {
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    double s = 0;
    for (std::size_t k = 0; k < gaussX.size(); ++k) s += gaussW[k] * (g(mid - half * gaussX[k]) + g(mid + half * gaussX[k]));
    return s * half;
}

} // namespace

SoftenedGravity::SoftenedGravity(KernelShape shape) : shape_(shape), table_(4 * (intervals + 1)) {
    withKernel(Kernel(shape), 3, [&]<class K, int D>() {
        const double c = 4.0 * M_PI * kernels::norm<K, 3>();
        auto f = [](double s) { return kernels::shapeF<K, 3>(s); };
        std::vector<double> m(intervals + 1, 0.0), psi(intervals + 1, 0.0);
        const double dq = 1.0 / intervals;
        for (int k = 1; k <= intervals; ++k) {
            m[k] = m[k - 1] + c * integrate((k - 1) * dq, k * dq, [&](double s) { return s * s * f(s); });
        }
        for (int k = intervals - 1; k >= 0; --k) {
            psi[k] = psi[k + 1] + c * integrate(k * dq, (k + 1) * dq, [&](double s) { return s * f(s); });
        }
        enclosedAtSupport_ = m[intervals];
        for (int k = 0; k <= intervals; ++k) {
            const double q = k * dq;
            double F, dF, P;
            if (k == 0) {
                F = c * f(0) / 3.0; // m(q) → c f(0) q³ / 3
                dF = 0;             // every shape has f'(0) = 0
                P = psi[0];
            } else {
                F = m[k] / (q * q * q);
                dF = (c * f(q) - 3.0 * F) / q;
                P = m[k] / q + psi[k];
            }
            table_[4 * k + 0] = F;
            table_[4 * k + 1] = dF;
            table_[4 * k + 2] = P;
            table_[4 * k + 3] = -q * F;
        }
    });
}

void SoftenedGravity::interpolate(double q, double& force, double& potential) const {
    const double x = q * intervals;
    int k = static_cast<int>(x);
    if (k >= intervals) k = intervals - 1;
    const double t = x - k, h = 1.0 / intervals;
    // Cubic Hermite basis on [q_k, q_k+1].
    const double t2 = t * t, t3 = t2 * t;
    const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
    const double* a = &table_[4 * k];
    const double* b = a + 4;
    force = h00 * a[0] + h10 * h * a[1] + h01 * b[0] + h11 * h * b[1];
    potential = h00 * a[2] + h10 * h * a[3] + h01 * b[2] + h11 * h * b[3];
}

} // namespace shizuku::gravity
