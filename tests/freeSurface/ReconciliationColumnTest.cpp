// Y-DISPH's EOS reconciliation in the note's column (tutorials/freeSurface/hydrostaticColumn's
// geometry) with a stiff liquid, Tait γ = 7 (c0 = 10, g = H = 1), started from its hydrostatic
// density, with the pressure floor Y-DISPH needs at the free surface. Near the surface
// Γ = ρc²/p reaches 1e5, where the note's fixed point contracts by 1 - 1/Γ per iteration:
// Newton steps on p must reach the tolerance 1e-10 in at most 6 iterations at every step after
// the first, and the fixed point, given the same cap, must not (so the test sees the difference
// it claims).
#include "CaseFixture.hpp"

#include "formulations/ydisph/YDISPH.hpp"

#include <fmt/format.h>

#include <cstdio>

namespace shizuku::testing {
namespace {

struct ReconciliationRun {
    int maxIterations;   // the most iterations any step took
    long cappedSteps;    // steps that ended at the cap above the tolerance
    long steps;
    double worstResidual;
    std::string statistics;
};

ReconciliationRun runColumn(const std::string& method) {
    CaseCopy c(tutorial("freeSurface/hydrostaticColumn"), "stiffColumn");
    const double dx = 0.05;
    c.write("system/controlDict", "endTime: 0.1\nwriteControl: none\nthreads: 1\n");
    c.write("system/sphSchemes",
            "dimension: 2\n"
            "formulation: {type: ydisph, pressureFloor: 1.0e-3, tolerance: 1e-10, maxIterations: 6, "
            "reconciliation: " + method + "}\n"
            "kernel: {type: quinticSpline}\nsmoothingLength: {eta: 1.2, hMax: 0.15}\n"
            "integrator: {type: leapfrog, cfl: 0.3}\n"
            "domain: {min: [0, -0.5], max: [1, 2.0], periodic: [true, false]}\n");
    // Hydrostatic Tait density: P = ρ0 g d, ρ = ρ0 (1 + P/B)^(1/7), B = ρ0 c0²/γ = 100/7.
    c.write("system/initDict",
            fmt::format("regions:\n"
                        "  - name: floor\n    shape: {{type: box, min: [0, {}], max: [1, 0]}}\n"
                        "    spacing: {}\n    material: floor\n"
                        "    fields: {{Density: 1.0097, InternalEnergy: 1, Velocity: [0, 0]}}\n"
                        "  - name: column\n    shape: {{type: box, min: [0, 0], max: [1, 1]}}\n"
                        "    spacing: {}\n    material: fluid\n"
                        "    fields: {{Density: \"(1 + 0.07 * (1 - y)) ^ (1 / 7)\", InternalEnergy: 1, "
                        "Velocity: [0, 0]}}\n",
                        -4 * dx, dx, dx));
    c.write("constant/materials", "fluid:\n  eos: {type: tait, rho0: 1, c0: 10, gamma: 7}\n"
                                  "floor:\n  eos: {type: tait, rho0: 1, c0: 10, gamma: 7}\n");
    c.write("constant/physics", "gravity: {type: uniformGravity, g: [0, -1]}\n"
                                "floor: {type: walls, material: floor, boundary: dynamic}\n");
    c.initialise();
    Case cs(c.dir());
    Simulation sim(cs);
    sim.run();
    const auto& y = dynamic_cast<const YDISPH&>(sim.formulation());
    return {y.maxIterationsSeen(), y.cappedSteps(), y.reconciledSteps(), y.worstResidual(), y.statistics()};
}

TEST(YDISPHReconciliation, NewtonReachesTheToleranceInAtMostSixIterationsInAStiffColumn) {
    const ReconciliationRun newton = runColumn("newton");
    std::printf("[ measured ] newton: %s\n", newton.statistics.c_str());
    ASSERT_GT(newton.steps, 50);
    // The first step also removes the start's inconsistency: the prescribed density's kernel
    // error times Γ, a residual of order 1e2 (measured 8e-9 after its 6 iterations). Every later
    // step must end below the tolerance within the cap.
    EXPECT_LE(newton.cappedSteps, 1) << newton.statistics;
    EXPECT_LE(newton.maxIterations, 6);
    EXPECT_LT(newton.worstResidual, 1e-8);
}

TEST(YDISPHReconciliation, TheFixedPointDoesNotConvergeThereWithTheSameCap) {
    const ReconciliationRun fixedPoint = runColumn("fixedPoint");
    std::printf("[ measured ] fixed point: %s\n", fixedPoint.statistics.c_str());
    EXPECT_GT(fixedPoint.cappedSteps, fixedPoint.steps / 2) << fixedPoint.statistics;
    EXPECT_GT(fixedPoint.worstResidual, 1e-6);
}

} // namespace
} // namespace shizuku::testing
