// Kernels: normalisation, derivatives, support, continuity, support ratios, run-time dispatch.
#include "kernels/Kernel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

using namespace shizuku;
using namespace shizuku::kernels;

namespace {

// Composite 5-point Gauss-Legendre on [a, b], exact for each panel's polynomial up to degree 9.
template <class F> double gauss(F&& f, double a, double b, int panels) {
    static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                0.9061798459386640};
    static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                0.4786286704993665, 0.2369268850561891};
    double sum = 0, h = (b - a) / panels;
    for (int p = 0; p < panels; ++p) {
        double mid = a + (p + 0.5) * h;
        for (int i = 0; i < 5; ++i) sum += w[i] * f(mid + 0.5 * h * x[i]);
    }
    return sum * 0.5 * h;
}

double shell(int D, double r) { return D == 1 ? 2.0 : D == 2 ? 2.0 * M_PI * r : 4.0 * M_PI * r * r; }

// ∫ W dV for support H, by radial quadrature (panels of 1/600 put every knot 1/3, 1/2, 2/3 on an edge).
template <class K, int D> double radialIntegral(double H) {
    return gauss([&](double r) { return kernelW<K, D>(r, 1.0 / H) * shell(D, r); }, 0.0, H, 600);
}

// Σ_j W(x_j) Δx^D over a Cartesian lattice through the origin, spacing dx.
template <class K, int D> double latticeSum(double H, double dx, const double offset[3]) {
    const int n = static_cast<int>(std::ceil(H / dx)) + 1;
    const double invH = 1.0 / H;
    double sum = 0;
    for (int i = -n; i <= n; ++i) {
        for (int j = (D >= 2 ? -n : 0); j <= (D >= 2 ? n : 0); ++j) {
            for (int k = (D == 3 ? -n : 0); k <= (D == 3 ? n : 0); ++k) {
                double x = i * dx + offset[0], y = D >= 2 ? j * dx + offset[1] : 0, z = D == 3 ? k * dx + offset[2] : 0;
                sum += kernelW<K, D>(std::sqrt(x * x + y * y + z * z), invH);
            }
        }
    }
    return sum * std::pow(dx, D);
}

template <class F> void forAllKernels(F&& f) {
    auto byDim = [&]<class K>() {
        f.template operator()<K, 1>();
        f.template operator()<K, 2>();
        f.template operator()<K, 3>();
    };
    byDim.template operator()<CubicSpline>();
    byDim.template operator()<QuinticSpline>();
    byDim.template operator()<WendlandC2>();
    byDim.template operator()<WendlandC4>();
}

std::string label(const char* name, int D) { return std::string(name) + " " + std::to_string(D) + "D"; }

} // namespace

TEST(Kernels, NormalisedByRadialQuadrature) {
    forAllKernels([]<class K, int D>() {
        [[maybe_unused]] const auto W = kernelW<K, D>;
        [[maybe_unused]] const auto dW = kernelDW<K, D>;
        [[maybe_unused]] const auto dWdH = kernelDWdH<K, D>;
        [[maybe_unused]] const auto sF = shapeF<K, D>;
        [[maybe_unused]] const auto sDF = shapeDF<K, D>;
        for (double H : {1.0, 0.37, 2.5}) {
            EXPECT_NEAR((radialIntegral<K, D>(H)), 1.0, 1e-6) << label(K::name, D) << " H = " << H;
        }
    });
}

TEST(Kernels, NormalisedByLatticeSum) {
    // A brute-force check that does not share the radial measure with the test above.
    const double H = 1.3, dx = H / 10;
    const double origin[3] = {0, 0, 0}, shifted[3] = {0.37 * dx, 0.11 * dx, 0.73 * dx};
    forAllKernels([&]<class K, int D>() {
        [[maybe_unused]] const auto W = kernelW<K, D>;
        [[maybe_unused]] const auto dW = kernelDW<K, D>;
        [[maybe_unused]] const auto dWdH = kernelDWdH<K, D>;
        [[maybe_unused]] const auto sF = shapeF<K, D>;
        [[maybe_unused]] const auto sDF = shapeDF<K, D>;
        EXPECT_NEAR((latticeSum<K, D>(H, dx, origin)), 1.0, 1e-3) << label(K::name, D);
        EXPECT_NEAR((latticeSum<K, D>(H, dx, shifted)), 1.0, 1e-3) << label(K::name, D) << " (shifted lattice)";
    });
}

