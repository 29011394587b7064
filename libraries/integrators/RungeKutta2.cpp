// Heun's method (explicit trapezoidal Runge-Kutta): second order, not symplectic, two rate
// evaluations per step — one at the predicted state and one at the corrected state, which the
// next step reuses as its first stage. Useful as the integrator axis of accuracy-cost studies.
#include "core/FieldNames.hpp"
#include "integrators/Integrator.hpp"

namespace shizuku {

namespace {

std::string startName(const std::string& value) { return "RK2Start" + value; }
std::string firstRate(const std::string& rate) { return "RK2FirstRate" + rate; }

class RungeKutta2 final : public GlobalStepIntegrator {
public:
    std::string name() const override { return "rk2"; }
    std::string describe() const override { return "Heun RK2 (2nd order, 2 evaluations/step)"; }
    int order() const override { return 2; }
    int evaluationsPerStep() const override { return 2; }

    void declareFields(Particles& p, const std::vector<EvolvedField>& evolved) override {
        p.addVector(startName(field::position));
        p.addVector(startName(field::velocity));
        p.addVector(firstRate(field::acceleration));
        for (const auto& e : scalars(evolved)) {
            p.addScalar(startName(e.value));
            p.addScalar(firstRate(e.rate));
        }
    }

private:
    void step(Evaluator& evaluator, double t, double dt) override {
        Particles& p = evaluator.particles();
        const std::vector<EvolvedField>& evolved = evaluator.evolved();
        const int D = p.dim();
        const auto all = scalars(evolved);
        std::size_t n = p.size();
        // Predictor: y1 = y0 + dt f(y0), keeping y0 and f(y0).
        for (int k = 0; k < D; ++k) {
            double* x = p.component(field::position, k);
            double* v = p.component(field::velocity, k);
            const double* a = p.component(field::acceleration, k);
            double* x0 = p.component(startName(field::position), k);
            double* v0 = p.component(startName(field::velocity), k);
            double* a0 = p.component(firstRate(field::acceleration), k);
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; ++i) {
                x0[i] = x[i];
                v0[i] = v[i];
                a0[i] = a[i];
                x[i] += dt * v[i];
                v[i] += dt * a[i];
            }
        }
        for (const auto& e : all) {
            double* y = p.scalar(e.value);
            const double* r = p.scalar(e.rate);
            double* y0 = p.scalar(startName(e.value));
            double* r0 = p.scalar(firstRate(e.rate));
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; ++i) {
                y0[i] = y[i];
                r0[i] = r[i];
                y[i] += dt * r[i];
            }
        }
        evaluator.evaluate(t + dt); // f(y1); particles may be re-sorted, so pointers are fetched again
        n = p.size();
        // Corrector: y = y0 + dt/2 (f(y0) + f(y1)); for x the rates are v0 and v1.
        for (int k = 0; k < D; ++k) {
            double* x = p.component(field::position, k);
            double* v = p.component(field::velocity, k);
            const double* a = p.component(field::acceleration, k);
            const double* x0 = p.component(startName(field::position), k);
            const double* v0 = p.component(startName(field::velocity), k);
            const double* a0 = p.component(firstRate(field::acceleration), k);
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; ++i) {
                x[i] = x0[i] + 0.5 * dt * (v0[i] + v[i]);
                v[i] = v0[i] + 0.5 * dt * (a0[i] + a[i]);
            }
        }
        for (const auto& e : all) {
            double* y = p.scalar(e.value);
            const double* r = p.scalar(e.rate);
            const double* y0 = p.scalar(startName(e.value));
            const double* r0 = p.scalar(firstRate(e.rate));
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; ++i) y[i] = y0[i] + 0.5 * dt * (r0[i] + r[i]);
        }
        evaluator.evaluate(t + dt); // f(y_{n+1}): the next step's first stage and its time step
    }

    static std::vector<EvolvedField> scalars(const std::vector<EvolvedField>& evolved) {
        std::vector<EvolvedField> all{{field::internalEnergy, field::energyRate}};
        all.insert(all.end(), evolved.begin(), evolved.end());
        return all;
    }
};

SHIZUKU_REGISTER(integratorRegistry(),
    {"rk2", "Heun's second-order Runge-Kutta, two rate evaluations per step", TimeStepSettings::params(),
     [](const Params& p) {
         auto integrator = std::make_unique<RungeKutta2>();
         integrator->setTimeStep(TimeStepSettings::fromParams(p));
         return integrator;
     }});

} // namespace
} // namespace shizuku
