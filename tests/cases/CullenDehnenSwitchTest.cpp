// The Cullen & Dehnen (2010) viscosity switch (physics/artificialViscosity/ViscositySwitch,
// `switch: cullenDehnen`): its update against the formulas, in the flows that tell it from the
// Morris & Monaghan switch (a growing convergence raises α at once; a steady convergence, a
// rotation and a shock-free homologous collapse let it decay), and the Kelvin-Helmholtz shear
// layers (α stays low); with self-gravity, gravity's own -4πGρ is not a source (a cold sphere's
// smooth infall keeps α at α_min, its bounce's shock raises it). Sod with it (the shock, conservation, a bit-for-bit restart) is in
// ViscositySwitchTest.cpp, beside the Morris & Monaghan switch's.
#include "CaseFixture.hpp"

#include "core/FieldNames.hpp"
#include "physics/artificialViscosity/ViscositySwitch.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace shizuku::testing {
namespace {

constexpr auto cd = ViscositySwitch::Kind::cullenDehnen;
constexpr auto mm = ViscositySwitch::Kind::morrisMonaghan;

// n particles with h = 0.1 and c = 2 (1/τ = decay c / h = 20 decay), the switch's fields declared.
Particles quiet(std::size_t n, const ViscositySwitch& sw) {
    Particles p(3);
    p.addScalar(field::smoothingLength);
    p.addScalar(field::soundSpeed);
    p.addScalar(field::viscosityAlpha);
    sw.declareFields(p);
    p.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        p.scalar(field::smoothingLength)[i] = 0.1;
        p.scalar(field::soundSpeed)[i] = 2.0;
    }
    return p;
}

// Advances the switch on one particle through ∇·v(t) and |∇×v|(t) sampled at `times`; α at the end.
template <class Div, class Curl>
double alphaAfter(ViscositySwitch sw, const std::vector<double>& times, Div div, Curl curl, double start = 0) {
    Particles p = quiet(1, sw);
    p.scalar(field::viscosityAlpha)[0] = start;
    for (double t : times) {
        const double d = div(t), w = curl(t);
        sw.advance(p, field::viscosityAlpha, &d, t, &w);
    }
    return p.scalar(field::viscosityAlpha)[0];
}

std::vector<double> steps(double dt, int n) {
    std::vector<double> t;
    for (int k = 0; k <= n; ++k) t.push_back(dt * k);
    return t;
}

auto none = [](double) { return 0.0; };

TEST(CullenDehnenSwitch, AGrowingConvergenceRaisesAlphaAtOnceToTheLocalValue) {
    // ∇·v falls from 0 to -100 within one step of 0.01: d(∇·v)/dt = -1e4, so h² A = 100 against
    // c² = 4: α_loc = 100 / 104 α_max, reached in that one step.
    auto div = [](double t) { return t > 0 ? -100.0 : 0.0; };
    const double alpha = alphaAfter(ViscositySwitch(0.0, 1.5, 0.1, cd), {0.0, 0.01}, div, none);
    EXPECT_NEAR(alpha, 1.5 * 100 / 104, 1e-12);
    // The same step with shear as strong as the convergence (|∇×v| = |∇·v|): ξ = 1/2.
    auto curl = [](double t) { return t > 0 ? 100.0 : 0.0; };
    EXPECT_NEAR(alphaAfter(ViscositySwitch(0.0, 1.5, 0.1, cd), {0.0, 0.01}, div, curl), 1.5 * 50 / 54, 1e-12);
}

TEST(CullenDehnenSwitch, ASteadyConvergenceLetsAlphaDecayWhereMorrisMonaghanHoldsIt) {
    // From α = 1 in a convergence that does not grow (∇·v = -100 throughout): no source, so α
    // decays as exp(-decay c t / h) = exp(-2 t) to α_min; Morris & Monaghan's source -∇·v holds
    // it near α_max.
    auto div = [](double) { return -100.0; };
    const auto t = steps(0.01, 100);
    const double alpha = alphaAfter(ViscositySwitch(0.05, 1.0, 0.1, cd), t, div, none, 1.0);
    EXPECT_NEAR(alpha, 0.05 + 0.95 * std::exp(-2.0), 1e-12);
    EXPECT_GT(alphaAfter(ViscositySwitch(0.05, 1.0, 0.1, mm), t, div, none, 1.0), 0.98);
}

