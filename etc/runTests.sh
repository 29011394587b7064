#!/usr/bin/env bash
# Sets Shizuku up with the tests (packages including ParaView, build of everything in the same
# build folder as etc/runTutorial.sh, install) and runs the whole test suite with CTest. Extra
# arguments go to ctest (e.g. -L unit, -R Sod).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/etc/setup.sh" --tests
# One OpenMP thread per test and one test per core: the suite is sized for a 2-core machine.
# Tests that compare thread counts set their threads themselves. (getconf, not nproc: nproc
# obeys OMP_NUM_THREADS and would run one test at a time.)
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
ctest --test-dir "$root/build" --output-on-failure -j"$(getconf _NPROCESSORS_ONLN)" --timeout 900 "$@"
