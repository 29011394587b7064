#!/usr/bin/env bash
# The customEOS tutorial as an out-of-tree user does it, against the installed framework:
# build the plugin, see it in -list, run the case with it, and check the physics of the output.
#   plugin_murnaghan.sh CMAKE SOURCE_DIR PREFIX WORK_DIR CHECKER
set -euo pipefail
cmake=$1 source=$2 prefix=$3 work=$4 checker=$5
tutorial="$source/tutorials/plugins/customEOS"
rm -rf "$work" && mkdir -p "$work"
# The case's libs: [../build/libmurnaghanEOS.so] then names $work/build.
"$cmake" -S "$tutorial" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" > "$work/log.cmake" 2>&1 &&
  "$cmake" --build "$work/build" >> "$work/log.cmake" 2>&1 || { cat "$work/log.cmake"; echo "plugin build failed"; exit 1; }
plugin="$work/build/libmurnaghanEOS.so"

# (a) the plugin's model is listed next to the built-in ones
"$prefix/bin/sphSolve" -lib "$plugin" -list | grep -E "^  murnaghan " || { echo "-list lacks murnaghan"; exit 1; }

# (b) the run ends and used the plugin's EOS
cp -r "$tutorial/case" "$work/case"
rm -rf "$work/case/0" "$work/case/VTK" "$work/case/checkpoint" "$work/case"/log.*   # a source tree that has been run
"$prefix/bin/sphInit" -case "$work/case"

# (a2) with -case, -list and -help load the case's libs: (no -lib needed)
"$prefix/bin/sphSolve" -case "$work/case" -list | grep -E "^  murnaghan " || { echo "-case -list lacks murnaghan"; exit 1; }
"$prefix/bin/sphSolve" -case "$work/case" -help eos murnaghan | grep -E "K0" ||
  { echo "-case -help eos murnaghan does not print its parameters"; exit 1; }
# (a3) a name that none of the listed plugin libraries provides says so
cp -r "$work/case" "$work/misspelt"
sed -i 's/type: murnaghan/type: murnagham/' "$work/misspelt/constant/materials"
out=$("$prefix/bin/sphSolve" -case "$work/misspelt" -validate 2>&1) && { echo "a misspelt plugin model was accepted"; exit 1; }
grep -F "None of the loaded plugin libraries" <<<"$out" || { echo "$out"; echo "no hint at the plugin libraries"; exit 1; }
log="$work/case/log.sphSolve"
"$prefix/bin/sphSolve" -case "$work/case" > "$log" 2>&1 || { cat "$log"; echo "sphSolve failed"; exit 1; }
grep -E "^  material 0 .*: murnaghan \(" "$log" || { cat "$log"; echo "the pipeline does not name murnaghan"; exit 1; }
grep -E "^  plugin .*libmurnaghanEOS.so" "$log" || { echo "the pipeline does not name the plugin"; exit 1; }
grep -E "^End at t = " "$log"
grep -E "^Conservation:" "$log"

# (c) P of every output particle is Murnaghan's P of its density (parameters as in the case)
param() { grep "type: murnaghan" "$work/case/constant/materials" | sed -n "s/.*[{ ,]$1: *\([^,} ]*\).*/\1/p"; }
last=$(ls "$work/case/VTK"/case_*.vtp | sort -V | tail -1)
"$checker" murnaghan "$last" 1 "$(param rho0)" "$(param K0)" "$(param n)"
