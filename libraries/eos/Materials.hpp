#pragma once
// The materials of a case (constant/materials). Each material has a name and an EOS; particles
// carry the material's index. File format:
//
//   gas:
//     eos: {type: idealGas, gamma: 1.4}
//   water:
//     eos: {type: tait, rho0: 1000, c0: 30}
//
// Materials are numbered in file order, starting at 0.
#include "core/Dictionary.hpp"
#include "core/Params.hpp"
#include "eos/EquationOfState.hpp"

#include <memory>
#include <string>
#include <vector>

namespace shizuku {

struct Material {
    std::string name;
    std::unique_ptr<EquationOfState> eos;
};

class Materials {
public:
    Materials() = default;
    static Materials fromDictionary(const Dictionary& dict);
    // The declared keys of one material's entry (constant/materials: `NAME: {eos: {type: ...}}`);
    // the EOS's own parameters are declared by each EOS (-help eos NAME).
    static ParamList entryParams();
    std::size_t size() const { return list_.size(); }
    const Material& operator[](std::size_t i) const { return list_.at(i); }
    const EquationOfState& eos(std::size_t i) const { return *list_.at(i).eos; }
    // Index of a material by name; an unknown name is an InputError at `where`/`key` listing the names.
    int index(const std::string& name, const Dictionary& where, const std::string& key) const;
    std::vector<std::string> names() const;
    bool has(const std::string& name) const;
    void add(std::string name, std::unique_ptr<EquationOfState> eos);

private:
    std::vector<Material> list_;
};

} // namespace shizuku
