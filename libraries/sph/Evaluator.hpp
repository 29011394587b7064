#pragma once
// What an integrator needs from the rest of the step: the rates of the current state, and the
// limits on the next step. The simulation's RateEvaluator implements it (neighbour search, h solve,
// formulation passes, effects); an integrator sees only this, so integrators do not know how rates
// are made, and a contributor that adds rates (self-gravity, a distributed run's halo exchange)
// joins the evaluator, not every integrator.
#include "core/Particles.hpp"
#include "neighbours/NeighbourList.hpp"
#include "sph/StepContext.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace shizuku {

// The run's simulated time and completed steps. Integrators advance `time`; the run counts steps.
struct Clock {
    double time = 0;
    std::uint64_t steps = 0;
};

// Which particles an evaluation computes rates for.
enum class EvaluationSet {
    all,   // every real particle
    active // the particles whose field::timeStepActive is 1 (individual time steps); the others
           // keep the rates of their last evaluation
};

// A drift of the slots [first, last) (individual time steps, Evaluator::drift): the positions
// too, or only the fields predicted along with them (velocity, u, ...).
using SlotDrift = std::function<void(std::size_t first, std::size_t last, bool positions)>;

// The slot whose per-slot entry stands for slot j (Evaluator::toRemoteGhosts): j itself for a
// real particle or a remote ghost, the owner for a periodic image.
inline std::size_t standInSlot(const Particles& p, std::size_t j) {
    if (j < p.size()) return j;
    const std::size_t o = p.ghostOwner(j);
    return o == Particles::remoteOwner ? j : o;
}

class Evaluator {
public:
    virtual ~Evaluator() = default;
    // Evaluates the rates (acceleration, du/dt, the evolved fields' rates, signal velocity) of the
    // current particle state, which is that of simulated time `time`. May re-sort the particles:
    // an integrator fetches its field pointers again afterwards.
    virtual void evaluate(double time, EvaluationSet set = EvaluationSet::all) = 0;
    // The largest step the effects allow (the minimum of their maxTimestep) in the state last evaluated.
    virtual double effectLimit() = 0;
    // The watchdog on a proposed step of length dt from the state last evaluated: throws a
    // RunError naming the particle that limits it when the run cannot advance (dt not finite, or
    // too small to move the clock).
    virtual void checkStep(double dt) = 0;
    // The smallest of `value` over every process of a distributed run (the time step every
    // process takes); the value itself in a serial run.
    virtual double minAcrossRanks(double value) const { return value; }
    // The other decisions of a distributed run that individual time steps take together (the
    // largest allowed step, the counters, whether the limiter changed a bin anywhere).
    virtual double maxAcrossRanks(double value) const { return value; }
    virtual bool anyAcrossRanks(bool value) const { return value; }
    // Element-wise sums over every process, in place (exact for integer counts below 2^53).
    virtual void sumAcrossRanks(std::vector<double>& values) const { (void)values; }
    // Per-slot values (indexed like the particles, ghosts included) between a distributed run's
    // processes; a serial run has no remote ghosts and they do nothing. Local periodic images
    // stand for their owners, whose entries are the ones that count.
    //   toRemoteGhosts: each remote ghost's entry becomes its owner's.
    //   foldIntoOwners: each remote ghost's entry goes back to its owner, which keeps the larger
    //   (or the smaller) of the two; returns the real particles whose entry changed. The remote
    //   ghosts' entries start from their owners' (a toRemoteGhosts of the same array first), and
    //   between two folds an owner's entry moves only the fold's way: only the entries that moved
    //   travel.
    virtual void toRemoteGhosts(std::vector<double>& perSlot) { (void)perSlot; }
    virtual std::vector<std::uint32_t> foldIntoOwners(std::vector<double>& perSlot, bool larger) {
        (void)perSlot;
        (void)larger;
        return {};
    }

    // Individual time steps, before an evaluation of `next`: applies `drift` to the real particles
    // and, in a distributed run, to the remote ghosts, which first receive their owners' current
    // fields, so that the halo need not send again what the drift wrote (`written`, the fields it
    // writes): the same arithmetic on the same values gives the same bits. A remote ghost that is
    // a periodic image of its owner's particle is predicted but not moved (its position is the
    // drifted one plus the shift, which is not the shifted one drifted) and gets its position
    // from the owner. With `next` all, the evaluation sends every field: only the real
    // particles are drifted.
    virtual void drift(const SlotDrift& drift, const std::vector<std::string>& written, EvaluationSet next) {
        (void)written;
        (void)next;
        drift(0, particles().size(), true);
    }

    virtual Particles& particles() = 0;
    // The candidate pairs of the last evaluation (a superset of the pairs within support).
    virtual const NeighbourList& pairs() const = 0;
    // H/h of the case's kernel.
    virtual double supportRatio() const = 0;
    // The formulation's evolved fields (besides position, velocity and internal energy).
    virtual const std::vector<EvolvedField>& evolved() const = 0;
    // Per material: whether u limits the step (its EOS reads u). For a barotropic liquid u is only
    // the account of the work -P dV and may pass through zero: no criterion on it. Empty: every
    // material.
    virtual const std::vector<char>& energyLimitedMaterials() const {
        static const std::vector<char> every;
        return every;
    }
};

} // namespace shizuku
