#!/usr/bin/env bash
# Standard SPH and Y-DISPH with a stiff liquid (Tait, c0 = 1400) at a free surface (issue #17
# item 3), on a small water drop (cases/liquidDrop):
# - standardSPH with tension: warned at start-up (-validate too) with the reason and the remedy,
#   and the run goes on although u of the surface particles falls below 0 (barotropic: u is not
#   checked); with noTension: true no warning, and it runs;
# - ydisph with a pressure floor: warned with Gamma = rho0 c0^2 / floor; it runs (the
#   reconciliation's kernel sum stays positive), with a time step below 1e-3 of the CFL step, as
#   its README says; ydisph with an ideal gas is not warned about.
#   check_liquidDrop.sh BIN_DIR SOURCE_DIR WORK_DIR
set -uo pipefail
bin=$1 src=$2 work=$3
source "$src/tests/cases/checks.sh"
export OMP_NUM_THREADS=1

fresh() { # a copy of the drop in $work/$1 with its particles
  rm -rf "${work:?}/$1" && mkdir -p "$work" && cp -r "$src/tests/freeSurface/cases/liquidDrop" "$work/$1"
  "$bin/sphInit" -case "$work/$1" > /dev/null
}

# Standard SPH, Tait with tension.
fresh tension
out=$("$bin/sphSolve" -case "$work/tension" -validate 2>&1)
check "standardSPH with tension: -validate accepts the case" test $? = 0
check "the warning names the material and the summation density at the surface" \
  has "$out" "standardSPH with material 'water' (tait (rho0 = 1000, c0 = 1400, gamma = 7)): at a free surface the summation density sum m W falls to about 0.6 rho0"
check "the warning gives the tension there and the remedies" has "$out" "gives P = -2.72e+08 (tension)"
check "the warning names noTension and volume" has "$out" "(tait: noTension: true) or use formulation volume"
out=$("$bin/sphSolve" -case "$work/tension" 2>&1)
rc=$?
check "standardSPH with tension runs: a barotropic material's u is not checked (exit 0)" test $rc = 0
check "it reaches the end time" has "$out" "End at t = 2e-05"
check "no stop on a negative internal energy" lacks "$out" "negative internal energy"
check "the run warns too" has "$out" "standardSPH with material 'water'"

# Standard SPH, Tait with noTension.
fresh noTension
"$bin/sphEdit" -case "$work/noTension" \
  "constant/materials:water.eos={type: tait, rho0: 1000, c0: 1400, gamma: 7, noTension: true}" > /dev/null
out=$("$bin/sphSolve" -case "$work/noTension" 2>&1)
check "standardSPH with noTension runs (exit 0)" test $? = 0
check "it reaches the end time" has "$out" "End at t = 2e-05"
check "and is not warned about" lacks "$out" "(tension)"

# Y-DISPH, Tait with a pressure floor of 200 Pa, for 1e-7 s.
fresh ydisph
"$bin/sphEdit" -case "$work/ydisph" "system/sphSchemes:formulation={type: ydisph, pressureFloor: 200}" \
  "system/controlDict:endTime=1.0e-7" > /dev/null
out=$("$bin/sphSolve" -case "$work/ydisph" -validate 2>&1)
check "ydisph with a liquid: -validate accepts the case" test $? = 0
check "the warning names the material and the floor's Gamma" \
  has "$out" "ydisph with material 'water' (tait (rho0 = 1000, c0 = 1400, gamma = 7)): P = 0 at rho0, so at a free surface p = sum Y W falls to the pressure floor 200, where Gamma = rho c^2 / p reaches rho0 c0^2 / floor = 9.8e+06"
check "the warning gives the reason and the remedy" has "$out" "cannot represent P -> 0. For a liquid with a free surface use formulation volume"
out=$("$bin/sphSolve" -case "$work/ydisph" 2>&1)
check "ydisph with a floor runs (exit 0)" test $? = 0
check "it reaches the end time" has "$out" "End at t = 1e-07"
check "the reconciliation's kernel sum stays positive" lacks "$out" "not positive in the EOS reconciliation"
# The CFL step 0.3 h / c0 with h = 1.5 dx = 0.075 is 1.6e-5; Y's limit keeps it below 1.6e-8
# (measured: at most 2.6e-9). A remedy for the collapse fails this check: then update the README.
largest=$(grep -o 'dt = [0-9.e+-]*' <<<"$out" | awk '{ print $3 }' | sort -g | tail -n 1)
check "its time step (largest $largest) stays below 1e-3 of the CFL step" \
  awk -v dt="${largest:-1}" 'BEGIN { exit !(dt > 0 && dt < 1.6e-8) }'

# Y-DISPH with a gas: nothing to warn about.
"$bin/sphEdit" -case "$work/ydisph" "constant/materials:water.eos={type: idealGas, gamma: 1.4}" > /dev/null
out=$("$bin/sphSolve" -case "$work/ydisph" -validate 2>&1)
check "ydisph with an ideal gas is valid" has "$out" "is valid"
check "and is not warned about" lacks "$out" "P = 0 at rho0"

if [ $fail = 0 ]; then echo "liquidDrop ok"; fi
exit $fail
