#!/usr/bin/env bash
# selfGravity with the built binaries: a cold, uniform, self-gravitating ball of 1021 particles
# (G = M = R = 1, u = 0.05, gamma 5/3, standard SPH with viscosity) collapses for 0.9 of its
# free-fall time (t_ff = 1.11); the run's final report must show the total energy (kinetic +
# thermal + the tree's potential 1/2 sum m phi) conserved within the stated bounds, with global
# and individual time steps, softening from h or fixed. A periodic domain is refused with the
# reason.
#   check_selfGravity.sh BIN_DIR WORK_DIR
set -uo pipefail
bin=$1 work=$2
source "$(dirname "$0")/checks.sh"

rm -rf "$work" && mkdir -p "$work/ball/system" "$work/ball/constant"
ball=$work/ball
cat > "$ball/system/controlDict" <<'END'
endTime: 1.0
writeControl: none
END
cat > "$ball/system/sphSchemes" <<'END'
dimension: 3
formulation: {type: standardSPH}
kernel: {type: cubicSpline}
smoothingLength: {eta: 1.2}
integrator: {type: leapfrog, cfl: 0.3}
domain: {min: [-2, -2, -2], max: [2, 2, 2], periodic: [false, false, false]}
END
cat > "$ball/system/initDict" <<'END'
regions:
  - shape: {type: sphere, centre: [0, 0, 0], radius: 1}
    spacing: 0.16
    material: gas
    fields: {Density: 0.2387324146, InternalEnergy: 0.05, Velocity: [0, 0, 0]}
END
cat > "$ball/constant/materials" <<'END'
gas:
  eos: {type: idealGas, gamma: 1.6666666666666667}
END
"$bin/sphInit" -case "$ball" > /dev/null
physics() { printf 'viscosity: {type: artificialViscosity, alpha: 1.0, beta: 2.0}\ngravity: {type: selfGravity%s}\n' "$1" > "$ball/constant/physics"; }

# run LABEL BOUND: runs the ball, checks exit 0, |relative energy change| < BOUND and that the
# total includes the potential energy (about -0.54; kinetic + thermal alone would be +0.05).
run() {
  local label=$1 bound=$2 log
  log=$(OMP_NUM_THREADS=1 "$bin/sphSolve" -case "$ball" 2>&1)
  check "$label: sphSolve exits 0" test $? = 0
  local line
  line=$(grep '^Conservation:' <<<"$log")
  echo "$label: $line"
  local total change
  total=$(sed -E 's/.*total energy ([-0-9.e+]+) .*/\1/' <<<"$line")
  change=$(sed -E 's/.*relative change ([-0-9.e+]+)\).*/\1/' <<<"$line")
  check "$label: the total energy includes the potential (E = $total < -0.5)" \
    awk -v e="$total" 'BEGIN { exit !(e + 0 < -0.5) }'
  check "$label: |relative energy change| = $change < $bound" \
    awk -v c="$change" -v b="$bound" 'BEGIN { if (c < 0) c = -c; exit !(c + 0 < b + 0) }'
}

# Softening from h with its dphi/dh terms (the default), and a fixed softening: the forces are
# the gradient of the potential, so energy is conserved to the integrator's accuracy (measured
# 5.0e-4 and 4.4e-4 with global steps, 6.6e-4 and 5.7e-4 with individual ones).
for softening in "from h|" "fixed epsilon 0.3|, epsilon: 0.3"; do
  physics "${softening#*|}"
  run "softening ${softening%|*}, global steps" 2e-3
  sed -i 's/cfl: 0.3}/cfl: 0.3, individualTimeSteps: {}}/' "$ball/system/sphSchemes"
  run "softening ${softening%|*}, individual steps" 2e-3
  sed -i 's/, individualTimeSteps: {}}/}/' "$ball/system/sphSchemes"
done
# Without the h terms the potential changes with h (which shrinks in the collapse) and no force
# accounts for it: the energy drifts (measured -1.19e-2), which the h terms remove.
physics ", hTerms: false"
log=$(OMP_NUM_THREADS=1 "$bin/sphSolve" -case "$ball" 2>&1)
change=$(grep '^Conservation:' <<<"$log" | sed -E 's/.*relative change ([-0-9.e+]+)\).*/\1/')
echo "softening from h without its h terms: relative energy change $change"
check "without the h terms the energy drifts by more than 5e-3 (the terms matter)" \
  awk -v c="$change" 'BEGIN { if (c < 0) c = -c; exit !(c + 0 > 5e-3) }'

# A periodic domain is refused with the reason, by -validate as by the run.
sed -i 's/periodic: \[false, false, false\]/periodic: [true, false, true]/' "$ball/system/sphSchemes"
out=$("$bin/sphSolve" -case "$ball" -validate 2>&1)
check "a periodic domain is an input error (2)" test $? = 2
check "the refusal names the entry" has "$out" "constant/physics:2: 'gravity.type'"
check "the refusal names the domain and its periodic directions" has "$out" "system/sphSchemes 'domain.periodic' makes x, z periodic"
check "the refusal says why" has "$out" "no periodic images"

out=$("$bin/sphSolve" -help effect selfGravity 2>&1)
check "-help effect selfGravity lists theta, G and epsilon" bash -c 'grep -q theta <<<"$1" && grep -q epsilon <<<"$1" && grep -qw G <<<"$1"' _ "$out"

if [ $fail = 0 ]; then echo "selfGravity ok"; fi
exit $fail