TEST(Kernels, CentralValuesMatchTheLiterature) {
    // W(0) for H = 1: the normalisation of Dehnen & Aly (2012), Table 1, times w(0).
    const double cubicW0 = 1.0 - 4.0 / 8.0;                       // (1)^3 - 4 (1/2)^3
    EXPECT_NEAR((kernelW<CubicSpline, 1>(0, 1)), 8.0 / 3.0 * cubicW0, 1e-14);
    EXPECT_NEAR((kernelW<CubicSpline, 2>(0, 1)), 80.0 / (7 * M_PI) * cubicW0, 1e-14);
    EXPECT_NEAR((kernelW<CubicSpline, 3>(0, 1)), 16.0 / M_PI * cubicW0, 1e-14);
    const double quinticW0 = 1.0 - 6.0 * std::pow(2.0 / 3, 5) + 15.0 * std::pow(1.0 / 3, 5);
    EXPECT_NEAR((kernelW<QuinticSpline, 3>(0, 1)), 2187.0 / (40 * M_PI) * quinticW0, 1e-13);
    EXPECT_NEAR((kernelW<WendlandC2, 3>(0, 1)), 21.0 / (2 * M_PI), 1e-14);
    EXPECT_NEAR((kernelW<WendlandC4, 3>(0, 1)), 495.0 / (32 * M_PI), 1e-14);
    EXPECT_NEAR((kernelW<WendlandC2, 1>(0, 1)), 5.0 / 4.0, 1e-14);
    EXPECT_NEAR((kernelW<WendlandC4, 2>(0, 1)), 9.0 / M_PI, 1e-14);
}

TEST(Kernels, ScalesAsOneOverHToTheD) {
    forAllKernels([]<class K, int D>() {
        [[maybe_unused]] const auto W = kernelW<K, D>;
        [[maybe_unused]] const auto dW = kernelDW<K, D>;
        [[maybe_unused]] const auto dWdH = kernelDWdH<K, D>;
        [[maybe_unused]] const auto sF = shapeF<K, D>;
        [[maybe_unused]] const auto sDF = shapeDF<K, D>;
        for (double q : {0.0, 0.2, 0.5, 0.8}) {
            const double H = 0.3;
            EXPECT_NEAR((std::pow(H, D) * W(q * H, 1 / H)), (W(q, 1.0)),
                        1e-12 * W(0, 1.0))
                << label(K::name, D);
        }
    });
}

TEST(Kernels, DerivativeInRMatchesFiniteDifference) {
    forAllKernels([]<class K, int D>() {
        [[maybe_unused]] const auto W = kernelW<K, D>;
        [[maybe_unused]] const auto dW = kernelDW<K, D>;
        [[maybe_unused]] const auto dWdH = kernelDWdH<K, D>;
        [[maybe_unused]] const auto sF = shapeF<K, D>;
        [[maybe_unused]] const auto sDF = shapeDF<K, D>;
        for (double H : {1.0, 0.05}) {
            const double invH = 1.0 / H, eps = 1e-6 * H;
            const double scale = std::abs(dW(0.25 * H, invH));
            int checked = 0;
            for (int i = 1; i < 240; ++i) {
                const double r = i * H / 200.0; // up to 1.2 H
                const double fd = (W(r + eps, invH) - W(r - eps, invH)) / (2 * eps);
                const double dw = dW(r, invH);
                if (std::abs(dw) < 1e-3 * scale) {
                    EXPECT_NEAR(dw, fd, 1e-6 * scale) << label(K::name, D) << " r/H = " << r / H;
                    continue;
                }
                EXPECT_NEAR(dw / fd, 1.0, 1e-6) << label(K::name, D) << " r/H = " << r / H;
                ++checked;
            }
            EXPECT_GT(checked, 150) << label(K::name, D);
        }
    });
}

