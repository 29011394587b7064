// The note's column (tutorials/freeSurface/hydrostaticColumn) with standard SPH at two coarse
// resolutions: the pressure profile approaches the exact hydrostatic one, P = g σ with σ the
// mass above per unit width, as the spacing halves; and the dynamic floor holds the column.
#include "CaseFixture.hpp"

#include "core/FieldNames.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace shizuku::testing {
namespace {

constexpr int fluid = 0;

// Mean |P_i - g σ_i| / (g σ_bottom) over the column's particles, σ_i the mass above i (half its
// own included) per unit width: exact hydrostatics whatever the positions.
double pressureError(const Particles& p, double width) {
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.materials()[i] == fluid) idx.push_back(i);
    const double* y = p.component(field::position, 1);
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return y[a] > y[b]; });
    double above = 0, err = 0, bottom = 0;
    for (std::size_t i : idx) {
        const double m = p.scalar(field::mass)[i];
        const double sigma = (above + 0.5 * m) / width;
        above += m;
        err += std::abs(p.scalar(field::pressure)[i] - sigma); // g = 1
        bottom = sigma;
    }
    return err / idx.size() / bottom;
}

double columnError(int perUnit, double endTime) {
    CaseCopy c(tutorial("freeSurface/hydrostaticColumn"), "column");
    const double dx = 1.0 / perUnit;
    // No launched particles; the column 1 wide (the periodic width must hold 2.5 supports).
    std::string init = "regions:\n"
                       "  - name: floor\n    shape: {type: box, min: [0, " + std::to_string(-4 * dx) + "], max: [1, 0]}\n"
                       "    spacing: " + std::to_string(dx) + "\n    material: floor\n"
                       "    fields: {Density: 1, InternalEnergy: 1, Velocity: [0, 0]}\n"
                       "  - name: column\n    shape: {type: box, min: [0, 0], max: [1, 1]}\n"
                       "    spacing: " + std::to_string(dx) + "\n    material: fluid\n"
                       "    fields: {Density: 1, InternalEnergy: 1, Velocity: [0, 0]}\n";
    c.write("system/initDict", init);
    c.replace("system/sphSchemes", "hMax: 0.05", "hMax: " + std::to_string(3 * dx));
    c.replace("system/sphSchemes", "max: [0.5, 2.0]", "max: [1, 2.0]");
    c.replace("system/controlDict", "endTime: 10", "endTime: " + std::to_string(endTime));
    c.replace("system/controlDict", "writeControl: runTime", "writeControl: none");
    c.initialise();
    Case cs(c.dir());
    Simulation sim(cs);
    sim.run();
    const Particles& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.materials()[i] == fluid) {
            EXPECT_GT(p.component(field::position, 1)[i], 0.0) << "below the floor";
        }
    }
    return pressureError(p, 1.0);
}

TEST(HydrostaticColumn, PressureProfileConvergesWithResolution) {
    const double coarse = columnError(10, 3.0), fine = columnError(20, 3.0);
    std::printf("column L1(P) / (rho g H): dx = 1/10 %.4f, dx = 1/20 %.4f\n", coarse, fine);
    EXPECT_LT(fine, 0.2);
    EXPECT_LT(fine, 0.75 * coarse);
}

} // namespace
} // namespace shizuku::testing
