#pragma once
// A case directory (OpenFOAM layout, see doc/architecture.md):
//   system/controlDict  system/sphSchemes  system/initDict  constant/materials  constant/physics
//   system/functions (optional)
// Case reads the dictionaries; it knows nothing of what they select. It is also where every
// path of the case is resolved: file() and outputDirectory() keep a run inside its directory
// (io/CasePaths.hpp), whatever the dictionaries name and whatever links the directory holds.
#include "core/Dictionary.hpp"
#include "core/Params.hpp"

#include <filesystem>
#include <string>

namespace shizuku {

// The declared dictionaries of a case (ASPECT style: declared once, read against the
// declaration, printed by `sphSolve -help sphSchemes`; system/controlDict's are RunControl's).
// system/sphSchemes at the top level; its models are `{type: NAME, ...}` of their registries.
ParamList schemesParams();
// system/sphSchemes' domain: the box and its periodic axes.
ParamList domainParams();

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
    // system/sphSchemes' dimension (1, 2 or 3): the one read sphInit, sphSolve and sphSample share.
    int dimension() const;
    // system/initDict, read on demand (only sphInit needs it).
    Dictionary initDict() const;
    // A file of the case, e.g. file("0/particles.vtp"), confined to the case directory: a path
    // that leaves it (absolute, "..", a symbolic link out) is an InputError naming the path.
    std::filesystem::path file(const std::string& relative) const;
    // The same for a path a dictionary names: the InputError names the file, line and key.
    std::filesystem::path file(const Dictionary& dict, const std::string& key, const std::string& relative) const;
    // An output directory of the case (VTK, checkpoint, crash, postProcessing/sample), created
    // without following symbolic links: a link there is refused (InputError naming it).
    std::filesystem::path outputDirectory(const std::string& relative) const;
    // Every key of every dictionary was read by someone: a typo anywhere is an error.
    void requireAllRead() const;
    // The dictionaries as read, one YAML document each, for the copy kept with the output.
    std::string dump() const;

private:
    std::filesystem::path dir_;
    Dictionary controlDict_, schemes_, materials_, physics_, functions_;
};

} // namespace shizuku
