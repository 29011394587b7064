#include "simulation/Case.hpp"

#include <fmt/format.h>

namespace shizuku {

namespace fs = std::filesystem;

Case::Case(const fs::path& dir) : dir_(dir) {
    if (!fs::is_directory(dir)) {
        throw InputError(dir.string(), 0, "", "case directory does not exist");
    }
    // Names in messages are relative to the case, as a user reads them: "system/controlDict:4".
    auto read = [&](const char* rel) {
        fs::path f = dir / rel;
        if (!fs::exists(f)) {
            throw InputError((dir / rel).string(), 0, "", fmt::format("missing case file '{}'", rel));
        }
        return Dictionary::fromFile(f);
    };
    controlDict_ = read("system/controlDict");
    schemes_ = read("system/sphSchemes");
    materials_ = read("constant/materials");
    // Optional dictionaries: an absent file reads as empty.
    auto optional = [&](const char* rel) {
        return fs::exists(dir / rel) ? Dictionary::fromFile(dir / rel) : Dictionary::fromString("", (dir / rel).string());
    };
    physics_ = optional("constant/physics");
    functions_ = optional("system/functions");
}

std::string Case::name() const {
    fs::path p = fs::absolute(dir_).lexically_normal();
    if (p.filename().empty()) p = p.parent_path();
    return p.filename().string();
}

Dictionary Case::initDict() const { return Dictionary::fromFile(dir_ / "system/initDict"); }

void Case::requireAllRead() const {
    controlDict_.requireAllRead();
    schemes_.requireAllRead();
    materials_.requireAllRead();
    physics_.requireAllRead();
}

std::string Case::dump() const {
    std::string out;
    for (auto [name, d] : {std::pair{"system/controlDict", &controlDict_}, std::pair{"system/sphSchemes", &schemes_},
                           std::pair{"constant/materials", &materials_}, std::pair{"constant/physics", &physics_},
                           std::pair{"system/functions", &functions_}}) {
        if (d == &functions_ && d->keys().empty()) continue; // only cases that list functions
        out += fmt::format("# {}\n---\n{}\n", name, d->dump());
    }
    return out;
}

} // namespace shizuku
