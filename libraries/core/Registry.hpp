#pragma once
// Run-time selection tables (OpenFOAM style). One Registry per model family; a model registers
// its name, a one-line description, its declared parameters and a constructor, in the one form
// every family uses (at namespace scope, at the bottom of the model's .cpp):
//
//   SHIZUKU_REGISTER(eosRegistry(), {"idealGas", "P = (γ-1) ρ u",
//       {ParamSpec::real("gamma", 5.0 / 3, "adiabatic index").above(1)},
//       [](const Params& p) { return std::make_unique<IdealGas>(p.real("gamma")); }});
//
// The entry is added while the library is loaded. Nothing has to reference it: every binary
// links the model libraries with --no-as-needed (cmake/ShizukuLinkFeature.cmake), and the model
// libraries compile every .cpp of their folders, so a model is its own folder and nothing else.
//
// Every registry also enters itself in RegistryIndex, which `sphSolve -list` and `-help` read.
#include "core/Params.hpp"
#include "core/Plugins.hpp"

#include <fmt/format.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace shizuku {

struct ModelInfo {
    std::string name;
    std::string description;
    ParamList params;
};

// All families by name, for listing. Lives once, in libshizukuCore.
class RegistryIndex {
public:
    using Lister = std::function<std::vector<ModelInfo>()>;
    static RegistryIndex& instance();
    // A family name can be taken by one live registry only (std::logic_error otherwise).
    void addFamily(const std::string& family, Lister lister);
    // Called by ~Registry, so that the index never calls into a registry that is gone.
    void removeFamily(const std::string& family);
    std::vector<std::string> families() const;
    std::vector<ModelInfo> models(const std::string& family) const; // throws if unknown family
    bool hasFamily(const std::string& family) const { return families_.count(family) > 0; }

private:
    std::map<std::string, Lister> families_;
};

template <class Base, class... Args> class Registry {
public:
    using Maker = std::function<std::unique_ptr<Base>(const Params&, Args...)>;
    struct Entry {
        std::string name;
        std::string description;
        ParamList params;
        Maker make;
    };

    explicit Registry(std::string family) : family_(std::move(family)) {
        RegistryIndex::instance().addFamily(family_, [this] { return infos(); });
    }
    ~Registry() { RegistryIndex::instance().removeFamily(family_); }
    // The index holds a pointer to this registry: it must stay where it is.
    Registry(const Registry&) = delete;
    Registry& operator=(const Registry&) = delete;

    const std::string& family() const { return family_; }

    bool add(Entry e) {
        if (entries_.count(e.name)) {
            throw std::logic_error(fmt::format("{} '{}' registered twice", family_, e.name));
        }
        std::string key = e.name;
        entries_.emplace(std::move(key), std::move(e));
        return true;
    }

    bool has(const std::string& name) const { return entries_.count(name) > 0; }

    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto& [n, e] : entries_) out.push_back(n);
        return out;
    }

    const Entry& entry(const std::string& name) const { return entries_.at(name); }

    // The entry selected by `dict[typeKey]`; an unknown name lists the valid ones.
    const Entry& select(const Dictionary& dict, const std::string& typeKey = "type") const {
        std::string type = dict.get<std::string>(typeKey);
        auto it = entries_.find(type);
        if (it == entries_.end()) {
            throw dict.error(typeKey, fmt::format("unknown {} type '{}'{}. Valid {} types: {}{}", family_, abbreviated(type),
                                                  didYouMean(type, names()), family_, joinNames(names()),
                                                  missingPluginHint(type)));
        }
        return it->second;
    }

    // Builds the model named by dict["type"] with the rest of dict as its parameters.
    std::unique_ptr<Base> create(const Dictionary& dict, Args... args) const {
        const Entry& e = select(dict);
        Params p(dict, e.params, fmt::format("{} '{}'", family_, e.name));
        return e.make(p, std::forward<Args>(args)...);
    }

    // Builds by name with parameters read from `dict` (which has no "type" key of its own).
    std::unique_ptr<Base> create(const std::string& name, const Dictionary& dict,
                                 std::vector<std::string> extraKeys, Args... args) const {
        auto it = entries_.find(name);
        if (it == entries_.end()) {
            throw dict.error(fmt::format("unknown {} type '{}'{}. Valid {} types: {}{}", family_, abbreviated(name),
                                         didYouMean(name, names()), family_, joinNames(names()),
                                         missingPluginHint(name)));
        }
        Params p(dict, it->second.params, fmt::format("{} '{}'", family_, name), std::move(extraKeys));
        return it->second.make(p, std::forward<Args>(args)...);
    }

    std::vector<ModelInfo> infos() const {
        std::vector<ModelInfo> out;
        for (const auto& [n, e] : entries_) out.push_back({e.name, e.description, e.params});
        return out;
    }

private:
    std::string family_;
    std::map<std::string, Entry> entries_;
};

} // namespace shizuku

#define SHIZUKU_REGISTRY_JOIN_(a, b) a##b
#define SHIZUKU_REGISTRY_JOIN(a, b) SHIZUKU_REGISTRY_JOIN_(a, b)
// SHIZUKU_REGISTER(registry, entry): adds `entry` to `registry` when the library is loaded. The
// entry is the braced Registry<...>::Entry (name, description, parameters, constructor).
#define SHIZUKU_REGISTER(registry, ...)                                                                    \
    [[maybe_unused]] static const bool SHIZUKU_REGISTRY_JOIN(shizukuRegistered_, __COUNTER__) =            \
        (registry).add(__VA_ARGS__)
