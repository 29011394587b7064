// The `powerLawSphere` shape: a sphere of equal-mass particles whose density falls as a power of
// the radius, rho = (3 - a) M / (4 pi R^(3-a)) r^(-a), 0 <= a < 3 (README.md in this folder):
//
//   - name: cloud
//     shape:
//       type: powerLawSphere
//       centre: [0, 0, 0]
//       radius: 1
//       mass: 1
//       exponent: 1              # rho ~ 1/r: the Evrard (1988) collapse
//       particles: 5000          # about; the cubic lattice decides the exact number
//       material: gas
//       InternalEnergy: 0.05
//       jitter: 0.2              # optional: each lattice point moved at random by up to
//                                # 0.1 spacing per coordinate before the stretch
//
// The particles are a cubic lattice filling the sphere (uniform density), each moved radially
// from r to R (r/R)^(3/(3-a)): the mass inside r' is then M (r'/R)^(3-a), the mass of the power
// law, and the particles keep equal masses. A lattice's rows through the centre stay rows under
// the radial stretch; `jitter` breaks them (README.md, "Jitter"). `placement: shells` instead puts
// the particles on concentric shells one local spacing thick, as equilibriumBody does (README.md,
// "Shells"): no rows and the same spacing along the radius as across it; with it, `envelopeMass`
// and `envelopeRefinement` put the outer mass into lighter particles (README.md, "Lighter
// envelope").
#include "core/Error.hpp"
#include "eos/Materials.hpp"
#include "init/BallShape.hpp"
#include "init/equilibriumBody/ShellPlacement.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace shizuku {

namespace {

const double unset = std::numeric_limits<double>::quiet_NaN();
constexpr double pi = 3.14159265358979323846;

class PowerLawSphere final : public BallShape {
public:
    explicit PowerLawSphere(const Params& p)
        : BallShape({p.reals("centre")[0], p.reals("centre")[1], p.reals("centre")[2]}, p.real("radius")), p_(p),
          exponent_(p.real("exponent")) {}
    std::string describe() const override { return "powerLawSphere"; }

    std::optional<std::vector<PlacedParticle>> placeParticles(const Materials& materials) const override {
        const int material = materials.index(p_.word("material"), p_.dict(), "material");
        const EquationOfState& eos = materials.eos(material);
        const double u = internalEnergy(eos);
        if (p_.word("placement") == "shells") return onShells(material, eos, u);
        const double R = radius_, M = p_.real("mass"), a = exponent_;
        // The uniform lattice: spacing for the requested count, points at cell centres (none at
        // the centre, where the stretched density is singular for a > 0), symmetric about it.
        const double N = static_cast<double>(p_.integer("particles"));
        const double spacing = std::cbrt(4.0 * pi / 3.0 * R * R * R / N);
        const long half = static_cast<long>(std::ceil(R / spacing));
        std::vector<std::array<double, 3>> offsets;
        for (long i = -half; i < half; ++i) {
            for (long j = -half; j < half; ++j) {
                for (long k = -half; k < half; ++k) {
                    const std::array<double, 3> d{(i + 0.5) * spacing, (j + 0.5) * spacing, (k + 0.5) * spacing};
                    if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < R * R) offsets.push_back(d);
                }
            }
        }
        jitter(offsets, spacing, R);
        if (offsets.empty()) throw p_.error("particles", "the lattice holds no point inside the sphere");
        const double m = M / static_cast<double>(offsets.size());
        const double power = 3.0 / (3.0 - a);
        const double rhoScale = densityScale();
        std::vector<PlacedParticle> out;
        out.reserve(offsets.size());
        for (const auto& d : offsets) {
            const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            const double stretched = R * std::pow(r / R, power); // r > 0: no point at the centre
            const double rho = rhoScale * std::pow(stretched, -a);
            std::array<double, 3> x{};
            for (int k = 0; k < 3; ++k) x[k] = centre_[k] + d[k] * (stretched / r);
            out.push_back({x, m, rho, eos.pressure(rho, u), u, material});
        }
        spdlog::info("powerLawSphere: R = {:.6g}, M = {:.6g}, rho = {:.6g} r^-{:g}; {} particles of mass {:.6g} (a cubic "
                     "lattice of spacing {:.4g}{}, stretched radially, r -> R (r/R)^{:.4g})",
                     R, M, rhoScale, a, out.size(), m, spacing,
                     p_.real("jitter") > 0 ? fmt::format(" jittered by {:g} of it", p_.real("jitter")) : "", power);
        return out;
    }

private:
    // rho = densityScale() r^-a: the power law's coefficient (3 - a) M / (4 pi R^(3-a)).
    double densityScale() const {
        return (3.0 - exponent_) * p_.real("mass") / (4.0 * pi * std::pow(radius_, 3.0 - exponent_));
    }

