#pragma once
// Edits of a case's dictionaries addressed as "file:key.path", e.g.
//   "system/sphSchemes:kernel.type"  or  "system/initDict:regions[0].particleMass".
// Used by sphStudy to derive each point of a sweep from one base case, and by sphEdit (the
// tutorials' Allrun -quick) to change a copied case.
#include <filesystem>
#include <string>

namespace shizuku {

// Sets the scalar at `address` (creating missing map keys, not list items) and rewrites the file
// atomically. The file must lie inside `caseDir` (no absolute path, no "..", no link out).
// Throws InputError naming `source` (where the edit was asked for) and the address when it does
// not, or when the file or a list index does not exist. `value` is YAML: 0.1, word, [1, 2], {type: x}.
void applyCaseEdit(const std::filesystem::path& caseDir, const std::string& address, const std::string& value,
                   const std::string& source = "studyDict");

} // namespace shizuku
