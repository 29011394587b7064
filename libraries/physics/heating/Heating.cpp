// A prescribed specific heating rate: du/dt += Γ_heat (energy per unit mass per unit time) on
// every particle. The energy injected, ∫ Σ m Γ dt, is kept
// (heating/EnergyLedger.hpp) and reported as potentialEnergy() = -injected, so the run's energy
// totals stay conserved. In Y-DISPH the heat reaches Y through U and the EOS reconciliation.
#include "core/FieldNames.hpp"
#include "physics/Effect.hpp"
#include "parallel/Collective.hpp"
#include "physics/heating/EnergyLedger.hpp"

#include <fmt/format.h>

#include <vector>

namespace shizuku {

namespace {

class Heating final : public Effect {
public:
    explicit Heating(double rate) : rate_(rate) {}
    std::string type() const override { return "heating"; }
    std::string describe() const override {
        return fmt::format("heating (du/dt += {:g})", rate_);
    }
    void addRates(StepContext& ctx) override {
        Particles& p = ctx.particles;
        const std::size_t n = p.size();
        double* dudt = p.scalar(field::energyRate);
        const double* m = p.scalar(field::mass);
        std::vector<double>& power = power_; // each particle's term (the member's storage: no allocation per evaluation)
        power.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            dudt[i] += rate_;
            power[i] = m[i] * rate_;
        }
        // Exact over every process of a distributed run (core/ExactSum.hpp): the serial run's
        // ledger bit for bit, whatever the order of the terms.
        ledger_.record(ctx.time, parallel::Collective(ctx.distribution).sum(power));
    }
    double potentialEnergy(const Particles&) const override { return -ledger_.injected(); }
    double injected() const { return ledger_.injected(); }

private:
    double rate_;
    EnergyLedger ledger_;
    std::vector<double> power_; // scratch of addRates: the particles' power terms, summed exactly
};

SHIZUKU_REGISTER(effectRegistry(),
    {"heating", "constant specific heating rate du/dt += rate; the injected energy enters the budget as -potential",
     {ParamSpec::requiredReal("rate", "specific heating rate Gamma_heat", "J/(kg s)")},
     [](const Params& p, int) -> std::unique_ptr<Effect> {
         return std::make_unique<Heating>(p.real("rate"));
     }});

} // namespace
} // namespace shizuku
