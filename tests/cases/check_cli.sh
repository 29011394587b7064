#!/usr/bin/env bash
# The applications' command lines as README.md documents them: -help shows the program's name and
# the single-dash forms; -help FAMILY [NAME]; an unknown model name hints at a missing plugin
# library; gravity along a periodic direction is warned about; the progress line shows the time
# step the criteria chose and says when one was shortened to land on an output.
#   check_cli.sh BIN_DIR SOURCE_DIR WORK_DIR
set -uo pipefail
bin=$1 src=$2 work=$3
source "$(dirname "$0")/checks.sh"

help=$("$bin/sphSolve" -help 2>&1)
check "sphSolve -help exits 0" test $? = 0
check "the usage line names sphSolve" has "$help" "Usage: sphSolve [OPTIONS] [case_dir]"
check "-help shows -case DIR" has "$help" "-case DIR"
check "-help shows -help [FAMILY [NAME]]" has "$help" "-help [FAMILY [NAME]]"
check "-help shows no CLI11 double-dash names" lacks "$help" "--help-model"
check "-help shows no -c,--case" lacks "$help" "--case"
for app in sphInit sphSample sphStudy sphEdit; do
  out=$("$bin/$app" -help 2>&1)
  check "$app -help names $app" has "$out" "Usage: $app [OPTIONS]"
  check "$app -help shows -case DIR" has "$out" "-case DIR"
done
out=$("$bin/sphSolve" -help eos 2>&1)
check "-help eos lists the EOS" has "$out" "idealGas"
out=$("$bin/sphSolve" -help eos idealGas 2>&1)
check "-help eos idealGas prints its parameters" has "$out" "gamma"
out=$("$bin/sphSolve" -help eos myEos 2>&1)
rc=$?
check "-help eos myEos fails with 2" test $rc = 2
check "-help eos myEos hints at a plugin library" has "$out" "If 'myEos' comes from a plugin library"

rm -rf "$work" && mkdir -p "$work"
cp -r "$src/tutorials/shockTube/sod" "$work/tube"
(cd "$work/tube" && ./Allclean > /dev/null)
"$bin/sphInit" -case "$work/tube" > /dev/null
"$bin/sphEdit" -case "$work/tube" "constant/materials:gas.eos={type: myEos}" > /dev/null
out=$("$bin/sphSolve" -case "$work/tube" -validate 2>&1)
rc=$?
check "an unknown eos type is an input error (2)" test $rc = 2
check "the error names the file and the type" has "$out" "constant/materials"
check "the error hints at a plugin the case does not list" has "$out" "list it in system/controlDict (libs:"

# Gravity along the periodic tube: warned, with the reason.
cp -r "$src/tutorials/shockTube/sod" "$work/gravity"
(cd "$work/gravity" && ./Allclean > /dev/null)
echo "gravity: {type: uniformGravity, g: [-1]}" >> "$work/gravity/constant/physics"
"$bin/sphInit" -case "$work/gravity" > /dev/null
out=$("$bin/sphSolve" -case "$work/gravity" -validate 2>&1)
check "gravity along a periodic direction is accepted" test $? = 0
check "gravity along a periodic direction is warned about" has "$out" "not defined across the wrap"
cp -r "$src/tutorials/freeSurface/stillTank" "$work/tank"
(cd "$work/tank" && ./Allclean > /dev/null)
"$bin/sphInit" -case "$work/tank" > /dev/null
out=$("$bin/sphSolve" -case "$work/tank" -validate 2>&1)
check "gravity across non-periodic walls is not warned about" lacks "$out" "wrap"

# The progress line: the chosen dt, and a step shortened to land on an output marked as such.
cp -r "$src/tutorials/shockTube/sod" "$work/progress"
(cd "$work/progress" && ./Allclean > /dev/null)
for r in 0 1; do "$bin/sphEdit" -case "$work/progress" "system/initDict:regions[$r].particleMass=4.4444444444444444e-3" > /dev/null; done
"$bin/sphInit" -case "$work/progress" > /dev/null
log=$(OMP_NUM_THREADS=1 "$bin/sphSolve" -case "$work/progress" 2>&1)
check "sphSolve runs the coarse tube" test $? = 0
short=$(grep -m1 "shortened to land on the output time" <<<"$log")
check "a shortened step is marked" test -n "$short"
# dt = CHOSEN (this step TAKEN, ...): the chosen step is the larger.
check "the dt shown is the chosen one, larger than the step taken" \
  awk -v l="$short" 'BEGIN { split(l, a, /dt = | \(this step |, shortened/); exit !(a[2] + 0 > a[3] + 0) }'
check "progress lines before the run has settled say ETA --" has "$log" "ETA --"
# No ETA before 2 s of wall time (EtaEstimate::settleSeconds): asserted when the run took less
# than that (its "total" stage), which a loaded machine or a sanitizer build need not give.
wall=$(awk '$1 == "total" { print $2 }' <<<"$log")
if awk -v w="$wall" 'BEGIN { exit !(w + 0 < 1.5) }'; then
  check "no ETA before the run has settled (a $wall s run)" bash -c '! grep -E "^step.*ETA [0-9]" <<<"$1"' _ "$log"
else
  echo "skipped: no-ETA check (the run took $wall s, more than the 2 s before an ETA)"
fi
[ $fail = 0 ] && echo "cli ok"
exit $fail
