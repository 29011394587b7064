#!/usr/bin/python3
"""Front of a dam break against Martin & Moyce (1952): Z = x_front / a against T = t sqrt(2 g / a).

usage: damBreak.py REFERENCE.csv OUT.png LABEL=CASE_DIR [LABEL=CASE_DIR ...] [--a 1] [--g 9.81]
                   [--tank 5] [--until 3] [--no-shifted] [--snapshots OUT.png]

x_front is the largest x of the water particles (material 0; the column stands on x in [0, a]).
For each case: the front at the reference times (linear interpolation between outputs), its
relative error |Z - Z_ref| / Z_ref up to the wall impact (front within a spacing of x = tank a),
and the largest and mean errors for T <= --until. Writes the table to stdout. As a diagnosis of a
lag in the experiment's start (the gate is pulled away in a finite time), it also reports the
shift of the time origin, 0 <= dT <= 0.5, that minimises the mean error, and the errors with it.
"""
import argparse
import glob
import os
import sys

import numpy as np

# The reader python/shizuku: share/shizuku/python when installed, <repo>/python from etc/plot.
sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), d) for d in ("../python", "../../python")]
from shizuku import readCsv, readPvd, readVtp  # noqa: E402


def front(case, a, g):
    pvd = glob.glob(os.path.join(case, "VTK", "*.pvd"))
    if not pvd:
        raise SystemExit(f"{case}: no VTK/*.pvd")
    T, Z, spacing = [], [], None
    for t, path in readPvd(pvd[0]):
        arrays = readVtp(path)[1]
        water = arrays["Material"] == 0
        x = arrays["Points"][water, 0]
        if spacing is None:  # the initial lattice: the smallest gap between columns
            xs = np.unique(np.round(x, 9))
            spacing = float(np.min(np.diff(xs)))
        T.append(t * np.sqrt(2 * g / a))
        Z.append(x.max() / a)
    return np.array(T), np.array(Z), spacing


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("reference")
    ap.add_argument("out")
    ap.add_argument("cases", nargs="+", help="LABEL=CASE_DIR")
    ap.add_argument("--a", type=float, default=1.0)
    ap.add_argument("--g", type=float, default=9.81)
    ap.add_argument("--tank", type=float, default=5.0, help="tank length in units of a")
    ap.add_argument("--until", type=float, default=3.0)
    ap.add_argument("--snapshots", default="", help="also plot the particles of the last case at T = 1, 2, 3, 4")
    ap.add_argument("--no-shifted", action="store_true", help="do not draw the time-shifted curves (many cases)")
    args = ap.parse_args()
    reference = readCsv(args.reference)
    ref = np.column_stack([reference["T"], reference["Z"]])

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    ax[0].plot(ref[:, 0], ref[:, 1], "ks", ms=5, mfc="none", label="Martin & Moyce 1952")
    print("case,T,Z_ref,Z,relativeError")
    summary = []
    for item in args.cases:
        label, case = item.split("=", 1)
        T, Z, dx = front(case, args.a, args.g)
        impact = np.argmax(Z >= args.tank - dx / args.a) if np.any(Z >= args.tank - dx / args.a) else len(T)
        t_impact = T[impact] if impact < len(T) else np.inf
        ax[0].plot(T, Z, "-", lw=1.3, label=f"{label} (dx = a/{args.a / dx:.0f})")
        errs = []
        for Tr, Zr in ref:
            if Tr > min(t_impact, T[-1]):
                continue
            Zs = float(np.interp(Tr, T, Z))
            e = abs(Zs - Zr) / Zr
            errs.append((Tr, e))
            print(f"{label},{Tr:.3f},{Zr:.3f},{Zs:.3f},{e:.4f}")
        errs = np.array(errs)
        upto = errs[errs[:, 0] <= args.until, 1]
        # Best shift of the time origin: Z_sim(T - dT) against Z_ref(T), up to the impact.
        used = ref[ref[:, 0] <= min(t_impact, T[-1], args.until)]
        shifts = np.linspace(0, 0.5, 51)
        mean = [np.mean(np.abs(np.interp(used[:, 0] - d, T, Z) - used[:, 1]) / used[:, 1]) for d in shifts]
        best = shifts[int(np.argmin(mean))]
        shifted = np.abs(np.interp(used[:, 0] - best, T, Z) - used[:, 1]) / used[:, 1]
        summary.append((label, args.a / dx, t_impact, errs, upto, best, shifted))
        ax[1].plot(errs[:, 0], 100 * errs[:, 1], "o-", ms=4, label=label)
        if not args.no_shifted:
            ax[0].plot(T + best, Z, ":", lw=1, color=ax[0].lines[-1].get_color(), label=f"{label}, T shifted by {best:.2f}")
    for label, n, t_impact, errs, upto, best, shifted in summary:
        print(f"summary: {label} (a/dx = {n:.0f}): wall impact at T = {t_impact:.2f}; error for T <= {args.until:g}: "
              f"max {100 * upto.max():.1f} %, mean {100 * upto.mean():.1f} %; up to the impact: max "
              f"{100 * errs[:, 1].max():.1f} %; with the time origin shifted by dT = {best:.2f}: "
              f"max {100 * shifted.max():.1f} %, mean {100 * shifted.mean():.1f} %")
    ax[0].set_xlabel("T = t sqrt(2g/a)")
    ax[0].set_ylabel("Z = x_front / a")
    ax[0].set_xlim(0, 5.5)
    ax[0].set_ylim(0.8, args.tank + 0.5)
    ax[0].legend(fontsize=8)
    ax[1].axhline(10, color="r", lw=0.8, ls="--", label="10 %")
    ax[1].axvline(args.until, color="gray", lw=0.8, ls=":")
    ax[1].set_xlabel("T")
    ax[1].set_ylabel("|Z - Z_ref| / Z_ref [%]")
    ax[1].legend(fontsize=8)
    for a in ax:
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"plot: {args.out}")
    if args.snapshots:
        snapshots(args.cases[-1].split("=", 1)[1], args.snapshots, args.a, args.g, args.tank, plt)


def snapshots(case, out, a, g, tank, plt):
    series = readPvd(glob.glob(os.path.join(case, "VTK", "*.pvd"))[0])
    times = np.array([t for t, _ in series]) * np.sqrt(2 * g / a)
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    for ax, T in zip(axes, (1, 2, 3, 4)):
        k = int(np.argmin(np.abs(times - T)))
        arrays = readVtp(series[k][1])[1]
        x, water = arrays["Points"], arrays["Material"] == 0
        speed = np.linalg.norm(arrays["Velocity"][water], axis=1) / np.sqrt(g * a)
        sc = ax.scatter(x[water, 0] / a, x[water, 1] / a, s=1, c=speed, vmin=0, vmax=2.5, cmap="viridis")
        ax.scatter(x[~water, 0] / a, x[~water, 1] / a, s=0.5, c="0.6")
        ax.set_aspect("equal")
        ax.set_ylim(-0.3, 2.2)
        ax.set_title(f"T = {times[k]:.2f}", fontsize=9)
    axes[-1].set_xlabel("x / a")
    fig.colorbar(sc, ax=list(axes), label="|v| / sqrt(g a)", shrink=0.6)
    fig.savefig(out, dpi=110)
    print(f"plot: {out}")


if __name__ == "__main__":
    main()