TEST(CullenDehnenSwitch, AUniformRotationLetsAlphaDecay) {
    // Rigid rotation at Ω = 10: |∇×v| = 2Ω = 20 and ∇·v only the particle noise of an SPH
    // estimate, here ±0.2 alternating from step to step (so d(∇·v)/dt = ±40 every other step):
    // ξ = 0.04 / 400.04 ≈ 1e-4 keeps h² A ≈ 4e-5 against c² = 4, and α decays from 1 as if
    // there were no source at all.
    auto div = [](double t) { return (static_cast<long>(std::lround(t / 0.01)) % 2 ? 0.2 : -0.2); };
    auto curl = [](double) { return 20.0; };
    const double alpha = alphaAfter(ViscositySwitch(0.0, 1.0, 0.1, cd), steps(0.01, 100), div, curl, 1.0);
    EXPECT_NEAR(alpha, std::exp(-2.0), 1e-4);
}

TEST(CullenDehnenSwitch, AShockFreeHomologousCollapseKeepsAlphaSmall) {
    // Ballistic homologous collapse v = -k x_0, x = x_0 (1 - k t): ∇·v = -3k / (1 - k t), so
    // d(∇·v)/dt = -(∇·v)²/3, the flow converging ever faster but without a shock. With k = 1 to
    // t = 0.5 (the sphere halves), h = 0.1 and c = 2, h² A ≤ 0.01 · 12 = 0.12 against c² = 4:
    // α_loc ≤ 0.03 α_max at the end. Morris & Monaghan's source, -∇·v up to 6 against 1/τ = 2,
    // raises α to about 0.75 instead.
    auto div = [](double t) { return -3.0 / (1.0 - t); };
    const auto t = steps(0.005, 100);
    const double alphaCD = alphaAfter(ViscositySwitch(0.0, 1.0, 0.1, cd), t, div, none);
    const double sEnd = 0.01 * 36.0 / 3.0;
    EXPECT_LT(alphaCD, sEnd / (sEnd + 4.0) * 1.02);
    EXPECT_GT(alphaCD, 0.02) << "a growing convergence is a source";
    EXPECT_GT(alphaAfter(ViscositySwitch(0.0, 1.0, 0.1, mm), t, div, none), 0.6);
}

TEST(CullenDehnenSwitch, SelfGravitysDivergenceIsRemovedFromTheSourceAndAShockStillRaisesAlpha) {
    // A uniform sphere released from rest: ∇·g = -4πGρ makes ∇·v = -4πGρ t, the growth of a
    // smooth free fall. With 4πGρ = 200, h = 0.1, c = 2: h² A = 2 against c² = 4, α_loc = 1/3
    // when gravity's part is kept; removed, there is no source and α stays at α_min.
    const double G = 1, rho = 200 / (4 * std::numbers::pi);
    auto fall = [](double t) { return -200.0 * t; };
    auto withGravity = [&](bool removed, auto div) {
        ViscositySwitch sw(0.05, 1.0, 0.1, cd);
        if (removed) sw.removeSelfGravity(G);
        Particles p = quiet(1, sw);
        for (double t : steps(0.001, 20)) {
            const double d = div(t), w = 0;
            sw.advance(p, field::viscosityAlpha, &d, t, &w, &rho);
        }
        return p.scalar(field::viscosityAlpha)[0];
    };
    EXPECT_EQ(withGravity(true, fall), 0.05);
    EXPECT_NEAR(withGravity(false, fall), 2.0 / 6.0, 1e-9);
    // A shock arriving in the last step (∇·v falls by 100 more within 0.001): A = 1e5 once
    // gravity's part is removed, h² A = 1000 against c² = 4.
    auto shock = [&](double t) { return fall(t) - (t > 0.0195 ? 100.0 : 0.0); };
    EXPECT_NEAR(withGravity(true, shock), 1000.0 / 1004.0, 1e-9);
}

