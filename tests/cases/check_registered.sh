#!/usr/bin/env bash
# Every built-in model must be visible from the built sphSolve binary: libraries that hold only
# self-registering objects are silently dropped by the linker's --as-needed unless referenced.
set -u
bin="$1"
listing=$("$bin" -list) || { echo "sphSolve -list failed"; exit 1; }
missing=0
for name in cubicSpline quinticSpline wendlandC2 wendlandC4 \
            idealGas isothermal polytropic linear tait stiffenedGas tillotson \
            standardSPH disph ydisph volume \
            artificialViscosity cooling densityDiffusion heating laminarViscosity uniformGravity walls \
            leapfrog rk2 box boxWalls sphere riemann sedov gresho hydrostaticColumn probes; do
  if ! grep -qE "^  $name( |$)" <<<"$listing"; then
    echo "not registered in $bin: $name"
    missing=1
  fi
done
[ $missing -eq 0 ] && echo "all built-in models registered"
exit $missing
