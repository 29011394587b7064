#pragma once
// The OpenMP thread count a user asks for (controlDict `threads`, `sphSolve -threads`, studyDict
// `threads`, OMP_NUM_THREADS), checked in one place.
#include <string>

namespace shizuku {

// The most threads any input may ask for. The largest shared-memory nodes have a few hundred
// hardware threads (two 128-core processors with SMT: 512), and threads beyond the cores only
// slow a run down. Far above that libgomp itself fails: every thread reserves its own stack, and
// 40 000 threads end in "Thread creation failed", 100 000 in a segmentation fault, while 20 000
// run at a tenth of a step per second.
inline constexpr long maxThreads = 1024;

// Why `n` threads cannot be used: "" when 1 <= n <= maxThreads, else the reason and the range.
std::string threadCountProblem(long n);

// A warning line when `n` exceeds the processors OpenMP sees (omp_get_num_procs), "" otherwise:
// more threads than cores is allowed (a shared node may be set up so) but almost always slower.
std::string oversubscriptionWarning(long n);

// "1 thread", "4 threads".
std::string threadCountText(long n);

} // namespace shizuku
