#!/usr/bin/env bash
# The start-up read of a distributed run (libraries/parallel/ScatterShares.hpp): the root alone
# reads the initial particles or the checkpoint and sends each process its share.
#   shares:      on 3 processes from the initial particles (1712 particles: shares 570, 571, 571)
#                and on 2 from the checkpoint that run left, every process holds its share right
#                after start-up and its memory holds no more particles than that (the run log's
#                start-up line: each process's particles and the particles its arrays have room
#                for), and the run continues from the checkpoint;
#   brokenFiles: missing or truncated initial particles and a corrupted checkpoint end mpirun -np 2
#                within the timeout (no hang) with the serial run's exit code, the first process
#                reporting the serial run's message (the file and what is wrong) once and no other
#                process anything (parallel/RootOnly.hpp).
#   check_mpi_startup.sh <bin dir> <mpiexec> <source dir> <scratch dir> shares|brokenFiles
set -uo pipefail
bin=$1 mpiexec=$2 src=$3 work=$4 mode=$5
fail() { echo "FAIL: $*"; exit 1; }
mpirun() { timeout 90 "$mpiexec" --oversubscribe --allow-run-as-root --mca mpi_yield_when_idle 1 --tag-output -np "$@"; }
export OMP_NUM_THREADS=1
rm -rf "$work" && mkdir -p "$work/c" || exit 1
cp -r "$src/tutorials/freeSurface/damBreak/system" "$src/tutorials/freeSurface/damBreak/constant" "$work/c" || exit 1
printf 'endTime: 1.0\nwriteControl: none\nprogressInterval: 1000\nthreads: 1\nstartFrom: latestTime\nmaxSteps: 2\n' \
  > "$work/c/system/controlDict"
"$bin/sphInit" -case "$work/c" > "$work/log.sphInit" 2>&1 || fail "sphInit: $(tail -3 "$work/log.sphInit")"
n=$("$bin/sphSolve" -case "$work/c" -validate 2>&1 | grep -o '(2D, [0-9]* particles' | grep -o '[0-9][0-9]* particles' | grep -o '[0-9]*')
[ -n "$n" ] || fail "no particle count from sphSolve -validate"

# shares <np> <log>: the start-up line lists, for rank r, floor(n (r+1) / np) - floor(n r / np)
# particles, held in exactly that much memory.
shares() {
  local np=$1 log=$2 expected="" r
  for ((r = 0; r < np; r++)); do
    local count=$(( n * (r + 1) / np - n * r / np ))
    expected+="${expected:+, }$count ($count)"
  done
  local line
  line=$(grep -o "each process's share of the particles (and the particles its memory holds): .*" "$log" | sed 's/.*holds): //')
  [ -n "$line" ] || fail "np $np: no start-up line in the log"
  [ "$line" = "$expected" ] || fail "np $np: start-up shares '$line', expected '$expected' (each process its share of $n)"
  echo "np $np: every process holds its share of $n particles after start-up: $line"
}
case "$mode" in
shares)
  mpirun 3 "$bin/sphSolve" -case "$work/c" > "$work/log.np3" 2>&1 || fail "mpirun -np 3: $(tail -3 "$work/log.np3")"
  shares 3 "$work/log.np3"
  [ -f "$work/c/checkpoint/latest.chk" ] || fail "no checkpoint after the first run"
  sed -i 's/^maxSteps: 2/maxSteps: 4/' "$work/c/system/controlDict"
  mpirun 2 "$bin/sphSolve" -case "$work/c" > "$work/log.np2" 2>&1 || fail "mpirun -np 2 from the checkpoint: $(tail -3 "$work/log.np2")"
  grep -q "Restart from" "$work/log.np2" || fail "the second run did not start from the checkpoint"
  grep -q "after 4 steps" "$work/log.np2" || fail "the second run did not continue to step 4"
  shares 2 "$work/log.np2"
  echo "startup shares ok"
  ;;
brokenFiles)
  # broken <name>: the case as it is now fails serially and under mpirun -np 2 alike.
  broken() {
    local name=$1 serial code
    "$bin/sphSolve" -case "$work/c" > "$work/log.$name.serial" 2>&1
    code=$?
    [ "$code" -ne 0 ] || fail "$name: the serial run accepted it"
    serial=$(grep -m1 '^Input error: \|^Error: ' "$work/log.$name.serial")
    [ -n "$serial" ] || fail "$name: no error message from the serial run: $(tail -2 "$work/log.$name.serial")"
    mpirun 2 "$bin/sphSolve" -case "$work/c" > "$work/log.$name.np2" 2>&1
    local rc=$?
    [ "$rc" -ne 124 ] || fail "$name: mpirun -np 2 hung (killed after 90 s)"
    [ "$rc" -eq "$code" ] || fail "$name: mpirun -np 2 exited with $rc, the serial run with $code"
    # The root reports, once, and ends every process: no other process reports anything.
    local reports
    reports=$(grep '<stderr>:Input error: \|<stderr>:Error: ' "$work/log.$name.np2")
    [ -n "$reports" ] && [ "$(wc -l <<< "$reports")" -eq 1 ] && [[ $reports == "["*",0]<stderr>:"* ]] &&
      [ "${reports#*<stderr>:}" = "$serial" ] ||
      fail "$name: mpirun -np 2 reported '$reports', not the serial run's message once, from the first process: '$serial'"
    echo "$name: every process ended, mpirun -np 2 with exit code $code, the first process reporting $serial"
  }
  cp "$work/c/0/particles.vtp" "$work/particles.vtp"
  head -c 3000 "$work/particles.vtp" > "$work/c/0/particles.vtp"
  broken truncatedInitialParticles
  rm "$work/c/0/particles.vtp"
  broken missingInitialParticles
  cp "$work/particles.vtp" "$work/c/0/particles.vtp"
  "$bin/sphSolve" -case "$work/c" > "$work/log.checkpoint" 2>&1 || fail "the run to write a checkpoint: $(tail -3 "$work/log.checkpoint")"
  chk=$work/c/checkpoint/latest.chk
  [ -f "$chk" ] || fail "no checkpoint"
  size=$(stat -c %s "$chk")
  printf '\x5a' | dd of="$chk" bs=1 seek=$((size / 2)) conv=notrunc status=none || fail "cannot corrupt the checkpoint"
  broken corruptCheckpoint
  grep -q 'checksum mismatch' "$work/log.corruptCheckpoint.np2" || fail "corruptCheckpoint: not refused for its checksum"
  echo "startup brokenFiles ok"
  ;;
*) fail "unknown mode '$mode' (shares, brokenFiles)" ;;
esac
