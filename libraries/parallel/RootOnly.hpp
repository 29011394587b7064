#pragma once
// Work the root does alone in a distributed run (reading the start-up file: ScatterShares.hpp),
// whose error must end every process alike. A case error is found by every process the same
// way; an error only the root can see (a damaged file it alone read) would leave the others
// waiting in the next collective. So the root's outcome is broadcast right after the work: on
// success nothing, on an error its kind and message. The root's error goes on from there (the
// application reports it and ends every process with its exit code: sphSolve's MPI_Abort). The
// other processes wait for that end, so that the message is the root's alone and no other
// process's abort can cut the root's report short; should the run not be ended within
// `rootEndsWithin` (a caller that goes on after the error), they throw the same error (an
// InputError with the same file, line, key and reason; a RunError or another
// std::runtime_error with the same text), so every process still ends with the same code.
#include "parallel/Communicator.hpp"

#include <chrono>
#include <functional>

namespace shizuku::parallel {

// Runs `work` on the root; serial (one process): runs it, errors as they are. Every process must
// call it at the same point (one broadcast).
void onRootAlone(const Communicator& comm, const std::function<void()>& work,
                 std::chrono::milliseconds rootEndsWithin = std::chrono::seconds(30));

} // namespace shizuku::parallel