TEST(Kernels, DerivativeInHMatchesFiniteDifference) {
    forAllKernels([]<class K, int D>() {
        [[maybe_unused]] const auto W = kernelW<K, D>;
        [[maybe_unused]] const auto dW = kernelDW<K, D>;
        [[maybe_unused]] const auto dWdH = kernelDWdH<K, D>;
        [[maybe_unused]] const auto sF = shapeF<K, D>;
        [[maybe_unused]] const auto sDF = shapeDF<K, D>;
        const double H = 0.8, eps = 1e-6 * H;
        const double scale = std::abs(dWdH(0, 1 / H));
        for (int i = 0; i < 240; ++i) {
            const double r = i * H / 200.0;
            const double fd = (W(r, 1 / (H + eps)) - W(r, 1 / (H - eps))) / (2 * eps);
            const double dwdh = dWdH(r, 1 / H);
            if (std::abs(dwdh) < 1e-3 * scale) {
                EXPECT_NEAR(dwdh, fd, 1e-6 * scale) << label(K::name, D) << " r/H = " << r / H;
            } else {
                EXPECT_NEAR(dwdh / fd, 1.0, 1e-6) << label(K::name, D) << " r/H = " << r / H;
            }
        }
        // At r = 0 only the H^-D prefactor changes: ∂W/∂H = -D W / H.
        EXPECT_NEAR(dWdH(0, 1 / H), -D * W(0, 1 / H) / H, 1e-12 * scale);
    });
}

TEST(Kernels, VanishAtAndBeyondTheSupport) {
    forAllKernels([]<class K, int D>() {
        [[maybe_unused]] const auto W = kernelW<K, D>;
        [[maybe_unused]] const auto dW = kernelDW<K, D>;
        [[maybe_unused]] const auto dWdH = kernelDWdH<K, D>;
        [[maybe_unused]] const auto sF = shapeF<K, D>;
        [[maybe_unused]] const auto sDF = shapeDF<K, D>;
        for (double H : {1.0, 0.1, 3.0}) {
            for (double q : {1.0, 1.0 + 1e-12, 1.1, 2.0, 10.0}) {
                EXPECT_EQ((W(q * H, 1 / H)), 0.0) << label(K::name, D) << " q = " << q;
                EXPECT_EQ((dW(q * H, 1 / H)), 0.0) << label(K::name, D) << " q = " << q;
                EXPECT_EQ((dWdH(q * H, 1 / H)), 0.0) << label(K::name, D) << " q = " << q;
            }
            // ... and approach zero smoothly from inside.
            EXPECT_LT((W((1 - 1e-4) * H, 1 / H)), 1e-8 * W(0, 1 / H));
            EXPECT_GT((W((1 - 1e-4) * H, 1 / H)), 0.0);
        }
    });
}

TEST(Kernels, PositiveAndMonotonicInside) {
    forAllKernels([]<class K, int D>() {
        [[maybe_unused]] const auto W = kernelW<K, D>;
        [[maybe_unused]] const auto dW = kernelDW<K, D>;
        [[maybe_unused]] const auto dWdH = kernelDWdH<K, D>;
        [[maybe_unused]] const auto sF = shapeF<K, D>;
        [[maybe_unused]] const auto sDF = shapeDF<K, D>;
        double previous = W(0, 1.0);
        EXPECT_GT(previous, 0.0);
        EXPECT_NEAR(dW(0, 1.0), 0.0, 1e-12 * previous) << label(K::name, D); // smooth at the centre (quintic: 0 up to rounding)
        for (int i = 1; i < 1000; ++i) {
            double q = i / 1000.0;
            double w = W(q, 1.0);
            EXPECT_GT(w, 0.0) << label(K::name, D) << " q = " << q;
            EXPECT_LT(w, previous) << label(K::name, D) << " q = " << q;
            EXPECT_LT((dW(q, 1.0)), 0.0) << label(K::name, D) << " q = " << q;
            previous = w;
        }
    });
}

