#pragma once
// Confinement: a Shizuku binary reads, writes and deletes only inside its case (or study)
// directory. Every path a case names, and every directory it writes into, goes through here.
//
//   confined(root, "0/particles.vtp")   a path named by an input file, checked before use
//   outputDirectory(root, "VTK")        a directory to write into, made without following links
//
// The root itself may be reached through symbolic links (it is the directory the user chose);
// below it, a path must stay inside both as written and after resolving symbolic links.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace shizuku::io {

// A path that would leave its root. what() is the reason, e.g. "'../x.vtp' leaves the case
// directory ('..' above it)"; callers turn it into an InputError naming file, line and key.
class OutsideRoot : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// root / relative, confined. Refused: an empty path, an absolute path, one that climbs out of
// root as written ("../x", "a/../../x"), one whose existing part resolves outside root through a
// symbolic link, and a dangling symbolic link. `what` names the root in messages ("case", "study").
std::filesystem::path confined(const std::filesystem::path& root, const std::string& relative,
                               const char* what = "case");

// Makes root / relative a directory (each missing component with mkdirat), following no
// symbolic link below root: a component that is a link, or not a directory, is refused with
// OutsideRoot. Returns root / relative.
std::filesystem::path outputDirectory(const std::filesystem::path& root, const std::filesystem::path& relative);

} // namespace shizuku::io
