// Probes (system/functions, libraries/simulation/functions/Probes.hpp) on the still tank
// (tutorials/freeSurface/stillTank): the probe pressure of settled water is the weight of the
// water above the probe, a restarted run continues the probe files without duplicated rows, and
// bad probe input is refused with the file, line and key.
#include "CaseFixture.hpp"

#include <cmath>
#include <cstdio>

namespace shizuku::testing {
namespace {

// The columns of a probes CSV (header skipped).
std::vector<std::vector<double>> readRows(const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
        std::vector<double> row;
        std::stringstream s(line);
        std::string cell;
        while (std::getline(s, cell, ',')) row.push_back(std::stod(cell));
        rows.push_back(row);
    }
    return rows;
}

// Weight per unit width of the water above height y (2D: masses are per unit depth): the
// hydrostatic pressure rho g h of the column above, compression included.
double weightAbove(const Particles& p, double y) {
    double m = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.materials()[i] == 0 && p.component(field::position, 1)[i] > y) m += p.scalar(field::mass)[i];
    }
    return 9.81 * m / 1.0;
}

constexpr double settled = 1.0, end = 2.0; // average over the second second

// Water probes midway between particle rows (dx = 0.05, rows at 0.025 + k dx), a support (0.14 m)
// or more from the surface and the floor; the same points from fluid and walls, and the floor's
// surface point (0.5, 0) both ways.
const char* tankFunctions = R"(probes:
  type: probes
  fields: [Pressure, Velocity]
  locations: [[0.5, 0.2], [0.5, 0.4], [0.5, 0.6], [0.5, 0.8], [0.5, 0.0]]
wallProbes:
  type: probes
  fields: [Pressure]
  includeWalls: true
  writeControl: runTime
  writeInterval: 0.01
  locations: [[0.5, 0.2], [0.5, 0.0]]
)";

TEST(Probes, SettledTankPressureIsTheWeightOfTheWaterAbove) {
    CaseCopy c(tutorial("freeSurface/stillTank"), "tank");
    c.replace("system/controlDict", "endTime: 20", "endTime: 2");
    c.replace("system/controlDict", "writeControl: runTime", "writeControl: none");
    c.write("system/functions", tankFunctions);
    c.initialise();
    Case cs(c.dir());
    Simulation sim(cs);
    sim.run();
    const fs::path folder = c.dir() / "postProcessing/probes/0";
    const auto rows = readRows(folder / "Pressure.csv");
    ASSERT_GT(rows.size(), 1000u);
    EXPECT_EQ(rows.size(), sim.steps() + 1) << "a row at the start and after every step";
    EXPECT_EQ(rows.front()[0], 0.0);
    EXPECT_EQ(rows.back()[0], sim.time());
    EXPECT_EQ(readRows(folder / "Velocity.csv").front().size(), 1 + 2 * 5) << "x and y per probe";
    const auto walls = readRows(c.dir() / "postProcessing/wallProbes/0/Pressure.csv");
    EXPECT_NEAR(walls.size(), 201, 1) << "every 0.01 s";
    auto mean = [&](const std::vector<std::vector<double>>& r, std::size_t column) {
        double sum = 0;
        int n = 0;
        for (const auto& row : r) {
            if (row[0] >= settled) sum += row[column], ++n;
        }
        return sum / n;
    };
    // The water settles (the kinetic energy of the start-up waves decays); the weight above a probe
    // barely moves after 1 s, so the final particles give it.
    const Particles& p = sim.particles();
    const double heights[] = {0.2, 0.4, 0.6, 0.8};
    for (int k = 0; k < 4; ++k) {
        const double ref = weightAbove(p, heights[k]);
        const double probe = mean(rows, 1 + k);
        std::printf("y = %.1f: probe %.1f Pa, weight above %.1f Pa (%+.2f %%), rho0 g (H - y) %.1f Pa\n",
                    heights[k], probe, ref, 100 * (probe / ref - 1), 1000 * 9.81 * (1 - heights[k]));
        EXPECT_NEAR(probe / ref, 1.0, 0.01) << "probe at y = " << heights[k];
    }
    const double walled = mean(walls, 1), wallSurface = mean(walls, 2), fluidSurface = mean(rows, 5);
    const double weight = weightAbove(p, -1);
    std::printf("y = 0.2 with walls: %.1f Pa; floor (0.5, 0): fluid only %.1f Pa (%+.2f %%), with walls %.1f Pa "
                "(%+.2f %%) of rho g H = %.1f Pa\n",
                walled, fluidSurface, 100 * (fluidSurface / weight - 1), wallSurface, 100 * (wallSurface / weight - 1),
                weight);
    EXPECT_NEAR(walled / mean(rows, 1), 1.0, 1e-3) << "far from the walls they do not enter the sum";
    // With the walls the floor point reads Adami's extrapolation of the water's pressure onto the
    // wall (+1.2 % measured: the water's own +0.8 % and the extrapolation's); from the water alone
    // the one-sided sum reads the pressure about 0.03 m (0.6 dx) above the floor (-2.0 %).
    EXPECT_NEAR(wallSurface / weight, 1.0, 0.015) << "fluid and walls: the floor's pressure";
    EXPECT_LT(fluidSurface, weight);
    EXPECT_GT(fluidSurface, weightAbove(p, 0.05));
}

