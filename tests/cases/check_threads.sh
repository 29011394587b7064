#!/usr/bin/env bash
# sphSolve's thread count from the command line and the environment: -threads 0, -3 and 100000
# (which crashed libgomp) are refused naming the option and the limit, as is OMP_NUM_THREADS=100000;
# more threads than processors are run with a warning; the header says "1 thread" for one.
set -uo pipefail
bin=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
cp -r "$src/tutorials/shockTube/sod/system" "$src/tutorials/shockTube/sod/constant" "$work/"
"$bin/sphInit" -case "$work" > "$work/log.sphInit" || { echo "sphInit failed"; exit 1; }
fail() { echo "$1"; exit 1; }
for n in 0 -3 100000; do
  out=$("$bin/sphSolve" -case "$work" -validate -threads "$n" 2>&1); rc=$?
  [ $rc -eq 2 ] || fail "-threads $n: exit $rc, expected 2 (input error): $out"
  grep -q "command line: '-threads': $n threads: must be at least 1 and at most 1024" <<<"$out" || fail "-threads $n: $out"
done
out=$(OMP_NUM_THREADS=100000 "$bin/sphSolve" -case "$work" -validate 2>&1); rc=$?
[ $rc -eq 2 ] || fail "OMP_NUM_THREADS=100000: exit $rc: $out"
grep -q "'OMP_NUM_THREADS': 100000 threads: must be at least 1 and at most 1024" <<<"$out" || fail "OMP_NUM_THREADS: $out"
out=$("$bin/sphSolve" -case "$work" -validate -threads 1 2>&1) || fail "-threads 1 failed: $out"
grep -q "particles, 1 thread)" <<<"$out" || fail "-threads 1: header: $out"
procs=$(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc) # nproc itself obeys OMP_NUM_THREADS
many=$(( procs + 1 ))
out=$("$bin/sphSolve" -case "$work" -validate -threads $many 2>&1) || fail "-threads $many failed: $out"
grep -q "particles, $many threads)" <<<"$out" || fail "-threads $many: header: $out"
grep -q "but this machine has $procs processors" <<<"$out" || fail "-threads $many: no warning: $out"
echo "threads ok"
