// libFuzzer target: bytes -> a .vtp file -> readVtp (what sphSolve does with 0/particles.vtp and
// sphSample with every output file). The contract: the particles are read or the project's
// InputError comes out; anything else (another exception, a crash inside VTK, a sanitizer report,
// a hang, an allocation past -rss_limit_mb) is a bug. With SHIZUKU_FUZZ_SEEDS set, the
// initialisation first writes the solver's own valid file (appended, raw, zlib) there as a seed.
#include "FuzzParticles.hpp"
#include "core/Error.hpp"
#include "io/VtpReader.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using namespace shizuku;

namespace {
fs::path input;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    spdlog::set_level(spdlog::level::off);
    if (const char* seeds = std::getenv("SHIZUKU_FUZZ_SEEDS")) {
        fs::create_directories(seeds);
        writeFuzzParticles(fs::path(seeds) / "particles_appended.vtp");
    }
    fs::path base = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    fs::path dir = base / ("shizuku-fuzz-vtp-" + std::to_string(getpid()));
    fs::create_directories(dir);
    input = dir / "particles.vtp";
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::ofstream(input, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                  static_cast<std::streamsize>(size));
    for (int dim = 1; dim <= 3; dim += 2) {
        try {
            VtpData d = readVtp(input, dim);
            (void)d;
        } catch (const InputError&) {
            // The documented outcome for a bad file.
        } catch (const std::exception& e) {
            std::fprintf(stderr, "not an InputError: %s\n", e.what());
            std::abort();
        }
    }
    return 0;
}
