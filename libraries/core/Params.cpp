#include "core/Params.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

namespace shizuku {

using Kind = ParamSpec::Kind;

ParamSpec ParamSpec::real(std::string name, double def, std::string description, std::string units) {
    ParamSpec s;
    s.name = std::move(name);
    s.kind = Kind::Real;
    s.realDefault = def;
    s.description = std::move(description);
    s.units = std::move(units);
    return s;
}
ParamSpec ParamSpec::requiredReal(std::string name, std::string description, std::string units) {
    ParamSpec s = real(std::move(name), 0, std::move(description), std::move(units));
    s.required = true;
    return s;
}
ParamSpec ParamSpec::integer(std::string name, long def, std::string description) {
    ParamSpec s;
    s.name = std::move(name);
    s.kind = Kind::Integer;
    s.realDefault = static_cast<double>(def);
    s.description = std::move(description);
    return s;
}
ParamSpec ParamSpec::word(std::string name, std::string def, std::string description,
                          std::vector<std::string> choices) {
    ParamSpec s;
    s.name = std::move(name);
    s.kind = Kind::Word;
    s.wordDefault = std::move(def);
    s.description = std::move(description);
    s.choices = std::move(choices);
    return s;
}
ParamSpec ParamSpec::requiredWord(std::string name, std::string description,
                                  std::vector<std::string> choices) {
    ParamSpec s = word(std::move(name), "", std::move(description), std::move(choices));
    s.required = true;
    return s;
}
ParamSpec ParamSpec::flag(std::string name, bool def, std::string description) {
    ParamSpec s;
    s.name = std::move(name);
    s.kind = Kind::Flag;
    s.realDefault = def ? 1 : 0;
    s.description = std::move(description);
    return s;
}
ParamSpec ParamSpec::reals(std::string name, std::vector<double> def, std::string description,
                           std::string units) {
    ParamSpec s;
    s.name = std::move(name);
    s.kind = Kind::Reals;
    s.realsDefault = std::move(def);
    s.description = std::move(description);
    s.units = std::move(units);
    return s;
}
ParamSpec ParamSpec::requiredReals(std::string name, std::string description, std::string units) {
    ParamSpec s = reals(std::move(name), {}, std::move(description), std::move(units));
    s.required = true;
    return s;
}
ParamSpec ParamSpec::words(std::string name, std::vector<std::string> def, std::string description) {
    ParamSpec s;
    s.name = std::move(name);
    s.kind = Kind::Words;
    s.wordsDefault = std::move(def);
    s.description = std::move(description);
    return s;
}

ParamSpec ParamSpec::flags(std::string name, std::string absent, std::string description) {
    ParamSpec s = words(std::move(name), {}, std::move(description));
    s.kind = Kind::Flags;
    s.defaultNote = std::move(absent);
    return s;
}

ParamSpec ParamSpec::model(std::string name, std::string family, std::string description) {
    ParamSpec s = dict(std::move(name), {}, std::move(description));
    s.family = std::move(family);
    s.required = true;
    return s;
}

ParamSpec ParamSpec::dicts(std::string name, std::vector<ParamSpec> sub, std::string description) {
    ParamSpec s = dict(std::move(name), std::move(sub), std::move(description));
    s.list = true;
    return s;
}

ParamSpec ParamSpec::dict(std::string name, std::vector<ParamSpec> sub, std::string description) {
    ParamSpec s;
    s.name = std::move(name);
    s.kind = Kind::Dict;
    s.sub = std::move(sub);
    s.description = std::move(description);
    return s;
}

std::string ParamSpec::kindName() const {
    switch (kind) {
    case Kind::Real: return "real";
    case Kind::Integer: return "integer";
    case Kind::Word: return "word";
    case Kind::Flag: return "bool";
    case Kind::Reals: return "list of reals";
    case Kind::Words: return "list of words";
    case Kind::Flags: return "list of bools";
    case Kind::Dict:
        if (!family.empty()) return family + " {type: ...}";
        return list ? "list of dicts" : "dictionary";
    }
    return "?";
}

std::string ParamSpec::defaultText() const {
    if (required) return "required";
    if (!defaultNote.empty()) return defaultNote;
    switch (kind) {
    // NaN marks "no fixed default" (e.g. a Tillotson coefficient taken from a named material).
    case Kind::Real: return std::isnan(realDefault) ? std::string("unset") : fmt::format("{:g}", realDefault);
    case Kind::Integer: return fmt::format("{}", static_cast<long>(realDefault));
    case Kind::Word: return wordDefault.empty() ? "\"\"" : wordDefault;
    case Kind::Flag: return realDefault != 0 ? "true" : "false";
    case Kind::Reals: return fmt::format("[{}]", fmt::join(realsDefault, ", "));
    case Kind::Words: return fmt::format("[{}]", fmt::join(wordsDefault, ", "));
    case Kind::Flags: return "[]";
    case Kind::Dict: return list ? "[]" : "absent (off)";
    }
    return "";
}

std::string ParamSpec::rangeText() const {
    if (!choices.empty()) return "one of " + joinNames(choices);
    bool lo = std::isfinite(min), hi = std::isfinite(max);
    if (!lo && !hi) return "";
    std::string s;
    if (lo) s += fmt::format("{}{:g}", minOpen ? "> " : ">= ", min);
    if (lo && hi) s += " and ";
    if (hi) s += fmt::format("{}{:g}", maxOpen ? "< " : "<= ", max);
    return s;
}

bool ParamSpec::inRange(double v) const {
    if (std::isnan(v)) return false;
    if (minOpen ? !(v > min) : !(v >= min)) return false;
    if (maxOpen ? !(v < max) : !(v <= max)) return false;
    return true;
}

Params::Params(const Dictionary& dict, const ParamList& specs, std::string owner,
               std::vector<std::string> extraKeys)
    : dict_(dict), specs_(specs), owner_(std::move(owner)) {
    std::vector<std::string> valid;
    for (const auto& s : specs) valid.push_back(s.name);
    std::vector<std::string> allowed = valid;
    allowed.insert(allowed.end(), extraKeys.begin(), extraKeys.end());
    dict_.expect(allowed);
    for (const auto& key : dict_.keys()) {
        if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
        throw dict_.error(key, fmt::format("unknown parameter of {}{}. Valid parameters: {}", owner_,
                                           didYouMean(key, valid),
                                           valid.empty() ? "none" : joinNames(valid)));
    }
    for (const auto& s : specs) {
        if (s.required && !dict_.has(s.name)) {
            throw dict_.error(s.name, fmt::format("required parameter of {} is missing ({}: {})", owner_,
                                                  s.kindName(), s.description));
        }
    }
}

const ParamSpec& Params::spec(const std::string& name) const {
    for (const auto& s : specs_) {
        if (s.name == name) return s;
    }
    // A model asking for an undeclared parameter is a programming error, not an input error.
    throw std::logic_error(fmt::format("{} reads undeclared parameter '{}'", owner_, name));
}

namespace {
void checkRange(const Dictionary& d, const ParamSpec& s, double v, const std::string& owner) {
    // A value the file gives is finite (Dictionary refuses .inf and .nan); NaN here is a default
    // that means "unset", read where the model needs it given.
    if (std::isnan(v)) {
        throw d.error(s.name, fmt::format("value is not a number (nan) for {}{}", owner,
                                          s.rangeText().empty() ? "" : ": must be " + s.rangeText()));
    }
    if (!s.inRange(v)) {
        throw d.error(s.name, fmt::format("value {:g} is out of range for {}: must be {}", v, owner,
                                          s.rangeText()));
    }
}
} // namespace

double Params::real(const std::string& name) const {
    const ParamSpec& s = spec(name);
    double v = dict_.get<double>(name, s.realDefault);
    checkRange(dict_, s, v, owner_);
    return v;
}

long Params::integer(const std::string& name) const {
    const ParamSpec& s = spec(name);
    long v = dict_.get<long>(name, static_cast<long>(s.realDefault));
    checkRange(dict_, s, static_cast<double>(v), owner_);
    return v;
}

std::string Params::word(const std::string& name) const {
    const ParamSpec& s = spec(name);
    std::string v = dict_.get<std::string>(name, s.wordDefault);
    if (!s.choices.empty() && std::find(s.choices.begin(), s.choices.end(), v) == s.choices.end()) {
        throw dict_.error(name, fmt::format("'{}' is not valid for {}{}. Valid: {}", abbreviated(v), owner_,
                                            didYouMean(v, s.choices), joinNames(s.choices)));
    }
    return v;
}

bool Params::flag(const std::string& name) const {
    const ParamSpec& s = spec(name);
    return dict_.get<bool>(name, s.realDefault != 0);
}

std::vector<double> Params::reals(const std::string& name) const {
    const ParamSpec& s = spec(name);
    std::vector<double> v = dict_.get<std::vector<double>>(name, s.realsDefault);
    for (double x : v) checkRange(dict_, s, x, owner_);
    return v;
}

std::vector<std::string> Params::words(const std::string& name) const {
    const ParamSpec& s = spec(name);
    return dict_.get<std::vector<std::string>>(name, s.wordsDefault);
}

std::vector<bool> Params::flags(const std::string& name, std::vector<bool> def) const {
    spec(name);
    return dict_.get<std::vector<bool>>(name, def);
}

bool Params::given(const std::string& name) const { return dict_.has(name); }

Params Params::sub(const std::string& name) const {
    const ParamSpec& s = spec(name);
    if (s.kind != Kind::Dict) throw std::logic_error(fmt::format("{}: '{}' is not a nested dictionary", owner_, name));
    return Params(dict_.subOrEmpty(name), s.sub, owner_ + " " + name, {});
}

std::string describeParams(const ParamList& specs) {
    if (specs.empty()) return "  (no parameters)\n";
    // Columns at least 18 and 14 wide, wider where a name or type needs it ("formulation {type: ...}").
    std::size_t nameWidth = 18, kindWidth = 14;
    for (const auto& s : specs) {
        nameWidth = std::max(nameWidth, s.name.size());
        kindWidth = std::max(kindWidth, s.kindName().size());
    }
    std::string out;
    for (const auto& s : specs) {
        out += fmt::format("  {:<{}} {:<{}} default {}", s.name, nameWidth, s.kindName(), kindWidth, s.defaultText());
        if (!s.units.empty()) out += fmt::format("  [{}]", s.units);
        std::string r = s.rangeText();
        if (!r.empty()) out += "  (" + r + ")";
        out += "\n      " + s.description + "\n";
        if (!s.family.empty()) out += fmt::format("      (its parameters: -help {} NAME)\n", s.family);
        if (s.kind == Kind::Dict && !s.sub.empty()) {
            // The nested parameters, indented under their dictionary.
            std::string inner = describeParams(s.sub);
            std::size_t pos = 0;
            while (pos < inner.size()) {
                std::size_t end = inner.find('\n', pos);
                if (end == std::string::npos) end = inner.size();
                out += "    " + inner.substr(pos, end - pos) + "\n";
                pos = end + 1;
            }
        }
    }
    return out;
}

std::vector<std::string> paramNames(const ParamList& specs) {
    std::vector<std::string> names;
    for (const auto& s : specs) names.push_back(s.name);
    return names;
}

const ParamList& subParams(const ParamList& specs, const std::string& name) {
    for (const auto& s : specs) {
        if (s.name == name && s.kind == Kind::Dict) return s.sub;
    }
    throw std::logic_error(fmt::format("no nested dictionary '{}' is declared", name));
}

} // namespace shizuku
