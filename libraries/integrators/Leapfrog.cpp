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
        // Kick to t + dt/2, drift to t + dt, predict the end-of-step values for the rates. One
        // parallel region per half step, not one per component: each region wakes the threads,
        // which costs more than these loops' work at a few 10⁴ particles per thread. The loops
        // touch disjoint arrays, so they need no barrier between them (nowait).
        struct Scalar {
            double* y;
            double* yh;
            const double* r;
        };
        double* x[3] = {};
        double* v[3] = {};
        double* vh[3] = {};
        const double* a[3] = {};
        std::vector<Scalar> ys;
        auto fetch = [&]() { // again after rates(), which may re-sort the particles
            for (int k = 0; k < D; ++k) {
                x[k] = p.component(field::position, k);
                v[k] = p.component(field::velocity, k);
                vh[k] = p.component(halfVelocity, k);
                a[k] = p.component(field::acceleration, k);
            }
            ys.clear();
            for (const auto& e : scalars) ys.push_back({p.scalar(e.value), p.scalar(halfName(e.value)), p.scalar(e.rate)});
        };
        fetch();
#pragma omp parallel
        {
            for (int k = 0; k < D; ++k) {
#pragma omp for schedule(static) nowait
                for (std::size_t i = 0; i < n; ++i) {
                    vh[k][i] = v[k][i] + 0.5 * dt * a[k][i];
                    x[k][i] += dt * vh[k][i];
                    v[k][i] = vh[k][i] + 0.5 * dt * a[k][i];
                }
            }
            for (const Scalar& e : ys) {
#pragma omp for schedule(static) nowait
                for (std::size_t i = 0; i < n; ++i) {
                    e.yh[i] = e.y[i] + 0.5 * dt * e.r[i];
                    e.y[i] = e.yh[i] + 0.5 * dt * e.r[i];
                }
            }
        }
        rates();
        fetch();
        const std::size_t m = p.size();
#pragma omp parallel
        {
            for (int k = 0; k < D; ++k) {
#pragma omp for schedule(static) nowait
                for (std::size_t i = 0; i < m; ++i) v[k][i] = vh[k][i] + 0.5 * dt * a[k][i];
            }
            for (const Scalar& e : ys) {
#pragma omp for schedule(static) nowait
                for (std::size_t i = 0; i < m; ++i) e.y[i] = e.yh[i] + 0.5 * dt * e.r[i];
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

const bool registered = integratorRegistry().add(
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