TEST(CullenDehnenSwitch, ARepeatedEvaluationChangesNothingAndTheFirstOneHasNoDerivative) {
    ViscositySwitch sw(0.1, 1.0, 0.1, cd);
    Particles p = quiet(1, sw);
    double d = -50, w = 0;
    sw.advance(p, field::viscosityAlpha, &d, 0.0, &w);
    EXPECT_EQ(p.scalar(field::viscosityAlpha)[0], 0.1) << "no earlier div v: no growth, alpha_min";
    d = -100;
    sw.advance(p, field::viscosityAlpha, &d, 0.1, &w);
    const double once = p.scalar(field::viscosityAlpha)[0];
    EXPECT_GT(once, 0.5);
    sw.advance(p, field::viscosityAlpha, &d, 0.1, &w);
    EXPECT_EQ(p.scalar(field::viscosityAlpha)[0], once);
    EXPECT_EQ(p.scalar(ViscositySwitch::previousDivergence)[0], -100);
}

TEST(CullenDehnenSwitch, KelvinHelmholtzShearLayersKeepAlphaLow) {
    // The smooth McNally et al. shear layers at 32², to t = 0.3, with α_max = 1 and α_min = 0:
    // no shock anywhere and a shear |∇×v| of 20 against the noise in ∇·v, so α stays near 0
    // (0.0066 measured).
    CaseCopy c(tutorial("instability/kelvinHelmholtz"), "kh");
    c.replace("system/initDict", "spacing: 0.015625", "spacing: 0.03125");
    c.write("system/controlDict", "endTime: 0.3\nwriteControl: none\nprogressInterval: 1000\n");
    c.write("constant/physics",
            "viscosity: {type: artificialViscosity, alpha: 1, alphaMin: 0, switch: cullenDehnen, balsara: false}\n");
    c.initialise();
    Case cs(c.dir());
    Simulation sim(cs);
    sim.run();
    const Particles& p = sim.particles();
    double sum = 0, largest = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        sum += p.scalar(field::viscosityAlpha)[i];
        largest = std::max(largest, p.scalar(field::viscosityAlpha)[i]);
    }
    const double mean = sum / static_cast<double>(p.size());
    RecordProperty("MeanAlpha", std::to_string(mean));
    RecordProperty("LargestAlpha", std::to_string(largest));
    EXPECT_LT(mean, 0.02);
}

// A uniform cold sphere (G = M = R = 1, 4πGρ = 3, u = 0.1: c² = 0.11) of about 500 particles
// (h ≈ 0.25) with self-gravity: it falls in homologously, the interior's pressure gradient zero,
// so the only sources of the switch are gravity's ∇·g = -4πGρ and the convergence's own
// tr((∇v)²) = 3 H² (H = ṙ/r ≈ -t early on); at the centre it bounces about t_ff = 1.11 with a
// shock. `removeGravity` is the viscosity entry's (empty: the default, true).
struct ColdSphere {
    CaseCopy c{tutorial("planets/evrard"), "coldSphere"};
    explicit ColdSphere(const std::string& removeGravity = "") {
        c.replace("system/initDict", "exponent: 1", "exponent: 0");
        c.replace("system/initDict", "particles: 4000", "particles: 500");
        c.replace("system/initDict", "InternalEnergy: 0.05", "InternalEnergy: 0.1");
        c.write("system/controlDict", "endTime: 1.3\nwriteControl: none\nprogressInterval: 1000\nthreads: 1\n");
        c.write("constant/physics", "viscosity: {type: artificialViscosity, alpha: 1.0, beta: 2.0, alphaMin: 0.05, "
                                    "switch: cullenDehnen" + removeGravity + "}\n"
                                    "gravity: {type: selfGravity, G: 1, theta: 0.5}\n");
        c.initialise();
    }
};

// The mean α of the particles within `radius` of the centre, and the largest α anywhere.
std::pair<double, double> alphaInside(const Particles& p, double radius) {
    const double* a = p.scalar(field::viscosityAlpha);
    double sum = 0, largest = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        double r2 = 0;
        for (int k = 0; k < 3; ++k) r2 += p.component(field::position, k)[i] * p.component(field::position, k)[i];
        if (r2 < radius * radius) sum += a[i], ++n;
        largest = std::max(largest, a[i]);
    }
    return {n ? sum / static_cast<double>(n) : 0.0, largest};
}

