#pragma once
// Runs one program of a study point (sphInit, sphSolve, sphSample) without a shell: posix_spawn
// with an argument vector, the point directory as working directory, stdout and stderr to a log.
// Nothing in a label, a path or a value is ever parsed as shell code.
#include <filesystem>
#include <string>
#include <vector>

namespace shizuku::study {

struct ProcessResult {
    int status = -1; // exit code; 128 + signal if killed; -1 if it could not start
    double wall = 0;
    double maxRssMB = 0;
};

// Runs argv (argv[0] an absolute path) in `dir` with OMP_NUM_THREADS=threads, output to `log`
// (created afresh, not through a link); wall time and peak memory from wait4's rusage.
ProcessResult runProcess(const std::vector<std::string>& argv, const std::filesystem::path& dir,
                         const std::filesystem::path& log, int threads);

} // namespace shizuku::study
