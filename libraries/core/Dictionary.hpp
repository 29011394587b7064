#pragma once
// A YAML dictionary that knows where it came from. Every look-up is typed; every error names the
// file, the line and the full key path. Keys are tracked as they are read, so that a key nobody
// read (a typo, an option of another model) is reported instead of silently ignored.
// A file is refused, naming the line, when it is larger than 1 MiB, holds more than one YAML document, a key that is
// not a plain word (a list or map as key), a key twice in one map, nesting deeper than 64 levels,
// or more than 100 000 nodes once aliases are expanded (an alias bomb). Values echoed into a
// message are shortened (abbreviated(), core/Error.hpp). A real number (or a list of them) must
// be finite: .inf and .nan are refused at their key.
#include "core/Error.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace shizuku {

class Dictionary {
public:
    Dictionary() = default;
    // Reads a YAML file; a missing file or malformed YAML is an InputError naming the file/line.
    static Dictionary fromFile(const std::filesystem::path& file);
    // Parses text as if it were the file `name` (used by tests and the fuzzer).
    static Dictionary fromString(const std::string& text, const std::string& name);

    const std::string& file() const; // "" for a default-constructed dictionary
    const std::string& path() const { return path_; } // "" for the root, "a.b" below
    int line() const;                                 // 1-based line of this node
    int lineOf(const std::string& key) const;         // line of `key`, or of this node
    bool valid() const { return static_cast<bool>(state_); }
    bool isMap() const { return node_.IsMap(); }

    bool has(const std::string& key) const;
    std::vector<std::string> keys() const;

    template <class T> T get(const std::string& key) const;
    template <class T> T get(const std::string& key, const T& fallback) const;
    template <class T> std::optional<T> find(const std::string& key) const;

    // A required nested dictionary; `subOrEmpty` gives an empty one if the key is absent.
    Dictionary sub(const std::string& key) const;
    Dictionary subOrEmpty(const std::string& key) const;
    // A sequence of dictionaries (`- {...}` items).
    std::vector<Dictionary> list(const std::string& key) const;

    // Mark a key as consumed without converting it (e.g. "type", read by a registry).
    void markRead(const std::string& key) const;
    // Suggest these names when an unread key at this level is reported.
    void expect(const std::vector<std::string>& keys) const;

    // Full key paths (with line) that exist in the file but were never read, below this node.
    struct Unread { std::string key; int line; std::string suggestion; };
    std::vector<Unread> unread() const;
    // Throws an InputError for the first unread key, with a did-you-mean where one is close.
    void requireAllRead() const;

    [[nodiscard]] InputError error(const std::string& key, const std::string& message) const;
    [[nodiscard]] InputError error(const std::string& message) const;

    const YAML::Node& node() const { return node_; }
    std::string keyPath(const std::string& key) const;
    // The dictionary as read, for the copy written next to the output.
    std::string dump() const;

private:
    struct State {
        std::string file;
        YAML::Node root;
        std::set<std::string> read;                                // full key paths
        std::map<std::string, std::set<std::string>> expected;     // path -> keys asked for
    };
    Dictionary(std::shared_ptr<State> s, YAML::Node n, std::string path)
        : state_(std::move(s)), node_(std::move(n)), path_(std::move(path)) {}
    YAML::Node child(const std::string& key) const;
    void touch(const std::string& key) const;
    void collectUnread(const YAML::Node& n, const std::string& path, std::vector<Unread>& out) const;
    template <class T> T convert(const std::string& key, const YAML::Node& n) const;

    std::shared_ptr<State> state_;
    YAML::Node node_;
    std::string path_;
};

// ---- template implementation -------------------------------------------------------------

namespace detail {
template <class T> struct TypeName { static constexpr const char* value = "value"; };
template <> struct TypeName<double> { static constexpr const char* value = "a real number"; };
template <> struct TypeName<int> { static constexpr const char* value = "an integer"; };
template <> struct TypeName<long> { static constexpr const char* value = "an integer"; };
template <> struct TypeName<bool> { static constexpr const char* value = "true or false"; };
template <> struct TypeName<std::string> { static constexpr const char* value = "a word"; };
template <> struct TypeName<std::vector<double>> {
    static constexpr const char* value = "a list of real numbers, e.g. [0, 1]";
};
template <> struct TypeName<std::vector<std::string>> {
    static constexpr const char* value = "a list of words, e.g. [a, b]";
};
template <> struct TypeName<std::vector<bool>> {
    static constexpr const char* value = "a list of true/false, e.g. [true, false]";
};
} // namespace detail

// Every real number a file gives must be finite: `.inf` passes every one-sided range check (an
// endless `endTime: .inf`, an infinite domain), `.nan` fails every comparison silently.
void requireFinite(const Dictionary& d, const std::string& key, double v, const std::string& text);

template <class T> T Dictionary::convert(const std::string& key, const YAML::Node& n) const {
    T value;
    try {
        if constexpr (std::is_same_v<T, std::string>) {
            if (!n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "not a scalar");
        }
        value = n.as<T>();
    } catch (const YAML::Exception&) {
        std::string shown = n.IsScalar() ? "'" + abbreviated(n.Scalar()) + "'"
                            : n.IsNull()   ? std::string("an empty value")
                                           : std::string("a nested entry");
        throw error(key, std::string("expected ") + detail::TypeName<T>::value + ", got " + shown);
    }
    if constexpr (std::is_same_v<T, double>) {
        requireFinite(*this, key, value, n.Scalar());
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
        for (std::size_t i = 0; i < value.size(); ++i) requireFinite(*this, key, value[i], n[i].Scalar());
    }
    return value;
}

template <class T> T Dictionary::get(const std::string& key) const {
    touch(key);
    YAML::Node n = child(key);
    if (!n) throw error(key, "required key is missing");
    return convert<T>(key, n);
}

template <class T> T Dictionary::get(const std::string& key, const T& fallback) const {
    touch(key);
    YAML::Node n = child(key);
    if (!n) return fallback;
    return convert<T>(key, n);
}

template <class T> std::optional<T> Dictionary::find(const std::string& key) const {
    touch(key);
    YAML::Node n = child(key);
    if (!n) return std::nullopt;
    return convert<T>(key, n);
}

} // namespace shizuku
