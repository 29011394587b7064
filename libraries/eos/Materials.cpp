#include "eos/Materials.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace shizuku {

Materials Materials::fromDictionary(const Dictionary& dict) {
    Materials out;
    std::vector<std::string> names = dict.keys(); // yaml-cpp keeps file order: that is the numbering
    if (names.empty()) throw dict.error("no materials defined (each top-level key names a material)");
    for (const auto& name : names) {
        if (out.has(name)) throw dict.error(name, fmt::format("material '{}' is defined twice", name));
        Dictionary m = dict.sub(name);
        // Anything outside the declared entries is a typo or belongs elsewhere.
        const std::vector<std::string> known = paramNames(entryParams());
        m.expect(known);
        for (const auto& key : m.keys()) {
            if (std::find(known.begin(), known.end(), key) != known.end()) continue;
            throw m.error(key, fmt::format("unknown entry of material '{}'{}. A material has: {}", name,
                                           didYouMean(key, known), joinNames(known)));
        }
        out.add(name, eosRegistry().create(m.sub("eos")));
    }
    return out;
}

ParamList Materials::entryParams() {
    return {ParamSpec::model("eos", "eos", "the equation of state of the material")};
}

bool Materials::has(const std::string& name) const {
    return std::any_of(list_.begin(), list_.end(), [&](const Material& m) { return m.name == name; });
}

int Materials::index(const std::string& name, const Dictionary& where, const std::string& key) const {
    for (std::size_t i = 0; i < list_.size(); ++i) {
        if (list_[i].name == name) return static_cast<int>(i);
    }
    throw where.error(key, fmt::format("unknown material '{}'{}. Materials: {}", name, didYouMean(name, names()),
                                       list_.empty() ? std::string("none defined") : joinNames(names())));
}

std::vector<std::string> Materials::names() const {
    std::vector<std::string> out;
    for (const auto& m : list_) out.push_back(m.name);
    return out;
}

void Materials::add(std::string name, std::unique_ptr<EquationOfState> eos) {
    // Programming errors (the file-driven path checks duplicates with a file position first).
    if (!eos) throw std::logic_error(fmt::format("material '{}' added without an equation of state", name));
    if (has(name)) throw std::logic_error(fmt::format("material '{}' added twice", name));
    list_.push_back({std::move(name), std::move(eos)});
}

} // namespace shizuku
