#!/usr/bin/python3
"""The README's table and plots for the n = 1 polytrope (G = M = R = 1): for each run, at the
first and the last output, the radii holding 90 % and 99 % of the mass (about the centre of
mass; at t = 0 both lie on the outermost shell of particles, which holds more than 10 % of the
mass) and the rms radius sqrt(sum m r^2 / M) (Lane-Emden: sqrt(1 - 6/pi^2) = 0.6261), the density error against Lane-Emden rho = rho_c sin(pi r) / (pi r) (mass-weighted mean
of |rho / rho_LE - 1|, inside r < 0.8 and in the outer layers 0.8 <= r < 1), max |v| / v_escape
(v_escape = sqrt(2 G M / R)) and the run's total energy change (its final report). The density
at t = 0 is also measured as the SPH sum rho_i = sum_j m_j W(r_ij, H_i) over the placed
particles, with the run's smoothing lengths: the error of the placement itself.

    polytrope.py RUNS_DIR FORMULATION... [--max-drift D]

writes RUNS_DIR/polytrope_radius.png and RUNS_DIR/polytrope_density.png. With --max-drift it
exits 1 when a run's 90 % radius moved by more than D (relative) at any output.
"""
import argparse
import os
import re
import shutil
import sys

import numpy as np

solver = shutil.which("sphSolve")
if solver:
    sys.path.insert(0, os.path.join(os.path.dirname(solver), "..", "share", "shizuku", "python"))
from shizuku import readPvd, readVtp  # noqa: E402

RHO_C = np.pi / 4          # M = 4 rho_c R^3 / pi = 1
V_ESC = np.sqrt(2.0)       # sqrt(2 G M / R)
GAMMA_WENDLAND_C2_3D = 1.936492  # H / h of the wendlandC2 kernel in 3D (libraries/kernels, SWIFT's convention)


def laneEmden(r):
    x = np.pi * np.maximum(r, 1e-12)
    return np.where(r < 1, RHO_C * np.sin(x) / x, 0.0)


def radii(a):
    m = a["Mass"]
    x = a["Points"] - (m[:, None] * a["Points"]).sum(axis=0) / m.sum()
    return np.sqrt((x ** 2).sum(axis=1))


def enclosing(r, m, fraction):
    order = np.argsort(r)
    cum = np.cumsum(m[order]) / m.sum()
    return float(np.interp(fraction, cum, r[order]))


def densityError(r, m, rho):
    """Mass-weighted mean |rho/rho_LE - 1| for r < 0.8 and 0.8 <= r < 1."""
    out = []
    for inside in (r < 0.8, (r >= 0.8) & (r < 1)):
        err = np.abs(rho[inside] / laneEmden(r[inside]) - 1)
        out.append(float((m[inside] * err).sum() / m[inside].sum()) if inside.any() else float("nan"))
    return out


def sphDensity(a):
    """rho_i = sum_j m_j W(|x_i - x_j|, H_i), Wendland C2, H = gamma h."""
    x, m = a["Points"], a["Mass"]
    H = GAMMA_WENDLAND_C2_3D * a["SmoothingLength"]
    rho = np.empty(len(m))
    for i in range(len(m)):
        q = np.sqrt(((x - x[i]) ** 2).sum(axis=1)) / H[i]
        w = np.where(q < 1, (1 - q) ** 4 * (1 + 4 * q), 0.0)
        rho[i] = 21 / (2 * np.pi * H[i] ** 3) * (m * w).sum()
    return rho


def energyChange(run):
    with open(os.path.join(run, "log.sphSolve")) as f:
        for line in f:
            hit = re.search(r"^Conservation:.*relative change ([-0-9.e+]+)\)", line)
            if hit:
                return float(hit.group(1))
    return float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs")
    ap.add_argument("formulations", nargs="+")
    ap.add_argument("--max-drift", type=float)
    args = ap.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    print("| formulation | t | r90 | r99 | r_rms | density error r < 0.8 | 0.8 <= r < 1 | max \\|v\\|/v_esc | energy change | largest r90 drift |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    figR, axR = plt.subplots(figsize=(6, 4))
    figD, axD = plt.subplots(figsize=(6, 4))
    failed = []
    for name in args.formulations:
        run = os.path.join(args.runs, name)
        series = readPvd(os.path.join(run, "VTK", f"{name}.pvd"))
        history = []
        for t, path in series:
            _, a = readVtp(path)
            r = radii(a)
            m = a["Mass"]
            history.append((t, enclosing(r, m, 0.9), enclosing(r, m, 0.99), np.sqrt((m * r * r).sum() / m.sum())))
        t0, path0 = series[0]
        _, a0 = readVtp(path0)
        r0 = radii(a0)
        inner, outer = densityError(r0, a0["Mass"], sphDensity(a0))
        print(f"| {name}: placed, SPH sum | {t0:g} | {history[0][1]:.4f} | {history[0][2]:.4f} | {history[0][3]:.4f} | {inner:.3f} | "
              f"{outer:.3f} | 0 | | |")
        h = np.array(history)
        drift = np.abs(h[:, 1] / h[0, 1] - 1).max()
        t1, path1 = series[-1]
        _, a1 = readVtp(path1)
        r1 = radii(a1)
        inner, outer = densityError(r1, a1["Mass"], a1["Density"])
        speed = np.sqrt((a1["Velocity"] ** 2).sum(axis=1)).max() / V_ESC
        speeds = [np.sqrt((readVtp(p)[1]["Velocity"] ** 2).sum(axis=1)).max() / V_ESC for _, p in series]
        print(f"| {name} | {t1:g} | {history[-1][1]:.4f} | {history[-1][2]:.4f} | {history[-1][3]:.4f} | {inner:.3f} | {outer:.3f} | "
              f"{speed:.3f} (largest over the outputs {max(speeds):.3f}) | {energyChange(run):.2e} | {drift:.3f} |")
        if args.max_drift is not None and not drift < args.max_drift:
            failed.append(f"{name}: the 90 % radius drifted by {drift:.3f} (bound {args.max_drift})")
        axR.plot(h[:, 0], h[:, 1], "-o", ms=3, label=f"{name}, 90 %")
        axR.plot(h[:, 0], h[:, 2], "--s", ms=3, label=f"{name}, 99 %")
        axD.plot(r1, a1["Density"], ".", ms=2, label=f"{name}, t = {t1:g}")
    rr = np.linspace(0, 1, 200)
    axD.plot(rr, laneEmden(rr), "k-", lw=1, label="Lane-Emden n = 1")
    axR.set_xlabel("t / t_dyn")
    axR.set_ylabel("radius holding the mass fraction")
    axR.legend(fontsize=8)
    axD.set_xlabel("r / R")
    axD.set_ylabel("density")
    axD.legend(fontsize=8)
    figR.tight_layout()
    figD.tight_layout()
    figR.savefig(os.path.join(args.runs, "polytrope_radius.png"), dpi=120)
    figD.savefig(os.path.join(args.runs, "polytrope_density.png"), dpi=120)
    for f in failed:
        print(f, file=sys.stderr)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
