// An effect that exists only as this folder: a uniform acceleration a along x on every particle
// (no potential energy: the budget counts its work as a change). tests/registration builds this
// folder with shizuku_library, as libraries/physics is built, and checks that sphSolve lists it
// and that a case's velocities grow by a t under it.
#include "core/FieldNames.hpp"
#include "physics/Effect.hpp"

#include <fmt/format.h>

#include <memory>

namespace shizuku {
namespace {

class FolderTestPush final : public Effect {
public:
    explicit FolderTestPush(double a) : a_(a) {}
    std::string type() const override { return "folderTestPush"; }
    std::string describe() const override { return fmt::format("folderTestPush (a = {:g})", a_); }
    void addRates(StepContext& ctx) override {
        double* ax = ctx.particles.component(field::acceleration, 0);
        for (std::size_t i = 0; i < ctx.activeCount(); ++i) ax[ctx.activeIndex(i)] += a_;
    }

private:
    double a_;
};

} // namespace

SHIZUKU_REGISTER(effectRegistry(),
    {"folderTestPush", "test model of tests/registration: uniform acceleration a along x",
     {ParamSpec::requiredReal("a", "acceleration along x", "m/s^2")},
     [](const Params& p, int) -> std::unique_ptr<Effect> { return std::make_unique<FolderTestPush>(p.real("a")); }});

} // namespace shizuku
