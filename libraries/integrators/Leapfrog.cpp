// Kick-drift-kick leapfrog: second order, symplectic for conservative forces, one rate
// evaluation per step. Velocity-dependent rates (viscosity) are evaluated at the predicted
// velocity v(t+dt) ≈ v(t+dt/2) + a(t) dt/2, as in Gadget/SWIFT.
//
// With `individualTimeSteps: {...}` the factory builds the leapfrog with individual time steps
// instead (IndividualLeapfrog.hpp), each particle taking its own power-of-two step.
#include "core/FieldNames.hpp"
#include "integrators/IndividualLeapfrog.hpp"
#include "integrators/Integrator.hpp"
#include "integrators/LeapfrogFields.hpp"

#include <memory>
#include <vector>

namespace shizuku {

namespace {


class Leapfrog final : public GlobalStepIntegrator {
public:
    std::string name() const override { return "leapfrog"; }
    std::string describe() const override { return leapfrog::description; }
    int order() const override { return 2; }
    int evaluationsPerStep() const override { return 1; }

    void declareFields(Particles& p, const std::vector<EvolvedField>& evolved) override {
        kickFields_ = leapfrog::declareHalfFields(p, evolved);
    }

private:
    void step(Evaluator& evaluator, double t, double dt) override {
        Particles& p = evaluator.particles();
        const int D = p.dim();
        const std::size_t n = p.size();
        // Kick to t + dt/2, drift to t + dt and predict the end-of-step values for the rates,
        // fused per array (the first D kicks are the velocity components, which also drift):
        // v_{1/2} = v + Δt/2 a, x += Δt v_{1/2}, v = v_{1/2} + Δt/2 a. One parallel region per
        // half step, not one per array: each region wakes the threads, which costs more than these
        // loops' work at a few 10⁴ particles per thread. The loops touch disjoint arrays, so they
        // need no barrier between them (nowait).
        const std::vector<leapfrog::Kick> opening = leapfrog::kicks(p, kickFields_, true);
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
        evaluator.evaluate(t + dt); // may re-sort the particles: the closing kicks fetch their arrays again
        const std::size_t m = p.size();
        const std::vector<leapfrog::Kick> closing = leapfrog::kicks(p, kickFields_, false);
#pragma omp parallel
        {
            for (const leapfrog::Kick& k : closing) {
#pragma omp for schedule(static) nowait
                for (std::size_t i = 0; i < m; ++i) k.target[i] = k.source[i] + 0.5 * dt * k.rate[i];
            }
        }
    }

    leapfrog::KickFields kickFields_; // resolved in declareFields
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
         std::unique_ptr<Integrator> integrator;
         if (p.given("individualTimeSteps")) {
             integrator = std::make_unique<IndividualLeapfrog>(
                 BlockTimeStepSettings::fromParams(p.sub("individualTimeSteps")));
         } else {
             integrator = std::make_unique<Leapfrog>();
         }
         integrator->setTimeStep(TimeStepSettings::fromParams(p));
         return integrator;
     }});

} // namespace
} // namespace shizuku
