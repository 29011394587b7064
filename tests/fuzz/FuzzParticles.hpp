#pragma once
// The valid particle file the fuzz targets start from: the case fuzzer's 0/particles.vtp and the
// .vtp fuzzer's seed.
#include "core/FieldNames.hpp"
#include "core/Particles.hpp"
#include "io/VtpWriter.hpp"

#include <cstdint>
#include <filesystem>

namespace shizuku {

// Eight particles of material 0 on a unit cube's corners: valid in 1, 2 and 3 dimensions (the
// reader keeps the first `dimension` coordinates).
inline void writeFuzzParticles(const std::filesystem::path& file) {
    Particles p(3);
    p.addScalar(field::mass, true);
    p.addScalar(field::internalEnergy, true);
    p.addScalar(field::density, true);
    p.addVector(field::velocity, true);
    p.addVector(field::position, false);
    p.resize(8);
    for (std::size_t i = 0; i < 8; ++i) {
        p.ids()[i] = static_cast<std::int64_t>(i);
        p.materials()[i] = 0;
        for (int k = 0; k < 3; ++k) p.component(field::position, k)[i] = (i >> k) & 1 ? 0.75 : 0.25;
        p.scalar(field::mass)[i] = 0.125;
        p.scalar(field::internalEnergy)[i] = 1.0;
        p.scalar(field::density)[i] = 1.0;
    }
    writeVtp(file, p, 0.0);
}

} // namespace shizuku
