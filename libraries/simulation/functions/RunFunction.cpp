#include "simulation/functions/RunFunction.hpp"

#include "core/Log.hpp"
#include "simulation/Case.hpp"

namespace shizuku {

RunFunctionRegistry& runFunctionRegistry() {
    static RunFunctionRegistry registry("function");
    return registry;
}

std::unique_ptr<RunFunctions> RunFunctions::fromCase(const Case& c, const Domain& domain, const Particles& particles) {
    const Dictionary& dict = c.functions();
    if (dict.keys().empty()) return nullptr;
    auto out = std::make_unique<RunFunctions>();
    for (const auto& name : dict.keys()) {
        FunctionSetup setup{name, c.dir(), domain, &particles};
        out->functions_.push_back(runFunctionRegistry().create(dict.sub(name), setup));
    }
    dict.requireAllRead();
    return out;
}

void RunFunctions::start(const Simulation& sim, bool restarted) {
    for (const auto& f : functions_) {
        spdlog::info("function {}", f->describe());
        f->start(sim, restarted);
    }
}

void RunFunctions::execute(const Simulation& sim) {
    for (const auto& f : functions_) f->execute(sim);
}

} // namespace shizuku
