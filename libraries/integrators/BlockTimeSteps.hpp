#pragma once
// Individual (hierarchical, block) time steps for the kick-drift-kick leapfrog, with the
// Saitoh & Makino (2009) time-step limiter. libraries/integrators/README.md has the details.
//
// Time is cut into cycles. A cycle starts when every particle is synchronised (the start of
// the run, and the end of the previous cycle); its length, the top step Δt_max, is set then:
// the smallest step any particle allows times 2^m, with m ≤ maxLevels the most doublings that
// stay within the largest step any particle allows, clipped to the next output or end time like
// a global step. A cycle has 2^40 ticks; a particle in bin k takes steps of Δt_max / 2^k
// (2^(40-k) ticks), the largest that its own criteria allow (CFL, acceleration, energy, the
// effects' limits). A step starts only at a tick that is a multiple of its length, so a particle
// moves to a larger bin only at a time synchronised with that bin.
//
// A sub-step runs from the current tick to the next tick at which some particle's step ends.
// Every particle is drifted; the particles whose step ends (the active ones) get their closing
// half kick from rates evaluated for them alone (StepContext::active), a new bin, and at the
// start of the next sub-step their opening half kick. The others are predicted: velocity, u and
// the evolved fields from their last rates (used by active neighbours), h and the kernel sums by
// the evaluator (simulation/RateEvaluator.cpp). When every particle lands in one bin the arithmetic is that
// of the global-step leapfrog, bit for bit.
//
// The limiter (limiter: true, ratio R = neighbourRatio, a power of two):
//  (a) a particle's step is at most R times the smallest step among its neighbours (pairs with
//      r < max(H_i, H_j)) — applied whenever it takes a new step, transitively;
//  (b) an active particle that finds a neighbour whose step is longer than R times its own wakes
//      it: the neighbour's step is shortened to end at the next sub-step boundary, and the half
//      kick it received at the start of that step is corrected for the shortened length (so that
//      its closing kick completes a leapfrog step of the new length); woken particles pass the
//      wake on to their own neighbours in the same way.
#include "core/Params.hpp"
#include "sph/Evaluator.hpp"
#include "sph/StepContext.hpp"
#include "integrators/Integrator.hpp"
#include "integrators/LeapfrogFields.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace shizuku {

struct BlockTimeStepSettings {
    int maxLevels = 10;      // top step at most 2^maxLevels × the smallest, at every synchronisation
    bool limiter = true;     // Saitoh & Makino (2009) (a) and (b)
    int neighbourRatio = 4;  // R, a power of two
    static ParamList params();
    static BlockTimeStepSettings fromParams(const Params& p);
};

// How well the limiter's condition holds right now, over the pairs within support.
struct LimiterCheck {
    std::uint64_t pairs = 0;         // pairs within support (each counted from both sides)
    std::uint64_t violations = 0;    // of them, with one step more than R times the other's
    std::uint64_t violationsSeen = 0; // of those, with a particle that took a step or was woken at this tick
    double worstRatio = 1;           // largest ratio of the two steps of a pair
};

class BlockTimeSteps {
public:
    static constexpr int depth = 40; // a cycle has 2^depth ticks; bins 0..depth

    explicit BlockTimeSteps(const BlockTimeStepSettings& s);
    const BlockTimeStepSettings& settings() const { return settings_; }
    std::string describe() const;

    // Declares the bins' fields; `kicks`: the leapfrog's arrays (leapfrog::declareHalfFields).
    void declareFields(Particles& p, leapfrog::KickFields kicks);

    // After an evaluation of every particle at a synchronised time (the start of the run): the
    // step each particle allows under `criteria` and the effects' limit, limited (a), for the
    // next cycle.
    void synchronised(Evaluator& evaluator, const TimeStepSettings& criteria);
    // One sub-step (see above): the rates of its active particles from the evaluator (of all of
    // them when every particle is active), clock.time advanced to its end; returns its length.
    double advance(Evaluator& evaluator, Clock& clock, double until, const TimeStepSettings& criteria);

    bool inCycle() const { return inCycle_; }

