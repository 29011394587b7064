#include "CaseEdit.hpp"

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/CasePaths.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <regex>
#include <vector>

namespace shizuku {

namespace {
struct Step {
    std::string key;
    int index = -1; // >= 0: a list item
};

std::vector<Step> parsePath(const std::string& path, const std::string& address, const std::string& source) {
    std::vector<Step> steps;
    static const std::regex part(R"(^([A-Za-z_][A-Za-z0-9_]*)(?:\[(\d+)\])?$)");
    std::size_t start = 0;
    while (start <= path.size()) {
        std::size_t dot = path.find('.', start);
        std::string piece = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
        std::smatch m;
        if (!std::regex_match(piece, m, part)) {
            throw InputError(source, 0, address, fmt::format("'{}' is not a key or key[index]", piece));
        }
        steps.push_back({m[1], m[2].matched ? std::stoi(m[2]) : -1});
        if (dot == std::string::npos) break;
        start = dot + 1;
    }
    return steps;
}
} // namespace

void applyCaseEdit(const std::filesystem::path& caseDir, const std::string& address, const std::string& value,
                   const std::string& source) {
    std::size_t colon = address.find(':');
    if (colon == std::string::npos) {
        throw InputError(source, 0, address, "expected 'file:key.path', e.g. 'system/sphSchemes:kernel.type'");
    }
    std::filesystem::path file;
    try {
        file = io::confined(caseDir, address.substr(0, colon)); // the point's own copy, nothing outside it
    } catch (const io::OutsideRoot& e) {
        throw InputError(source, 0, address, e.what());
    }
    if (!std::filesystem::exists(file)) {
        throw InputError(source, 0, address, fmt::format("the case has no file '{}'", address.substr(0, colon)));
    }
    YAML::Node root = YAML::LoadFile(file.string());
    YAML::Node node = root;
    auto steps = parsePath(address.substr(colon + 1), address, source);
    for (std::size_t s = 0; s < steps.size(); ++s) {
        YAML::Node next = node[steps[s].key];
        if (steps[s].index >= 0) {
            if (!next.IsSequence() || static_cast<int>(next.size()) <= steps[s].index) {
                throw InputError(source, 0, address,
                                 fmt::format("'{}' has no item [{}]", steps[s].key, steps[s].index));
            }
            YAML::Node item = next[steps[s].index];
            next.reset(item); // rebind: yaml-cpp's operator= would overwrite the list itself
        }
        if (s + 1 == steps.size()) {
            if (steps[s].index >= 0) throw InputError(source, 0, address, "cannot replace a whole list item");
            node[steps[s].key] = YAML::Load(value);
        }
        node.reset(next); // rebind (operator= would overwrite the node it refers to)
    }
    YAML::Emitter out;
    out << root;
    io::writeFileAtomically(file, std::string(out.c_str()) + "\n");
}

} // namespace shizuku
