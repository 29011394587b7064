#include "simulation/Case.hpp"

#include "io/CasePaths.hpp"
#include "neighbours/NeighbourSettings.hpp"
#include "neighbours/SmoothingLength.hpp"

#include <fmt/format.h>

namespace shizuku {

namespace fs = std::filesystem;

ParamList domainParams() {
    return {
        ParamSpec::requiredReals("min", "lower corner of the box, one entry per dimension"),
        ParamSpec::requiredReals("max", "upper corner of the box (each above min), one entry per dimension"),
        ParamSpec::flags("periodic", "[false, ...]", "periodic axes, one entry per dimension"),
    };
}

ParamList schemesParams() {
    return {
        ParamSpec::integer("dimension", 0, "space dimension").atLeast(1).atMost(3).require(),
        ParamSpec::model("kernel", "kernel", "the smoothing kernel"),
        ParamSpec::model("formulation", "formulation", "the SPH formulation"),
        ParamSpec::model("integrator", "integrator", "the time integrator and its time-step criteria"),
        ParamSpec::dict("smoothingLength", SmoothingLengthSettings::params(), "the smoothing-length solve")
            .absentMeans("every key's default"),
        ParamSpec::dict("neighbourSearch", NeighbourSettings::params(), "the neighbour search")
            .absentMeans("every key's default"),
        ParamSpec::dict("domain", domainParams(), "the simulation box").require(),
    };
}

Case::Case(const fs::path& dir) : dir_(dir) {
    if (!fs::is_directory(dir)) {
        throw InputError(dir.string(), 0, "", "case directory does not exist");
    }
    // Names in messages are relative to the case, as a user reads them: "system/controlDict:4".
    auto read = [&](const char* rel) {
        fs::path f = file(rel);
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
        return fs::exists(file(rel)) ? read(rel) : Dictionary::fromString("", (dir / rel).string());
    };
    physics_ = optional("constant/physics");
    functions_ = optional("system/functions");
}

std::string Case::name() const {
    fs::path p = fs::absolute(dir_).lexically_normal();
    if (p.filename().empty()) p = p.parent_path();
    return p.filename().string();
}

int Case::dimension() const {
    const long dim = schemes_.get<long>("dimension");
    if (dim < 1 || dim > 3) throw schemes_.error("dimension", fmt::format("must be 1, 2 or 3, not {}", dim));
    return static_cast<int>(dim);
}

Dictionary Case::initDict() const { return Dictionary::fromFile(file("system/initDict")); }

fs::path Case::file(const std::string& relative) const {
    try {
        return io::confined(dir_, relative);
    } catch (const io::OutsideRoot& e) {
        throw InputError((dir_ / relative).string(), 0, "", e.what());
    }
}

fs::path Case::file(const Dictionary& dict, const std::string& key, const std::string& relative) const {
    try {
        return io::confined(dir_, relative);
    } catch (const io::OutsideRoot& e) {
        throw dict.error(key, e.what());
    }
}

fs::path Case::outputDirectory(const std::string& relative) const {
    try {
        return io::outputDirectory(dir_, relative);
    } catch (const io::OutsideRoot& e) {
        throw InputError((dir_ / relative).string(), 0, "", e.what());
    }
}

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
