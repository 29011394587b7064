// The integrators through their one entry point, advance(evaluator, clock, until), driven by an
// evaluator written here (no simulation, no neighbour search): independent harmonic oscillators,
// a_i = -ω_i² x_i, whose exact solution is known. What is tested is the contract every integrator
// shares: rates asked for at the state's own time, the clock advanced by the integrator alone,
// `until` landed on exactly, the formal order, and individual time steps asking for the active
// particles only.
#include "core/Dictionary.hpp"
#include "core/FieldNames.hpp"
#include "integrators/IndividualLeapfrog.hpp"
#include "integrators/Integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace shizuku {
namespace {

class Oscillators final : public Evaluator {
public:
    explicit Oscillators(std::vector<double> omega) : omega_(std::move(omega)), p_(1) {
        for (const char* v : {field::position, field::velocity, field::acceleration}) p_.addVector(v);
        for (const char* s : {field::internalEnergy, field::energyRate, field::smoothingLength, field::signalVelocity})
            p_.addScalar(s);
    }
    // x = 1, v = 0 for each; h and the signal velocity make the CFL step h/c = 1/ω.
    void place(Integrator& integrator) {
        integrator.declareFields(p_, evolved_);
        p_.resize(omega_.size());
        for (std::size_t i = 0; i < omega_.size(); ++i) {
            p_.component(field::position, 0)[i] = 1;
            p_.scalar(field::internalEnergy)[i] = 1;
            p_.scalar(field::smoothingLength)[i] = 1;
            p_.scalar(field::signalVelocity)[i] = omega_[i];
            p_.ids()[i] = static_cast<std::int64_t>(i);
        }
    }
    void evaluate(double time, EvaluationSet set) override {
        times.push_back(time);
        sets.push_back(set);
        const double* x = p_.component(field::position, 0);
        double* a = p_.component(field::acceleration, 0);
        const double* active = p_.has(field::timeStepActive) ? p_.scalar(field::timeStepActive) : nullptr;
        std::size_t count = 0;
        for (std::size_t i = 0; i < p_.size(); ++i) {
            if (set == EvaluationSet::active && active[i] == 0) continue;
            a[i] = -omega_[i] * omega_[i] * x[i];
            ++count;
        }
        evaluated.push_back(count);
    }
    double effectLimit() override { return std::numeric_limits<double>::infinity(); }
    void checkStep(double dt) override { ASSERT_TRUE(std::isfinite(dt) && dt > 0); }
    Particles& particles() override { return p_; }
    const NeighbourList& pairs() const override { return pairs_; }
    double supportRatio() const override { return 2; }
    const std::vector<EvolvedField>& evolved() const override { return evolved_; }

    double x(std::size_t i) const { return p_.component(field::position, 0)[i]; }
    double v(std::size_t i) const { return p_.component(field::velocity, 0)[i]; }
    double energy(std::size_t i) const { return 0.5 * (v(i) * v(i) + omega_[i] * omega_[i] * x(i) * x(i)); }

