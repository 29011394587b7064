#pragma once
// A physical effect a scene may call for (constant/physics): artificial viscosity, gravity,
// walls, conduction, heating... An effect that the case does not list is never constructed,
// so it allocates no field and costs no time.
#include "core/Registry.hpp"
#include "sph/StateContract.hpp"
#include "sph/StepContext.hpp"
#include "neighbours/Domain.hpp"

#include <limits>
#include <string>
#include <vector>

namespace shizuku {

class Effect {
public:
    virtual ~Effect() = default;
    // The registered type name, and the instance name the case gave it.
    virtual std::string type() const = 0;
    virtual std::string describe() const = 0;
    // What the formulation tells the effects about its state (sph/StateContract.hpp), given once
    // before declareFields(): an effect that depends on the formulation keeps what it needs here
    // (and refuses, in declareFields(), a formulation whose contract it cannot work with).
    virtual void bind(const StateContract& formulation) {}
    // The case's effects (this one among them), given once before declareFields(): for an effect
    // whose model depends on another's (the Cullen & Dehnen switch on self-gravity's G).
    virtual void bindEffects(const std::vector<const Effect*>& effects) {}
    // Where this effect is Newtonian self-gravity, its G: its acceleration then has the
    // divergence -4πGρ (Poisson's equation). 0 for every other effect.
    virtual double selfGravityConstant() const { return 0; }
    virtual void declareFields(Particles& p) const {}
    // Fields this effect computes per particle before addRates() that ghosts must carry.
    virtual std::vector<std::string> ghostFields() const { return {}; }
    // After the formulation's state (ρ, P, c known), before any rate: e.g. Balsara's switch.
    virtual void prepare(StepContext& ctx) {}
    // Adds to acceleration, du/dt (and the signal velocity used for the time step).
    virtual void addRates(StepContext& ctx) = 0;
    // After every effect's addRates(): an effect that holds particles in place (walls) overwrites
    // their rates here, so that it wins whatever the order of constant/physics.
    virtual void constrainRates(StepContext& ctx) {}
    // Energy the effect stores outside the particles' kinetic and internal energy (e.g. the
    // potential energy of gravity), so that the run's energy budget closes.
    virtual double potentialEnergy(const Particles& p) const { return 0.0; }
    // A restarted run does not evaluate its rates again (the checkpoint holds them): an effect
    // that remembers something between evaluations (the time of the last one) takes it from the
    // restored particles and time here.
    virtual void restored(const StepContext& ctx) {}
    // What the user should know about this effect in this domain ("" if nothing): a warning
    // logged when the case is assembled and repeated under the final report's conservation line.
    virtual std::string domainCaveat(const Domain& domain) const { return ""; }
    // Checks what this effect names of constant/materials (an InputError at its entry otherwise);
    // made at start-up, by the run and by sphSolve -validate alike (Simulation::checkStartup).
    virtual void checkMaterials(const Materials& materials) const {}
    // The largest time step this effect allows (e.g. a heating time scale).
    virtual double maxTimestep(const StepContext& ctx) const { return std::numeric_limits<double>::infinity(); }
    // Whether this effect's pair term goes into the formulation's force loop (sph/PairTerms.hpp).
    // Asked once, when the pipeline is assembled, and only when the formulation's loop evaluates
    // pair terms. True: the effect fills in ctx.pairTerms in prepare() at every evaluation and adds
    // none of those terms in addRates(). False (the default): it runs its own pass.
    virtual bool usePairTerms() { return false; }
    // Whether this effect takes ρ∇·v and ρ|∇×v| from the h solve (neighbours/SmoothingLength.hpp,
    // VelocityMoments) instead of a pass of its own: true means the evaluator writes them into the
    // fields VelocityDivergence and VelocityCurl (which the effect declares) for every real
    // particle before prepare() in an evaluation of all particles (not in one of the active ones
    // only, ctx.active set: the effect then makes its own pass over those).
    virtual bool readsVelocityMoments() const { return false; }
    // Individual time steps: an evaluation computes only the particles of ctx.active (the others
    // keep their rates). "" if this effect honours that; otherwise why not (the case is refused).
    virtual std::string individualTimeStepsLimitation() const {
        return "it has not been adapted to them (it assumes every particle is evaluated at every step)";
    }
};

// Effects are built knowing the dimension (to check vectors such as g against it).
using EffectRegistry = Registry<Effect, int>;
EffectRegistry& effectRegistry();

} // namespace shizuku