    // The step length (simulated time) of bin k in the current cycle.
    double binStep(int k) const;

    // Checkpoints: the cycle's start, top step and tick, and the counters.
    std::vector<double> state() const;
    void restore(const std::vector<double>& s);

    // Counters: sub-steps, particle-updates (active particles summed over the evaluations),
    // cycles, wakes, deepest bin, particle-updates per bin.
    std::uint64_t subSteps() const { return subSteps_; }
    std::uint64_t updates() const { return updates_; }
    std::uint64_t cycles() const { return cycles_; }
    std::uint64_t wakes() const { return wakes_; }
    int deepestBin() const { return deepest_; }
    const std::vector<std::uint64_t>& updatesPerBin() const { return updatesPerBin_; }
    // Particles per bin now.
    std::vector<std::size_t> histogram(const Particles& p) const;
    // For the progress line and the final report.
    std::string progress(const Particles& p) const;
    std::string statistics(const Particles& p) const;

    // The limiter's condition over every pair within support (for tests and diagnostics; in a
    // distributed run a remote ghost's bin is the one of the last halo exchange).
    LimiterCheck checkLimiter(const Particles& p, const NeighbourList& pairs, double supportRatio) const;

private:
    void startCycle(Evaluator& evaluator, double time, double until);
    // The new bins of the active particles, the limiter; returns this process's wakes.
    std::uint64_t reassign(Evaluator& evaluator, const TimeStepSettings& criteria);
    // The drift of a sub-step ending at tick `nextEnd`, on the slots [first, last) (real particles
    // or remote ghosts, whose fields are their owners'; the same arithmetic on the same values
    // gives the same bits): x += δt v_{1/2} (with `positions`), and v, u and the evolved fields
    // predicted, v = v_{1/2} + (t - t_mid) a for a step that goes on, v_{1/2} + Δt_i/2 a for one that
    // ends now (as in the global leapfrog).
    void driftSlots(Particles& p, std::size_t first, std::size_t last, double nextEnd, bool positions) const;
    // The fields driftSlots writes.
    static std::vector<std::string> driftedFields(const std::vector<EvolvedField>& evolved);
    // The sub-step's counters (`counts`, laid out as below) summed over every process, added to the
    // run's; the bins' histogram over every process for the log.
    void summary(Evaluator& evaluator, std::vector<double>& counts);
    static constexpr std::size_t activeCount = 0, wakeCount = 1, particleCount = 2, updatesFirst = 3,
                                 histogramFirst = updatesFirst + depth + 1, summaryCounts = histogramFirst + depth + 1;
    std::vector<std::size_t> histogramEverywhere(const Particles& p) const;
    std::size_t particlesEverywhere(const Particles& p) const;
    // Simulated time between two ticks of this cycle: exact for whole bins, top 2^(depth-k) 2^-depth.
    double stepLength(double begin, double end) const { return tick_ * (end - begin); }
    void setTop(double top);
    int ratioLevels() const;

    BlockTimeStepSettings settings_;
    leapfrog::KickFields kicks_; // the arrays of the half kicks, resolved in declareFields
    bool inCycle_ = false;
    double t0_ = 0;          // time at the cycle's start
    double top_ = 0;         // Δt_max of the cycle
    double tick_ = 0;        // top_ / 2^depth
    double binSteps_[depth + 1] = {}; // top_ / 2^k
    std::int64_t now_ = 0;   // current tick
    std::uint64_t subSteps_ = 0, updates_ = 0, cycles_ = 0, wakes_ = 0;
    int deepest_ = 0;
    std::vector<std::uint64_t> updatesPerBin_;
    std::vector<std::uint32_t> touched_; // particles that took a step or were woken at this tick
    // Scratch of the limiter, kept to avoid reallocating every sub-step.
    std::vector<std::size_t> histogram_; // particles per bin over every process after the last sub-step
    std::size_t particles_ = 0;         // particles over every process then
    std::vector<double> bins_;          // per slot
    std::vector<char> woken_;
    std::vector<double> supports_;
    std::vector<std::uint32_t> work_;
};

} // namespace shizuku
