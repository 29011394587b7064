// libFuzzer target: bytes -> dictionaries -> validated case (what `sphSolve -validate` does).
//
// The input is the text of a case's dictionaries, one after the other, separated by lines that
// are exactly "%%":
//     system/controlDict %% system/sphSchemes %% constant/materials %% constant/physics
// A section that is not there is a missing file (the case must say so). The sections are written
// into a private case directory that also holds a small valid 0/particles.vtp, then the case is
// read and every model it names is built (Case + Simulation). The contract: either that succeeds
// or the project's InputError comes out. Anything else (another exception, a crash, a sanitizer
// report, a hang) is a bug.
#include "core/Error.hpp"
#include "FuzzParticles.hpp"
#include "simulation/Case.hpp"
#include "simulation/Simulation.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace shizuku;

namespace {

fs::path caseDir;
const char* files[] = {"system/controlDict", "system/sphSchemes", "constant/materials", "constant/physics"};

std::vector<std::string> splitSections(const std::string& text) {
    std::vector<std::string> out(1);
    std::size_t pos = 0;
    while (pos <= text.size()) {
        std::size_t end = text.find('\n', pos);
        std::string line = text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
        if (line == "%%") {
            out.emplace_back();
        } else {
            out.back() += line;
            if (end != std::string::npos) out.back() += '\n';
        }
        if (end == std::string::npos) break;
        pos = end + 1;
    }
    return out;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    spdlog::set_level(spdlog::level::off);
    // One directory per process (libFuzzer -jobs/-fork run several), in memory where possible.
    fs::path base = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    caseDir = base / ("shizuku-fuzz-" + std::to_string(getpid())) / "case";
    fs::create_directories(caseDir / "system");
    fs::create_directories(caseDir / "constant");
    fs::create_directories(caseDir / "0");
    writeFuzzParticles(caseDir / "0/particles.vtp");
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> sections = splitSections(std::string(reinterpret_cast<const char*>(data), size));
    for (std::size_t k = 0; k < 4; ++k) {
        fs::path f = caseDir / files[k];
        if (k < sections.size()) {
            std::ofstream(f, std::ios::binary) << sections[k];
        } else {
            fs::remove(f);
        }
    }
    try {
        Case c(caseDir);
        Simulation sim(c);
        (void)sim.pipeline();
    } catch (const InputError&) {
        // The documented outcome for bad input.
    } catch (const std::exception& e) {
        std::fprintf(stderr, "not an InputError: %s\n", e.what());
        std::abort();
    }
    return 0;
}
