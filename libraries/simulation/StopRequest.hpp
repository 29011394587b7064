#pragma once
// Graceful stop (OpenFOAM's `stopAt writeNow`): SIGINT, SIGTERM or a file named `stop` in the case
// directory ask a run to finish its current step, write an output and a checkpoint, say why and
// end early (sphSolve then exits with exitCode::stopped). The signal handler only sets a flag; the
// run loop polls it after each step. A second signal while stopping kills the process at once.
#include <filesystem>
#include <string>

namespace shizuku {

// The file a user creates (`touch stop`) in the case directory; removed when it is honoured.
inline constexpr const char* stopFileName = "stop";

// Installs the SIGINT and SIGTERM handlers (sphSolve does, before running). Without them (a test
// running a Simulation in-process) only the stop file asks for a stop.
void installStopSignalHandlers();

// Why the run should stop now ("" to go on): a signal received since the handlers were installed,
// or `caseDir/stop` (removed here). Cheap enough to call after every step.
std::string stopRequested(const std::filesystem::path& caseDir);

} // namespace shizuku
