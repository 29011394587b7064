#!/usr/bin/env bash
# The model folders of tests/registration/models are registered and usable, with nothing but the
# folders added (see CMakeLists.txt here):
#   check_model_folders.sh SOLVER SPHINIT SOURCE_DIR WORK_DIR
set -euo pipefail
solver=$1 init=$2 source=$3 work=$4
here="$source/tests/registration"

# (a) -list shows both, under eos and effect, next to every built-in model (the expected names
#     read from the sources, as builtin_models_registered does).
bash "$source/tests/cases/check_registered.sh" "$solver" "$source/libraries" "$here/models"
"$solver" -list | grep -E "^  folderTestGas " || { echo "-list lacks folderTestGas"; exit 1; }
"$solver" -list | grep -E "^  folderTestPush " || { echo "-list lacks folderTestPush"; exit 1; }
"$solver" -help eos folderTestGas | grep -E "gamma" || { echo "-help eos folderTestGas lacks gamma"; exit 1; }

# (b) a case runs with both. sphInit is not linked with the test models: it builds the particles
#     from the same gas under its built-in name (the same P(rho, u) for the same gamma).
rm -rf "$work" && mkdir -p "$work"
cp -r "$here/case" "$work/case"
sed -i 's/type: folderTestGas/type: idealGas/' "$work/case/constant/materials"
"$init" -case "$work/case" > "$work/log.sphInit" 2>&1 || { cat "$work/log.sphInit"; echo "sphInit failed"; exit 1; }
cp "$here/case/constant/materials" "$work/case/constant/materials"
log="$work/log.sphSolve"
"$solver" -case "$work/case" > "$log" 2>&1 || { cat "$log"; echo "sphSolve failed"; exit 1; }
grep -E "^  material 0 .*: folderTestGas \(gamma = 1.4\)" "$log" || { cat "$log"; echo "the run does not use folderTestGas"; exit 1; }
grep -E "folderTestPush \(a = 2\)" "$log" || { cat "$log"; echo "the run does not use folderTestPush"; exit 1; }
# The pressure forces of the uniform periodic gas cancel: the push alone gives the total momentum
# M a t = 1 kg * 2 m/s^2 * 0.1 s (0 without it).
grep -E "^End at t = 0.1\b" "$log" || { cat "$log"; echo "the run did not end at t = 0.1"; exit 1; }
grep -E "^Conservation: .*momentum \(2\.000e-01\)" "$log" ||
  { grep "^Conservation" "$log"; echo "total momentum is not M a t = 0.2"; exit 1; }
# and the push's work M a^2 t^2 / 2 = 0.02 is the whole energy change (u stays 1, E0 = 1).
grep -E "^Conservation: total energy 1\.02 \(relative change 2\.000e-02\)" "$log" ||
  { grep "^Conservation" "$log"; echo "the energy gained is not the push's work 0.02"; exit 1; }
echo "model folders registered and used"
