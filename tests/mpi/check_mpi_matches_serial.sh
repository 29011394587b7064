#!/usr/bin/env bash
# A case run under mpirun on 1, 2 and 3 processes gives the serial run's results bit for bit:
# the final checkpoint (every field of every particle in the serial storage order, the time, the
# step count, the initial totals) and every .vtp and the .pvd byte for byte. Then a run stopped
# at step <half> on 2 processes (maxSteps) and continued from its checkpoint on 3 ends in the
# checkpoint of the same two legs run serially, byte for byte, and in the uninterrupted run's
# state (its checkpoint but for the next output index and the checksum: a run stopped by maxSteps
# writes an end output of its own, which the index counts). Every run
# checkpoints at step <half>: a checkpoint starts a fresh neighbour list, so an uninterrupted run
# must write one where the legs meet to take the same steps.
# Optional arguments after <half>, in any order:
#   "<dictionary>:<key>: <value>": an edit of the case, replacing the line of that key in
#              system/<dictionary> or constant/<dictionary> (or adding it), e.g.
#              "sphSchemes:integrator: {...}"; with individual time steps the serial run must have
#              used more than one bin;
#   functions=<file>: <file> is the case's system/functions, and every file under postProcessing/
#              (probe and gauge series) of each run, the legs' included, is the serial run's byte
#              for byte (without it the case runs without system/functions);
#   bytes=<np2>:<np3>: the run report's bytes sent between processes per particle-update are
#              below <np2> on 2 processes and <np3> on 3 (what the halo sends, e.g. that a
#              sub-step of individual time steps sends only what its active particles changed);
#   report:    the run report's conservation line (total energy, heating and cooling ledgers
#              included) and the formulation's statistics (Y-DISPH: its iteration counts and
#              residuals) are the serial run's.
#   check_mpi_matches_serial.sh <bin dir> <mpiexec> <case dir> <scratch dir> <endTime> <writeInterval> <half> [<edit>|functions=<file>|bytes=<np2>:<np3>|report ...]
set -uo pipefail
bin=$1 mpiexec=$2 case=$3 work=$4 endTime=$5 interval=$6 half=$7
shift 7
checks=, edits=()
for arg in "$@"; do
  case "$arg" in
    report | functions=* | bytes=*) checks+="$arg," ;;
    *) edits+=("$arg") ;;
  esac
