#include "simulation/StopRequest.hpp"

#include <fmt/format.h>

#include <atomic>
#include <csignal>
#include <cstring>

namespace shizuku {

namespace fs = std::filesystem;

namespace {
// The signal number received, 0 for none. A lock-free atomic: the only thing a handler may touch.
std::atomic<int> receivedSignal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void onStopSignal(int signal) { receivedSignal.store(signal); }
} // namespace

void installStopSignalHandlers() {
    struct sigaction action;
    std::memset(&action, 0, sizeof action);
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    // SA_RESETHAND: the handler runs once; a second signal has the default effect (kills at once),
    // for a user who does not want to wait for the last step and its output.
    action.sa_flags = SA_RESETHAND | SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

std::string stopRequested(const fs::path& caseDir) {
    if (int s = receivedSignal.load()) {
        return fmt::format("{} received (a second one kills at once)", s == SIGINT ? "SIGINT" : "SIGTERM");
    }
    const fs::path file = caseDir / stopFileName;
    std::error_code ec;
    if (fs::exists(file, ec)) {
        fs::remove(file, ec);
        return fmt::format("stop file '{}' found (removed)", file.string());
    }
    return "";
}

} // namespace shizuku
