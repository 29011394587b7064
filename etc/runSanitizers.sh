#!/usr/bin/env bash
# Builds the whole tree with AddressSanitizer and UndefinedBehaviorSanitizer in its own build
# directory and runs the test suite there:
#     etc/runSanitizers.sh [ctest arguments...]     e.g. etc/runSanitizers.sh -L unit
# Environment: BUILD (default build-asan), JOBS (ninja -j, default 2), SANITIZE (default
# address,undefined), TARGETS (GoogleTest executables to build and run whole instead of building
# everything and running ctest: "test_core test_io" is the small job .ci/run runs). The ParaView and plugin-install tests need pvpython and an install; they run
# here too when those are present, and fail for the same reasons as in the normal build when not.
# Leak checking is on (ASan's default). OpenMP's runtime (libgomp) is not instrumented: ASan
# reports nothing inside it, and TSan would report its own barriers, so TSan is not offered.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD:-$root/build-asan}
jobs=${JOBS:-2}
sanitize=${SANITIZE:-address,undefined}
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHIZUKU_NATIVE=OFF \
    -DSHIZUKU_SANITIZE="$sanitize" "${launcher[@]}"
fi
# shellcheck disable=SC2086
ninja -C "$build" -j"$jobs" ${TARGETS:-}
# halt_on_error: the first report fails the test; the suppressions are none (every report is a bug).
# fast_unwind_on_malloc=0: full allocation stacks through VTK (built without frame pointers), so
# that the suppressions of leaks inside VTK itself (tests/fuzz/lsan.supp) can match.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:abort_on_error=1:detect_stack_use_after_return=1:fast_unwind_on_malloc=0}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tests/fuzz/lsan.supp}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
if [ -n "${TARGETS:-}" ]; then
  for target in $TARGETS; do
    echo "== $target (ASan/UBSan)"
    "$build/bin/$target" --gtest_brief=1 "$@"
  done
  exit 0
fi
# Sanitized code runs 2-5 times slower: a longer per-test limit than the normal suite's (the
# tests' own TIMEOUTs are scaled in tests/CMakeLists.txt).
ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 2700 "$@"