TEST(Kernels, ContinuousAtInteriorKnots) {
    auto check = []<class K, int D>(double knot) {
        [[maybe_unused]] const auto W = kernelW<K, D>;
        [[maybe_unused]] const auto dW = kernelDW<K, D>;
        [[maybe_unused]] const auto dWdH = kernelDWdH<K, D>;
        [[maybe_unused]] const auto sF = shapeF<K, D>;
        [[maybe_unused]] const auto sDF = shapeDF<K, D>;
        // Across [knot - d, knot + d] a continuous W changes by about 2 d |W'|; a jump would add to it.
        const double d = 1e-12;
        const double w0 = W(0, 1.0), dw0 = std::abs(dW(0.25, 1.0));
        const double slope = std::abs(dW(knot, 1.0)), curvature = 100 * dw0;
        EXPECT_NEAR((W(knot - d, 1.0)), (W(knot + d, 1.0)), 4 * d * slope + 1e-14 * w0)
            << label(K::name, D) << " knot " << knot;
        EXPECT_NEAR((dW(knot - d, 1.0)), (dW(knot + d, 1.0)), 4 * d * curvature + 1e-14 * dw0)
            << label(K::name, D) << " knot " << knot;
        // Second derivative too (cubic spline is C2, quintic C4): compare one-sided differences.
        const double h = 1e-6;
        double left = (dW(knot - h, 1.0) - dW(knot - 2 * h, 1.0)) / h;
        double right = (dW(knot + 2 * h, 1.0) - dW(knot + h, 1.0)) / h;
        EXPECT_NEAR(left, right, 1e-3 * dw0) << label(K::name, D) << " knot " << knot;
    };
    check.template operator()<CubicSpline, 1>(0.5);
    check.template operator()<CubicSpline, 3>(0.5);
    check.template operator()<QuinticSpline, 1>(1.0 / 3);
    check.template operator()<QuinticSpline, 1>(2.0 / 3);
    check.template operator()<QuinticSpline, 3>(1.0 / 3);
    check.template operator()<QuinticSpline, 3>(2.0 / 3);
}

TEST(Kernels, ShapeDerivativesMatchShapes) {
    // df is the derivative of f (independent of the norm): checked on the raw shapes.
    forAllKernels([]<class K, int D>() {
        [[maybe_unused]] const auto W = kernelW<K, D>;
        [[maybe_unused]] const auto dW = kernelDW<K, D>;
        [[maybe_unused]] const auto dWdH = kernelDWdH<K, D>;
        [[maybe_unused]] const auto sF = shapeF<K, D>;
        [[maybe_unused]] const auto sDF = shapeDF<K, D>;
        for (int i = 1; i < 100; ++i) {
            double q = i / 100.0, e = 1e-7;
            double fd = (sF(q + e) - sF(q - e)) / (2 * e);
            EXPECT_NEAR((sDF(q)), fd, 1e-6) << label(K::name, D) << " q = " << q;
        }
    });
}

TEST(Kernel, SupportRatio3DMatchesScienceTable) {
    const std::vector<std::pair<KernelShape, double>> table = {{KernelShape::CubicSpline, 1.825742},
                                                               {KernelShape::QuinticSpline, 2.195775},
                                                               {KernelShape::WendlandC2, 1.936492},
                                                               {KernelShape::WendlandC4, 2.207940}};
    for (auto [shape, expected] : table) {
        Kernel k(shape);
        EXPECT_NEAR(k.supportRatio(3) / expected, 1.0, 1e-5) << k.name() << ": " << k.supportRatio(3);
    }
}

