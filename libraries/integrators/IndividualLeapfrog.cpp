#include "integrators/IndividualLeapfrog.hpp"

#include "integrators/LeapfrogFields.hpp"

namespace shizuku {

std::string IndividualLeapfrog::describe() const {
    return std::string(leapfrog::description) + ", " + blocks_.describe();
}

void IndividualLeapfrog::declareFields(Particles& p, const std::vector<EvolvedField>& evolved) {
    blocks_.declareFields(p, leapfrog::declareHalfFields(p, evolved));
}

StepTaken IndividualLeapfrog::advance(Evaluator& evaluator, Clock& clock, double until) {
    const double dt = blocks_.advance(evaluator, clock, until, timeStep());
    return {dt, dt}; // a sub-step is never cut: the cycle's top step was landed on `until`
}

} // namespace shizuku
