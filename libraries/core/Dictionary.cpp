#include "core/Dictionary.hpp"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace shizuku {

namespace {
std::string describeYamlError(const YAML::Exception& e) { return e.msg; }

// Limits on a dictionary's shape. yaml-cpp shares one node among all the aliases of an anchor, so
// nine levels of `&lN [*lN-1, ... x9]` are a few lines of text but 9^9 nodes to anyone who walks
// them (every check below, the unread-key scan, the copy written next to the output). Nodes are
// counted as walked, aliases expanded, and the walk stops at the budget: no case file comes near it
// (the largest dictionaries of the tutorials have a few hundred nodes).
constexpr std::size_t maxNodes = 100000;
constexpr int maxDepth = 64;
// Case dictionaries are a few kB; yaml-cpp takes seconds over megabytes (a 10 MB value: 2.6 s).
// The same bound holds for the text of the keys and values once aliases are expanded, so that
// what the readers copy out of a file (sphStudy copies every edit of every axis value) stays small.
constexpr std::uintmax_t maxFileBytes = 1 << 20;

// One walk over the parsed file that refuses what a look-up would silently get wrong or what
// would make later walks explode: a key given twice in one map (yaml-cpp keeps both and look-ups
// see only the first, so a repeated 'endTime' would be ignored), a key that is not a plain word
// (a list or a map as key: `? [a, b] : 1`, which no look-up can name), nesting deeper than
// maxDepth and more than maxNodes nodes.
class ShapeCheck {
public:
    explicit ShapeCheck(std::string file) : file_(std::move(file)) {}
    void walk(const YAML::Node& n, const std::string& path, int depth) {
        const int line = n.Mark().line + 1;
        if (++nodes_ > maxNodes) {
            throw InputError(file_, line, path,
                             fmt::format("more than {} entries once aliases (*name) are expanded: a dictionary this "
                                         "large is not a case file (an alias bomb?); write the entries out or use fewer "
                                         "aliases",
                                         maxNodes));
        }
        if (depth > maxDepth) {
            throw InputError(file_, line, path, fmt::format("nested more than {} levels deep", maxDepth));
        }
        if (n.IsScalar() && (bytes_ += n.Scalar().size()) > maxFileBytes) {
            throw InputError(file_, line, path,
                             fmt::format("more than {} bytes of keys and values once aliases (*name) are expanded; "
                                         "write the entries out or use fewer aliases",
                                         maxFileBytes));
        }
        if (n.IsSequence()) {
            for (std::size_t i = 0; i < n.size(); ++i) walk(n[i], path + fmt::format("[{}]", i), depth + 1);
            return;
        }
        if (!n.IsMap()) return;
        std::map<std::string, int> seen; // key -> 1-based line
        for (auto it = n.begin(); it != n.end(); ++it) {
            const int keyLine = it->first.Mark().line + 1;
            if (!it->first.IsScalar()) {
                throw InputError(file_, keyLine, path,
                                 fmt::format("a key must be a plain word, not {}",
                                             it->first.IsNull() ? "empty" : "a list or a dictionary"));
            }
            const std::string& key = it->first.Scalar();
            bytes_ += key.size();
            const std::string full = path.empty() ? key : path + "." + key;
            auto [where, inserted] = seen.emplace(key, keyLine);
            if (!inserted) {
                throw InputError(file_, keyLine, full,
                                 fmt::format("duplicate key (first given at line {}); remove one of them",
                                             where->second));
            }
            walk(it->second, full, depth + 1);
        }
    }

private:
    std::string file_;
    std::size_t nodes_ = 0;
    std::uintmax_t bytes_ = 0;
};
// Records where documents start, and nothing else.
class DocumentStarts : public YAML::EventHandler {
public:
    int secondLine = 0;
    void OnDocumentStart(const YAML::Mark& mark) override {
        if (++documents_ == 2) secondLine = mark.line + 1;
    }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}

private:
    int documents_ = 0;
};

