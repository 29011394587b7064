#include "eos/Tillotson.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace shizuku {

namespace {

// doc/science.md §3, SI units. Order: rho0, a, b, A, B, u0, uiv, ucv, alpha, beta.
const std::map<std::string, TillotsonParameters>& materialTable() {
    static const std::map<std::string, TillotsonParameters> table = {
        {"granite", {2680, 0.5, 1.3, 1.8e10, 1.8e10, 1.6e7, 3.5e6, 1.8e7, 5, 5}},     // Benz 1986
        {"basalt", {2700, 0.5, 1.5, 2.67e10, 2.67e10, 4.87e8, 4.72e6, 1.82e7, 5, 5}}, // Benz & Asphaug 1999
        {"iron", {7800, 0.5, 1.5, 1.28e11, 1.05e11, 9.5e6, 2.4e6, 8.67e6, 5, 5}},     // Melosh 1989
        {"water", {998, 0.7, 0.15, 2.18e9, 1.325e10, 7.0e6, 4.19e5, 2.69e6, 10, 5}},  // Melosh 1989
        {"ice", {917, 0.3, 0.1, 9.47e9, 9.47e9, 1.0e7, 7.73e5, 3.04e6, 10, 5}},       // Benz & Asphaug 1999
    };
    return table;
}

constexpr double unset = std::numeric_limits<double>::quiet_NaN();

// The ten coefficients in the order of TillotsonParameters, with their specs.
struct Coefficient {
    const char* name;
    double TillotsonParameters::*field;
};
const Coefficient coefficients[] = {
    {"rho0", &TillotsonParameters::rho0}, {"a", &TillotsonParameters::a},
    {"b", &TillotsonParameters::b},       {"A", &TillotsonParameters::A},
    {"B", &TillotsonParameters::B},       {"u0", &TillotsonParameters::u0},
    {"uiv", &TillotsonParameters::uiv},   {"ucv", &TillotsonParameters::ucv},
    {"alpha", &TillotsonParameters::alpha}, {"beta", &TillotsonParameters::beta},
};

ParamList tillotsonParams() {
    std::vector<std::string> choices = {"none"};
    for (const auto& n : tillotsonMaterialNames()) choices.push_back(n);
    // The coefficients default to "unset" (NaN): they come from `material`, or must all be given.
    const std::string from = " (default: the material's value)";
    return {
        ParamSpec::word("material", "none", "named parameter set; 'none' means give all ten coefficients",
                        choices),
        ParamSpec::real("rho0", unset, "reference density" + from, "kg/m^3").above(0),
        ParamSpec::real("a", unset, "a" + from).atLeast(0),
        ParamSpec::real("b", unset, "b" + from).atLeast(0),
        ParamSpec::real("A", unset, "bulk modulus A" + from, "Pa").above(0),
        ParamSpec::real("B", unset, "nonlinear compression coefficient B" + from, "Pa"),
        ParamSpec::real("u0", unset, "energy scale u0" + from, "J/kg").above(0),
        ParamSpec::real("uiv", unset, "energy of incipient vaporisation" + from, "J/kg").atLeast(0),
        ParamSpec::real("ucv", unset, "energy of complete vaporisation, > uiv" + from, "J/kg").above(0),
        ParamSpec::real("alpha", unset, "alpha, multiplies nu^2 in exp(-alpha nu^2)" + from).atLeast(0),
        ParamSpec::real("beta", unset, "beta, multiplies nu in exp(-beta nu)" + from).atLeast(0),
        ParamSpec::real("cFloor2", unset, "floor on c^2 (default A/rho0, as SWIFT)", "m^2/s^2").atLeast(0),
        ParamSpec::real("pressureFloor", -std::numeric_limits<double>::infinity(),
                        "floor on P (default none; DISPH codes use 100 Pa to 1e7 Pa)", "Pa"),
    };
}

std::unique_ptr<EquationOfState> makeTillotson(const Params& p) {
    std::string material = p.word("material");
    bool named = material != "none";
    TillotsonParameters par{unset, unset, unset, unset, unset, unset, unset, unset, unset, unset};
    if (named) par = *tillotsonMaterial(material);
    bool modified = false;
    for (const auto& c : coefficients) {
        if (p.given(c.name)) {
            par.*c.field = p.real(c.name);
            modified = true;
        } else if (!named) {
            throw p.error(c.name, fmt::format("required by {} when no material is named (give 'material: {}' or "
                                              "all of rho0, a, b, A, B, u0, uiv, ucv, alpha, beta)",
                                              p.owner(), joinNames(tillotsonMaterialNames(), "|")));
        }
    }
    if (!(par.ucv > par.uiv)) {
        throw p.error("ucv", fmt::format("ucv = {:g} must be greater than uiv = {:g} (complete vaporisation needs "
                                         "more energy than incipient vaporisation; swapped?)",
                                         par.ucv, par.uiv));
    }
    double cFloor2 = p.given("cFloor2") ? p.real("cFloor2") : par.A / par.rho0;
    double pFloor = p.real("pressureFloor");
    std::string label = named ? (modified ? material + ", modified" : material) : "custom";
    return std::make_unique<Tillotson>(par, label, cFloor2, pFloor);
}

} // namespace

