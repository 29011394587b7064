// An equation of state that exists only as this folder: P = (gamma-1) rho u, the ideal gas under
// another name. tests/registration builds this folder with shizuku_library, as libraries/eos is
// built, and checks that sphSolve lists it and that a case runs with it.
#include "eos/EquationOfState.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>

namespace shizuku {
namespace {

class FolderTestGas final : public EquationOfState {
public:
    explicit FolderTestGas(double gamma) : gamma_(gamma) {}
    double pressure(double rho, double u) const override { return (gamma_ - 1) * rho * u; }
    double soundSpeed(double, double u) const override { return std::sqrt(gamma_ * (gamma_ - 1) * u); }
    std::string describe() const override { return fmt::format("folderTestGas (gamma = {:g})", gamma_); }

private:
    double gamma_;
};

} // namespace

SHIZUKU_REGISTER(eosRegistry(),
    {"folderTestGas", "test model of tests/registration: the ideal gas P = (gamma-1) rho u",
     {ParamSpec::real("gamma", 1.4, "adiabatic index").above(1)},
     [](const Params& p) { return std::make_unique<FolderTestGas>(p.real("gamma")); }});

} // namespace shizuku
