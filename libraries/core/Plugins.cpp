#include "core/Plugins.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

namespace shizuku {

namespace {
std::vector<std::string>& loaded() {
    static std::vector<std::string> libs;
    return libs;
}
} // namespace

const std::vector<std::string>& loadedPlugins() { return loaded(); }

void loadPlugin(const std::string& library, const std::filesystem::path& caseDir,
                const Dictionary& where, const std::string& key) {
    std::filesystem::path candidate = library;
    std::string chosen = library;
    if (candidate.is_relative()) {
        std::filesystem::path inCase = caseDir / candidate;
        if (std::filesystem::exists(inCase)) chosen = inCase.string();
    }
    // RTLD_GLOBAL so that a plugin's symbols can be shared by later plugins.
    void* handle = dlopen(chosen.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!handle) {
        const char* why = dlerror();
        throw where.error(key, fmt::format("cannot load plugin library '{}': {}", library,
                                           why ? why : "unknown dlopen error"));
    }
    loaded().push_back(chosen);
}

std::string missingPluginHint(const std::string& name) {
    if (loaded().empty()) {
        return fmt::format(". If '{}' comes from a plugin library, list it in system/controlDict "
                           "(libs: [libMyModels.so]) or give it with -lib",
                           name);
    }
    std::string libs;
    for (const auto& l : loaded()) libs += (libs.empty() ? "" : ", ") + l;
    return fmt::format(". None of the loaded plugin libraries ({}) provides '{}': is another one missing from libs:?",
                       libs, name);
}

void loadPlugins(const Dictionary& controlDict, const std::filesystem::path& caseDir) {
    auto libs = controlDict.get<std::vector<std::string>>("libs", {});
    for (const auto& lib : libs) loadPlugin(lib, caseDir, controlDict, "libs");
}

} // namespace shizuku