// The coarse tank (dx = 0.1): 120 steps; 60 steps, then continued to 120 (maxSteps, so that no
// step is shortened to land on an end time; a checkpoint every 60 steps in both, so that both
// rebuild the neighbour list there, the restart contract), with rows of a killed run (past the
// checkpoint, a cut line) left in the files. The continued files equal the uninterrupted ones
// byte for byte.
// The still tank at dx = 0.1 (4-layer walls) for `maxSteps` steps, without VTK output, with
// `functions` as system/functions.
std::unique_ptr<CaseCopy> coarseTank(const std::string& name, const std::string& functions, int maxSteps) {
    auto c = std::make_unique<CaseCopy>(tutorial("freeSurface/stillTank"), name);
    c->replace("system/initDict", "spacing: 0.05", "spacing: 0.1");
    c->replace("system/initDict", "thickness: 0.2", "thickness: 0.4");
    c->replace("system/controlDict", "endTime: 20",
               fmt::format("endTime: 20\nmaxSteps: {}\ncheckpointEverySteps: 60", maxSteps));
    c->replace("system/controlDict", "writeControl: runTime", "writeControl: none");
    c->write("system/functions", functions);
    c->initialise();
    return c;
}

void runCase(const CaseCopy& c) {
    Case cs(c.dir());
    Simulation sim(cs);
    sim.run();
}

TEST(Probes, ARestartedRunAppendsWithoutDuplicatingRows) {
    const std::string functions =
        R"(probes: {type: probes, fields: [Pressure], locations: [[0.5, 0.3]], writeControl: timeStep, writeInterval: 3}
gauge: {type: probes, gauges: [[0.5, -0.2]], gaugeStep: 0.01, writeControl: runTime, writeInterval: 0.0053}
)";
    auto makeCase = [&](const std::string& name) { return coarseTank(name, functions, 120); };
    auto straight = makeCase("straight");
    runCase(*straight);
    auto continued = makeCase("continued");
    continued->replace("system/controlDict", "maxSteps: 120", "maxSteps: 60");
    runCase(*continued);
    const fs::path probe = continued->dir() / "postProcessing/probes/0/Pressure.csv";
    const fs::path depth = continued->dir() / "postProcessing/gauge/0/depth.csv";
    std::ofstream(probe, std::ios::app) << "1.15,1234\n1.16,12";
    std::ofstream(depth, std::ios::app) << "1.15,0.5\n";
    continued->replace("system/controlDict", "maxSteps: 60", "maxSteps: 120\nstartFrom: latestTime");
    runCase(*continued);
    for (const char* file : {"probes/0/Pressure.csv", "gauge/0/depth.csv"}) {
        const std::string a = straight->read(std::string("postProcessing/") + file);
        const std::string b = continued->read(std::string("postProcessing/") + file);
        EXPECT_GT(std::count(a.begin(), a.end(), '\n'), 10) << file;
        EXPECT_EQ(a, b) << file;
    }
    // The depth gauge sees the water column: about H = 1 m at rest (the start-up sloshing is small).
    const auto rows = readRows(straight->dir() / "postProcessing/gauge/0/depth.csv");
    EXPECT_NEAR(rows.front()[1], 1.0, 0.02);
    EXPECT_NEAR(rows.back()[1], 1.0, 0.02);
}

