#include "core/Threads.hpp"

#include <fmt/format.h>
#include <omp.h>

namespace shizuku {

std::string threadCountProblem(long n) {
    if (n >= 1 && n <= maxThreads) return {};
    return fmt::format("{} threads: must be at least 1 and at most {} (more threads than cores only slow a run "
                       "down; this machine has {} processors)",
                       n, maxThreads, omp_get_num_procs());
}

std::string oversubscriptionWarning(long n) {
    const int procs = omp_get_num_procs();
    if (n <= procs) return {};
    return fmt::format("{} asked for, but this machine has {} processors: the run will be slower than with {}",
                       threadCountText(n), procs, threadCountText(procs));
}

std::string threadCountText(long n) { return fmt::format("{} thread{}", n, n == 1 ? "" : "s"); }

} // namespace shizuku
