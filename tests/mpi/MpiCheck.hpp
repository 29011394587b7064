#pragma once
// The checks of the test programs run under mpirun (tests/mpi/*Mpi.cpp): each failed check prints
// its rank and what failed, and `ok` says whether every check of this process passed (the
// programs reduce it over the processes before the root prints its pass line).
#include "parallel/Communicator.hpp"

#include <cstdio>
#include <string>

namespace shizuku::test {

struct Check {
    bool ok = true;
    void expect(bool pass, const std::string& what) {
        if (!pass) std::printf("FAIL (rank %d): %s\n", parallel::Communicator::world().rank(), what.c_str());
        ok = ok && pass;
    }
};

} // namespace shizuku::test
