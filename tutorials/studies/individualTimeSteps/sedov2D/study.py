#!/usr/bin/python3
"""Table of the individual-time-step study: for each run directory, the relative energy error and
the wall time from log.sphSolve, sub-steps and particle-updates from its Work line, and the
shock radius from the final VTK output (density peak: shell means of a quarter spacing, a
parabola through the highest shell and its neighbours), against R = xi0 (E t^2 / rho0)^(1/4).

    study.py <installed plot dir (share/shizuku/plot)> <runs dir> <variant> ...
"""
import glob
import math
import os
import re
import sys

import numpy as np

# The reader python/shizuku is installed beside the plot folder (share/shizuku/python).
sys.path[:0] = [os.path.join(sys.argv[1], d) for d in ("../python", "../../python")]
from shizuku import readPvd, readVtp  # noqa: E402

XI0, E0, RHO0, SPACING = 1.15379, 1.0, 1.0, 1.0 / 128


def peak_radius(arrays, spacing, rmax=0.48):
    x = arrays["Points"]
    r = np.sqrt((x ** 2).sum(axis=1))
    rho = arrays["Density"]
    b = 0.25 * spacing
    nb = int(rmax / b) + 1
    inside = r < rmax
    idx = (r[inside] / b).astype(int)
    total = np.bincount(idx, weights=rho[inside], minlength=nb)
    count = np.bincount(idx, minlength=nb)
    mean = np.where(count >= 3, total / np.maximum(count, 1), 0.0)
    best = int(np.argmax(mean))
    radius = (best + 0.5) * b
    if 0 < best < nb - 1 and count[best - 1] >= 3 and count[best + 1] >= 3:
        a, m, c = mean[best - 1], mean[best], mean[best + 1]
        if a - 2 * m + c < 0:
            radius += 0.5 * b * (a - c) / (a - 2 * m + c)
    return radius, rho.max()


def measure(run):
    log = open(os.path.join(run, "log.sphSolve")).read()
    energy = float(re.search(r"relative change ([-+0-9.e]+)\)", log).group(1))
    wall = float(re.search(r"^\s*total\s+([0-9.]+)", log, re.M).group(1))
    steps = int(re.search(r"after (\d+) steps", log).group(1))
    updates = int(re.search(r"(\d+) particle-updates", log).group(1))
    particles = int(re.search(r"Work: (\d+) particles", log).group(1))
    builds = int(re.search(r"pair list built (\d+) times", log).group(1))
    stages = {m.group(1).strip(): float(m.group(2))
              for m in re.finditer(r"^  (neighbour search|smoothing length|effect viscosity|forces|integration)\s+([0-9.]+)", log, re.M)}
    t, path = readPvd(glob.glob(os.path.join(run, "VTK", "*.pvd"))[0])[-1]
    _, arrays = readVtp(path)
    radius, peak = peak_radius(arrays, SPACING)
    exact = XI0 * (E0 * t * t / RHO0) ** 0.25
    return dict(energy=energy, wall=wall, steps=steps, updates=updates, particles=particles, builds=builds,
                radius=radius / exact - 1, peak=peak, stages=stages, t=t)


def main():
    runs, variants = sys.argv[2], sys.argv[3:]
    rows = {v: measure(os.path.join(runs, v)) for v in variants}
    base = rows[variants[0]]
    print("| run | ΔE/E | R/R_exact - 1 | peak ρ | steps | particle-updates | wall s | speed-up | "
          "wall s without the neighbour search | speed-up without it | list builds |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for v in variants:
        r = rows[v]
        rest = r["wall"] - r["stages"].get("neighbour search", 0.0)
        base_rest = base["wall"] - base["stages"].get("neighbour search", 0.0)
        print(f"| {v} | {r['energy']:+.2e} | {100 * r['radius']:+.1f} % | {r['peak']:.2f} | {r['steps']} | "
              f"{r['updates']:.3g} | {r['wall']:.1f} | {base['wall'] / r['wall']:.2f}x | {rest:.1f} | "
              f"{base_rest / rest:.2f}x | {r['builds']} |")
    print()
    print("Stage seconds (the run's own timers):")
    print()
    names = ["neighbour search", "smoothing length", "effect viscosity", "forces", "integration"]
    print("| run | " + " | ".join(names) + " |")
    print("|---|" + "---|" * len(names))
    for v in variants:
        print(f"| {v} | " + " | ".join(f"{rows[v]['stages'].get(n, 0.0):.2f}" for n in names) + " |")


if __name__ == "__main__":
    main()
