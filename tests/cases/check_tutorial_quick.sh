#!/usr/bin/env bash
# A tutorial as a user takes it: the folder copied under another name to another place, its
# ./Allrun -quick called from yet another directory with the binaries on PATH; it must succeed and
# leave its main outputs. A pattern "py:PATTERN" is required only where /usr/bin/python3 has numpy
# and matplotlib (the plot scripts' needs).
#   check_tutorial_quick.sh BIN_DIR TUTORIAL_DIR WORK_DIR PATTERN...   (patterns relative to the copy)
set -euo pipefail
bin=$1 tutorial=$2 work=$3
shift 3
rm -rf "$work" && mkdir -p "$work/elsewhere"
copy=$work/elsewhere/myCopy
cp -r "$tutorial" "$copy"
(cd "$copy" && ./Allclean > /dev/null 2>&1) || true # a source tree that has been run
cd "$work"
PATH="$bin:$PATH" OMP_NUM_THREADS=1 "$copy/Allrun" -quick
python=0
/usr/bin/python3 -c "import numpy, matplotlib" 2> /dev/null && python=1
for pattern in "$@"; do
  if [[ $pattern == py:* ]]; then
    [ $python = 1 ] || { echo "no numpy/matplotlib: not checking ${pattern#py:}"; continue; }
    pattern=${pattern#py:}
  fi
  compgen -G "$copy/$pattern" > /dev/null || { echo "Allrun -quick did not write $pattern"; exit 1; }
  echo "written: $pattern"
done
echo "tutorial quick ok"
