#pragma once
// The contract of an SPH formulation (standard SPH, DISPH, Y-DISPH, volume SPH, ...). Each one
// lives in its own folder with the same set of files (Formulation.cpp/.hpp, README.md).
//
// A step asks the formulation, in order:
// A run starts with one evaluation marked StepContext::startup, then start(), then a normal
// evaluation; a run continued from a checkpoint calls resume() instead and evaluates nothing
// (the stored rates are those the next step needs).
//   smoothingWeights()  -> the weight w_j whose kernel sum sets h (m, U, Y or V)
//   computeState()      -> after h: density, pressure, sound speed (through the EOS) and any
//                          formulation field; lists the fields ghosts need (ghostFields())
//   computeRates()      -> acceleration, du/dt, rates of its own evolved fields, signal velocity
// The integrator advances position, velocity, u and every evolvedFields() pair. What the effects
// may rely on about the state (the evolved volume, whether a boundary may override P and ρ, the
// viscosity's density) is stateContract(), sph/StateContract.hpp.
#include "core/Registry.hpp"
#include "sph/StateContract.hpp"
#include "sph/StepContext.hpp"

#include <string>
#include <vector>

namespace shizuku {

class Formulation {
public:
    virtual ~Formulation() = default;
    virtual std::string name() const = 0;
    virtual std::string describe() const = 0;

    // Allocates the fields this formulation needs (once, after the initial particles are read).
    virtual void declareFields(Particles& p) const = 0;
    // "" if this formulation can run with every material's EOS; otherwise why not, naming the
    // material (e.g. DISPH needs P = (γ-1) ρ u). Asked before the first evaluation, by the run and
    // by sphSolve -validate alike (Simulation::checkStartup), through the EOS's capabilities.
    virtual std::string materialsLimitation(const Materials& materials) const { return ""; }
    // After the start-up evaluation: derives the formulation's own variables (V, Y) from its
    // state (the initial density, energy, pressure).
    virtual void start(StepContext& ctx) {}
    // Instead of start() when the run continues from a checkpoint: the particle fields, the
    // formulation's variables included, are the stored ones and must not be derived again.
    virtual void resume(StepContext& ctx) {}
    // Per-particle weights (length p.total()) for the smoothing-length equation; the
    // evaluation's context gives the particles and whether it is the start-up one.
    virtual const double* smoothingWeights(const StepContext& ctx) = 0;
    virtual void computeState(StepContext& ctx) = 0;
    virtual std::vector<std::string> ghostFields() const = 0;
    virtual void computeRates(StepContext& ctx) = 0;
    virtual std::vector<EvolvedField> evolvedFields() const { return {}; }
    // What effects may rely on about this formulation's state; the run binds every effect to it
    // (Effect::bind) before they declare their fields. The default promises nothing: no evolved
    // volume, no boundary override of P and ρ, the viscosity on Density.
    virtual StateContract stateContract() const { return {}; }
    // Called by the integrator after it changed the state (e.g. EOS reconciliation of Y).
    virtual void afterUpdate(StepContext& ctx) {}
    // A line of per-run statistics for the final report ("" if none).
    virtual std::string statistics() const { return ""; }
    // Individual time steps (integrator individualTimeSteps): an evaluation then computes the
    // rates of the active particles only (StepContext::active), while the others keep theirs and
    // have their h and kernel sums predicted. "" if this formulation works that way; otherwise
    // why not, and the case is refused at input time with that reason.
    virtual std::string individualTimeStepsLimitation() const {
        return "it has not been adapted to them (it assumes every particle is evaluated at every step)";
    }
    // Whether computeRates() evaluates the pair terms effects hand over in ctx.pairTerms
    // (sph/PairTerms.hpp) in its force loop; the built-in formulations do (PressureForce.hpp).
    virtual bool evaluatesPairTerms() const { return false; }
    // Memory it keeps between steps besides the particle fields (per-particle scratch), in bytes.
    virtual std::size_t scratchBytes() const { return 0; }
};

// Bytes allocated by some vectors (their capacity), for scratchBytes().
template <class... V> std::size_t heldBytes(const V&... v) {
    return (std::size_t{0} + ... + (v.capacity() * sizeof(typename V::value_type)));
}

using FormulationRegistry = Registry<Formulation>;
FormulationRegistry& formulationRegistry();

// Fields every formulation needs and writes: the ones doc/architecture.md lists for output ("Output and restart").
void declareCommonFields(Particles& p);

} // namespace shizuku
