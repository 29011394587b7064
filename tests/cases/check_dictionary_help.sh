#!/usr/bin/env bash
# Every case dictionary is declared: `sphSolve -help DICTIONARY` (and `sphStudy -help studyDict`)
# prints its keys with their types, defaults and ranges, as `-help eos tait` prints a model. And
# `sphSolve -validate` makes the start-up checks the run makes, refusing with the run's message:
# disph with a Tait EOS and an unknown wall material (which -validate passed while the run refused
# them), Adami walls with disph.
#   check_dictionary_help.sh BIN_DIR SOURCE_DIR WORK_DIR
set -uo pipefail
bin=$1 src=$2 work=$3
source "$(dirname "$0")/checks.sh"
# A key's line of the table: name, type and default in that order (describeParams' columns).
row() { grep -qE -- "^ +$2 +$3 +default $4( |$)" <<<"$1"; }

out=$("$bin/sphSolve" -help controlDict 2>&1)
check "-help controlDict exits 0" test $? = 0
check "controlDict names its file" has "$out" "controlDict (system/controlDict)"
check "endTime: a required real >= 0" row "$out" endTime real "required +\(>= 0\)"
check "writeControl: a word, default runTime, its choices" row "$out" writeControl word "runTime +\(one of runTime, timeStep, none\)"
check "threads: an integer, default 0, its range" row "$out" threads integer "0 +\(>= 0 and <= 1024\)"
check "startFrom is declared" row "$out" startFrom word startTime
check "libs: a list of words" row "$out" libs "list of words" "\[\]"

out=$("$bin/sphSolve" -help sphSchemes 2>&1)
check "-help sphSchemes exits 0" test $? = 0
check "dimension: a required integer 1 to 3" row "$out" dimension integer "required +\(>= 1 and <= 3\)"
check "formulation: a required model, pointing to -help formulation" row "$out" formulation "formulation \{type: ...\}" required
check "formulation points to its family's help" has "$out" "(its parameters: -help formulation NAME)"
check "the domain's keys are listed under it" row "$out" periodic "list of bools" "\[false, ...\]"
check "domain min is a required list of reals" row "$out" min "list of reals" required
check "smoothingLength's keys are listed under it" row "$out" eta real 1.2

out=$("$bin/sphSolve" -help materials 2>&1)
check "-help materials exits 0" test $? = 0
check "a material's eos: a required eos model" row "$out" eos "eos \{type: ...\}" required

out=$("$bin/sphSolve" -help initDict 2>&1)
check "-help initDict exits 0" test $? = 0
check "regions: a list of dictionaries" row "$out" regions "list of dicts" "\[\]"
check "a region's lattice: cubic or hexagonal" row "$out" lattice word "cubic +\(one of cubic, hexagonal\)"
check "a region's shape is a region model" row "$out" shape "region \{type: ...\}" required
check "a region's fields: Density required" row "$out" Density word required

out=$("$bin/sphSolve" -help sampleDict 2>&1)
check "-help sampleDict exits 0" test $? = 0
check "errors' weight: particle or volume" row "$out" weight word "particle +\(one of particle, volume\)"
check "the exact solution is an exact model" row "$out" exact "exact \{type: ...\}" required

out=$("$bin/sphStudy" -help studyDict 2>&1)
check "sphStudy -help studyDict exits 0" test $? = 0
check "parallel: default cores / threads, its range" row "$out" parallel integer "cores / threads +\(>= 1 and <= 1024\)"
check "case: required" row "$out" case word required
check "axes' values' label: required" row "$out" label word required

out=$("$bin/sphSolve" -help contrlDict 2>&1)
check "a misspelt dictionary is refused with 2" test $? = 2
check "a misspelt dictionary gets a suggestion" has "$out" "did you mean 'controlDict'"
out=$("$bin/sphSolve" -help eos tait 2>&1)
check "-help eos tait still prints the model" has "$out" "rho0"

# -validate and the run refuse disph with a Tait EOS with one message (sphInit with the ideal
# gas the tube was made for, then the EOS changed).
rm -rf "$work" && mkdir -p "$work"
cp -r "$src/tutorials/shockTube/sod" "$work/tait"
(cd "$work/tait" && ./Allclean > /dev/null)
"$bin/sphInit" -case "$work/tait" > /dev/null
"$bin/sphEdit" -case "$work/tait" "system/sphSchemes:formulation={type: disph}" \
  "constant/materials:gas.eos={type: tait, rho0: 1, c0: 10}" > /dev/null
# The error line of each (the run logs its pipeline before it; -validate prints it).
refusal() { grep '^Input error: ' <<<"$1"; }
validate=$("$bin/sphSolve" -case "$work/tait" -validate 2>&1)
rc=$?
check "-validate refuses disph with tait (2)" test $rc = 2
check "the refusal names sphSchemes' formulation and the EOS" \
  grep -qE "^Input error: .*/system/sphSchemes:[0-9]+: 'formulation.type': formulation disph needs an ideal-gas EOS" <<<"$validate"
check "the refusal names the material and points to ydisph" has "$validate" "material 'gas' uses tait (rho0 = 1, c0 = 10, gamma = 7): use ydisph"
run=$(OMP_NUM_THREADS=1 "$bin/sphSolve" -case "$work/tait" 2>&1)
check "the run refuses it too (2)" test $? = 2
check "-validate's message is the run's" test "$(refusal "$validate")" = "$(refusal "$run")"
check "the run wrote no output" test ! -e "$work/tait/VTK"

# Adami walls with disph: refused alike.
cp -r "$src/tutorials/freeSurface/stillTank" "$work/tank"
(cd "$work/tank" && ./Allclean > /dev/null)
"$bin/sphInit" -case "$work/tank" > /dev/null
"$bin/sphEdit" -case "$work/tank" "system/sphSchemes:formulation={type: disph}" > /dev/null
validate=$("$bin/sphSolve" -case "$work/tank" -validate 2>&1)
check "-validate refuses Adami walls with disph" has "$validate" "Adami walls need a formulation"
run=$(OMP_NUM_THREADS=1 "$bin/sphSolve" -case "$work/tank" 2>&1)
check "the run refuses the walls with an input error" test -n "$(refusal "$run")"
check "-validate's walls message is the run's" test "$(refusal "$validate")" = "$(refusal "$run")"
# A wall material constant/materials does not define: found at the first evaluation, which
# -validate never made; now refused by both, with the run's message.
cp -r "$src/tutorials/freeSurface/stillTank" "$work/wal"
(cd "$work/wal" && ./Allclean > /dev/null)
"$bin/sphInit" -case "$work/wal" > /dev/null
"$bin/sphEdit" -case "$work/wal" "constant/physics:walls.material=wal" > /dev/null
validate=$("$bin/sphSolve" -case "$work/wal" -validate 2>&1)
check "-validate refuses an unknown wall material (2)" test $? = 2
check "the refusal names the key and suggests the material" \
  grep -qE "^Input error: .*constant/physics:[0-9]+: 'walls.material': unknown material 'wal' \(did you mean 'wall'\?\)" <<<"$validate"
run=$(OMP_NUM_THREADS=1 "$bin/sphSolve" -case "$work/wal" 2>&1)
check "the run refuses it (2)" test $? = 2
check "-validate's material message is the run's" test "$(refusal "$validate")" = "$(refusal "$run")"
[ $fail = 0 ] && echo "dictionary help ok"
exit $fail