// A case without system/functions builds no function: no stage in the timing table, no
// postProcessing/ folder; with one listed, the stage appears.
TEST(Probes, WithoutSystemFunctionsNothingIsBuilt) {
    auto tank = coarseTank("tank", "", 5);
    const CaseCopy& c = *tank;
    fs::remove(c.dir() / "system/functions");
    auto stages = [&] {
        Case cs(c.dir());
        Simulation sim(cs);
        sim.run();
        return sim.timers().stages();
    };
    const auto without = stages();
    EXPECT_EQ(std::count(without.begin(), without.end(), "functions"), 0);
    EXPECT_FALSE(fs::exists(c.dir() / "postProcessing"));
    c.write("system/functions", "probes: {type: probes, fields: [Pressure], locations: [[0.5, 0.5]]}\n");
    const auto with = stages();
    EXPECT_EQ(std::count(with.begin(), with.end(), "functions"), 1);
    EXPECT_TRUE(fs::exists(c.dir() / "postProcessing/probes/0/Pressure.csv"));
}

// A restart that samples one more field: the files it continues keep their rows, the new field's
// file starts at the restart.
TEST(Probes, ARestartWithAnotherFieldContinuesTheOldFilesAndStartsTheNewOne) {
    auto c = coarseTank("tank", "probes: {type: probes, fields: [Pressure], locations: [[0.5, 0.3]]}\n", 30);
    runCase(*c);
    const fs::path folder = c->dir() / "postProcessing/probes/0";
    const double checkpoint = readRows(folder / "Pressure.csv").back()[0];
    c->write("system/functions", "probes: {type: probes, fields: [Pressure, Density], locations: [[0.5, 0.3]]}\n");
    c->replace("system/controlDict", "maxSteps: 30", "maxSteps: 40\nstartFrom: latestTime");
    runCase(*c);
    const auto pressure = readRows(folder / "Pressure.csv"), density = readRows(folder / "Density.csv");
    EXPECT_EQ(pressure.size(), 41u) << "steps 0 to 40, each once";
    ASSERT_EQ(density.size(), 10u) << "steps 31 to 40";
    EXPECT_GT(density.front()[0], checkpoint);
    EXPECT_EQ(density.back()[0], pressure.back()[0]);
    // Water 0.7 m deep: rho0 (1 + rho0 g d / (rho0 c0^2)) to first order, 1007 kg/m^3.
    EXPECT_NEAR(density.back()[1], 1000 * (1 + 1000 * 9.81 * 0.7 / (1000 * 31.32 * 31.32)), 3);
}

// Bad probe input: the message names system/functions, its line and the key, and what is valid.
TEST(Probes, BadInputIsRefusedWithFileLineAndKey) {
    struct Bad { const char* functions; std::vector<std::string> expected; };
    const std::vector<Bad> cases = {
        {"probes:\n  type: probes\n  fields: [Pressure]\n  locations: [[0.5, 0.2], [0.5, 3.5]]\n",
         {"system/functions:4: 'probes.locations'", "point 1 lies outside the domain", "y = 3.5 is not in [-0.5, 2]"}},
        {"probes: {type: probes, fields: [Presure], locations: [[0.5, 0.5]]}\n",
         {"system/functions:1: 'probes.fields'", "unknown field 'Presure'", "did you mean 'Pressure'"}},
        {"probes: {type: probes, fields: [Pressure], locations: [[0.5, 0.5, 0.1]]}\n",
         {"'probes.locations'", "point 0 must have 2 coordinates (the case is 2D)"}},
        {"probes: {type: probes, feilds: [Pressure], locations: [[0.5, 0.5]]}\n",
         {"'probes.feilds'", "unknown parameter of function 'probes'", "did you mean 'fields'"}},
        {"probes: {type: prob, fields: [Pressure]}\n", {"'probes.type'", "unknown function type 'prob'"}},
        {"probes: {type: probes, fields: [Pressure]}\n", {"without locations or gauges"}},
        {"probes: {type: probes, gauges: [[0.5, 0]]}\n", {"'probes.gaugeStep'", "gauges need gaugeStep > 0"}},
        {"probes: {type: probes, fields: [Pressure], locations: [[0.5, 0.5]], writeInterval: 2.5}\n",
         {"'probes.writeInterval'", "must be a whole number"}},
    };
    CaseCopy c(tutorial("freeSurface/stillTank"), "tank");
    c.initialise();
    for (const auto& bad : cases) {
        c.write("system/functions", bad.functions);
        const std::string what = inputErrorOf(c, false);
        for (const auto& part : bad.expected) EXPECT_NE(what.find(part), std::string::npos) << what;
    }
}

} // namespace
} // namespace shizuku::testing
