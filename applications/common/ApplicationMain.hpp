#pragma once
// What every Shizuku application does around its own work: parse OpenFOAM-style options with
// CLI11, and turn errors into one clear message and an exit code
// (2: bad input, 3: the run went unstable, 1: anything else).
#include "OpenFoamStyleArgs.hpp"
#include "Version.hpp"
#include "core/Error.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <optional>

namespace shizuku {

// Parses argv (after "-name" -> "--name" for `longNames`); returns an exit code if the
// application should stop now (help printed or a usage error).
inline std::optional<int> parseArguments(CLI::App& app, std::vector<std::string> args) {
    app.set_version_flag("--version", versionString());
    std::reverse(args.begin(), args.end()); // CLI11 consumes a reversed vector
    try {
        app.parse(args);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    return std::nullopt;
}

template <class Body> int runReportingErrors(Body&& body) {
    try {
        return body();
    } catch (const InputError& e) {
        fmt::print(stderr, "Input error: {}\n", e.what());
        return 2;
    } catch (const RunError& e) {
        fmt::print(stderr, "Run stopped: {}\n", e.what());
        return 3;
    } catch (const std::exception& e) {
        fmt::print(stderr, "Error: {}\n", e.what());
        return 1;
    }
}

} // namespace shizuku
