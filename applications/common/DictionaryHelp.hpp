#pragma once
// `-help DICTIONARY`: the declared keys of a case dictionary (types, defaults, ranges), printed
// like `-help FAMILY NAME` prints a model's parameters. Each application lists the dictionaries it
// reads; the declarations live with the code that reads them (simulation/Case.hpp, ...).
#include "core/Error.hpp"
#include "core/Params.hpp"

#include <fmt/format.h>

#include <string>
#include <vector>

namespace shizuku {

struct DeclaredDictionary {
    std::string name;        // as given to -help, e.g. "controlDict"
    std::string file;        // relative to the case, e.g. "system/controlDict"
    std::string description; // one line
    ParamList params;
};

inline std::vector<std::string> dictionaryNames(const std::vector<DeclaredDictionary>& dicts) {
    std::vector<std::string> names;
    for (const auto& d : dicts) names.push_back(d.name);
    return names;
}

// Prints the dictionary `name` and returns true, or returns false if none has that name.
inline bool printDictionaryHelp(const std::vector<DeclaredDictionary>& dicts, const std::string& name) {
    for (const auto& d : dicts) {
        if (d.name != name) continue;
        fmt::print("{} ({}): {}\nkeys:\n{}", d.name, d.file, d.description, describeParams(d.params));
        return true;
    }
    return false;
}

} // namespace shizuku
