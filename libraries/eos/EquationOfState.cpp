#include "eos/EquationOfState.hpp"

#include "core/Error.hpp"
#include "eos/RootFinder.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace shizuku {

EosRegistry& eosRegistry() {
    static EosRegistry registry("eos");
    return registry;
}

double EquationOfState::adiabaticIndex(double rho, double u) const {
    double p = pressure(rho, u);
    if (std::isnan(p)) return p;
    if (p <= 0) return std::numeric_limits<double>::infinity();
    double c = soundSpeed(rho, u);
    return rho * c * c / p;
}

bool EquationOfState::zeroPressureAtReference() const {
    return !dependsOnEnergy() && pressure(referenceDensity(), uMin()) <= 0;
}

std::optional<double> EquationOfState::tensionBelowReference(double fraction) const {
    if (dependsOnEnergy()) return std::nullopt;
    const double p = pressure(fraction * referenceDensity(), uMin());
    if (p < 0) return p;
    return std::nullopt;
}

double EquationOfState::pressureDensityDerivative(double rho, double u) const {
    const double step = 1e-6 * rho;
    return (pressure(rho + step, u) - pressure(rho - step, u)) / (2 * step);
}

namespace {
// Within 1e-12 relative: "the same pressure" for a model whose P does not depend on u.
bool samePressure(double a, double b) {
    return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b));
}

std::string searchedRange(const roots::Result& r, double target, const char* var) {
    std::string s;
    if (std::isfinite(r.fMin) && std::isfinite(r.fMax)) {
        s = fmt::format("P stays within [{:.6g}, {:.6g}] for {} in [{:.6g}, {:.6g}]", r.fMin + target,
                        r.fMax + target, var, r.searchedLower, r.searchedUpper);
    } else {
        s = fmt::format("searched {} in [{:.6g}, {:.6g}]", var, r.searchedLower, r.searchedUpper);
    }
    if (!r.reason.empty()) s += " (" + r.reason + ")";
    return s;
}
} // namespace

double EquationOfState::internalEnergyFromPressure(double rho, double p) const {
    if (!(rho > 0) || !std::isfinite(rho) || !std::isfinite(p)) {
        throw RunError(fmt::format("{}: internal energy asked for an invalid state (rho = {:.6g}, p = {:.6g})",
                                   describe(), rho, p));
    }
    const double lower = uMin();
    const double pLower = pressure(rho, lower);
    if (!dependsOnEnergy()) {
        // Any u gives the same pressure: only a consistent p has an answer, and uMin is as good as any.
        if (samePressure(p, pLower)) return lower;
        throw RunError(fmt::format("{}: pressure does not depend on internal energy, so no u gives p = {:.6g} "
                                   "at rho = {:.6g} (the model gives P = {:.6g} there)",
                                   describe(), p, rho, pLower));
    }
    if (pLower == p) return lower;
    // dP/du ~ ρ for most models, so |Δp|/ρ is the right order of magnitude for a first step.
    double step = std::abs(p - pLower) / rho;
    if (!(step > 0) || !std::isfinite(step)) step = 1.0;
    double guess = lower + step;
    if (!(guess > lower)) guess = std::nextafter(lower, std::numeric_limits<double>::infinity());
    auto r = roots::findRootAbove([&](double u) { return pressure(rho, u) - p; }, lower, guess);
    if (r.found) return r.x;
    throw RunError(fmt::format("{}: no internal energy u >= {:.6g} gives pressure p = {:.6g} at density "
                               "rho = {:.6g}: {}",
                               describe(), lower, p, rho, searchedRange(r, p, "u")));
}

double EquationOfState::densityFromPressure(double p, double u) const {
    if (!std::isfinite(p) || !std::isfinite(u)) {
        throw RunError(fmt::format("{}: density asked for an invalid state (p = {:.6g}, u = {:.6g})", describe(),
                                   p, u));
    }
    double guess = referenceDensity();
    if (!(guess > 0) || !std::isfinite(guess)) guess = 1.0;
    auto r = roots::findPositiveRoot([&](double rho) { return pressure(rho, u) - p; }, guess);
    if (r.found) return r.x;
    throw RunError(fmt::format("{}: no density rho > 0 gives pressure p = {:.6g} at internal energy u = {:.6g}: {}",
                               describe(), p, u, searchedRange(r, p, "rho")));
}

} // namespace shizuku
