#!/usr/bin/env bash
# The restart contract under a chain of SIGKILLs: sphSolve with `startFrom: latestTime` on a
# small Sod tube with checkpoints every few steps, killed $kills times at random moments (random
# delays: some legs die before their first checkpoint, some between an output and the next
# checkpoint, some in the middle of a write; at least 10 kills should a leg finish first on a
# machine that sped up), then run to the end. The result must be the
# uninterrupted run's: the final checkpoint bit for bit, the .pvd byte for byte (each output
# listed once, at its time, numbered as in one run) and every listed .vtp byte for byte.
#   check_kill_chain.sh <bin dir> <source dir> <scratch dir> [kills]
set -uo pipefail
bin=$1 src=$2 work=$3/killChain kills=${4:-12}
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work/whole" "$work/chain" || exit 1
for dir in "$work/whole/sod" "$work/chain/sod"; do
  mkdir -p "$dir" && cp -r "$src/tutorials/shockTube/sod/system" "$src/tutorials/shockTube/sod/constant" "$dir"
  sed -i 's|5.5555555555555556e-4|0.0025|' "$dir/system/initDict"
  cat > "$dir/system/controlDict" <<DICT
endTime: 0.2
writeControl: runTime
writeInterval: 0.004
progressInterval: 1000
threads: 1
startFrom: latestTime
checkpointEverySteps: 7
DICT
  "$bin/sphInit" -case "$dir" > "$dir/log.sphInit" 2>&1 || fail "sphInit: $(cat "$dir/log.sphInit")"
done
ms() { echo $(( $(date +%s%N) / 1000000 )); }
start=$(ms)
"$bin/sphSolve" -case "$work/whole/sod" -validate > /dev/null 2>&1 || fail "the case is not valid"
startMs=$(( $(ms) - start )) # reading the case and particles, before the first step
start=$(ms)
"$bin/sphSolve" -case "$work/whole/sod" > "$work/whole/log" 2>&1 || fail "the uninterrupted run failed: $(tail -3 "$work/whole/log")"
wholeMs=$(( $(ms) - start ))

chain=$work/chain/sod killed=0 legs=0 beforeCheckpoint=0 finished=
while [ "$killed" -lt "$kills" ]; do
  legs=$((legs + 1))
  stamp=$(stat -c %Y.%i "$chain/checkpoint/latest.chk" 2>/dev/null || echo none)
  "$bin/sphSolve" -case "$chain" > "$work/chain/log.$legs" 2>&1 &
  pid=$!
  # A random moment: one leg in four dies starting up (within the measured start-up time), the
  # others after they begin stepping (sphSolve takes the case lock then, naming its pid), within
  # 3 % of the stepping time: in a step, between an output and the next checkpoint, in the middle
  # of a write. Together the legs step for about a fifth of the run, so (on a machine as fast as
  # when it was measured) every one of them is killed.
  if [ $((RANDOM % 4)) -eq 0 ]; then
    delay=$(awk -v a=$RANDOM -v s="$startMs" 'BEGIN{printf "%.3f", s * a / 32768 / 1000}')
  else
    for _ in $(seq 3000); do
      grep -q "^$pid " "$chain/.shizuku.lock" 2>/dev/null || ! kill -0 "$pid" 2>/dev/null && break
      sleep 0.005
    done
    delay=$(awk -v b=$RANDOM -v s="$startMs" -v w="$wholeMs" 'BEGIN{printf "%.3f", b / 32768 * (w - s) * 0.03 / 1000}')
  fi
  sleep "$delay"
  kill -9 "$pid" 2>/dev/null
  wait "$pid"; rc=$?
  if [ "$rc" -eq 0 ]; then # the machine sped up: the chain ends here, if it is long enough
    [ "$killed" -ge 10 ] || fail "leg $legs finished before it was killed, after only $killed kills"
    finished=$legs
    break
  fi
  [ "$rc" -eq 137 ] || fail "leg $legs failed (exit $rc): $(tail -3 "$work/chain/log.$legs")"
  killed=$((killed + 1))
  [ "$(stat -c %Y.%i "$chain/checkpoint/latest.chk" 2>/dev/null || echo none)" = "$stamp" ] && beforeCheckpoint=$((beforeCheckpoint + 1))
done
if [ -n "$finished" ]; then
  mv "$work/chain/log.$finished" "$work/chain/log.final" && legs=$((legs - 1))
else
  "$bin/sphSolve" -case "$chain" > "$work/chain/log.final" 2>&1 || fail "the final leg failed: $(tail -3 "$work/chain/log.final")"
fi
resumed=$(for leg in $(seq "$legs") final; do grep -o "Restart from .* step [0-9]*" "$work/chain/log.$leg" | awk '{printf "%s ", $NF}' || printf -- "- "; done)
echo "$killed kills in $legs legs ($beforeCheckpoint before writing a new checkpoint); steps the legs (and the final one) resumed from, - for none: $resumed"
grep -q "Restart from" "$work/chain/log.final" || fail "the final leg did not restart from a checkpoint"

cmp "$work/whole/sod/checkpoint/latest.chk" "$chain/checkpoint/latest.chk" || fail "final checkpoints differ"
cmp "$work/whole/sod/VTK/sod.pvd" "$chain/VTK/sod.pvd" || { diff "$work/whole/sod/VTK/sod.pvd" "$chain/VTK/sod.pvd"; fail "the .pvd series differ"; }
files=$(grep -o 'file="[^"]*"' "$chain/VTK/sod.pvd" | sed 's/file="\(.*\)"/\1/')
[ "$(echo "$files" | sort | uniq -d)" = "" ] || fail "a file is listed twice: $(echo "$files" | sort | uniq -d)"
n=0
for f in $files; do
  cmp "$work/whole/sod/VTK/$f" "$chain/VTK/$f" || fail "$f differs from the uninterrupted run's"
  n=$((n + 1))
done
[ "$n" -ge 20 ] || fail "only $n outputs listed"
[ "$(cd "$work/whole/sod/VTK" && ls)" = "$(cd "$chain/VTK" && ls)" ] || fail "the chain left other files in VTK/"
echo "kill chain ok: $n outputs and the final checkpoint identical to the uninterrupted run (one run ${wholeMs} ms, start-up ${startMs} ms)"
