#pragma once
// Time integrators. An integrator advances position, velocity, specific internal energy and the
// formulation's evolved fields, asking the Evaluator (sph/Evaluator.hpp) for the rates of each
// state it makes. Every integrator has one entry point, advance(); what differs between them
// (one step for all particles, or individual steps with sub-steps) stays inside.
// Its scratch state lives in particle fields, so it moves with the particles when they are
// re-sorted and goes into checkpoints.
#include "core/Registry.hpp"
#include "sph/Evaluator.hpp"
#include "sph/StepContext.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace shizuku {

struct TimeStepSettings {
    double cfl = 0.3;            // Δt ≤ cfl · h_i / v_sig,i
    double acceleration = 0.25;  // Δt ≤ acceleration · sqrt(h_i / |a_i|)
    double energy = 0.3;         // Δt ≤ energy · u_i / |du_i/dt| when u decreases
    double volume = 0.3;         // Δt ≤ volume · X_i / |dX_i/dt| when a positive evolved X (V, Y) decreases
    double maxDeltaT = 0;        // 0: no cap
    static ParamList params();
    static TimeStepSettings fromParams(const Params& p);
};

// What one advance() did: the step the criteria chose, and the time it advanced (shorter where
// the step was cut to land on `until`).
struct StepTaken {
    double chosen = 0;
    double taken = 0;
};

class Integrator {
public:
    virtual ~Integrator() = default;
    virtual std::string name() const = 0;
    virtual std::string describe() const = 0;
    // Formal order of accuracy and rate evaluations per step (for cost comparisons).
    virtual int order() const = 0;
    virtual int evaluationsPerStep() const = 0;

    virtual void declareFields(Particles& p, const std::vector<EvolvedField>& evolved) = 0;
    // Once, when a run starts (not when it continues from a checkpoint), after the first
    // evaluation of every particle.
    virtual void start(Evaluator& evaluator) {}
    // Advances the state from clock.time by one step (or sub-step) that does not pass `until`.
    // On entry the rates are those of the state at clock.time; on return they are those of the
    // new state, and clock.time is its time. The run counts the steps.
    virtual StepTaken advance(Evaluator& evaluator, Clock& clock, double until) = 0;

    // Whether it evaluates subsets of the particles (EvaluationSet::active): then every model of
    // the case must allow that (their individualTimeStepsLimitation()).
    virtual bool evaluatesSubsets() const { return false; }
    // For the progress line and the final report ("" if it has nothing to add).
    virtual std::string progress(const Particles& p) const { return ""; }
    virtual std::string statistics(const Particles& p) const { return ""; }

    const TimeStepSettings& timeStep() const { return timeStep_; }
    void setTimeStep(const TimeStepSettings& s) { timeStep_ = s; }

    // State beside the particle fields that a checkpoint must carry (empty for most).
    virtual std::vector<double> saveState() const { return {}; }
    // Takes back what saveState() gave; throws std::runtime_error if it does not fit.
    virtual void restoreState(const std::vector<double>& state);

private:
    TimeStepSettings timeStep_;
};

// An integrator that moves every particle with one step: the smallest any particle's criteria
// and the effects allow, landed exactly on `until`. Leapfrog and RK2 implement step().
class GlobalStepIntegrator : public Integrator {
public:
    StepTaken advance(Evaluator& evaluator, Clock& clock, double until) final;

protected:
    // One step of length dt from the state at time t; the rates of the states it makes come from
    // evaluator.evaluate(time of that state).
    virtual void step(Evaluator& evaluator, double t, double dt) = 0;
};

using IntegratorRegistry = Registry<Integrator>;
IntegratorRegistry& integratorRegistry();

// The step particle i allows: the CFL, acceleration and energy criteria and the maxDeltaT cap
// (infinity where none binds).
class TimestepCriteria {
public:
    // `evolved`: the formulation's evolved fields; those marked positive are limited as well.
    // `energyLimited` (Evaluator::energyLimitedMaterials): per material, whether the energy
    // criterion applies (its EOS reads u); empty: every material.
    TimestepCriteria(const Particles& p, const TimeStepSettings& s, const std::vector<EvolvedField>& evolved,
                     const std::vector<char>& energyLimited = {});
    double operator()(std::size_t i) const {
        double a2 = 0;
        for (int k = 0; k < dim_; ++k) a2 += a_[k][i] * a_[k][i];
        double t = vs_[i] > 0 ? s_.cfl * h_[i] / vs_[i] : std::numeric_limits<double>::infinity();
        if (a2 > 0) t = std::min(t, s_.acceleration * std::sqrt(h_[i] / std::sqrt(a2)));
        if (du_[i] < 0 && u_[i] > 0 && (!energyLimited_ || energyLimited_[material_[i]])) {
            t = std::min(t, s_.energy * u_[i] / -du_[i]);
        }
        for (const auto& [x, dx] : positive_) {
            if (dx[i] < 0 && x[i] > 0) t = std::min(t, s_.volume * x[i] / -dx[i]);
        }
        return std::min(cap_, t);
    }

private:
    const TimeStepSettings& s_;
    int dim_;
    const double *h_, *vs_, *u_, *du_;
    const double* a_[3];
    const int* material_;
    const char* energyLimited_; // null: every material
    std::vector<std::pair<const double*, const double*>> positive_; // value, rate
    double cap_;
};

// The step every particle allows, min over particles (CFL, acceleration and energy criteria).
double stableTimestep(const Particles& p, const TimeStepSettings& s, const std::vector<EvolvedField>& evolved,
                      const std::vector<char>& energyLimited = {});

} // namespace shizuku
