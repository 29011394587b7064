#!/usr/bin/env bash
# check_deb.sh BUILD_DIR SCRATCH
# Builds the .deb from BUILD_DIR, checks its dependencies resolve on this Debian
# (apt-get install --simulate), unpacks it into SCRATCH/root, and from there runs the Sod tutorial
# and builds and runs the plugin tutorial (tutorials/plugins/customEOS) against its CMake package.
set -euo pipefail
build=$1 scratch=$2
rm -rf "$scratch" && mkdir -p "$scratch"
fail() { echo "check_deb.sh: FAILED: $*"; exit 1; }

(cd "$scratch" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch/cpack" >"$scratch/log.cpack" 2>&1) ||
  { tail -n 20 "$scratch/log.cpack"; fail "cpack"; }
deb=$(ls "$scratch"/cpack/shizuku_*.deb)
echo "built $(basename "$deb")"

depends=$(dpkg-deb -f "$deb" Depends)
for lib in libvtk9 libyaml-cpp libfmt libspdlog libmuparser libgomp1 python3-numpy; do
  [[ $depends == *"$lib"* ]] || fail "Depends lacks $lib: $depends"
done
contents=$(dpkg-deb -c "$deb")
for f in usr/bin/sphSolve usr/bin/sphInit usr/bin/sphSample usr/bin/sphStudy usr/bin/shizukuRender \
         usr/share/shizuku/paraview/render.py usr/include/shizuku/core/Particles.hpp \
         usr/lib/cmake/Shizuku/ShizukuConfig.cmake usr/share/shizuku/tutorials/shockTube/sod/Allrun \
         usr/share/shizuku/tutorials/plugins/customEOS/Murnaghan.cpp usr/share/shizuku/plot/plotProfiles.py \
         usr/share/shizuku/python/shizuku/__init__.py usr/lib/python3/dist-packages/shizuku.pth; do
  grep -q " \./$f\$" <<<"$contents" || fail "the package lacks /$f"
done
grep -Eq "/(VTK|postProcessing|checkpoint)/" <<<"$contents" && fail "the package carries tutorial output"

# Dependencies: apt resolves them from this machine's package lists without installing anything.
apt-get install --simulate "$deb" >"$scratch/log.apt" 2>&1 || { tail -n 20 "$scratch/log.apt"; fail "apt-get --simulate"; }
grep -q "^Inst shizuku " "$scratch/log.apt" || fail "apt-get --simulate would not install shizuku"

root=$scratch/root
dpkg -x "$deb" "$root"
[ "$(cat "$root/usr/lib/python3/dist-packages/shizuku.pth")" = /usr/share/shizuku/python ] ||
  fail "shizuku.pth does not point at /usr/share/shizuku/python"
export PATH="$root/usr/bin:$PATH"
sphSolve -version | grep -q "^Shizuku " || fail "sphSolve -version"

# Sod, from the tutorials the package installs, as a user copies them.
cp -r "$root/usr/share/shizuku/tutorials/shockTube/sod" "$scratch/sod"
(cd "$scratch/sod" && ./Allrun >log.Allrun 2>&1) || { tail -n 20 "$scratch/sod/log.Allrun"; fail "Sod Allrun"; }
grep -q "Open in ParaView: .*/VTK/sod.pvd" "$scratch/sod/log.Allrun" || fail "Sod did not finish"
/usr/bin/python3 - "$root/usr/share/shizuku/python" "$scratch/sod" <<'PY' || fail "Sod's result"
import sys
sys.path.insert(0, sys.argv[1])
import numpy as np
import shizuku
t, a = shizuku.Case(sys.argv[2]).frame()
x, rho = a["Points"][:, 0], a["Density"]
assert abs(t - 0.2) < 1e-12, t
assert abs(np.median(rho[(x > 0.4) & (x < 0.45)]) - 0.125) < 0.01, "right state"
assert abs(np.median(rho[(x > -0.45) & (x < -0.3)]) - 1.0) < 0.02, "left state"
PY

# The plugin tutorial against the unpacked package's CMake package.
cp -r "$root/usr/share/shizuku/tutorials/plugins/customEOS" "$scratch/customEOS"
(cd "$scratch/customEOS" && ./Allrun >log.Allrun 2>&1) || { tail -n 20 "$scratch/customEOS/log.Allrun"; fail "customEOS Allrun"; }
grep -q "Open in ParaView" "$scratch/customEOS/log.Allrun" || fail "customEOS did not finish"
echo "check_deb.sh: package ok"
