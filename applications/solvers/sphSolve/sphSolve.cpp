// sphSolve: runs one case directory (system/, constant/, 0/) and writes VTK/<case>.pvd.
//   sphSolve [-case DIR] [-validate] [-list] [-help FAMILY NAME] [-threads N]
#include "../../common/ApplicationMain.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Plugins.hpp"
#include "core/Registry.hpp"
#include "core/Threads.hpp"
#include "exact/ExactRegistry.hpp"
#include "init/Shape.hpp"
#include "simulation/Simulation.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <iostream>

using namespace shizuku;

namespace {

void listModels() {
    for (const auto& family : RegistryIndex::instance().families()) {
        fmt::print("{}:\n", family);
        for (const auto& m : RegistryIndex::instance().models(family)) fmt::print("  {:<22} {}\n", m.name, m.description);
    }
}

int helpModel(const std::vector<std::string>& what) {
    auto& index = RegistryIndex::instance();
    if (what.empty()) {
        fmt::print("families: {}\n(use -help FAMILY NAME, e.g. -help eos idealGas)\n", joinNames(index.families()));
        return 0;
    }
    if (!index.hasFamily(what[0])) {
        fmt::print(stderr, "unknown family '{}'{}. Families: {}\n", what[0], didYouMean(what[0], index.families()),
                   joinNames(index.families()));
        return 2;
    }
    auto models = index.models(what[0]);
    if (what.size() < 2) {
        for (const auto& m : models) fmt::print("  {:<22} {}\n", m.name, m.description);
        return 0;
    }
    std::vector<std::string> names;
    for (const auto& m : models) names.push_back(m.name);
    auto it = std::find_if(models.begin(), models.end(), [&](const ModelInfo& m) { return m.name == what[1]; });
    if (it == models.end()) {
        fmt::print(stderr, "unknown {} '{}'{}. Valid: {}\n", what[0], what[1], didYouMean(what[1], names),
                   joinNames(names));
        return 2;
    }
    fmt::print("{} {}: {}\nparameters:\n{}", what[0], it->name, it->description, describeParams(it->params));
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    linkBuiltinModels();
    linkInitLibrary();
    linkExactLibrary();
    setupLogging();
    CLI::App app{"sphSolve: run a Shizuku SPH case directory"};
    std::string caseDir = ".";
    bool validate = false, list = false;
    std::vector<std::string> help;
    int threads = 0;
    std::vector<std::string> libs;
    app.add_option("-c,--case", caseDir, "case directory (default: current directory)");
    app.add_option("case_dir", caseDir, "case directory (positional form of -case)");
    app.add_flag("--validate", validate, "read and check the whole case, build every model, do not run");
    app.add_flag("-l,--list", list, "list every registered model by family");
    app.add_option("--help-model", help, "parameters of one model: -help FAMILY NAME")->expected(0, 2);
    app.add_option("-t,--threads", threads, fmt::format("OpenMP threads, 1 to {} (overrides controlDict)", maxThreads));
    app.add_option("--lib", libs, "load a plugin library before listing/help (like controlDict libs)");
    auto args = openFoamStyleArgs(argc, argv, {"case", "validate", "list", "threads", "lib"});
    // `-help` alone is CLI11's help; `-help FAMILY NAME` asks for a model's parameters.
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "-help" && i + 1 < args.size()) args[i] = "--help-model";
    }
    if (std::find(args.begin(), args.end(), "-help") != args.end()) std::replace(args.begin(), args.end(), std::string("-help"), std::string("--help"));
    if (auto code = parseArguments(app, args)) return *code;
    return runReportingErrors([&] {
        for (const auto& lib : libs) loadPlugin(lib, caseDir, Dictionary::fromString("", "command line"), "lib");
        if (list) {
            listModels();
            return 0;
        }
        if (app.count("--help-model")) return helpModel(help);
        const bool threadsGiven = app.count("--threads") > 0;
        if (threadsGiven) {
            if (std::string why = threadCountProblem(threads); !why.empty()) {
                throw InputError("command line", 0, "-threads", why);
            }
            if (std::string w = oversubscriptionWarning(threads); !w.empty()) spdlog::warn("-threads: {}", w);
            omp_set_num_threads(threads);
        }
        Case c(caseDir);
        Simulation sim(c);
        if (threadsGiven) omp_set_num_threads(threads); // over controlDict's threads
        if (validate) {
            fmt::print("{}", sim.pipeline());
            fmt::print("Case {} is valid.\n", c.name());
            return 0;
        }
        sim.run();
        return 0;
    });
}
