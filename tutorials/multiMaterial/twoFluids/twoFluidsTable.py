#!/usr/bin/python3
"""The README's table for the two-fluid case: at the first and the last output, the largest
|P - P0|/P0 of each material at the interfaces (within 0.05 of y = 0.25 or 0.75) and in the
bulk, and the largest speed; then whether a gas particle is inside the liquid layer.

    twoFluidsTable.py CASE_DIR [--p0 1]

The .vtp reader is the project's Python reader (python/shizuku), installed next to sphSolve
(share/shizuku/python).
"""
import argparse
import glob
import os
import shutil
import sys

import numpy as np

solver = shutil.which("sphSolve")
if solver:
    sys.path.insert(0, os.path.join(os.path.dirname(solver), "..", "share", "shizuku", "python"))
from shizuku import readPvd, readVtp  # noqa: E402

INTERFACES, BAND = (0.25, 0.75), 0.05
LIQUID, GAS = 0, 1


def row(arrays, p0):
    y = arrays["Points"][:, 1]
    dev = np.abs(arrays["Pressure"] - p0) / p0
    near = np.min([np.abs(y - yi) for yi in INTERFACES], axis=0) < BAND
    cells = []
    for m in (LIQUID, GAS):
        mine = arrays["Material"] == m
        cells.append(f"{dev[mine & near].max():.2f} / {dev[mine & ~near].max():.2f}")
    speed = np.sqrt((arrays["Velocity"] ** 2).sum(axis=1)).max()
    return cells, speed


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("--p0", type=float, default=1.0)
    args = ap.parse_args()
    pvd = glob.glob(os.path.join(args.case, "VTK", "*.pvd"))
    if not pvd:
        raise SystemExit(f"{args.case}: no VTK/*.pvd")
    series = readPvd(pvd[0])
    print("| t | max \\|P-P0\\|/P0 liquid, interface / bulk | gas, interface / bulk | max \\|v\\| |")
    print("|---|---|---|---|")
    for t, path in (series[0], series[-1]):
        _, arrays = readVtp(path)
        (liquid, gas), speed = row(arrays, args.p0)
        print(f"| {t:g} | {liquid} | {gas} | {speed:.2g} |")
    _, arrays = readVtp(series[-1][1])
    y = arrays["Points"][:, 1]
    mixed = int(((arrays["Material"] == GAS) & (y > INTERFACES[0]) & (y < INTERFACES[1])).sum())
    print(f"\nGas particles inside the liquid layer at t = {series[-1][0]:g}: {mixed}")


if __name__ == "__main__":
    main()