// The line of a second document in `text` (0: none): a second one (after '---') would be silently
// ignored by YAML::Load. Not YAML::LoadAll: on some malformed input (",]!j") yaml-cpp 0.7's parser
// reports documents without advancing, and LoadAll collects them until memory runs out. Two
// documents are all this needs to look at.
int secondDocumentLine(const std::string& text) {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts starts;
    if (parser.HandleNextDocument(starts)) parser.HandleNextDocument(starts);
    return starts.secondLine;
}
} // namespace

void requireFinite(const Dictionary& d, const std::string& key, double v, const std::string& text) {
    if (std::isfinite(v)) return;
    throw d.error(key, fmt::format("expected a finite real number, got '{}' ({})", abbreviated(text),
                                   std::isnan(v) ? "not a number" : "infinite"));
}

Dictionary Dictionary::fromFile(const std::filesystem::path& file) {
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec)) {
        // std::ifstream opens a directory and reads nothing, which would pass as an empty file.
        throw InputError(file.string(), 0, "", "is a directory, not a dictionary file");
    }
    std::ifstream in(file);
    if (!in) {
        throw InputError(file.string(), 0, "", "cannot open file (does it exist and is it readable?)");
    }
    if (const std::uintmax_t size = std::filesystem::file_size(file, ec); !ec && size > maxFileBytes) {
        throw InputError(file.string(), 0, "",
                         fmt::format("{} bytes: a dictionary file may hold at most {} (1 MiB)", size, maxFileBytes));
    }
    std::stringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(file.string(), 0, "", "read error");
    return fromString(text.str(), file.string());
}

Dictionary Dictionary::fromString(const std::string& text, const std::string& name) {
    auto state = std::make_shared<State>();
    state->file = name;
    try {
        state->root = YAML::Load(text);
        if (const int line = secondDocumentLine(text)) {
            throw InputError(name, line, "",
                             "a second YAML document (after '---', or text the first one does not take, like a "
                             "stray ']'): a dictionary file holds one");
        }
    } catch (const YAML::Exception& e) {
        throw InputError(name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                         "malformed YAML: " + abbreviated(describeYamlError(e), 200));
    }
    if (state->root.IsNull()) state->root = YAML::Node(YAML::NodeType::Map);
    if (!state->root.IsMap()) {
        throw InputError(name, 1, "", "expected a dictionary of 'key: value' entries at the top level");
    }
    ShapeCheck(name).walk(state->root, "", 0);
    return Dictionary(state, state->root, "");
}

const std::string& Dictionary::file() const {
    static const std::string none;
    return state_ ? state_->file : none;
}

int Dictionary::line() const {
    if (!state_) return 0;
    YAML::Mark m = node_.Mark();
    return m.line >= 0 ? m.line + 1 : 0;
}

int Dictionary::lineOf(const std::string& key) const {
    if (node_.IsMap()) {
        for (auto it = node_.begin(); it != node_.end(); ++it) {
            if (it->first.IsScalar() && it->first.Scalar() == key) {
                YAML::Mark m = it->first.Mark();
                if (m.line >= 0) return m.line + 1;
            }
        }
    }
    return line();
}

std::string Dictionary::keyPath(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
}

