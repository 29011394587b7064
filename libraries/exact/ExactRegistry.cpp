#include "exact/ExactRegistry.hpp"

#include <fmt/format.h>

namespace shizuku {

ExactRegistry& exactRegistry() {
    static ExactRegistry registry("exact");
    return registry;
}

namespace {

GasState gasState(const Params& p, const std::string& key) {
    auto v = p.reals(key);
    if (v.size() != 3) throw p.error(key, "expected [density, velocity, pressure]");
    return {v[0], v[1], v[2]};
}

SHIZUKU_REGISTER(exactRegistry(),
    {"riemann", "exact Riemann solution of an ideal-gas shock tube along x (Toro ch. 4)",
     {ParamSpec::requiredReals("left", "left state [density, velocity, pressure]"),
      ParamSpec::requiredReals("right", "right state [density, velocity, pressure]"),
      ParamSpec::real("gamma", 1.4, "adiabatic index").above(1),
      ParamSpec::real("x0", 0.0, "initial position of the discontinuity"),
      ParamSpec::reals("periodic", {}, "[a, b]: periodic tube whose mirror discontinuity sits at a = b")},
     [](const Params& p) -> std::unique_ptr<ExactSolution> {
         auto per = p.reals("periodic");
         std::optional<std::pair<double, double>> domain;
         if (!per.empty()) {
             if (per.size() != 2) throw p.error("periodic", "expected [a, b]");
             domain = std::make_pair(per[0], per[1]);
         }
         try {
             return std::make_unique<RiemannExact>(gasState(p, "left"), gasState(p, "right"), p.real("gamma"),
                                                   p.real("x0"), domain);
         } catch (const std::invalid_argument& e) {
             throw p.error("left", e.what());
         }
     }});

} // namespace
ParamList sampleDictParams() {
    return {
        ParamSpec::model("exact", "exact", "the exact solution the output is compared with"),
        ParamSpec::dict("profile",
                        {ParamSpec::word("type", "cartesian", "cartesian: positions as they are; radial: r from a centre",
                                         {"cartesian", "radial"}),
                         ParamSpec::reals("centre", {}, "centre of a radial profile (default: the exact solution's centre)")},
                        "how positions are measured"),
        ParamSpec::dict("errors",
                        {ParamSpec::words("fields", {}, "fields to measure (default: every field of the exact solution)"),
                         ParamSpec::reals("min", {}, "lower corner of the region measured ([rmin] radial; default: everywhere)"),
                         ParamSpec::reals("max", {}, "upper corner of the region measured ([rmax] radial)"),
                         ParamSpec::word("weight", "particle", "particle: mean over particles; volume: weighted by m/rho",
                                         {"particle", "volume"})},
                        "the L1 errors written to postProcessing/sample/errors.csv")
            .require(),
    };
}

} // namespace shizuku
