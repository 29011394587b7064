// Optically thin cooling with a power-law cooling function (energy per unit volume per time)
//
//     Λ(ρ, u) = rate ρ^a u^b,        du/dt -= (Λ/ρ) (1 - uFloor/u)   for u > uFloor, 0 below.
//
// The factor (1 - uFloor/u) makes the cooling act on the excess e = u - uFloor only: it vanishes
// at the floor, so u relaxes onto uFloor instead of crossing it, and the cooling time
// t_c = e / |du/dt| = ρ u / Λ stays finite there (no time-step collapse). Two guards:
//   - maxTimestep(): Δt ≤ timestepFactor · min_i ρ_i u_i / Λ_i over cooling particles;
//   - a clamp in addRates(): |du/dt|_cool ≤ e_i / Δt_last (Δt_last = the time since the previous
//     evaluation), so with leapfrog one step can remove at most half of e_i: u never drops
//     below the floor through cooling (the hydrodynamics may still expand a parcel below it).
// The energy removed, ∫ Σ m |du/dt|_cool dt, is kept (heating/EnergyLedger.hpp) and reported
// as potentialEnergy() = +removed, so the run's energy totals stay conserved.
#include "core/FieldNames.hpp"
#include "parallel/Collective.hpp"
#include "physics/Effect.hpp"
#include "physics/heating/EnergyLedger.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace shizuku {

namespace {

class Cooling final : public Effect {
public:
    Cooling(double rate, double a, double b, double uFloor, double factor)
        : rate_(rate), a_(a), b_(b), uFloor_(uFloor), factor_(factor) {}
    std::string type() const override { return "cooling"; }
    std::string describe() const override {
        return fmt::format("cooling (Lambda = {:g} rho^{:g} u^{:g}, uFloor = {:g}, dt <= {:g} t_cool)", rate_, a_, b_,
                           uFloor_, factor_);
    }
    // Λ/ρ at (ρ, u): the specific cooling rate before the floor factor.
    double specific(double rho, double u) const { return rate_ * std::pow(rho, a_ - 1.0) * std::pow(u, b_); }

    void addRates(StepContext& ctx) override {
        Particles& p = ctx.particles;
        const std::size_t n = p.size();
        double* dudt = p.scalar(field::energyRate);
        const double* m = p.scalar(field::mass);
        const double* u = p.scalar(field::internalEnergy);
        const double* rho = p.scalar(field::density);
        const double dtLast = ledger_.lastStep(ctx.time);
        std::vector<double>& power = power_; // each particle's term (x - y is x + (-y) exactly)
        power.assign(n, 0.0);
        for (std::size_t i = 0; i < n; ++i) {
            const double e = u[i] - uFloor_;
            if (!(e > 0) || !(rho[i] > 0)) continue;
            double r = specific(rho[i], u[i]) * e / u[i];
            if (dtLast > 0) r = std::min(r, e / dtLast);
            dudt[i] -= r;
            power[i] = -(m[i] * r);
        }
        // Exact over every process of a distributed run (core/ExactSum.hpp): the serial run's
        // ledger bit for bit, whatever the order of the terms.
        ledger_.record(ctx.time, parallel::Collective(ctx.distribution).sum(power));
    }
    double maxTimestep(const StepContext& ctx) const override {
        const Particles& p = ctx.particles;
        const double* u = p.scalar(field::internalEnergy);
        const double* rho = p.scalar(field::density);
        double tc = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (!(u[i] > uFloor_) || !(rho[i] > 0)) continue;
            const double s = specific(rho[i], u[i]);
            if (s > 0) tc = std::min(tc, u[i] / s);
        }
        return factor_ * tc;
    }
    double potentialEnergy(const Particles&) const override { return -ledger_.injected(); }

private:
    double rate_, a_, b_, uFloor_, factor_;
    EnergyLedger ledger_;
    std::vector<double> power_; // scratch of addRates: the particles' power terms, summed exactly
};

SHIZUKU_REGISTER(effectRegistry(),
    {"cooling",
     "power-law cooling Lambda = rate rho^a u^b acting on u - uFloor; du/dt -= (Lambda/rho)(1 - uFloor/u); the removed "
     "energy enters the budget as +potential",
     {ParamSpec::requiredReal("rate", "coefficient of Lambda = rate rho^a u^b (energy per volume per time)").atLeast(0),
      ParamSpec::real("a", 2.0, "density exponent of Lambda (2: two-body collisional cooling)"),
      ParamSpec::real("b", 0.5, "specific-energy exponent of Lambda (0.5: free-free ~ sqrt(T))"),
      ParamSpec::real("uFloor", 0.0, "energy floor: no cooling at or below it", "J/kg").atLeast(0),
      ParamSpec::real("timestepFactor", 0.25, "time step limit as a fraction of the cooling time rho u / Lambda")
          .above(0)
          .atMost(1)},
     [](const Params& p, int) -> std::unique_ptr<Effect> {
         return std::make_unique<Cooling>(p.real("rate"), p.real("a"), p.real("b"), p.real("uFloor"),
                                          p.real("timestepFactor"));
     }});

} // namespace
} // namespace shizuku