TEST(CullenDehnenSwitch, WithSelfGravityASmoothCollapseKeepsAlphaMinAndItsBounceRaisesAlpha) {
    // At t = 0.3 the interior has fallen to 0.95 R; gravity's part alone would give α_loc =
    // h² 4πGρ / (h² 4πGρ + c²) ≈ 0.6, the convergence's 3 H² ≈ 0.27 gives h² 3H² / c² ≈ 0.15,
    // α_loc ≈ 0.13 at t = 0.3 (0.06 at t = 0.2). Measured: mean α within 0.6 R 0.063 with
    // gravity's part removed, 0.61 kept (the switch as Cullen & Dehnen write it).
    ColdSphere removed;
    Case cs(removed.c.dir());
    Simulation sim(cs);
    while (sim.time() < 0.3 - 1e-12) sim.step(0.3);
    const auto [infall, largestInfall] = alphaInside(sim.particles(), 0.6);
    RecordProperty("MeanAlphaInfall", std::to_string(infall));
    EXPECT_LT(infall, 0.12) << "self-gravity taken for a shock";
    // The bounce: the centre's shock raises α towards α_max (measured: largest α 0.91 by t = 1.2).
    double largest = 0;
    while (sim.time() < 1.2 - 1e-12) {
        sim.step(1.2);
        largest = std::max(largest, alphaInside(sim.particles(), 10).second);
    }
    RecordProperty("LargestAlphaAtTheBounce", std::to_string(largest));
    EXPECT_GT(largest, 0.7) << "the bounce's shock did not raise alpha";

    ColdSphere kept(", removeGravity: false");
    Case ck(kept.c.dir());
    Simulation withGravity(ck);
    while (withGravity.time() < 0.3 - 1e-12) withGravity.step(0.3);
    const double keptInfall = alphaInside(withGravity.particles(), 0.6).first;
    RecordProperty("MeanAlphaInfallGravityKept", std::to_string(keptInfall));
    EXPECT_GT(keptInfall, 0.3) << "the case does not tell the two apart";
}

// What building the Sod case with `physics` as constant/physics throws, "" if nothing.
std::string refusal(const std::string& physics, const std::string& integrator = "") {
    CaseCopy c(tutorial("shockTube/sod"), "sod");
    c.write("constant/physics", physics);
    if (!integrator.empty()) c.replace("system/sphSchemes", "type: leapfrog", integrator);
    return inputErrorOf(c);
}

TEST(CullenDehnenSwitch, AnUnknownSwitchAndIndividualTimeStepsAreRefused) {
    std::string e = refusal("viscosity: {type: artificialViscosity, switch: cullenDenhen}\n");
    EXPECT_NE(e.find("physics:1"), std::string::npos) << e;
    EXPECT_NE(e.find("cullenDehnen"), std::string::npos) << e;
    e = refusal("viscosity: {type: artificialViscosity, switch: cullenDehnen}\n",
                "type: leapfrog, individualTimeSteps: {maxLevels: 4}");
    EXPECT_NE(e.find("successive evaluations"), std::string::npos) << e;
    EXPECT_EQ(refusal("viscosity: {type: artificialViscosity, switch: cullenDehnen}\n"), "");
    EXPECT_EQ(refusal("viscosity: {type: artificialViscosity, switch: morrisMonaghan}\n",
                      "type: leapfrog, individualTimeSteps: {maxLevels: 4}"),
              "");
}

TEST(CullenDehnenSwitch, RemoveGravityIsRefusedWithoutCullenDehnenOrWithoutSelfGravity) {
    std::string e = refusal("viscosity: {type: artificialViscosity, alphaMin: 0.1, removeGravity: false}\n");
    EXPECT_NE(e.find("removeGravity"), std::string::npos) << e;
    EXPECT_NE(e.find("switch: cullenDehnen"), std::string::npos) << e;
    // Sod has no selfGravity: removeGravity would do nothing there.
    e = refusal("viscosity: {type: artificialViscosity, switch: cullenDehnen, removeGravity: true}\n");
    EXPECT_NE(e.find("physics:1"), std::string::npos) << e;
    EXPECT_NE(e.find("lists selfGravity"), std::string::npos) << e;
}

} // namespace
} // namespace shizuku::testing
