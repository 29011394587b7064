#include "StudyPaths.hpp"

#include "io/CasePaths.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace shizuku::study {

namespace fs = std::filesystem;

namespace {
bool labelChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '+' || c == '-';
}
bool validLabel(const std::string& s) {
    if (s.empty() || s.size() > maxLabelLength) return false;
    const unsigned char first = static_cast<unsigned char>(s[0]);
    return (std::isalnum(first) || s[0] == '_') && std::all_of(s.begin(), s.end(), labelChar);
}
} // namespace

std::string safeLabel(const Dictionary& value) {
    const auto label = value.get<std::string>("label");
    if (!validLabel(label)) {
        throw value.error("label", fmt::format("'{}' is not a safe name for the point's directory: use letters, digits "
                                               "and . _ + - (starting with a letter, digit or _), at most {} characters",
                                               label.substr(0, maxLabelLength), maxLabelLength));
    }
    return label;
}

void checkEditTarget(const Dictionary& set, const std::string& address, const fs::path& baseCase) {
    const std::size_t colon = address.find(':');
    if (colon == std::string::npos) return; // applyCaseEdit names the missing 'file:' part
    try {
        io::confined(baseCase, address.substr(0, colon));
    } catch (const io::OutsideRoot& e) {
        throw set.error(address, fmt::format("{}; a `set:` edit may change only the point's own copy of the case",
                                             e.what()));
    }
}

fs::path pointDirectory(const fs::path& runs, const std::string& name) {
    const fs::path dir = runs / name;
    if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos ||
        dir.parent_path() != runs) {
        throw std::runtime_error(fmt::format("'{}' is not a point directory inside '{}'", name, runs.string()));
    }
    return dir;
}

void preparePointCopy(const fs::path& base, const fs::path& dir) {
    fs::remove_all(dir);
    fs::create_directory(dir);
    for (const char* sub : {"system", "constant"}) {
        fs::copy(base / sub, dir / sub, fs::copy_options::recursive | fs::copy_options::copy_symlinks);
    }
}

} // namespace shizuku::study