    std::vector<double> times;
    std::vector<EvaluationSet> sets;
    std::vector<std::size_t> evaluated;

private:
    std::vector<double> omega_;
    Particles p_;
    NeighbourList pairs_;
    std::vector<EvolvedField> evolved_;
};

std::unique_ptr<Integrator> make(const std::string& yaml) {
    return integratorRegistry().create(Dictionary::fromString(yaml, "integrator"));
}

// Runs to t = end from the start of the run; returns the largest error of x against cos(ω t).
struct Result {
    double error = 0;
    double energyDrift = 0;
    std::size_t steps = 0;
};
Result runTo(const std::string& yaml, std::vector<double> omega, double end) {
    auto integrator = make(yaml);
    Oscillators ev(omega);
    ev.place(*integrator);
    Clock clock;
    ev.evaluate(clock.time, EvaluationSet::all);
    integrator->start(ev);
    Result r;
    while (clock.time < end) {
        const double before = clock.time;
        const StepTaken s = integrator->advance(ev, clock, end);
        EXPECT_GT(clock.time, before);
        EXPECT_LE(clock.time, end);
        EXPECT_LE(s.taken, s.chosen);
        ++r.steps;
        ++clock.steps;
    }
    EXPECT_EQ(clock.time, end); // landed exactly
    for (std::size_t i = 0; i < omega.size(); ++i) {
        r.error = std::max(r.error, std::abs(ev.x(i) - std::cos(omega[i] * end)));
        r.energyDrift = std::max(r.energyDrift, std::abs(ev.energy(i) / (0.5 * omega[i] * omega[i]) - 1));
    }
    return r;
}

TEST(IntegratorAdvance, RatesAreAskedForAtTheNewStatesOwnTimeAndOnlyTheIntegratorMovesTheClock) {
    for (const auto& [yaml, perStep] : std::vector<std::pair<std::string, std::size_t>>{
             {"{type: leapfrog, cfl: 0.1}", 1}, {"{type: rk2, cfl: 0.1}", 2}}) {
        auto integrator = make(yaml);
        EXPECT_EQ(integrator->evaluationsPerStep(), static_cast<int>(perStep));
        Oscillators ev({1.0});
        ev.place(*integrator);
        Clock clock;
        ev.evaluate(0, EvaluationSet::all);
        ev.times.clear();
        const StepTaken s = integrator->advance(ev, clock, 10.0);
        EXPECT_DOUBLE_EQ(s.taken, 0.1); // cfl h / c
        ASSERT_EQ(ev.times.size(), perStep) << yaml;
        for (double t : ev.times) EXPECT_EQ(t, clock.time) << yaml; // the new state's time, no shift
        EXPECT_EQ(clock.steps, 0u) << "the run counts steps, not the integrator";
    }
}

TEST(IntegratorAdvance, AStepThatWouldOvershootUntilLandsOnIt) {
    auto integrator = make("{type: leapfrog, cfl: 0.3, accelerationFactor: 1}");
    Oscillators ev({1.0});
    ev.place(*integrator);
    Clock clock{0.95, 0};
    ev.evaluate(clock.time, EvaluationSet::all);
    const StepTaken s = integrator->advance(ev, clock, 1.0);
    EXPECT_DOUBLE_EQ(s.chosen, 0.3);
    EXPECT_EQ(clock.time, 1.0);
    EXPECT_DOUBLE_EQ(s.taken, 1.0 - 0.95);
}

// Both are second order: halving the step divides the error by about four.
TEST(IntegratorAdvance, LeapfrogAndRk2ConvergeAtSecondOrder) {
    for (const std::string type : {"leapfrog", "rk2"}) {
        const Result coarse = runTo("{type: " + type + ", cfl: 0.04}", {1.0}, 10.0);
        const Result fine = runTo("{type: " + type + ", cfl: 0.02}", {1.0}, 10.0);
        const double order = std::log2(coarse.error / fine.error);
        EXPECT_NEAR(order, 2.0, 0.15) << type << ": errors " << coarse.error << ", " << fine.error;
    }
}

// The leapfrog is symplectic: over 100 periods its energy error stays bounded at O(dt²) (here
// below 3e-3 at ω dt = 0.1), while Heun's grows with time.
TEST(IntegratorAdvance, LeapfrogEnergyStaysBoundedOverAHundredPeriods) {
    const double end = 200 * M_PI;
    const Result leapfrog = runTo("{type: leapfrog, cfl: 0.1}", {1.0}, end);
    const Result rk2 = runTo("{type: rk2, cfl: 0.1}", {1.0}, end);
    EXPECT_LT(leapfrog.energyDrift, 3e-3);
    EXPECT_GT(rk2.energyDrift, 10 * leapfrog.energyDrift);
}

// Individual time steps: oscillators 16 times apart in frequency take steps 16 times apart, so
// most sub-steps evaluate the fast one only; each stays as accurate as with global steps of its
// own length.
TEST(IntegratorAdvance, IndividualTimeStepsEvaluateTheActiveParticlesOnly) {
    const std::string yaml = "{type: leapfrog, cfl: 0.05, individualTimeSteps: {maxLevels: 6, limiter: false}}";
    auto integrator = make(yaml);
    EXPECT_TRUE(integrator->evaluatesSubsets());
    EXPECT_NE(dynamic_cast<IndividualLeapfrog*>(integrator.get()), nullptr);
    Oscillators ev({16.0, 1.0});
    ev.place(*integrator);
    Clock clock;
    ev.evaluate(0, EvaluationSet::all);
    integrator->start(ev);
    ev.evaluated.clear();
    ev.sets.clear();
    const double end = 2 * M_PI;
    while (clock.time < end) integrator->advance(ev, clock, end);
    EXPECT_EQ(clock.time, end);
    std::size_t single = 0;
    for (std::size_t k = 0; k < ev.evaluated.size(); ++k) {
        if (ev.evaluated[k] == 1) {
            ++single;
            EXPECT_EQ(ev.sets[k], EvaluationSet::active);
        }
    }
    EXPECT_GE(single, ev.evaluated.size() * 14 / 16) << "the slow oscillator is evaluated about 1 in 16 sub-steps";
    const Result fastAlone = runTo("{type: leapfrog, cfl: 0.05}", {16.0}, end);
    const Result slowAlone = runTo("{type: leapfrog, cfl: 0.05}", {1.0}, end);
    EXPECT_NEAR(ev.x(0), std::cos(16.0 * end), 2 * fastAlone.error + 1e-12);
    EXPECT_NEAR(ev.x(1), std::cos(end), 2 * slowAlone.error + 1e-12);
}

} // namespace
} // namespace shizuku
