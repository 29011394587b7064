#!/usr/bin/python3
"""The README's results table of the 3D dam break from a run's probe files: when the front
reaches the gauges and the obstacle's face, the impact peak on the face, the mean face pressure
over two windows, the water in the box's lee and the column's depth.

    damBreak3DTable.py RUN_DIR [LABEL]

Reads RUN_DIR/postProcessing/obstaclePressure/0/Pressure.csv (probe0..2: the face at z = 0.01,
0.02, 0.03 m) and waterDepth/0/depth.csv (gauge0..3 at x = 0.5, 0.3, 0.2, 0.06 m) with the
project's Python reader (python/shizuku, installed next to sphSolve) and prints a markdown table
of one column. A gauge is wet above 1 mm of water, the face above 1 Pa at z = 0.01 m.
"""
import os
import shutil
import sys

import numpy as np

solver = shutil.which("sphSolve")
if solver:
    sys.path.insert(0, os.path.join(os.path.dirname(solver), "..", "share", "shizuku", "python"))
from shizuku import readCsv  # noqa: E402

WET_DEPTH, WET_PRESSURE = 1e-3, 1.0
WINDOWS = [(0.25, 0.3), (0.3, 0.4)]


def first(t, wet):
    return f"{t[np.argmax(wet)]:.3f} s" if wet.any() else "not reached"


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    run = sys.argv[1]
    label = sys.argv[2] if len(sys.argv) > 2 else os.path.basename(os.path.abspath(run))
    p = readCsv(os.path.join(run, "postProcessing", "obstaclePressure", "0", "Pressure.csv"))
    d = readCsv(os.path.join(run, "postProcessing", "waterDepth", "0", "depth.csv"))
    tp, td = p["time"], d["time"]
    face = [p[f"probe{k}"] for k in range(3)]
    rows = [("front at x = 0.3 (gauge 1 wet, > 1 mm)", first(td, d["gauge1"] > WET_DEPTH)),
            ("front at x = 0.2 (gauge 2 wet)", first(td, d["gauge2"] > WET_DEPTH)),
            ("face wet (P > 1 Pa at z = 0.01)", first(tp, face[0] > WET_PRESSURE))]
    k = int(np.argmax(face[0]))
    rows.append(("impact peak on the face (samples)",
                 ", ".join(f"{f.max() / 1e3:.3g}" for f in face) + f" kPa at z = 0.01, 0.02, 0.03 (z = 0.01 at t = {tp[k]:.3f} s)"))
    for a, b in WINDOWS:
        inside = (tp >= a) & (tp < b)
        covered = tp[-1] >= b * (1 - 1e-9)
        value = ", ".join(f"{f[inside].mean() / 1e3:.2f}" for f in face) + " kPa" if covered else f"(run ends at {tp[-1]:.3g} s)"
        rows.append((f"mean face pressure, {a:g}–{b:g} s", value))
    lee = d["gauge3"]
    rows.append(("water in the box's lee (gauge 3 wet)",
                 first(td, lee > WET_DEPTH) + (f", peak depth {lee.max():.3f} m at {td[np.argmax(lee)]:.3f} s"
                                               if (lee > WET_DEPTH).any() else "")))
    rows.append(("column depth (gauge 0)", f"{d['gauge0'][0]:.3f} m → {d['gauge0'][-1]:.3f} m at {td[-1]:.3g} s"))
    print(f"| | {label} |")
    print("|---|---|")
    for name, value in rows:
        print(f"| {name} | {value} |")


if __name__ == "__main__":
    main()
