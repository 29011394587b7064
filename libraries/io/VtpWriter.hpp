#pragma once
// One VTK XML PolyData file (.vtp) per output time: the real particles as vertex cells, every
// field marked for output as a point array, plus Id, Material and the physical time (field array
// "TimeValue"). Binary, zlib-compressed appended data: lossless, so a .vtp restarts a run exactly.
// Field data also names what the numbers are (README.md, "A case directory"):
// "MaterialNames" (entry i names Material i) and "FieldUnits" ("Density [kg/m^3]", one entry per
// point array whose unit is known).
#include "core/Particles.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace shizuku {

// Writes p's real particles (ghosts are copies and are left out) to `file`, through "<file>.tmp"
// and a rename. Point arrays: each field with write == true, then `extraFields` (a vector field
// becomes a 3-component array, components beyond p.dim() written as 0), Id and Material.
// `materialNames` (constant/materials in file order) become the MaterialNames field data.
// Throws std::invalid_argument for an unknown extra field and std::runtime_error naming `file`
// if it cannot be written.
void writeVtp(const std::filesystem::path& file, const Particles& p, double time,
              const std::vector<std::string>& extraFields = {},
              const std::vector<std::string>& materialNames = {});

// The unit of a field Shizuku writes, in SI for a case whose inputs are SI ("" for a dimensionless
// field, std::nullopt for a field it does not know, e.g. one a plugin adds). Mass, volume and
// Y = pV are per unit depth in 2D and per unit area in 1D.
std::optional<std::string> fieldUnit(const std::string& name, int dim);

} // namespace shizuku