done
has() { [[ $checks == *,$1[,=]* ]]; }
functions=$(sed -n 's/.*,functions=\([^,]*\),.*/\1/p' <<< "$checks")
fail() { echo "FAIL: $*"; exit 1; }
# Oversubscribed (more processes than cores): a process waiting in a collective yields its core.
mpirun() { "$mpiexec" --oversubscribe --allow-run-as-root --mca mpi_yield_when_idle 1 -np "$@"; }
# Every run's case is named c (its own folder), so that their file names are the same.
rm -rf "$work" && mkdir -p "$work/base/c" || exit 1
cp -r "$case/system" "$case/constant" "$work/base/c" || exit 1
rm -f "$work/base/c/system/functions"
individual=no
for edit in "${edits[@]}"; do
  dict=${edit%%:*} line=${edit#*:}
  key=${line%%:*} file=$work/base/c/system/$dict
  [ -f "$file" ] || file=$work/base/c/constant/$dict
  [ -f "$file" ] || fail "edit '$edit': no system/$dict or constant/$dict in the case"
  sed -i "/^$key:/d" "$file" && echo "$line" >> "$file" || fail "edit '$edit' failed"
  [[ "$line" == *individualTimeSteps* ]] && individual=yes
done
if has functions; then cp "$functions" "$work/base/c/system/functions" || fail "no functions file '$functions'"; fi
cat > "$work/base/c/system/controlDict" <<DICT
endTime: $endTime
writeControl: runTime
writeInterval: $interval
progressInterval: 1000
threads: 1
startFrom: latestTime
checkpointEverySteps: $half
DICT
"$bin/sphInit" -case "$work/base/c" > "$work/base/log.sphInit" 2>&1 || fail "sphInit: $(tail -3 "$work/base/log.sphInit")"
for run in serial np1 np2 np3 restart legs; do cp -r "$work/base" "$work/$run"; done
export OMP_NUM_THREADS=1
"$bin/sphSolve" -case "$work/serial/c" > "$work/serial/log" 2>&1 || fail "serial run: $(tail -3 "$work/serial/log")"
steps=$(grep -o 'after [0-9]* steps' "$work/serial/log" | grep -o '[0-9]*')
[ "$steps" -gt "$half" ] || fail "the serial run took $steps steps, not more than $half"
if [ "$individual" = yes ]; then
  bins=$(grep -o 'deepest bin [0-9]*' "$work/serial/log" | grep -o '[0-9]*$')
  [ "${bins:-0}" -ge 2 ] || fail "the serial run's particles did not take individual steps (deepest bin ${bins:-none})"
  grep -m1 'Individual time steps:' "$work/serial/log"
fi
same() { # <run>: its files are the serial run's
  cmp -s "$work/serial/c/checkpoint/latest.chk" "$work/$1/c/checkpoint/latest.chk" || fail "$1: the final checkpoint differs from the serial run's"
  cmp -s "$work/serial/c/VTK/c.pvd" "$work/$1/c/VTK/c.pvd" || fail "$1: the .pvd differs from the serial run's"
  local n=0
  for f in "$work/serial/c/VTK/"c_*.vtp; do
    cmp -s "$f" "$work/$1/c/VTK/${f##*/}" || fail "$1: ${f##*/} differs from the serial run's"
    n=$((n + 1))
  done
  [ "$n" -ge 2 ] || fail "only $n outputs"
  echo "$1: checkpoint and $n outputs identical to the serial run's"
  if has functions; then samePostProcessing serial "$1"; fi
  if has report; then
    local line
    for line in 'Conservation: .*' 'Y reconciliation.*'; do
      [ "$(grep -o "$line" "$work/serial/log")" = "$(grep -o "$line" "$work/$1/log")" ] || \
        fail "$1: the report's '${line%%[:. ]*}' line differs: $(grep -o "$line" "$work/$1/log") (serial: $(grep -o "$line" "$work/serial/log"))"
    done
    grep -q 'Conservation: ' "$work/$1/log" || fail "$1: no conservation line in the report"
    echo "$1: report identical: $(grep -o 'Conservation: .*\|Y reconciliation.*' "$work/$1/log" | cut -c1-90 | paste -sd ';')"
  fi
}
samePostProcessing() { # <reference run> <run>: every postProcessing file is the reference's
  local n=0 f
  while IFS= read -r f; do
    cmp -s "$work/$1/c/postProcessing/$f" "$work/$2/c/postProcessing/$f" || fail "$2: postProcessing/$f differs from $1's"
    n=$((n + 1))
  done < <(cd "$work/$1/c/postProcessing" && find . -type f | sort)
  [ "$n" -ge 1 ] || fail "$1: no postProcessing files"
  [ "$(cd "$work/$1/c/postProcessing" && find . -type f | sort)" = "$(cd "$work/$2/c/postProcessing" && find . -type f | sort)" ] || \
    fail "$2: other postProcessing files than $1's"
  echo "$2: $n postProcessing files identical to $1's"
}
for np in 1 2 3; do
  mpirun "$np" "$bin/sphSolve" -case "$work/np$np/c" > "$work/np$np/log" 2>&1 || fail "mpirun -np $np: $(tail -3 "$work/np$np/log")"
  same "np$np"
done
if has bytes; then
  bounds=$(sed -n 's/.*,bytes=\([^,]*\),.*/\1/p' <<< "$checks")
  for np in 2 3; do
    bound=${bounds%%:*}
    [ "$np" = 3 ] && bound=${bounds#*:}
    line=$(grep -o 'Distributed: .*' "$work/np$np/log") || fail "np$np: no 'Distributed:' line in the report"
    sent=$(grep -o '[0-9.e+]* bytes sent per particle-update' <<< "$line" | cut -d' ' -f1)
    ghosts=$(grep -o '[0-9.e+]* remote ghosts per particle' <<< "$line" | cut -d' ' -f1)
    [ -n "$sent" ] && [ -n "$ghosts" ] || fail "np$np: cannot read the 'Distributed:' line: $line"
    awk -v s="$sent" -v g="$ghosts" 'BEGIN { exit !(g > 0) }' || fail "np$np: no remote ghosts ($line): nothing was exchanged"
    awk -v s="$sent" -v b="$bound" 'BEGIN { exit !(s < b) }' || \
      fail "np$np: $sent bytes sent per particle-update, not below $bound ($ghosts remote ghosts per particle)"
    echo "np$np: $sent bytes sent per particle-update (below $bound), $ghosts remote ghosts per particle"
  done
fi
# The same two legs: serially, then 2 processes to step $half and 3 to the end.
legs() { # <run> <first leg's command...> -- <second leg's command...>
  local run=$1; shift
  echo "maxSteps: $half" >> "$work/$run/c/system/controlDict"
  "$@" > "$work/$run/log.1" 2>&1 || fail "$run, first leg: $(tail -3 "$work/$run/log.1")"
  grep -q "after $half steps" "$work/$run/log.1" || fail "$run: the first leg did not stop at step $half"
  sed -i '/^maxSteps/d' "$work/$run/c/system/controlDict"
}
legs legs "$bin/sphSolve" -case "$work/legs/c"
"$bin/sphSolve" -case "$work/legs/c" > "$work/legs/log.2" 2>&1 || fail "serial second leg: $(tail -3 "$work/legs/log.2")"
legs restart mpirun 2 "$bin/sphSolve" -case "$work/restart/c"
mpirun 3 "$bin/sphSolve" -case "$work/restart/c" > "$work/restart/log.2" 2>&1 || fail "mpirun -np 3, second leg: $(tail -3 "$work/restart/log.2")"
grep -q "Restart from" "$work/restart/log.2" || fail "the second leg did not restart from the checkpoint"
cmp -s "$work/legs/c/checkpoint/latest.chk" "$work/restart/c/checkpoint/latest.chk" || fail "restart 2 -> 3 processes: the final checkpoint differs from the serial legs'"
if has functions; then samePostProcessing legs restart; fi
# Bytes 64 to the checksum: from the initial totals on (the first 56 bytes, the time and the step
# count included, are compared too: they are equal but for the output index at bytes 56-63).
size=$(stat -c %s "$work/serial/c/checkpoint/latest.chk")
cmp -s -n 56 "$work/serial/c/checkpoint/latest.chk" "$work/restart/c/checkpoint/latest.chk" && \
  cmp -s -i 64 -n $((size - 72)) "$work/serial/c/checkpoint/latest.chk" "$work/restart/c/checkpoint/latest.chk" || fail "restart 2 -> 3 processes: the final state differs from the uninterrupted run's"
echo "restart: 2 processes to step $half, 3 to step $steps: the serial legs' checkpoint, the uninterrupted run's state"
echo "mpi ok"
