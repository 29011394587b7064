#pragma once
// A uniform periodic box of ideal gas at rest with small random velocities, assembled as a real
// case directory in a temporary folder (the same path users take), for benchmarks.
#include "eos/Materials.hpp"
#include "init/ParticleGenerator.hpp"
#include "io/VtpWriter.hpp"
#include "simulation/Case.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace shizuku::bench {

namespace fs = std::filesystem;

// `perSide` particles per unit length in a unit box of dimension `dim`; `physics`, when not empty,
// is written as constant/physics (e.g. the artificial viscosity).
inline fs::path writeBoxCase(int dim, int perSide, const std::string& formulation, double eta,
                             const std::string& kernel = "cubicSpline", const std::string& physics = "") {
    std::random_device rd;
    fs::path dir = fs::temp_directory_path() / fmt::format("shizuku-bench-{}", rd()) / "box";
    fs::create_directories(dir / "system");
    fs::create_directories(dir / "constant");
    std::string lo = dim == 1 ? "[0]" : dim == 2 ? "[0, 0]" : "[0, 0, 0]";
    std::string hi = dim == 1 ? "[1]" : dim == 2 ? "[1, 1]" : "[1, 1, 1]";
    std::string per = dim == 1 ? "[true]" : dim == 2 ? "[true, true]" : "[true, true, true]";
    std::string vel = dim == 1 ? "[\"0.01*sin(2*pi*x)\"]"
                      : dim == 2 ? "[\"0.01*sin(2*pi*y)\", \"0.01*sin(2*pi*x)\"]"
                                 : "[\"0.01*sin(2*pi*y)\", \"0.01*sin(2*pi*z)\", \"0.01*sin(2*pi*x)\"]";
    std::ofstream(dir / "system/controlDict") << "endTime: 1.0\nwriteControl: none\nprogressInterval: 1e9\n";
    std::ofstream(dir / "system/sphSchemes")
        << fmt::format("dimension: {}\nformulation: {{type: {}}}\nkernel: {{type: {}}}\n"
                       "smoothingLength: {{eta: {}}}\nintegrator: {{type: leapfrog}}\n"
                       "domain: {{min: {}, max: {}, periodic: {}}}\n",
                       dim, formulation, kernel, eta, lo, hi, per);
    std::ofstream(dir / "system/initDict")
        << fmt::format("regions:\n  - shape: {{type: box, min: {}, max: {}}}\n    spacing: {:.17g}\n"
                       "    material: gas\n    fields: {{Density: 1, Pressure: 1, Velocity: {}}}\n",
                       lo, hi, 1.0 / perSide, vel);
    std::ofstream(dir / "constant/materials") << "gas:\n  eos: {type: idealGas, gamma: 1.6666666666666667}\n";
    if (!physics.empty()) std::ofstream(dir / "constant/physics") << physics << "\n";
    Case c(dir);
    Materials m = Materials::fromDictionary(c.materials());
    Particles p = generateParticles(c.initDict(), dim, m);
    fs::create_directories(dir / "0");
    writeVtp(dir / "0/particles.vtp", p, 0.0);
    return dir;
}

} // namespace shizuku::bench
