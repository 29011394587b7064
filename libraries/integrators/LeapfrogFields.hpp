#pragma once
// The scratch fields of the kick-drift-kick leapfrog, shared by the global-step integrator
// (Leapfrog.cpp) and its individual time steps (IndividualLeapfrog, BlockTimeSteps.cpp): the half-step values
// v_{n+1/2}, u_{n+1/2} and those of every evolved field.
#include "core/FieldNames.hpp"
#include "core/Particles.hpp"
#include "sph/StepContext.hpp"

#include <string>
#include <vector>

namespace shizuku::leapfrog {

inline constexpr const char* halfVelocity = "LeapfrogHalfVelocity";

inline std::string halfName(const std::string& value) { return "LeapfrogHalf" + value; }

inline constexpr const char* description = "kick-drift-kick leapfrog (2nd order, 1 evaluation/step)";

// Internal energy first, then the formulation's evolved fields.
inline std::vector<EvolvedField> scalars(const std::vector<EvolvedField>& evolved) {
    std::vector<EvolvedField> all{{field::internalEnergy, field::energyRate}};
    all.insert(all.end(), evolved.begin(), evolved.end());
    return all;
}

// The arrays the kicks read and write, resolved once when the fields are declared: the velocity,
// its half-step value and the acceleration; then for u and each evolved field its value, half-step
// value and rate.
struct KickFields {
    VectorHandle velocity, halfVelocity, acceleration;
    struct Scalar {
        ScalarHandle value, half, rate;
    };
    std::vector<Scalar> scalars;
};

// Declares the half-step fields (v_{1/2}, u_{1/2} and one per evolved field) and resolves the
// arrays of the kicks (the formulation has declared the others).
inline KickFields declareHalfFields(Particles& p, const std::vector<EvolvedField>& evolved) {
    p.addVector(halfVelocity);
    p.addScalar(halfName(field::internalEnergy));
    for (const auto& e : evolved) p.addScalar(halfName(e.value));
    KickFields f{p.vectorHandle(field::velocity), p.vectorHandle(halfVelocity), p.vectorHandle(field::acceleration), {}};
    for (const auto& e : scalars(evolved)) {
        f.scalars.push_back({p.scalarHandle(e.value), p.scalarHandle(halfName(e.value)), p.scalarHandle(e.rate)});
    }
    return f;
}

// The arrays of a leapfrog kick, target = source + w rate: the velocity components (first, in
// order) and every scalar of `f` (u, the evolved fields). Opening: the half-step values from
// the current ones; otherwise the current values from the half-step ones.
struct Kick {
    double* target;
    double* source;
    const double* rate;
};

inline std::vector<Kick> kicks(Particles& p, const KickFields& f, bool opening) {
    std::vector<Kick> out;
    for (int k = 0; k < p.dim(); ++k) {
        double* v = p.component(f.velocity, k);
        double* vh = p.component(f.halfVelocity, k);
        out.push_back({opening ? vh : v, opening ? v : vh, p.component(f.acceleration, k)});
    }
    for (const auto& s : f.scalars) {
        double* y = p.scalar(s.value);
        double* yh = p.scalar(s.half);
        out.push_back({opening ? yh : y, opening ? y : yh, p.scalar(s.rate)});
    }
    return out;
}

} // namespace shizuku::leapfrog
