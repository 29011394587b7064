#pragma once
// The radial structure of a self-gravitating sphere in hydrostatic equilibrium, made of layers:
//
//   dm/dr = 4 pi r^2 rho,    dP/dr = -G m rho / r^2,    rho = rho_layer(P),
//
// integrated outward from the centre (Boost.Odeint's Dormand-Prince 5(4) stepper with error
// control and dense output) until P falls to the surface pressure. Each layer has its own
// barotrope rho(P) (its EOS along the layer's thermal state, e.g. a constant u, or an adiabat);
// a layer ends at its outer radius or outer mass, where the next one starts with the same
// pressure (P is continuous, rho jumps). The event points (layer edges, the surface) are located
// on the dense output to 1e-13 relative.
//
// Nothing here knows about dictionaries: a failure is a ProfileError with the layer's index, and
// the caller (equilibriumBody) turns it into an InputError at the entry.
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace shizuku::hydrostatic {

// One layer's barotrope. `density` may throw shizuku::RunError (an EOS with no rho at that P).
struct Layer {
    std::string name;                              // for messages: the material's name
    std::function<double(double P)> density;       // rho(P) along this layer's thermal state
    std::function<double(double rho)> pressure;    // its inverse, P(rho) (only the first layer's is used: P_c)
    // Where the layer ends: at r = outerRadius or m = outerMass (at most one is finite); the last
    // layer ends at the surface and has neither.
    double outerRadius = std::numeric_limits<double>::quiet_NaN();
    double outerMass = std::numeric_limits<double>::quiet_NaN();
};

struct ProfileError : std::runtime_error {
    ProfileError(int layer, const std::string& message, double massReached = std::numeric_limits<double>::quiet_NaN())
        : std::runtime_error(message), layer(layer), massReached(massReached) {}
    int layer; // the layer the failure belongs to (-1: the body as a whole)
    // Where the surface came before a layer's outer edge: the mass the body got (less than that
    // edge's), so that a search on the central density knows which way to go.
    double massReached;
};

// The tabulated solution of one layer: monotone r, with m, P, rho at each point.
struct LayerTable {
    std::vector<double> r, m, P, rho;
};

class Profile {
public:
    double G = 1;
    double centralDensity = 0, centralPressure = 0;
    double radius = 0, mass = 0;  // the surface and the total mass
    std::vector<LayerTable> layers;

    int layerAt(double r) const;       // the layer holding radius r (the inner one at an edge)
    // m(r), P(r) by cubic Hermite interpolation (the slopes are the ODE's), rho from the layer's
    // table by linear interpolation (use the layer's barotrope for the exact value at that P).
    double massAt(double r) const;
    double pressureAt(double r) const;
    double densityAt(double r) const;
    // The radius enclosing mass m (0 <= m <= mass): the inverse of massAt, to 1e-12 relative.
    double radiusOfMass(double m) const;
    double layerInnerRadius(int l) const { return layers[l].r.front(); }
    double layerOuterRadius(int l) const { return layers[l].r.back(); }
    double layerMass(int l) const { return layers[l].m.back() - layers[l].m.front(); }
};

struct Options {
    double relTol = 1e-12, absTolFraction = 1e-15; // dopri5 tolerances (abs: of the central values)
    long maxSteps = 1000000;
    double maxRadiusInScaleLengths = 1e3;          // no surface by then: refused (e.g. an isothermal sphere)
};

// The profile with central density rho_c and surface pressure P_s (>= 0).
Profile integrate(const std::vector<Layer>& layers, double G, double centralDensity, double surfacePressure,
                  const Options& options = {});

// The profile of total mass M: the central density is found by a root search on log rho_c
// (eos/RootFinder.hpp), started at `densityGuess`.
Profile integrateForMass(const std::vector<Layer>& layers, double G, double mass, double surfacePressure,
                         double densityGuess, const Options& options = {});

} // namespace shizuku::hydrostatic