YAML::Node Dictionary::child(const std::string& key) const {
    // An absent key must give an *undefined* node: a default-constructed YAML::Node is a defined
    // null node, for which `!n` is false, so every absent key would look present (and empty).
    if (!node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    for (auto it = node_.begin(); it != node_.end(); ++it) {
        if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
    }
    return YAML::Node(YAML::NodeType::Undefined);
}

void Dictionary::touch(const std::string& key) const {
    if (!state_) return;
    state_->expected[path_].insert(key);
    state_->read.insert(keyPath(key));
}

void Dictionary::markRead(const std::string& key) const { touch(key); }

void Dictionary::expect(const std::vector<std::string>& keys) const {
    if (!state_) return;
    state_->expected[path_].insert(keys.begin(), keys.end());
}

bool Dictionary::has(const std::string& key) const {
    if (state_) state_->expected[path_].insert(key);
    return static_cast<bool>(child(key));
}

std::vector<std::string> Dictionary::keys() const {
    std::vector<std::string> out;
    if (!node_.IsMap()) return out;
    for (auto it = node_.begin(); it != node_.end(); ++it) {
        if (it->first.IsScalar()) out.push_back(it->first.Scalar());
    }
    return out;
}

Dictionary Dictionary::sub(const std::string& key) const {
    touch(key);
    YAML::Node n = child(key);
    if (!n) throw error(key, "required entry is missing");
    if (!n.IsMap()) throw error(key, "expected a nested dictionary of 'key: value' entries");
    return Dictionary(state_, n, keyPath(key));
}

Dictionary Dictionary::subOrEmpty(const std::string& key) const {
    touch(key);
    YAML::Node n = child(key);
    if (!n) return Dictionary(state_, YAML::Node(YAML::NodeType::Map), keyPath(key));
    if (!n.IsMap()) throw error(key, "expected a nested dictionary of 'key: value' entries");
    return Dictionary(state_, n, keyPath(key));
}

std::vector<Dictionary> Dictionary::list(const std::string& key) const {
    touch(key);
    YAML::Node n = child(key);
    std::vector<Dictionary> out;
    if (!n) return out;
    if (!n.IsSequence()) throw error(key, "expected a list of entries ('- ...' lines)");
    for (std::size_t i = 0; i < n.size(); ++i) {
        if (!n[i].IsMap()) {
            throw InputError(file(), n[i].Mark().line + 1, keyPath(key) + fmt::format("[{}]", i),
                             "expected a dictionary of 'key: value' entries");
        }
        out.push_back(Dictionary(state_, n[i], keyPath(key) + fmt::format("[{}]", i)));
    }
    return out;
}

void Dictionary::collectUnread(const YAML::Node& n, const std::string& path,
                               std::vector<Unread>& out) const {
    if (n.IsSequence()) {
        for (std::size_t i = 0; i < n.size(); ++i) {
            if (n[i].IsMap()) collectUnread(n[i], path + fmt::format("[{}]", i), out);
        }
        return;
    }
    if (!n.IsMap()) return;
    for (auto it = n.begin(); it != n.end(); ++it) {
        if (!it->first.IsScalar()) continue;
        const std::string& key = it->first.Scalar();
        std::string full = path.empty() ? key : path + "." + key;
        if (!state_->read.count(full)) {
            std::vector<std::string> known;
            auto e = state_->expected.find(path);
            if (e != state_->expected.end()) {
                // A key only asked about with has() is expected but unread: never suggest it to itself.
                for (const auto& k : e->second) {
                    if (k != key) known.push_back(k);
                }
            }
            out.push_back({full, it->first.Mark().line + 1, closestMatch(key, known)});
        } else {
            collectUnread(it->second, full, out);
        }
    }
}

std::vector<Dictionary::Unread> Dictionary::unread() const {
    std::vector<Unread> out;
    if (state_) collectUnread(node_, path_, out);
    return out;
}

void Dictionary::requireAllRead() const {
    auto u = unread();
    if (u.empty()) return;
    const Unread& first = u.front();
    std::string msg = "unknown key: nothing reads it";
    if (!first.suggestion.empty()) msg += fmt::format(" (did you mean '{}'?)", first.suggestion);
    auto e = state_->expected.find(first.key.rfind('.') == std::string::npos
                                       ? std::string()
                                       : first.key.substr(0, first.key.rfind('.')));
    if (e != state_->expected.end() && !e->second.empty()) {
        msg += ". Valid keys here: " +
               joinNames(std::vector<std::string>(e->second.begin(), e->second.end()));
    }
    throw InputError(file(), first.line, first.key, msg);
}

InputError Dictionary::error(const std::string& key, const std::string& message) const {
    return InputError(state_ ? state_->file : "<none>", lineOf(key), keyPath(key), message);
}

InputError Dictionary::error(const std::string& message) const {
    return InputError(state_ ? state_->file : "<none>", line(), path_, message);
}

std::string Dictionary::dump() const {
    YAML::Emitter out;
    out << node_;
    return out.c_str();
}

} // namespace shizuku
