#pragma once
// Run-time functions (OpenFOAM's function objects): work a case asks for during the run that does
// not change the run, such as probes. They are listed in `system/functions`, one named entry each
// with its `type` (like the effects of constant/physics); a case without that file builds none
// and pays nothing. Each writes under postProcessing/<entry name>/.
//
// The run calls start() once its state at the start is known (after the first rates of a fresh
// run, or from the checkpoint of a continued one) and execute() after every step, before a
// checkpoint is written, so that what a function wrote up to a checkpoint is on disk with it.
#include "core/Registry.hpp"
#include "neighbours/Domain.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace shizuku {

class Case;
class Particles;
class Simulation;

// What a function needs to check its input against the case: the entry's name, the case
// directory, the domain and the particle fields that exist.
struct FunctionSetup {
    std::string name;
    std::filesystem::path caseDir;
    Domain domain;
    const Particles* particles = nullptr;
};

class RunFunction {
public:
    virtual ~RunFunction() = default;
    virtual std::string describe() const = 0;
    // `restarted`: the run continues a checkpoint (its neighbour search is not built yet).
    virtual void start(const Simulation& sim, bool restarted) = 0;
    virtual void execute(const Simulation& sim) = 0;
};

using RunFunctionRegistry = Registry<RunFunction, const FunctionSetup&>;
RunFunctionRegistry& runFunctionRegistry();

// The functions a case lists, in the order of system/functions.
class RunFunctions {
public:
    // Null when the case has no system/functions (or it lists nothing). Every key of the file
    // must be read by the functions it names (a typo is an InputError).
    static std::unique_ptr<RunFunctions> fromCase(const Case& c, const Domain& domain, const Particles& particles);
    void start(const Simulation& sim, bool restarted);
    void execute(const Simulation& sim);

private:
    std::vector<std::unique_ptr<RunFunction>> functions_;
};

} // namespace shizuku
