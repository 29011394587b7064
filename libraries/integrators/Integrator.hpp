#pragma once
// Time integrators. An integrator advances position, velocity, specific internal energy and the
// formulation's evolved fields by one step, calling back for fresh rates when it needs them.
// Its scratch state lives in particle fields, so it moves with the particles when they are
// re-sorted and goes into checkpoints.
#include "core/Registry.hpp"
#include "sph/StepContext.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace shizuku {

class BlockTimeSteps;

struct TimeStepSettings {
    double cfl = 0.3;            // Δt ≤ cfl · h_i / v_sig,i
    double acceleration = 0.25;  // Δt ≤ acceleration · sqrt(h_i / |a_i|)
    double energy = 0.3;         // Δt ≤ energy · u_i / |du_i/dt| when u decreases
    double volume = 0.3;         // Δt ≤ volume · X_i / |dX_i/dt| when a positive evolved X (V, Y) decreases
    double maxDeltaT = 0;        // 0: no cap
    static ParamList params();
    static TimeStepSettings fromParams(const Params& p);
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
    // Advances from t to t + dt. On entry the rates are those of the state at t; on return they
    // are those of the new state. `rates()` recomputes them for the current state.
    virtual void step(Particles& p, const std::vector<EvolvedField>& evolved, double dt,
                      const std::function<void()>& rates) = 0;

    const TimeStepSettings& timeStep() const { return timeStep_; }
    void setTimeStep(const TimeStepSettings& s) { timeStep_ = s; }

    // Individual (block) time steps, when this integrator was asked for them
    // (integrator.individualTimeSteps); null: every particle advances with one Δt per step.
    virtual BlockTimeSteps* blockTimeSteps() { return nullptr; }
    virtual const BlockTimeSteps* blockTimeSteps() const { return nullptr; }
    // State beside the particle fields that a checkpoint must carry (empty for most).
    virtual std::vector<double> saveState() const { return {}; }
    // Takes back what saveState() gave; throws std::runtime_error if it does not fit.
    virtual void restoreState(const std::vector<double>& state);

private:
    TimeStepSettings timeStep_;
};

using IntegratorRegistry = Registry<Integrator>;
IntegratorRegistry& integratorRegistry();

// The step particle i allows: the CFL, acceleration and energy criteria and the maxDeltaT cap
// (infinity where none binds).
class TimestepCriteria {
public:
    // `evolved`: the formulation's evolved fields; those marked positive are limited as well.
    TimestepCriteria(const Particles& p, const TimeStepSettings& s, const std::vector<EvolvedField>& evolved);
    double operator()(std::size_t i) const {
        double a2 = 0;
        for (int k = 0; k < dim_; ++k) a2 += a_[k][i] * a_[k][i];
        double t = vs_[i] > 0 ? s_.cfl * h_[i] / vs_[i] : std::numeric_limits<double>::infinity();
        if (a2 > 0) t = std::min(t, s_.acceleration * std::sqrt(h_[i] / std::sqrt(a2)));
        if (du_[i] < 0 && u_[i] > 0) t = std::min(t, s_.energy * u_[i] / -du_[i]);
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
    std::vector<std::pair<const double*, const double*>> positive_; // value, rate
    double cap_;
};

// The step every particle allows, min over particles (CFL, acceleration and energy criteria).
double stableTimestep(const Particles& p, const TimeStepSettings& s, const std::vector<EvolvedField>& evolved);

} // namespace shizuku
