#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang, ASan and UBSan in its own build directory,
# seeds their corpora and runs each for a set time:
#     etc/runFuzzer.sh <seconds> [build-dir]        (default build dir: build-fuzz)
#     TARGETS="vtpFuzzer" etc/runFuzzer.sh 60       (only some; default: all three)
# caseFuzzer (case dictionaries) is seeded from the tutorials' and hard cases' dictionaries,
# vtpFuzzer (.vtp files) from tests/fuzz/seeds/ and the solver's own output, studyDictFuzzer from
# the tutorials' studyDicts. Crashes are written to <build-dir>/crashes/<target>/; the grown corpus
# is kept in <build-dir>/corpus/<target>/ so that a second run continues where the first stopped.
# libFuzzer's last lines give the number of executions ("Done N runs in S second(s)").
set -euo pipefail
seconds=${1:?usage: etc/runFuzzer.sh <seconds> [build-dir]}
root=$(cd "$(dirname "$0")/.." && pwd)
build=${2:-$root/build-fuzz}
jobs=${JOBS:-2}

san="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++ -DSHIZUKU_FUZZ=ON -DSHIZUKU_NATIVE=OFF \
    -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link $san" \
    -DCMAKE_EXE_LINKER_FLAGS="$san" -DCMAKE_SHARED_LINKER_FLAGS="$san"
fi
targets=${TARGETS:-caseFuzzer vtpFuzzer studyDictFuzzer}
# shellcheck disable=SC2086
ninja -C "$build" -j"$jobs" $targets

# caseFuzzer's seeds: each tutorial case's four dictionaries, joined by "%%" lines (its input format).
seeds="$build/seeds/caseFuzzer"
mkdir -p "$seeds" "$build/seeds/vtpFuzzer" "$build/seeds/studyDictFuzzer"
cp "$root"/tests/fuzz/seeds/*.vtp "$build/seeds/vtpFuzzer/"
for study in $(find "$root/tutorials" -name studyDict | sort); do
  cp "$study" "$build/seeds/studyDictFuzzer/$(echo "${study#$root/}" | tr '/' '_')"
done
for control in $(find "$root/tutorials" "$root/tests/hard/cases" -path '*/system/controlDict' | sort); do
  dir=$(dirname "$(dirname "$control")")
  name=$(echo "${dir#$root/}" | tr '/' '_')
  [ -f "$dir/system/sphSchemes" ] && [ -f "$dir/constant/materials" ] || continue
  {
    cat "$dir/system/controlDict"; echo "%%"
    cat "$dir/system/sphSchemes"; echo "%%"
    cat "$dir/constant/materials"; echo "%%"
    if [ -f "$dir/constant/physics" ]; then cat "$dir/constant/physics"; fi
  } > "$seeds/$name"
done

# Leaks are reported per input by libFuzzer (-detect_leaks=1, its default with ASan).
# One input normally takes well under a second; -timeout is generous because on a loaded machine
# at nice 19 a starved process once took more than 10 s over an input that runs in 0.1 s.
cd "$build"
declare -A dict=([caseFuzzer]=case.dict [vtpFuzzer]=vtp.dict [studyDictFuzzer]=study.dict)
worst=0
for target in $targets; do
  mkdir -p "$build/corpus/$target" "$build/crashes/$target"
  start=$(date +%s)
  set +e
  LSAN_OPTIONS="suppressions=$root/tests/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}" \
  SHIZUKU_FUZZ_SEEDS="$build/seeds/$target" ./bin/$target -max_total_time="$seconds" -timeout=120 -rss_limit_mb=2048 \
    -dict="$root/tests/fuzz/${dict[$target]}" -artifact_prefix="$build/crashes/$target/" -print_final_stats=1 \
    "$build/corpus/$target" "$build/seeds/$target"
  rc=$?
  set -e
  echo "$target exit code $rc after $(( $(date +%s) - start )) s of fuzzing"
  [ "$rc" -gt "$worst" ] && worst=$rc
done
exit $worst