    // The power law as a one-layer radial profile for the shell placement of equilibriumBody:
    // m(r) = M (r/R)^(3-a) and rho(r) tabulated on radii spaced evenly in log r from 1e-9 R (the
    // interpolation's cubic Hermite m(r) with the exact slopes 4 pi r^2 rho, linear rho), and r = 0.
    hydrostatic::Profile powerLawProfile() const {
        const double R = radius_, M = p_.real("mass"), a = exponent_;
        const double rhoScale = densityScale();
        hydrostatic::Profile profile;
        profile.radius = R;
        profile.mass = M;
        hydrostatic::LayerTable t;
        const int points = 20000;
        for (int k = 0; k <= points; ++k) {
            const double r = k == 0 ? 0.0 : R * std::pow(1e-9, 1.0 - static_cast<double>(k) / points);
            t.r.push_back(r);
            t.m.push_back(M * std::pow(r / R, 3.0 - a));
            t.P.push_back(0.0);
            t.rho.push_back(rhoScale * std::pow(k == 0 ? R * 1e-9 : r, -a));
        }
        t.r.back() = R;
        t.m.back() = M;
        profile.layers.push_back(std::move(t));
        profile.centralDensity = profile.layers[0].rho.front();
        return profile;
    }

    // `placement: shells`: particles on concentric shells one local spacing thick
    // (libraries/init/equilibriumBody/ShellPlacement.hpp), of equal mass or with a lighter
    // envelope, a particle at the centre whose density is the mean density of the sphere holding
    // its mass.
    std::vector<PlacedParticle> onShells(int material, const EquationOfState& eos, double u) const {
        const double R = radius_, M = p_.real("mass"), a = exponent_;
        const double rhoScale = densityScale();
        const hydrostatic::Profile profile = powerLawProfile();
        const double m = M / static_cast<double>(p_.integer("particles"));
        const double F = p_.real("envelopeMass"), lighter = p_.real("envelopeRefinement");
        // The lighter envelope: the target mass falls geometrically from m at the enclosed mass
        // (1 - 2F) M to m / lighter at (1 - F) M, so that neighbouring shells' masses differ little.
        const auto massAt = [=](double enclosed) {
            const double x = std::clamp((enclosed / M - (1.0 - 2.0 * F)) / F, 0.0, 1.0);
            return m * std::pow(lighter, -x);
        };
        const hydrostatic::ShellPlan plan = F > 0 ? hydrostatic::placeOnGradedShells(profile, massAt)
                                                  : hydrostatic::placeOnShells(profile, m);
        std::vector<PlacedParticle> out;
        out.reserve(plan.particles.size());
        for (const auto& q : plan.particles) {
            const double rho = q.r > 0 ? rhoScale * std::pow(q.r, -a)
                                       : q.mass / (4.0 * pi / 3.0 * std::pow(profile.radiusOfMass(q.mass), 3));
            std::array<double, 3> x{};
            for (int k = 0; k < 3; ++k) x[k] = centre_[k] + q.x[k];
            out.push_back({x, q.mass, rho, eos.pressure(rho, u), u, material});
        }
        spdlog::info("powerLawSphere: R = {:.6g}, M = {:.6g}, rho = {:.6g} r^-{:g}; {} particles of mass {:.6g} on {} "
                     "shells{}", R, M, rhoScale, a, out.size(), plan.particles.front().mass, plan.shells,
                     F > 0 ? fmt::format(", the outer {:g} of the mass in particles up to {:g} times lighter (the "
                                         "outermost shell's: {:.6g}, {:.3g} times lighter)", F, lighter,
                                         plan.particles.back().mass, m / plan.particles.back().mass)
                           : "");
        return out;
    }

    // Moves each lattice point by (jitter · spacing) · (ξ − ½) per coordinate, ξ uniform in [0, 1)
    // from a 64-bit Mersenne twister seeded with `seed` (its 53 high bits: the same points on every
    // platform, which std::uniform_real_distribution does not promise). A point moved out of the
    // sphere is moved back along its radius to just inside it (the count stays the lattice's).
    void jitter(std::vector<std::array<double, 3>>& points, double spacing, double R) const {
        const double amplitude = p_.real("jitter") * spacing;
        if (amplitude == 0) return;
        std::mt19937_64 random(static_cast<std::uint64_t>(p_.integer("seed")));
        const double unit = 1.0 / 9007199254740992.0; // 2^-53
        for (auto& d : points) {
            for (double& c : d) c += amplitude * (static_cast<double>(random() >> 11) * unit - 0.5);
            const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
            if (r >= R) {
                for (double& c : d) c *= (1 - 1e-12) * R / r;
            }
        }
    }