TEST(Kernel, SupportRatio1DAnd2D) {
    // SWIFT's values (kernel_hydro.h) for the same kernels; h = 2σ in each dimension.
    const std::vector<std::tuple<KernelShape, double, double>> table = {
        {KernelShape::CubicSpline, 1.732051, 1.778002},
        {KernelShape::QuinticSpline, 2.121321, 2.158131},
        {KernelShape::WendlandC2, 1.620185, 1.897367},
        {KernelShape::WendlandC4, 1.936492, 2.171239}};
    for (auto [shape, r1, r2] : table) {
        Kernel k(shape);
        ::testing::Test::RecordProperty(k.name() + "_1D", std::to_string(k.supportRatio(1)));
        ::testing::Test::RecordProperty(k.name() + "_2D", std::to_string(k.supportRatio(2)));
        EXPECT_NEAR(k.supportRatio(1) / r1, 1.0, 1e-5) << k.name() << " 1D: " << k.supportRatio(1);
        EXPECT_NEAR(k.supportRatio(2) / r2, 1.0, 1e-5) << k.name() << " 2D: " << k.supportRatio(2);
    }
    EXPECT_THROW(Kernel(KernelShape::CubicSpline).supportRatio(0), std::out_of_range);
    EXPECT_THROW(Kernel(KernelShape::CubicSpline).supportRatio(4), std::out_of_range);
}

TEST(Kernel, SupportRatioIsTwiceTheStandardDeviation) {
    // Independent of Kernel.cpp's quadrature: σ² = ∫ r² W dV / D with H = 1, so h = 2σ = H / γ.
    forAllKernels([]<class K, int D>() {
        [[maybe_unused]] const auto W = kernelW<K, D>;
        [[maybe_unused]] const auto dW = kernelDW<K, D>;
        [[maybe_unused]] const auto dWdH = kernelDWdH<K, D>;
        [[maybe_unused]] const auto sF = shapeF<K, D>;
        [[maybe_unused]] const auto sDF = shapeDF<K, D>;
        const double second =
            gauss([&](double r) { return r * r * W(r, 1.0) * shell(D, r); }, 0.0, 1.0, 600);
        const double gamma = 1.0 / (2.0 * std::sqrt(second / D));
        KernelShape shape = std::string(K::name) == "cubicSpline"     ? KernelShape::CubicSpline
                            : std::string(K::name) == "quinticSpline" ? KernelShape::QuinticSpline
                            : std::string(K::name) == "wendlandC2"    ? KernelShape::WendlandC2
                                                                      : KernelShape::WendlandC4;
        EXPECT_NEAR(Kernel(shape).supportRatio(D) / gamma, 1.0, 1e-8) << label(K::name, D);
    });
}

TEST(Kernel, Names) {
    EXPECT_EQ(Kernel(KernelShape::CubicSpline).name(), "cubicSpline");
    EXPECT_EQ(Kernel(KernelShape::QuinticSpline).name(), "quinticSpline");
    EXPECT_EQ(Kernel(KernelShape::WendlandC2).name(), "wendlandC2");
    EXPECT_EQ(Kernel(KernelShape::WendlandC4).name(), "wendlandC4");
}

TEST(KernelRegistry, ContainsTheFourShapes) {
    auto names = kernelRegistry().names();
    for (const char* n : {"cubicSpline", "quinticSpline", "wendlandC2", "wendlandC4"}) {
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    }
    EXPECT_EQ(kernelRegistry().family(), "kernel");
    ASSERT_TRUE(RegistryIndex::instance().hasFamily("kernel"));
    EXPECT_GE(RegistryIndex::instance().models("kernel").size(), 4u);
}

TEST(KernelRegistry, CreatesTheNamedShape) {
    const std::vector<std::pair<std::string, KernelShape>> cases = {{"cubicSpline", KernelShape::CubicSpline},
                                                                    {"quinticSpline", KernelShape::QuinticSpline},
                                                                    {"wendlandC2", KernelShape::WendlandC2},
                                                                    {"wendlandC4", KernelShape::WendlandC4}};
    for (const auto& [name, shape] : cases) {
        Dictionary d = Dictionary::fromString("type: " + name + "\n", "system/kernel");
        auto k = kernelRegistry().create(d);
        ASSERT_TRUE(k);
        EXPECT_EQ(k->shape(), shape);
        EXPECT_EQ(k->name(), name);
    }
}

TEST(KernelRegistry, UnknownKernelSuggests) {
    Dictionary d = Dictionary::fromString("type: cubicSpine\n", "system/kernel");
    try {
        kernelRegistry().create(d);
        FAIL() << "did not throw";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("did you mean 'cubicSpline'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("cubicSpline, quinticSpline, wendlandC2, wendlandC4"),
                  std::string::npos)
            << e.what();
    }
    Dictionary extra = Dictionary::fromString("type: wendlandC2\neta: 1.2\n", "system/kernel");
    EXPECT_THROW(kernelRegistry().create(extra), InputError); // no parameters declared
}

