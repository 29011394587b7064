#!/usr/bin/env bash
# check_render.sh SHIZUKU_RENDER BIN_DIR SOURCE_DIR SOD_CASE SCRATCH
# shizukuRender headless on two cases, each picture checked not blank by check_png.py:
#   the Sod tutorial's output (1D, Density);
#   the still-tank tutorial at its own resolution run for 0.01 s (2D, Pressure), whose wall
#   particles must show in grey apart from the coloured water.
set -euo pipefail
render=$1 bin=$2 src=$3 sod=$4 scratch=$5
here=$(dirname "$(readlink -f "$0")")
rm -rf "$scratch" && mkdir -p "$scratch"
"$render" "$sod" --field Density --out "$scratch/sod.png"
/usr/bin/python3 "$here/check_png.py" "$scratch/sod.png" 20 0.01

tank=$scratch/tank
cp -r "$src/tutorials/freeSurface/stillTank" "$tank"
sed -i -e 's/^endTime:.*/endTime: 0.01/' -e 's/^writeInterval:.*/writeInterval: 0.01/' "$tank/system/controlDict"
"$bin/sphInit" -case "$tank" >"$tank/log.sphInit"
"$bin/sphSolve" -case "$tank" >"$tank/log.sphSolve" 2>&1
"$render" "$tank" --field Pressure --out "$scratch/tank.png"
/usr/bin/python3 "$here/check_png.py" "$scratch/tank.png" 20 0.05 0.01
echo "render ok"
