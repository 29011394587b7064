#pragma once
// What every Shizuku application does around its own work: parse OpenFOAM-style options with
// CLI11, and turn errors into one clear message and an exit code (exitCode below).
#include "OpenFoamStyleArgs.hpp"
#include "Version.hpp"
#include "core/Error.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <optional>

namespace shizuku {

// The exit codes of every application (README.md, "Applications").
namespace exitCode {
inline constexpr int ok = 0;
inline constexpr int other = 1;    // any other error (a file that cannot be written, ...)
inline constexpr int badInput = 2; // InputError: a case or option that is wrong, named with file, line, key
inline constexpr int unstable = 3; // RunError: the run went unstable (the watchdog stopped it; see crash/)
// Stopped on request (SIGINT, SIGTERM or the case's `stop` file) after writing an output and a
// checkpoint: continue with `startFrom: latestTime`. A second signal while stopping kills at
// once (then the shell's 128 + signal, e.g. 130 or 143, and the previous checkpoint).
inline constexpr int stopped = 4;
} // namespace exitCode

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
        return exitCode::badInput;
    } catch (const RunError& e) {
        fmt::print(stderr, "Run stopped: {}\n", e.what());
        return exitCode::unstable;
    } catch (const std::exception& e) {
        fmt::print(stderr, "Error: {}\n", e.what());
        return exitCode::other;
    }
}

} // namespace shizuku
