// Kick-drift-kick leapfrog: second order, symplectic for conservative forces, one rate
// evaluation per step. Velocity-dependent rates (viscosity) are evaluated at the predicted
// velocity v(t+dt) ≈ v(t+dt/2) + a(t) dt/2, as in Gadget/SWIFT.
//
// With `individualTimeSteps: {...}` each particle takes its own power-of-two step instead
// (BlockTimeSteps.hpp); Simulation then drives the sub-steps through blockTimeSteps().
#include "core/FieldNames.hpp"
#include "integrators/BlockTimeSteps.hpp"
#include "integrators/Integrator.hpp"
#include "integrators/LeapfrogFields.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace shizuku {

namespace {

using leapfrog::halfName;
using leapfrog::halfVelocity;

class Leapfrog final : public Integrator {
public:
    explicit Leapfrog(std::optional<BlockTimeStepSettings> blocks) {
        if (blocks) blocks_ = std::make_unique<BlockTimeSteps>(*blocks);
    }
    std::string name() const override { return "leapfrog"; }
    std::string describe() const override {
        std::string s = "kick-drift-kick leapfrog (2nd order, 1 evaluation/step)";
        if (blocks_) s += ", " + blocks_->describe();
        return s;
    }
    int order() const override { return 2; }
    int evaluationsPerStep() const override { return 1; }

    void declareFields(Particles& p, const std::vector<EvolvedField>& evolved) override {
        p.addVector(halfVelocity);
        p.addScalar(halfName(field::internalEnergy));
        for (const auto& e : evolved) p.addScalar(halfName(e.value));
        if (blocks_) blocks_->declareFields(p);
    }

    BlockTimeSteps* blockTimeSteps() override { return blocks_.get(); }
    const BlockTimeSteps* blockTimeSteps() const override { return blocks_.get(); }
    std::vector<double> saveState() const override { return blocks_ ? blocks_->state() : std::vector<double>{}; }
    void restoreState(const std::vector<double>& state) override {
        if (blocks_) blocks_->restore(state);
        else Integrator::restoreState(state);
    }

    void step(Particles& p, const std::vector<EvolvedField>& evolved, double dt,
              const std::function<void()>& rates) override {
        const int D = p.dim();
        auto scalars = leapfrog::scalars(evolved);
        const std::size_t n = p.size();
        // Kick to t + dt/2, drift to t + dt and predict the end-of-step values for the rates,
        // fused per array (the first D kicks are the velocity components, which also drift):
        // v_{1/2} = v + Δt/2 a, x += Δt v_{1/2}, v = v_{1/2} + Δt/2 a. One parallel region per
        // half step, not one per array: each region wakes the threads, which costs more than these
        // loops' work at a few 10⁴ particles per thread. The loops touch disjoint arrays, so they
        // need no barrier between them (nowait).
        const std::vector<leapfrog::Kick> opening = leapfrog::kicks(p, scalars, true);
        double* x[3] = {};
        for (int k = 0; k < D; ++k) x[k] = p.component(field::position, k);
#pragma omp parallel
        {
            for (std::size_t e = 0; e < opening.size(); ++e) {
                const leapfrog::Kick k = opening[e];
                double* drift = e < static_cast<std::size_t>(D) ? x[e] : nullptr;
#pragma omp for schedule(static) nowait
                for (std::size_t i = 0; i < n; ++i) {
                    const double half = k.source[i] + 0.5 * dt * k.rate[i];
                    k.target[i] = half;
                    if (drift) drift[i] += dt * half;
                    k.source[i] = half + 0.5 * dt * k.rate[i];
                }
            }
        }
        rates(); // may re-sort the particles: the closing kicks fetch their arrays again
        const std::size_t m = p.size();
        const std::vector<leapfrog::Kick> closing = leapfrog::kicks(p, scalars, false);
#pragma omp parallel
        {
            for (const leapfrog::Kick& k : closing) {
#pragma omp for schedule(static) nowait
                for (std::size_t i = 0; i < m; ++i) k.target[i] = k.source[i] + 0.5 * dt * k.rate[i];
            }
        }
    }

private:
    std::unique_ptr<BlockTimeSteps> blocks_;
};

ParamList leapfrogParams() {
    ParamList list = TimeStepSettings::params();
    list.push_back(ParamSpec::dict("individualTimeSteps", BlockTimeStepSettings::params(),
                                   "individual (block) time steps: each particle takes the largest power-of-two "
                                   "fraction of the top step its criteria allow (absent: one step for all)"));
    return list;
}

SHIZUKU_REGISTER(integratorRegistry(),
    {"leapfrog", "kick-drift-kick leapfrog, 2nd order, one rate evaluation per step; optional individual time steps",
     leapfrogParams(),
     [](const Params& p) {
         std::optional<BlockTimeStepSettings> blocks;
         if (p.given("individualTimeSteps")) blocks = BlockTimeStepSettings::fromParams(p.sub("individualTimeSteps"));
         auto integrator = std::make_unique<Leapfrog>(blocks);
         integrator->setTimeStep(TimeStepSettings::fromParams(p));
         return integrator;
     }});

} // namespace
} // namespace shizuku
