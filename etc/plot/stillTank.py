#!/usr/bin/python3
"""Measure and plot a still-tank run (tutorials/freeSurface/stillTank): bottom pressure against
the weight of the water, particles outside the tank, kinetic-energy decay.

usage: stillTank.py CASE_DIR OUT.png [--width 1] [--g 9.81] [--fluid 0]

The bottom pressure is the y = 0 intercept of a least-squares line P(y) through the water
particles between 0.1 H and 0.4 H (above the first layers at the wall, whose pressures scatter);
the reference is the weight per unit width g * sum(m) / width, which is rho g H with rho the mean
density (exact for any compression). The plotted exact profile is the weight of the water above.
Prints one line per output and a summary; exits 1 if a particle ever left the tank.
"""
import argparse
import glob
import os
import sys

import numpy as np

# The reader python/shizuku: share/shizuku/python when installed, <repo>/python from etc/plot.
sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), d) for d in ("../python", "../../python")]
from shizuku import readPvd, readVtp  # noqa: E402


def measure(arrays, fluid, width, g):
    water = arrays["Material"] == fluid
    x, y = arrays["Points"][water, 0], arrays["Points"][water, 1]
    P, m = arrays["Pressure"][water], arrays["Mass"][water]
    v = arrays["Velocity"][water]
    top = y.max()
    band = (y > 0.1 * top) & (y < 0.4 * top)
    slope, intercept = np.polyfit(y[band], P[band], 1)
    weight = g * m.sum() / width
    outside = int(np.sum((x < 0) | (x > width) | (y < 0)))
    return {
        "bottom": intercept, "weight": weight, "outside": outside,
        "kinetic": 0.5 * float(np.sum(m * np.sum(v * v, axis=1))), "top": top,
        "y": y, "P": P, "m": m,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("out")
    ap.add_argument("--width", type=float, default=1.0)
    ap.add_argument("--g", type=float, default=9.81)
    ap.add_argument("--fluid", type=int, default=0, help="material index of the water")
    args = ap.parse_args()
    pvd = glob.glob(os.path.join(args.case, "VTK", "*.pvd"))
    if not pvd:
        raise SystemExit(f"{args.case}: no VTK/*.pvd")
    series = []
    for t, path in readPvd(pvd[0]):
        series.append((t, measure(readVtp(path)[1], args.fluid, args.width, args.g)))
    print("time,bottomPressure,weightPerWidth,relativeError,kineticEnergy,outside")
    for t, s in series:
        print(f"{t:.4g},{s['bottom']:.6g},{s['weight']:.6g},{s['bottom'] / s['weight'] - 1:.4e},"
              f"{s['kinetic']:.4e},{s['outside']}")
    t_end, last = series[-1]
    outside = max(s["outside"] for _, s in series)
    ke = np.array([s["kinetic"] for _, s in series[1:]])
    first = ke[: max(1, len(ke) // 4)].mean()
    final = ke[-max(1, len(ke) // 4):].mean()
    print(f"summary: t = {t_end:g} s, bottom pressure {last['bottom']:.6g} Pa vs rho g H = {last['weight']:.6g} Pa "
          f"({100 * (last['bottom'] / last['weight'] - 1):+.2f} %), particles outside the tank (any output) "
          f"{outside}, kinetic energy first quarter {first:.3e} J/m -> last quarter {final:.3e} J/m")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
    ax[0].plot(last["P"], last["y"], ".", ms=3, label=f"water particles, t = {t_end:g} s")
    # Exact hydrostatics at each row of particles: P = g (mass above + half the row's) / width.
    rows = np.round(last["y"], 3)
    levels = np.unique(rows)[::-1]
    mass = np.array([last["m"][rows == r].sum() for r in levels])
    exact = args.g * (np.cumsum(mass) - 0.5 * mass) / args.width
    ax[0].plot(exact, levels, "k-", lw=1, label="weight of the water above")
    ax[0].set_xlabel("pressure [Pa]")
    ax[0].set_ylabel("y [m]")
    ax[0].legend(fontsize=8)
    times = [t for t, _ in series]
    ax[1].plot(times, [100 * (s["bottom"] / s["weight"] - 1) for _, s in series], "o-", ms=3)
    ax[1].axhspan(-2, 2, color="g", alpha=0.1, label="±2 %")
    ax[1].set_xlabel("t [s]")
    ax[1].set_ylabel("bottom pressure / (rho g H) - 1 [%]")
    ax[1].legend(fontsize=8)
    ax[2].semilogy(times[1:], ke, "o-", ms=3)
    ax[2].set_xlabel("t [s]")
    ax[2].set_ylabel("kinetic energy of the water [J/m]")
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"plot: {args.out}")
    return 1 if outside else 0


if __name__ == "__main__":
    sys.exit(main())
