#!/usr/bin/env bash
# sphInit's equilibriumBody shape with the built binary, on a copy of tutorials/planets/polytrope:
# it reports the body it built (R = 1, M = 1 for the n = 1 polytrope of K = 2/pi, G = 1) and
# writes the particles; bad input is an input error (exit 2) naming the file, line and key: a 2D
# case, a region that also gives `material`, a layer mass fraction with centralDensity, an
# isothermal layer that never reaches its surface, a later region overlapping the body (its
# lattice points inside the body are skipped).
#   check_equilibriumBody.sh BIN_DIR TUTORIAL_DIR WORK_DIR
set -uo pipefail
bin=$1 tutorial=$2 work=$3
source "$(dirname "$0")/checks.sh"

rm -rf "$work" && mkdir -p "$work"
star=$work/star
cp -r "$tutorial" "$star"
rm -rf "$star/runs" "$star/quick"
out=$("$bin/sphInit" -case "$star" 2>&1)
check "sphInit exits 0" test $? = 0
check "it reports the n = 1 polytrope's radius and mass" has "$out" "R = 1, M = 1, rho_c = 0.785398"
check "3000 particles in the region" has "$out" "region star              3000 particles"
check "it wrote the particles" test -s "$star/0/particles.vtp"
out=$("$bin/sphSolve" -case "$star" -validate 2>&1)
check "sphSolve -validate accepts the case" test $? = 0

# refused CASE KEY TEXT: sphInit on the case exits 2 and names KEY and TEXT.
refused() {
  local what=$1 key=$2 text=$3 out
  out=$("$bin/sphInit" -case "$star" 2>&1)
  check "$what: input error (2)" test $? = 2
  check "$what: names $key" has "$out" "$key"
  check "$what: says '$text'" has "$out" "$text"
}
keep=$(cat "$star/system/initDict")
edit() { printf '%s\n' "$keep" > "$star/system/initDict"; sed -i "$1" "$star/system/initDict"; }

sed -i 's/^dimension: 3/dimension: 2/; s/domain: .*/domain: {min: [-4, -4], max: [4, 4], periodic: [false, false]}/' \
  "$star/system/sphSchemes"
refused "2D" "system/initDict:6: 'regions[0].shape.type'" "equilibriumBody is a 3D body"
cp "$tutorial/system/sphSchemes" "$star/system/sphSchemes"

edit 's/^  - name: star/  - name: star\n    material: gas/'
refused "material given" "'regions[0].material'" "remove 'material'"

edit 's/mass: 1$/centralDensity: 1/; s/{material: gas, K: 0.6366197723675814}/{material: gas, K: 0.6366, massFraction: 0.5}\n        - {material: gas, K: 0.6366}/'
refused "massFraction with centralDensity" "'regions[0].shape.layers[0].massFraction'" "needs the body's mass"

printf 'gas:\n  eos: {type: idealGas, gamma: 2}\niso:\n  eos: {type: isothermal, c0: 1}\n' > "$star/constant/materials"
edit 's/mass: 1$/centralDensity: 1/; s/{material: gas, K: 0.6366197723675814}/{material: iso}/'
refused "isothermal" "'regions[0].shape.layers[0].material'" "no surface"

# A box region after the body: its lattice points inside the body are skipped.
edit '$a\  - {shape: {type: box, min: [-2, -2, -2], max: [2, 2, 2]}, spacing: 0.5, material: gas, fields: {Density: 1e-3, InternalEnergy: 1}}'
out=$("$bin/sphInit" -case "$star" 2>&1)
check "a body then a box: sphInit exits 0" test $? = 0
check "the box keeps the 512 - 32 lattice points outside the unit sphere" has "$out" "480 particles"

if [ $fail = 0 ]; then echo "equilibriumBody ok"; fi
exit $fail
