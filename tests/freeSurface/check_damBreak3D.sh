#!/usr/bin/env bash
# The 3D dam break tutorial as a user runs it, quick mode (dx = 0.02 m, 0.3 s), from a copy under
# another name: its Allrun must finish, and its probes must show the flow it describes:
#   - the obstacle's upstream face is dry (P = 0) until the front arrives, then takes an impact
#     peak above the column's hydrostatic pressure rho g H0 = 1177 Pa between t = 0.18 and 0.28 s;
#   - the depth gauge in the column starts at the column's height 0.12 m and falls as it drains;
#   - the gauge in front of the obstacle is dry at first and under water at the end.
#   check_damBreak3D.sh <bin dir> <source dir> <scratch dir>
set -uo pipefail
bin=$1 src=$2 dir=$3/damBreak3DCopy
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$dir" && mkdir -p "$dir" && cp -r "$src/tutorials/freeSurface/damBreak3D/." "$dir"
(cd "$dir" && ./Allclean && PATH="$bin:$PATH" ./Allrun -quick) > "$3/damBreak3D.log" 2>&1 || {
  tail -30 "$3/damBreak3D.log"; fail "Allrun -quick failed"; }
tail -12 "$3/damBreak3D.log"
post=$dir/quick/postProcessing
P=$post/obstaclePressure/0/Pressure.csv D=$post/waterDepth/0/depth.csv
[ -f "$P" ] && [ -f "$D" ] || fail "no probe files in $post"
# Column 2: probe0 (z = 0.01) of the face; depth columns 2 (column, x = 0.5) and 4 (x = 0.2).
awk -F, 'NR > 1 && $1 < 0.15 && ($2 > 1 || $2 < -1) { print "FAIL: face wet at t = " $1 ": P = " $2; bad = 1 }
         NR > 1 && $2 > peak { peak = $2; at = $1 }
         END { if (bad) exit 1
               printf "obstacle face z = 0.01: peak %.0f Pa at t = %.4f s\n", peak, at
               if (!(peak > 1177 && at > 0.18 && at < 0.28)) { print "FAIL: no impact peak above rho g H0 in 0.18..0.28 s"; exit 1 }
               if (last < 0.3 - 1e-9) { print "FAIL: pressure rows end at " last; exit 1 } }
         { last = $1 }' "$P" || exit 1
awk -F, 'NR == 2 { first = $2 }
         NR > 1 && $1 < 0.1 && $4 > 1e-3 { print "FAIL: gauge x = 0.2 wet at t = " $1 ": " $4; bad = 1 }
         END { if (bad) exit 1
               printf "depth at x = 0.5: %.4f m -> %.4f m; at x = 0.2: %.4f m at t = %.3f s\n", first, column, front, last
               if (first < 0.115 || first > 0.125) { print "FAIL: column gauge does not start at 0.12 m"; exit 1 }
               if (!(column < 0.09)) { print "FAIL: the column did not drain"; exit 1 }
               if (!(front > 0.01)) { print "FAIL: no water in front of the obstacle at the end"; exit 1 } }
         { last = $1; column = $2; front = $4 }' "$D" || exit 1
# The README's table (damBreak3DTable.py) and the ParaView picture, where their tools are present.
if /usr/bin/python3 -c "import numpy, matplotlib" 2> /dev/null; then
  grep -q "^| front at x = 0.3 (gauge 1 wet, > 1 mm) | 0\.1" "$dir/quick/damBreak3D.md" || fail "no results table in quick/damBreak3D.md"
fi
for pv in pvbatch pvpython; do
  if command -v $pv > /dev/null && $pv -c "import paraview.simple" > /dev/null 2>&1; then
    /usr/bin/python3 "$src/tests/paraview/check_png.py" "$dir/quick/damBreak3D.png" 20 0.02 || fail "the ParaView picture"
    break
  fi
done
echo "damBreak3D ok"