    // u from InternalEnergy, for an EOS that depends on it; none for one that does not.
    double internalEnergy(const EquationOfState& eos) const {
        const bool hasU = p_.given("InternalEnergy");
        if (!eos.dependsOnEnergy()) {
            if (hasU) {
                throw p_.error("InternalEnergy", fmt::format("material '{}' ({}) does not depend on u: remove it",
                                                             p_.word("material"), eos.describe()));
            }
            return 0.0;
        }
        if (!hasU) {
            throw p_.error("material", fmt::format("material '{}' ({}) depends on u: give InternalEnergy",
                                                   p_.word("material"), eos.describe()));
        }
        const double u = p_.real("InternalEnergy");
        if (!(u >= eos.uMin())) {
            throw p_.error("InternalEnergy", fmt::format("{:g} is below the lowest u {:g} that material '{}' accepts", u,
                                                         eos.uMin(), p_.word("material")));
        }
        return u;
    }

    Params p_;
    double exponent_;
};

SHIZUKU_REGISTER(shapeRegistry(),
    {"powerLawSphere",
     "sphere with density ~ r^-exponent (Evrard's collapse: exponent 1), equal-mass particles on a radially stretched "
     "cubic lattice (3D)",
     {ParamSpec::requiredReals("centre", "centre of the sphere"),
      ParamSpec::requiredReal("radius", "radius R", "m").above(0),
      ParamSpec::requiredReal("mass", "total mass M", "kg").above(0),
      ParamSpec::real("exponent", 1, "a in rho ~ r^-a: 0 (uniform) <= a < 3 (a finite mass)").atLeast(0).below(3),
      ParamSpec::integer("particles", 0, "the number of particles, approximately (the cubic lattice inside the "
                                         "sphere decides it)")
          .atLeast(1)
          .require(),
      ParamSpec::requiredWord("material", "a material of constant/materials"),
      ParamSpec::word("placement", "lattice", "lattice (a cubic lattice stretched radially) or shells (concentric "
                                              "shells one local spacing thick, as equilibriumBody places them)",
                      {"lattice", "shells"}),
      ParamSpec::real("envelopeMass", 0, "with placement shells: the outer fraction F of the mass in lighter "
                                         "particles (envelopeRefinement times lighter; their mass falls from M / "
                                         "particles at the enclosed mass (1 - 2F) M to that at (1 - F) M); 0: none")
          .atLeast(0).below(0.5),
      ParamSpec::real("envelopeRefinement", 1, "how many times lighter the envelope's particles are (envelopeMass)")
          .atLeast(1),
      ParamSpec::real("jitter", 0, "each lattice point moved at random by up to jitter/2 of the spacing per coordinate "
                                   "before the stretch (0: the lattice itself), which breaks its rows through the centre")
          .atLeast(0).below(1),
      ParamSpec::integer("seed", 1, "the seed of jitter's random numbers").atLeast(0),
      ParamSpec::real("InternalEnergy", unset, "the specific internal energy, uniform; for an EOS that depends on u",
                      "J/kg")},
     [](const Params& p, int dim) -> std::unique_ptr<Shape> {
         if (dim != 3) {
             throw p.error("type", fmt::format("powerLawSphere is a 3D body; this case has dimension {} "
                                               "(system/sphSchemes): use dimension 3", dim));
         }
         if (p.reals("centre").size() != 3) throw p.error("centre", "expected 3 coordinates");
         if (p.word("placement") == "shells" && p.given("jitter")) {
             throw p.error("jitter", "jitter moves the points of the lattice, and placement is shells (no lattice, no "
                                     "rows to break): remove jitter, or use placement: lattice");
         }
         if (p.given("envelopeMass") != p.given("envelopeRefinement")) {
             const char* given = p.given("envelopeMass") ? "envelopeMass" : "envelopeRefinement";
             throw p.error(given, "envelopeMass and envelopeRefinement go together (the outer fraction of the mass, "
                                  "and how many times lighter its particles are): give both, or neither");
         }
         if (p.given("envelopeMass") && p.word("placement") != "shells") {
             throw p.error("envelopeMass", "a lighter envelope needs placement: shells (the lattice's particles "
                                           "are all of one mass)");
         }
         if (p.given("envelopeMass") && !(p.real("envelopeMass") > 0 && p.real("envelopeRefinement") > 1)) {
             throw p.error("envelopeMass", fmt::format("envelopeMass {:g} with envelopeRefinement {:g} changes no "
                                                       "particle: give envelopeMass > 0 and envelopeRefinement > 1, or "
                                                       "remove both", p.real("envelopeMass"),
                                                       p.real("envelopeRefinement")));
         }
         if (p.given("seed") && p.real("jitter") == 0) {
             throw p.error("seed", "seed sets jitter's random numbers, and jitter is 0: give jitter > 0 as well, or "
                                   "remove seed");
         }
         return std::make_unique<PowerLawSphere>(p);
     }});

} // namespace
} // namespace shizuku
