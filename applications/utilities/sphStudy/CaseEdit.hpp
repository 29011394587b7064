#pragma once
// Edits of a case's dictionaries addressed as "file:key.path", e.g.
//   "system/sphSchemes:kernel.type"  or  "system/initDict:regions[0].particleMass".
// Used by sphStudy to derive each point of a sweep from one base case.
#include <filesystem>
#include <string>

namespace shizuku {

// Sets the scalar at `address` (creating missing map keys, not list items) and rewrites the file
// atomically. The file must lie inside `caseDir` (no absolute path, no "..", no link out).
// Throws InputError naming the address when it does not, or the file or a list index does not exist.
void applyCaseEdit(const std::filesystem::path& caseDir, const std::string& address, const std::string& value);

} // namespace shizuku