TEST(WithKernel, DispatchesToTheRightShapeAndDimension) {
    const std::vector<std::pair<KernelShape, std::string>> shapes = {{KernelShape::CubicSpline, "cubicSpline"},
                                                                     {KernelShape::QuinticSpline, "quinticSpline"},
                                                                     {KernelShape::WendlandC2, "wendlandC2"},
                                                                     {KernelShape::WendlandC4, "wendlandC4"}};
    for (const auto& [shape, name] : shapes) {
        Kernel k(shape);
        for (int dim = 1; dim <= 3; ++dim) {
            auto [gotName, gotDim, w] = withKernel(k, dim, [&]<class K, int D>() {
        [[maybe_unused]] const auto W = kernelW<K, D>;
        [[maybe_unused]] const auto dW = kernelDW<K, D>;
        [[maybe_unused]] const auto dWdH = kernelDWdH<K, D>;
        [[maybe_unused]] const auto sF = shapeF<K, D>;
        [[maybe_unused]] const auto sDF = shapeDF<K, D>;
                return std::tuple<std::string, int, double>(K::name, D, W(0.3, 1.0));
            });
            EXPECT_EQ(gotName, name);
            EXPECT_EQ(gotDim, dim);
            // The value is the one of the matching template instance.
            double expected = 0;
            if (name == "cubicSpline") {
                expected = dim == 1 ? kernelW<CubicSpline, 1>(0.3, 1.0)
                                                 : dim == 2 ? kernelW<CubicSpline, 2>(0.3, 1.0)
                                                            : kernelW<CubicSpline, 3>(0.3, 1.0);
            }
            if (name == "wendlandC4") {
                expected = dim == 1 ? kernelW<WendlandC4, 1>(0.3, 1.0)
                                                : dim == 2 ? kernelW<WendlandC4, 2>(0.3, 1.0)
                                                           : kernelW<WendlandC4, 3>(0.3, 1.0);
            }
            if (expected != 0) {
                EXPECT_EQ(w, expected);
            }
        }
    }
}

TEST(WithKernel, VoidBodiesAndBadDimension) {
    Kernel k(KernelShape::QuinticSpline);
    int calls = 0, seenD = 0;
    withKernel(k, 2, [&]<class K, int D>() {
        [[maybe_unused]] const auto W = kernelW<K, D>;
        [[maybe_unused]] const auto dW = kernelDW<K, D>;
        [[maybe_unused]] const auto dWdH = kernelDWdH<K, D>;
        [[maybe_unused]] const auto sF = shapeF<K, D>;
        [[maybe_unused]] const auto sDF = shapeDF<K, D>;
        ++calls;
        seenD = D;
    });
    EXPECT_EQ(calls, 1);
    EXPECT_EQ(seenD, 2);
    EXPECT_THROW(withKernel(k, 0, [&]<class K, int D>() {
        [[maybe_unused]] const auto W = kernelW<K, D>;
        [[maybe_unused]] const auto dW = kernelDW<K, D>;
        [[maybe_unused]] const auto dWdH = kernelDWdH<K, D>;
        [[maybe_unused]] const auto sF = shapeF<K, D>;
        [[maybe_unused]] const auto sDF = shapeDF<K, D>; return 0; }), std::logic_error);
    EXPECT_THROW(withKernel(k, 4, [&]<class K, int D>() {
        [[maybe_unused]] const auto W = kernelW<K, D>;
        [[maybe_unused]] const auto dW = kernelDW<K, D>;
        [[maybe_unused]] const auto dWdH = kernelDWdH<K, D>;
        [[maybe_unused]] const auto sF = shapeF<K, D>;
        [[maybe_unused]] const auto sDF = shapeDF<K, D>; ++calls; }), std::logic_error);
    EXPECT_EQ(calls, 1);
}