const TillotsonParameters* tillotsonMaterial(const std::string& name) {
    auto it = materialTable().find(name);
    return it == materialTable().end() ? nullptr : &it->second;
}

std::vector<std::string> tillotsonMaterialNames() {
    std::vector<std::string> out;
    for (const auto& [n, p] : materialTable()) out.push_back(n);
    return out;
}

Tillotson::Tillotson(const TillotsonParameters& params, std::string label, double cFloor2, double pressureFloor)
    : par_(params), label_(std::move(label)), cFloor2_(cFloor2), pressureFloor_(pressureFloor) {}

Tillotson::Branch Tillotson::branch(double rho, double u) const {
    if (rho >= par_.rho0 || u < par_.uiv) return Branch::Cold;
    if (u > par_.ucv) return Branch::Hot;
    return Branch::Blend;
}

Tillotson::Derivatives Tillotson::cold(double rho, double u) const {
    const auto& t = par_;
    double eta = rho / t.rho0, mu = eta - 1;
    double w1 = u / (t.u0 * eta * eta); // w - 1
    double w = w1 + 1;
    double p = (t.a + t.b / w) * rho * u + t.A * mu + t.B * mu * mu;
    // ∂w/∂ρ = -2 (w-1)/ρ, ∂w/∂u = (w-1)/u.
    double dpdrho = t.a * u + t.b * u / w + 2 * t.b * u * w1 / (w * w) + (t.A + 2 * t.B * mu) / t.rho0;
    double dpdu = rho * (t.a + t.b / (w * w));
    return {p, dpdrho, dpdu};
}

Tillotson::Derivatives Tillotson::hot(double rho, double u) const {
    const auto& t = par_;
    double eta = rho / t.rho0, mu = eta - 1;
    double nu = t.rho0 / rho - 1;
    double w1 = u / (t.u0 * eta * eta);
    double w = w1 + 1;
    double e1 = std::exp(-t.beta * nu);          // β multiplies ν
    double e2 = std::exp(-t.alpha * nu * nu);    // α multiplies ν²
    double x = t.b * rho * u / w + t.A * mu * e1; // the bracket [...]
    double p = t.a * rho * u + x * e2;
    // dν/dρ = -ρ0/ρ² = -(ν+1)/ρ; written so that a vanishing exponential never multiplies inf.
    double dnudrho = -(nu + 1) / rho;
    double de1 = e1 > 0 ? -t.beta * e1 * dnudrho : 0.0;
    double dx = t.b * u / w + 2 * t.b * u * w1 / (w * w) + t.A / t.rho0 * e1 + t.A * mu * de1;
    double de2 = e2 > 0 ? -2 * t.alpha * nu * e2 * dnudrho : 0.0;
    double dpdrho = t.a * u + (e2 > 0 ? dx * e2 : 0.0) + x * de2;
    double dpdu = rho * (t.a + t.b / (w * w) * e2);
    return {p, dpdrho, dpdu};
}

Tillotson::Derivatives Tillotson::evaluate(double rho, double u) const {
    Derivatives d;
    switch (branch(rho, u)) {
    case Branch::Cold: d = cold(rho, u); break;
    case Branch::Hot: d = hot(rho, u); break;
    case Branch::Blend: {
        Derivatives c = cold(rho, u), h = hot(rho, u);
        double width = par_.ucv - par_.uiv;
        double s = (u - par_.uiv) / width;
        d.p = c.p + (h.p - c.p) * s;
        d.dpdrho = c.dpdrho + (h.dpdrho - c.dpdrho) * s;
        d.dpdu = c.dpdu + (h.dpdu - c.dpdu) * s + (h.p - c.p) / width; // the weight depends on u too
        break;
    }
    }
    if (d.p < pressureFloor_) d = {pressureFloor_, 0.0, 0.0};
    return d;
}

double Tillotson::soundSpeed(double rho, double u) const {
    Derivatives d = evaluate(rho, u);
    double c2 = d.dpdrho + d.p / (rho * rho) * d.dpdu;
    return std::sqrt(std::max(c2, cFloor2_)); // NaN stays NaN: std::max keeps its first argument then
}

std::string Tillotson::describe() const {
    const auto& t = par_;
    std::string s = fmt::format("tillotson ({}: rho0 = {:g}, a = {:g}, b = {:g}, A = {:g}, B = {:g}, u0 = {:g}, "
                                "uiv = {:g}, ucv = {:g}, alpha = {:g}, beta = {:g}, cFloor2 = {:g}",
                                label_, t.rho0, t.a, t.b, t.A, t.B, t.u0, t.uiv, t.ucv, t.alpha, t.beta, cFloor2_);
    if (std::isfinite(pressureFloor_)) s += fmt::format(", pressureFloor = {:g}", pressureFloor_);
    return s + ")";
}

SHIZUKU_REGISTER(eosRegistry(),
    {"tillotson", "Tillotson EOS for rock/metal/ice (Melosh 1989 convention), named sets or explicit",
     tillotsonParams(), makeTillotson});

} // namespace shizuku
