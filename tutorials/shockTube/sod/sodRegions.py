#!/usr/bin/python3
"""FORMULATIONS.md's second table: where the L1 errors of each run sit. For three regions of the
tube at t = 0.2 (the contact, the rarefaction, the shock) the contribution of the region to the
L1 error of sphSample, sum over the region's rows of w |f - f_exact| divided by the sum of w
over all rows: the three contributions and the rest add up to the run's L1.

    sodRegions.py LABEL=RUN_DIR [LABEL=RUN_DIR ...]

Each RUN_DIR is a case that sphSample has sampled; its last postProcessing/sample/<name>_<k>.csv
is read with the project's Python reader (python/shizuku, installed next to sphSolve).
"""
import glob
import os
import re
import shutil
import sys

import numpy as np

solver = shutil.which("sphSolve")
if solver:
    sys.path.insert(0, os.path.join(os.path.dirname(solver), "..", "share", "shizuku", "python"))
from shizuku import Case  # noqa: E402

# (column, first x, end x, heading): the regions of the exact solution at t = 0.2.
REGIONS = [("Pressure", 0.14, 0.23, "P over the contact (0.14 ≤ x < 0.23)"),
           ("Density", -0.27, 0.0, "ρ over the rarefaction (-0.27 ≤ x < 0)"),
           ("Density", 0.33, 0.38, "ρ over the shock (0.33 ≤ x < 0.38)")]


def lastSample(case):
    """postProcessing-relative path of the sample with the highest output index."""
    samples = [f for f in case.csvFiles() if re.match(r"sample/.*_\d+\.csv$", f)]
    if not samples:
        sys.exit(f"sodRegions.py: {case.directory} has no postProcessing/sample/<name>_<k>.csv (run sphSample)")
    return max(samples, key=lambda f: int(re.search(r"_(\d+)\.csv$", f).group(1)))


def contributions(directory):
    case = Case(directory)
    s = case.csv(lastSample(case))
    x, w = s["x"], s["weight"]
    def contribution(f, a, b):
        inside = (x >= a) & (x < b)
        return np.sum(w[inside] * np.abs(s[f] - s[f + "Exact"])[inside]) / np.sum(w)

    return [contribution(f, a, b) for f, a, b, _ in REGIONS]


def main():
    runs = [arg.split("=", 1) for arg in sys.argv[1:]]
    if not runs or any(len(r) != 2 for r in runs):
        sys.exit(__doc__)
    print("| formulation | " + " | ".join(r[3] for r in REGIONS) + " |")
    print("|---|" + "---|" * len(REGIONS))
    for label, directory in runs:
        print(f"| {label} | " + " | ".join(f"{c:.1e}" for c in contributions(directory)) + " |")


if __name__ == "__main__":
    main()
