#pragma once
// Declared parameters of a model (ASPECT style: declare, then parse, reject the rest).
// A model lists its parameters once, as ParamSpecs; `-help <family> <name>` prints that list and
// `Params` reads a dictionary against it: defaults applied, ranges checked, unknown keys refused.
#include "core/Dictionary.hpp"

#include <limits>
#include <string>
#include <vector>

namespace shizuku {

struct ParamSpec {
    enum class Kind { Real, Integer, Word, Flag, Reals, Words, Flags, Dict };
    std::string name;
    Kind kind = Kind::Real;
    std::string description;
    std::string units;
    bool required = false;
    double realDefault = 0;
    std::string wordDefault;
    std::vector<double> realsDefault;
    std::vector<std::string> wordsDefault;
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool minOpen = false, maxOpen = false;
    std::vector<std::string> choices; // for words
    std::vector<ParamSpec> sub;       // for a nested dictionary: its own parameters
    std::string family;               // for a model selection: the registry family
    std::string defaultNote;          // what an absent key means where no fixed value does
    bool list = false;                // a Dict kind: a list of such dictionaries

    // Fluent builders: ParamSpec::real("gamma", 1.4, "adiabatic index").above(1)
    static ParamSpec real(std::string name, double def, std::string description, std::string units = "");
    static ParamSpec requiredReal(std::string name, std::string description, std::string units = "");
    static ParamSpec integer(std::string name, long def, std::string description);
    static ParamSpec word(std::string name, std::string def, std::string description,
                          std::vector<std::string> choices = {});
    static ParamSpec requiredWord(std::string name, std::string description,
                                  std::vector<std::string> choices = {});
    static ParamSpec flag(std::string name, bool def, std::string description);
    static ParamSpec reals(std::string name, std::vector<double> def, std::string description,
                           std::string units = "");
    static ParamSpec requiredReals(std::string name, std::string description, std::string units = "");
    static ParamSpec words(std::string name, std::vector<std::string> def, std::string description);
    // A list of bools, e.g. `periodic: [true, false]`; `absent` says what leaving it out means.
    static ParamSpec flags(std::string name, std::string absent, std::string description);
    // An optional nested dictionary with its own declared parameters, e.g.
    // `integrator: {type: leapfrog, individualTimeSteps: {maxLevels: 10}}`; absent means off.
    static ParamSpec dict(std::string name, std::vector<ParamSpec> sub, std::string description);
    // A required nested dictionary that selects a model, `{type: NAME, ...}`, read by the
    // family's registry (its parameters: -help FAMILY NAME).
    static ParamSpec model(std::string name, std::string family, std::string description);
    // A list of nested dictionaries, each with the parameters `sub` (e.g. initDict's regions).
    static ParamSpec dicts(std::string name, std::vector<ParamSpec> sub, std::string description);
    ParamSpec& require() { required = true; return *this; }
    // -help shows `note` as the default: for a default computed at run time ("cores / threads").
    ParamSpec& absentMeans(std::string note) { defaultNote = std::move(note); return *this; }

    ParamSpec& atLeast(double v) { min = v; minOpen = false; return *this; }
    ParamSpec& above(double v) { min = v; minOpen = true; return *this; }
    ParamSpec& atMost(double v) { max = v; maxOpen = false; return *this; }
    ParamSpec& below(double v) { max = v; maxOpen = true; return *this; }

    std::string kindName() const;
    std::string defaultText() const; // "required" if none
    std::string rangeText() const;   // "" if unbounded
    bool inRange(double v) const;
};

using ParamList = std::vector<ParamSpec>;

// Reads one model's dictionary against its declared parameters.
class Params {
public:
    // `owner` names the model in messages, e.g. "eos 'idealGas'". Keys in `extraKeys` are
    // allowed and left to the caller (e.g. "type", or a material's "eos" sub-entry).
    Params(const Dictionary& dict, const ParamList& specs, std::string owner,
           std::vector<std::string> extraKeys = {"type"});

    double real(const std::string& name) const;
    long integer(const std::string& name) const;
    std::string word(const std::string& name) const;
    bool flag(const std::string& name) const;
    std::vector<double> reals(const std::string& name) const;
    std::vector<std::string> words(const std::string& name) const;
    std::vector<bool> flags(const std::string& name, std::vector<bool> def) const;
    bool given(const std::string& name) const; // present in the file (not defaulted)
    // The nested dictionary `name` (a Dict parameter) read against its own parameters; an absent
    // one reads as empty (every default). Unknown keys inside it are refused like any other.
    Params sub(const std::string& name) const;

    const Dictionary& dict() const { return dict_; }
    const std::string& owner() const { return owner_; }
    [[nodiscard]] InputError error(const std::string& key, const std::string& message) const {
        return dict_.error(key, message);
    }

private:
    const ParamSpec& spec(const std::string& name) const;
    Dictionary dict_;
    ParamList specs_; // a copy: callers may pass a temporary list
    std::string owner_;
};

// A printable table of parameters for -help.
std::string describeParams(const ParamList& specs);

// The names of a parameter list, in order (the valid keys of a declared dictionary).
std::vector<std::string> paramNames(const ParamList& specs);
// The parameters of the nested dictionary `name` of a list (a logic_error if it has none).
const ParamList& subParams(const ParamList& specs, const std::string& name);

} // namespace shizuku
