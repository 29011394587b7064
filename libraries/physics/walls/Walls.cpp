#include "physics/walls/Walls.hpp"

#include "core/FieldNames.hpp"
#include "sph/PairLoop.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace shizuku {

Walls::Walls(const WallSettings& s, Dictionary where) : settings_(s), where_(std::move(where)) {}

std::string Walls::describe() const {
    if (!settings_.adami) {
        return fmt::format("walls (material '{}', dynamic boundary: state from the formulation, held in place)",
                           settings_.material);
    }
    return fmt::format("walls (material '{}', Adami et al. 2012 pressure, g = [{:g}, {:g}, {:g}], P_w >= {:g})",
                       settings_.material, settings_.g[0], settings_.g[1], settings_.g[2], settings_.minPressure);
}

void Walls::declareFields(Particles& p) const {
    if (!settings_.adami) return;
    // The formulation's contract says whether its force reads the P and ρ this effect sets: DISPH
    // and Y-DISPH take theirs from kernel sums of U or Y, fixed before this effect runs.
    if (!override_) {
        throw where_.error("type", "Adami walls need a formulation whose force reads each particle's P and rho "
                                   "(or V): standardSPH or volume; DISPH and Y-DISPH derive P from sums of U or Y "
                                   "(use boundary: dynamic with them)");
    }
}

void Walls::checkMaterials(const Materials& materials) const {
    materials.index(settings_.material, where_, "material");
    if (materials.names().size() < 2) {
        throw where_.error("material", "the wall material is the only one: no fluid to hold");
    }
}

void Walls::resolve(const StepContext& ctx) {
    if (material_ >= 0) return;
    checkMaterials(ctx.materials);
    material_ = ctx.materials.index(settings_.material, where_, "material");
    if (!settings_.adami) return; // nothing overwritten: no ghost field to refresh
    ghostFields_ = {field::density, field::pressure, field::soundSpeed};
    // The formulation's own fields that follow from them (grad-h factor, volume).
    ghostFields_.insert(ghostFields_.end(), override_->fields.begin(), override_->fields.end());
}

void Walls::prepare(StepContext& ctx) {
    resolve(ctx);
    Particles& p = ctx.particles;
    const auto& mat = p.materials();
    // Particles are re-sorted every step: find this step's wall particles.
    walls_.clear();
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (mat[i] == material_) walls_.push_back(i);
    }
    if (!settings_.adami) return;
    const std::vector<double>& invH = ctx.invH();
    const double* u = p.scalar(field::internalEnergy);
    double* rho = p.scalar(field::density);
    double* P = p.scalar(field::pressure);
    double* c = p.scalar(field::soundSpeed);
    const EquationOfState& eos = ctx.materials.eos(material_);
    const int wall = material_;
    const std::array<double, 3> g = settings_.g;
    const double floor = settings_.minPressure;
    // A loop over the wall particles only (not forEachPair, which visits every particle and
    // evaluates kernel gradients): here only W at h_w is needed, and walls are a minority.
    withKernel(ctx.kernel, p.dim(), [&]<class K, int D>() {
        const double* x[3];
        for (int k = 0; k < D; ++k) x[k] = p.component(field::position, k);
        const std::size_t nw = walls_.size();
#pragma omp parallel
        {
            RowReader rows(ctx.pairs);
#pragma omp for schedule(guided, 64)
            for (std::size_t w = 0; w < nw; ++w) {
                const std::size_t i = walls_[w];
                double sumW = 0, sumP = 0, sumHydro = 0;
                for (const std::size_t j : rows(i)) {
                    if (mat[j] == wall) continue;
                    double r2 = 0, gr = 0;
                    for (int k = 0; k < D; ++k) {
                        const double d = x[k][i] - x[k][j]; // x_w - x_f
                        r2 += d * d;
                        gr += g[k] * d;
                    }
                    const double W = kernelW<K, D>(std::sqrt(r2), invH[i]);
                    sumW += W;
                    sumP += P[j] * W;
                    sumHydro += rho[j] * gr * W;
                }
                // No fluid within reach: the wall is at rest at its reference state.
                const double Pw = std::max(sumW > 0 ? (sumP + sumHydro) / sumW : 0.0, floor);
                P[i] = Pw;
                rho[i] = eos.densityFromPressure(Pw, u[i]);
                c[i] = eos.soundSpeed(rho[i], u[i]);
            }
        }
    });
    // The formulation's own fields that follow from ρ and P (its contract): e.g. grad-h factor 1,
    // Adami's wall having no h-dependence of its own; V = m / ρ.
    override_->complete(p, walls_);
}

void Walls::constrainRates(StepContext& ctx) {
    Particles& p = ctx.particles;
    const int D = p.dim();
    double* du = p.scalar(field::energyRate);
    // Rates of the variables the override replaces (the contract's heldRates, e.g. VolumeRate): an
    // Adami wall's volume follows its pressure instead; a dynamic boundary particle's evolves like
    // the fluid's.
    std::vector<double*> rates;
    if (settings_.adami) {
        for (const std::string& r : override_->heldRates) rates.push_back(p.scalar(r));
    }
    for (std::size_t i : walls_) {
        for (int k = 0; k < D; ++k) {
            p.component(field::acceleration, k)[i] = 0;
            p.component(field::velocity, k)[i] = 0;
        }
        du[i] = 0;
        for (double* r : rates) r[i] = 0;
    }
}

namespace {

SHIZUKU_REGISTER(effectRegistry(),
    {"walls",
     "fixed wall particles of one material with the pressure of Adami, Hu & Adams (2012); they never move",
     {ParamSpec::requiredWord("material", "the material of the wall particles (constant/materials)"),
      ParamSpec::reals("g", {}, "body acceleration of the fluid for the hydrostatic term: the g of uniformGravity "
                               "(default: none)", "m/s^2"),
      ParamSpec::real("minPressure", 0, "lower bound on the wall pressure (0: no suction at a free surface)", "Pa"),
      ParamSpec::word("boundary", "adami",
                      "adami: pressure extrapolated from the fluid (standardSPH, volume); dynamic: the formulation's "
                      "own state, only held in place (any formulation)",
                      {"adami", "dynamic"})},
     [](const Params& p, int dim) -> std::unique_ptr<Effect> {
         WallSettings s;
         s.material = p.word("material");
         auto g = p.reals("g");
         if (!g.empty() && g.size() != static_cast<std::size_t>(dim)) {
             throw p.error("g", fmt::format("expected {} components (the case is {}D), got {}", dim, dim, g.size()));
         }
         for (std::size_t k = 0; k < g.size(); ++k) s.g[k] = g[k];
         s.minPressure = p.real("minPressure");
         s.adami = p.word("boundary") == "adami";
         return std::make_unique<Walls>(s, p.dict());
     }});

} // namespace
} // namespace shizuku
