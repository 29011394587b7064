#pragma once
// The kick-drift-kick leapfrog with individual (block) time steps: each particle takes the
// largest power-of-two fraction of the cycle's top step that its criteria allow, and an advance()
// is one sub-step, evaluating only the particles whose step ends there (BlockTimeSteps.hpp).
// The leapfrog factory builds it when the integrator dictionary has `individualTimeSteps`.
#include "integrators/BlockTimeSteps.hpp"
#include "integrators/Integrator.hpp"

namespace shizuku {

class IndividualLeapfrog final : public Integrator {
public:
    explicit IndividualLeapfrog(const BlockTimeStepSettings& s) : blocks_(s) {}
    std::string name() const override { return "leapfrog"; }
    std::string describe() const override;
    int order() const override { return 2; }
    int evaluationsPerStep() const override { return 1; }

    void declareFields(Particles& p, const std::vector<EvolvedField>& evolved) override;
    void start(Evaluator& evaluator) override { blocks_.synchronised(evaluator, timeStep()); }
    StepTaken advance(Evaluator& evaluator, Clock& clock, double until) override;

    bool evaluatesSubsets() const override { return true; }
    std::string progress(const Particles& p) const override { return blocks_.progress(p); }
    std::string statistics(const Particles& p) const override { return blocks_.statistics(p); }
    std::vector<double> saveState() const override { return blocks_.state(); }
    void restoreState(const std::vector<double>& state) override { blocks_.restore(state); }

    // The bins, counters and the limiter's check (for tests and diagnostics).
    const BlockTimeSteps& blocks() const { return blocks_; }

private:
    BlockTimeSteps blocks_;
};

} // namespace shizuku
