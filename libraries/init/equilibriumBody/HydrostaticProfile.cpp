#include "init/equilibriumBody/HydrostaticProfile.hpp"

#include "core/Error.hpp"
#include "eos/RootFinder.hpp"

#include <boost/numeric/odeint.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace shizuku::hydrostatic {

namespace {

namespace odeint = boost::numeric::odeint;

// The equations in the body's natural units: lengths in L = sqrt(P_c / (G rho_c^2)), densities in
// rho_c, pressures in P_c, masses in rho_c L^3. Then dm/dr = 4 pi r^2 rho, dP/dr = -m rho / r^2 and
// both state components are of order one, so one absolute tolerance suits them.
using State = std::array<double, 2>; // {m, P}

struct Scales {
    double L, rho, P, m;
};

// rho(P) of one layer in scaled units, held at its surface value below the surface pressure so
// that a trial stage past the surface stays defined (the RHS is continuous there).
struct ScaledLayer {
    const Layer* layer;
    Scales s;
    double surfaceP, surfaceRho; // scaled
    double operator()(double P) const {
        if (P <= surfaceP) return surfaceRho;
        return layer->density(P * s.P) / s.rho;
    }
};

constexpr double pi = 3.14159265358979323846;

struct Event {
    double r = std::numeric_limits<double>::infinity();
    enum Kind { none, edge, surface } kind = none;
};

// g(r) along the dense output changes sign between a and b: the root, by bisection to round-off.
template <class Dense, class G>
double bisect(const Dense& dense, double a, double b, G g) {
    State x;
    for (int i = 0; i < 200 && b - a > 1e-15 * std::abs(b); ++i) {
        double c = 0.5 * (a + b);
        dense.calc_state(c, x);
        (g(c, x) > 0 ? a : b) = c;
    }
    return b;
}

void record(LayerTable& t, double r, const State& x, double rho, const Scales& s) {
    t.r.push_back(r * s.L);
    t.m.push_back(x[0] * s.m);
    t.P.push_back(x[1] * s.P);
    t.rho.push_back(rho * s.rho);
}

// The segment [i, i+1] of table t holding r (clamped to the table).
std::size_t segment(const std::vector<double>& v, double x) {
    auto it = std::upper_bound(v.begin(), v.end(), x);
    std::size_t i = it == v.begin() ? 0 : static_cast<std::size_t>(it - v.begin()) - 1;
    return std::min(i, v.size() - 2);
}

double hermite(double r0, double r1, double f0, double f1, double d0, double d1, double r) {
    const double h = r1 - r0, t = (r - r0) / h, t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * f0 + (t3 - 2 * t2 + t) * h * d0 + (-2 * t3 + 3 * t2) * f1 + (t3 - t2) * h * d1;
}

} // namespace

