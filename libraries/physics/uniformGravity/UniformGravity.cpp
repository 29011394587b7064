// A uniform gravitational acceleration g (e.g. [0, -9.81] in 2D). Potential energy -m g·x.
#include "core/FieldNames.hpp"
#include "physics/Effect.hpp"

#include <fmt/format.h>

#include <array>

namespace shizuku {

namespace {

class UniformGravity final : public Effect {
public:
    explicit UniformGravity(std::array<double, 3> g) : g_(g) {}
    std::string type() const override { return "uniformGravity"; }
    std::string describe() const override {
        return fmt::format("uniformGravity (g = [{:g}, {:g}, {:g}])", g_[0], g_[1], g_[2]);
    }
    void addRates(StepContext& ctx) override {
        Particles& p = ctx.particles;
        const std::size_t n = ctx.activeCount(); // all real particles, or the active ones
        for (int k = 0; k < p.dim(); ++k) {
            if (g_[k] == 0) continue;
            double* a = p.component(field::acceleration, k);
            const double gk = g_[k];
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; ++i) a[ctx.activeIndex(i)] += gk;
        }
    }
    std::string individualTimeStepsLimitation() const override { return ""; }
    // The dynamics are fine (every particle feels g), but -m g.x jumps by m g L where a particle
    // wraps across a periodic direction along g: the energy budget then changes for no reason.
    std::string domainCaveat(const Domain& domain) const override {
        std::string along;
        for (int k = 0; k < domain.dim; ++k) {
            if (domain.periodic[k] && g_[k] != 0) along += fmt::format("{}{}", along.empty() ? "" : ", ", "xyz"[k]);
        }
        if (along.empty()) return "";
        return fmt::format("g has a component along the periodic direction(s) {}: the potential energy -m g.x is not "
                           "defined across the wrap (a particle leaving at one end re-enters at the other with its "
                           "potential changed by m g L), so the total energy's relative change in the final report "
                           "does not measure conservation",
                           along);
    }
    double potentialEnergy(const Particles& p) const override {
        const double* m = p.scalar(field::mass);
        double e = 0;
        for (int k = 0; k < p.dim(); ++k) {
            const double* x = p.component(field::position, k);
            for (std::size_t i = 0; i < p.size(); ++i) e -= m[i] * g_[k] * x[i];
        }
        return e;
    }

private:
    std::array<double, 3> g_;
};

SHIZUKU_REGISTER(effectRegistry(),
    {"uniformGravity", "uniform gravitational acceleration g; adds the potential energy -m g.x to the budget",
     {ParamSpec::requiredReals("g", "acceleration vector, one component per dimension", "m/s^2")},
     [](const Params& p, int dim) -> std::unique_ptr<Effect> {
         auto v = p.reals("g");
         if (v.size() != static_cast<std::size_t>(dim)) {
             throw p.error("g", fmt::format("expected {} components (the case is {}D), got {}", dim, dim, v.size()));
         }
         std::array<double, 3> g{0, 0, 0};
         for (std::size_t k = 0; k < v.size(); ++k) g[k] = v[k];
         return std::make_unique<UniformGravity>(g);
     }});

} // namespace
} // namespace shizuku
