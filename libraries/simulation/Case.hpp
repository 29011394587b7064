#pragma once
// A case directory (OpenFOAM layout, see ARCHITECTURE.md):
//   system/controlDict  system/sphSchemes  system/initDict  constant/materials  constant/physics
//   system/functions (optional)
// Case reads the dictionaries; it knows nothing of what they select.
#include "core/Dictionary.hpp"

#include <filesystem>
#include <string>

namespace shizuku {

class Case {
public:
    // Reads the case's dictionaries. controlDict, sphSchemes and materials are required;
    // physics is optional (a scene without effects). Missing directory: InputError.
    explicit Case(const std::filesystem::path& dir);

    const std::filesystem::path& dir() const { return dir_; }
    std::string name() const; // the directory's name
    const Dictionary& controlDict() const { return controlDict_; }
    const Dictionary& schemes() const { return schemes_; }
    const Dictionary& materials() const { return materials_; }
    const Dictionary& physics() const { return physics_; }
    // system/functions: the run-time functions (probes; functions/RunFunction.hpp), empty if absent.
    const Dictionary& functions() const { return functions_; }
    // system/initDict, read on demand (only sphInit needs it).
    Dictionary initDict() const;
    // Path relative to the case, e.g. file("0/particles.vtp").
    std::filesystem::path file(const std::string& relative) const { return dir_ / relative; }
    // Every key of every dictionary was read by someone: a typo anywhere is an error.
    void requireAllRead() const;
    // The dictionaries as read, one YAML document each, for the copy kept with the output.
    std::string dump() const;

private:
    std::filesystem::path dir_;
    Dictionary controlDict_, schemes_, materials_, physics_, functions_;
};

} // namespace shizuku
