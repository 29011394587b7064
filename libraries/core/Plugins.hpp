#pragma once
// Loads user plugin libraries (controlDict `libs: [...]`) before any model is built, so that the
// models they register are known when the case is read (LAMMPS/OpenFOAM style).
#include "core/Dictionary.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace shizuku {

// dlopen()s each library. Relative names are looked up next to the case first, then by the
// dynamic linker (LD_LIBRARY_PATH, rpath). Failure is an InputError with dlerror()'s text.
void loadPlugins(const Dictionary& controlDict, const std::filesystem::path& caseDir);
void loadPlugin(const std::string& library, const std::filesystem::path& caseDir,
                const Dictionary& where, const std::string& key);
// Libraries loaded so far (for the start-up log).
const std::vector<std::string>& loadedPlugins();
// Appended to "unknown <family> type 'name'": the model may come from a plugin library that the
// case does not list (none loaded) or that is not among the loaded ones.
std::string missingPluginHint(const std::string& name);

} // namespace shizuku