Profile integrate(const std::vector<Layer>& layers, double G, double centralDensity, double surfacePressure,
                  const Options& options) {
    if (layers.empty()) throw ProfileError(-1, "no layers");
    Profile prof;
    prof.G = G;
    prof.centralDensity = centralDensity;
    double Pc;
    try {
        Pc = layers[0].pressure(centralDensity);
    } catch (const RunError& e) {
        throw ProfileError(0, fmt::format("no central pressure at the central density {:g}: {}", centralDensity,
                                          e.what()));
    }
    if (!(Pc > surfacePressure) || !std::isfinite(Pc)) {
        throw ProfileError(0, fmt::format("the central pressure {:g} at the central density {:g} does not exceed the "
                                          "surface pressure {:g}: there is nothing to hold up",
                                          Pc, centralDensity, surfacePressure));
    }
    prof.centralPressure = Pc;
    Scales s;
    s.rho = centralDensity;
    s.P = Pc;
    s.L = std::sqrt(Pc / (G * centralDensity * centralDensity));
    s.m = centralDensity * s.L * s.L * s.L;

    // The first point: the centre's series m = 4/3 pi r^3, P = 1 - 2/3 pi r^2 (scaled; rho = 1).
    double r = 1e-4;
    State x{4.0 / 3.0 * pi * r * r * r, 1 - 2.0 / 3.0 * pi * r * r};
    prof.layers.resize(layers.size());
    record(prof.layers[0], 0, {0, 1}, 1, s);
    const double Ps = surfacePressure / Pc;
    for (std::size_t l = 0; l < layers.size(); ++l) {
        const Layer& layer = layers[l];
        const int li = static_cast<int>(l);
        LayerTable& table = prof.layers[l];
        ScaledLayer rhoOf{&layer, s, Ps, 0};
        try {
            rhoOf.surfaceRho = layer.density(surfacePressure) / s.rho;
        } catch (const RunError& e) {
            // A gas: rho -> 0 as P -> 0, and its EOS refuses P = 0 itself.
            if (surfacePressure > 0) {
                throw ProfileError(li, fmt::format("no density at the surface pressure {:g}: {}", surfacePressure,
                                                   e.what()));
            }
        }
        const double edgeR = layer.outerRadius / s.L, edgeM = layer.outerMass / s.m;
        if (l > 0) {
            // The layer starts where the last one ended, with the same P and m (rho jumps).
            double rho0;
            try {
                rho0 = rhoOf(x[1]);
            } catch (const RunError& e) {
                throw ProfileError(li, fmt::format("no density at the pressure {:g} of its inner edge: {}",
                                                   x[1] * s.P, e.what()));
            }
            record(table, r, x, rho0, s);
        }
        if (r >= edgeR || x[0] >= edgeM) {
            throw ProfileError(li, fmt::format("its outer edge ({} {:g}) lies inside the layers before it (which end "
                                               "at r = {:g}, m = {:g})",
                                               std::isfinite(edgeR) ? "radius" : "mass",
                                               std::isfinite(edgeR) ? layer.outerRadius : layer.outerMass, r * s.L,
                                               x[0] * s.m));
        }
        auto rhs = [&](const State& y, State& dydr, double rr) {
            const double rho = rhoOf(y[1]);
            dydr[0] = 4 * pi * rr * rr * rho;
            dydr[1] = -std::max(y[0], 0.0) * rho / (rr * rr);
        };
        auto dense = odeint::make_dense_output(options.absTolFraction, options.relTol, 0.01,
                                               odeint::runge_kutta_dopri5<State>());
        dense.initialize(x, r, 1e-4);
        Event event;
        try {
            for (long step = 0; event.kind == Event::none; ++step) {
                if (step > options.maxSteps || r > options.maxRadiusInScaleLengths) {
                    throw ProfileError(li, fmt::format(
                        "no surface: the pressure is still {:.6g} (surface pressure {:g}) at r = {:.6g}, {:g} times "
                        "the body's scale length sqrt(P_c/(G rho_c^2)) = {:.6g}; this layer's density does not fall "
                        "fast enough with the pressure (an isothermal atmosphere never ends): give a surfacePressure "
                        "> 0, or another thermal state",
                        x[1] * s.P, surfacePressure, r * s.L, options.maxRadiusInScaleLengths, s.L));
                }
                auto [r0, r1] = dense.do_step(rhs);
                const State& x1 = dense.current_state();
                // The earliest event in the step: the surface or the layer's edge.
                if (x1[1] <= Ps) {
                    event = {bisect(dense, r0, r1, [&](double, const State& y) { return y[1] - Ps; }),
                             Event::surface};
                }
                double e = std::numeric_limits<double>::infinity();
                if (std::isfinite(edgeR) && r1 >= edgeR) e = edgeR;
                if (std::isfinite(edgeM) && x1[0] >= edgeM) {
                    e = bisect(dense, r0, r1, [&](double, const State& y) { return edgeM - y[0]; });
                }
                if (std::isfinite(e) && e <= event.r) event = {e, Event::edge};
                const double rEnd = std::min(r1, event.r);
                for (int k = 1; k <= 4; ++k) { // the step's points for the table, from the dense output
                    const double rk = r0 + (rEnd - r0) * k / 4;
                    State xk;
                    dense.calc_state(rk, xk);
                    if (k == 4 && event.kind == Event::surface) xk[1] = Ps;
                    record(table, rk, xk, rhoOf(xk[1]), s);
                    r = rk;
                    x = xk;
                }
            }
        } catch (const RunError& e) {
            throw ProfileError(li, fmt::format("no density at a pressure the integration met (r = {:g}): {} (an EOS "
                                               "with a pressure floor has none below it: give a surfacePressure "
                                               "above the floor)",
                                               r * s.L, e.what()));
        }
        if (event.kind == Event::surface) {
            if (l + 1 < layers.size()) {
                throw ProfileError(li, fmt::format("the surface (P = {:g}) comes at r = {:.6g}, m = {:.6g}, inside "
                                                   "this layer, before its outer edge: the layers after it would be "
                                                   "empty",
                                                   surfacePressure, r * s.L, x[0] * s.m),
                                   x[0] * s.m);
            }
            prof.radius = r * s.L;
            prof.mass = x[0] * s.m;
            return prof;
        }
        if (l + 1 == layers.size()) {
            throw ProfileError(li, "the last layer must end at the surface: give it neither outerRadius nor massFraction");
        }
    }
    return prof; // not reached
}

