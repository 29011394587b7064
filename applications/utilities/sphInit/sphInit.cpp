// sphInit: builds a case's initial particles from system/initDict and writes 0/particles.vtp
// (the role blockMesh + setFields play in OpenFOAM).
#include "../../common/ApplicationMain.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Plugins.hpp"
#include "eos/Materials.hpp"
#include "init/ParticleGenerator.hpp"
#include "init/Shape.hpp"
#include "io/CaseLock.hpp"
#include "io/VtpWriter.hpp"
#include "simulation/Case.hpp"
#include "simulation/Simulation.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>

using namespace shizuku;

int main(int argc, char** argv) {
    setupLogging();
    CLI::App app{"sphInit: build initial particles from system/initDict into 0/particles.vtp", "sphInit"};
    useOpenFoamStyleHelp(app);
    std::string caseDir = ".";
    app.add_option("-c,--case", caseDir, "case directory (default: current directory)")->option_text("DIR");
    app.add_option("case_dir", caseDir, "case directory");
    if (auto code = parseArguments(app, openFoamStyleArgs(argc, argv, {"case"}))) return *code;
    return runReportingErrors([&] {
        Case c(caseDir);
        io::CaseLock lock(c.dir(), "sphInit");
        loadPlugins(c.controlDict(), c.dir());
        const int dim = c.dimension(); // read as sphSolve reads it
        Materials materials = Materials::fromDictionary(c.materials());
        std::vector<RegionSummary> summary;
        Particles p = generateParticles(c.initDict(), dim, materials, &summary);
        std::filesystem::path out = c.outputDirectory("0") / "particles.vtp";
        writeVtp(out, p, 0.0, {}, materials.names());
        for (const auto& s : summary) {
            fmt::print("region {:<12} {:>9} particles  spacing {:.6g}  mass {:.6g}..{:.6g}\n", s.name, s.particles,
                       s.spacing, s.massMin, s.massMax);
        }
        fmt::print("Wrote {} particles to {}\n", p.size(), out.string());
        return 0;
    });
}
