#pragma once
// What keeps a sweep inside its study directory: a point runs in <study>/runs/<label>_<label>/,
// so labels are restricted to safe names, and each `set:` edit must name a file of the point's
// own copy of the case (io/CasePaths.hpp does the resolving).
#include "core/Dictionary.hpp"

#include <filesystem>
#include <string>

namespace shizuku::study {

// Characters a label may hold: letters, digits and . _ + - ; it starts with a letter, a digit or
// '_' (no "..", no hidden or option-like names) and is at most maxLabelLength long.
inline constexpr std::size_t maxLabelLength = 64;

// value["label"], refused at its file:line:key when it is not a safe name.
std::string safeLabel(const Dictionary& value);

// The file part of a `set:` address ("system/initDict:regions[0].spacing") must be a file of the
// base case that stays inside it (no absolute path, no "..", no link out): refused at
// set:line:address otherwise. The point's copy has the same layout, so this holds there too.
void checkEditTarget(const Dictionary& set, const std::string& address, const std::filesystem::path& baseCase);

// <runs>/<name> for a point whose name is a join of safe labels: one component, directly in runs.
std::filesystem::path pointDirectory(const std::filesystem::path& runs, const std::string& name);

// Copies base/system and base/constant into the fresh point directory `dir` (emptied first:
// remove_all does not follow links, and `dir` is a direct child of the study's runs/).
// Symbolic links are copied as links, never followed out of the base case.
void preparePointCopy(const std::filesystem::path& base, const std::filesystem::path& dir);

} // namespace shizuku::study