Profile integrateForMass(const std::vector<Layer>& layers, double G, double mass, double surfacePressure,
                         double densityGuess, const Options& options) {
    std::string lastError;
    auto f = [&](double rhoc) {
        try {
            return integrate(layers, G, rhoc, surfacePressure, options).mass / mass - 1;
        } catch (const ProfileError& e) {
            lastError = e.what();
            return e.massReached / mass - 1; // NaN where the failure says nothing of the mass
        }
    };
    roots::Options ro;
    ro.relTol = 1e-13;
    roots::Result res = roots::findPositiveRoot(f, densityGuess, ro);
    if (!res.found) {
        throw ProfileError(-1, fmt::format("no central density gives the mass {:g} (searched {:g} .. {:g}: {}){}", mass,
                                           res.searchedLower, res.searchedUpper, res.reason,
                                           lastError.empty() ? "" : "; last failure: " + lastError));
    }
    return integrate(layers, G, res.x, surfacePressure, options);
}

int Profile::layerAt(double r) const {
    for (std::size_t l = 0; l < layers.size(); ++l) {
        if (r <= layers[l].r.back()) return static_cast<int>(l);
    }
    return static_cast<int>(layers.size()) - 1;
}

double Profile::massAt(double r) const {
    if (r >= radius) return mass;
    const LayerTable& t = layers[layerAt(r)];
    const std::size_t i = segment(t.r, r);
    auto slope = [&](std::size_t k) { return 4 * 3.14159265358979323846 * t.r[k] * t.r[k] * t.rho[k]; };
    return hermite(t.r[i], t.r[i + 1], t.m[i], t.m[i + 1], slope(i), slope(i + 1), r);
}

double Profile::pressureAt(double r) const {
    if (r >= radius) return layers.back().P.back();
    const LayerTable& t = layers[layerAt(r)];
    const std::size_t i = segment(t.r, r);
    auto slope = [&](std::size_t k) { return t.r[k] > 0 ? -G * t.m[k] * t.rho[k] / (t.r[k] * t.r[k]) : 0.0; };
    return hermite(t.r[i], t.r[i + 1], t.P[i], t.P[i + 1], slope(i), slope(i + 1), r);
}

double Profile::densityAt(double r) const {
    const LayerTable& t = layers[layerAt(std::min(r, radius))];
    const std::size_t i = segment(t.r, r);
    const double w = std::clamp((r - t.r[i]) / (t.r[i + 1] - t.r[i]), 0.0, 1.0);
    return (1 - w) * t.rho[i] + w * t.rho[i + 1];
}

double Profile::radiusOfMass(double m) const {
    if (m <= 0) return 0;
    if (m >= mass) return radius;
    double a = 0, b = radius;
    for (int i = 0; i < 200 && b - a > 1e-13 * b; ++i) {
        const double c = 0.5 * (a + b);
        (massAt(c) < m ? a : b) = c;
    }
    return 0.5 * (a + b);
}

} // namespace shizuku::hydrostatic
