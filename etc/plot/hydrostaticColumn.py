#!/usr/bin/python3
"""The note's hydrostatic column (tutorials/freeSurface/hydrostaticColumn), one or more runs.

usage: hydrostaticColumn.py OUT_PREFIX LABEL=CASE_DIR [...] [--g 1] [--P0 100] [--rho0 1] [--width 0.5]
                            [--launched 4] [--markdown FILE [--failed LABEL=REASON ...]]

Per run, averaged per particle (by Id) over the outputs with t >= --average times the end time
(the settling oscillation averages out), and the surface and kinetic energy at every output:
- depth coordinate: particle i carries the fluid mass above it per unit width,
  sigma_i = (sum of m_j above + half the mass of its row) / width; the exact column holds sigma at the depth
  d(sigma) = (P0/g) ln(1 + g sigma / (rho0 P0)), where rho = rho0 exp(g d / P0) and
  P = g sigma. L1 errors: mean |rho - rho(d)| / (rho_bottom - rho0) (relative to the bottom
  compression) and mean |P - g sigma| / (g sigma_bottom), over the column and over its upper
  90 % (without the rows next to the floor);
- layers: the column's particles ranked by y in groups of one lattice row (width / dx); the
  spacing of the mean y of the top three against the exact local spacing m / (rho(d) dx);
- surface: mean y of the top layer against time, and its change;
- kinetic energy of the column (launched particles excluded) against time;
- launched particles (Id < --launched): deviation from the ballistic path in free flight
  (t <= --flight, before they come within the reach of the capped kernel of the surface), the
  lowest height above the top layer they reach, and their height above it at the end.
Writes OUT_PREFIX_profiles.png and OUT_PREFIX_history.png; prints a table. With --markdown, also
the README's table (the runs, then a row per --failed run with its reason) into FILE.
"""
import argparse
import glob
import os
import sys

import numpy as np

# The reader python/shizuku: share/shizuku/python when installed, <repo>/python from etc/plot.
sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), d) for d in ("../python", "../../python")]
from shizuku import readPvd, readVtp  # noqa: E402


def layers(y, per_row):
    """Mean y of successive groups of `per_row` particles ranked by y, top first."""
    ys = np.sort(y)[::-1]
    rows = len(ys) // per_row
    return ys[: rows * per_row].reshape(rows, per_row).mean(axis=1)


def mass_above(y, m, width, tol):
    """sigma_i: the mass above particle i per unit width, half of its own row's (|dy| <= tol) included."""
    order = np.argsort(-y)
    ys, ms = y[order], m[order]
    csum = np.concatenate([[0.0], np.cumsum(ms)])
    hi = np.searchsorted(-ys, -ys - tol, side="left")   # first index with y <= y_i + tol
    lo = np.searchsorted(-ys, -ys + tol, side="right")  # past the last with y >= y_i - tol
    sigma = np.empty_like(y)
    sigma[order] = (csum[hi] + 0.5 * (csum[lo] - csum[hi])) / width
    return sigma


def analyse(case, args):
    pvd = glob.glob(os.path.join(case, "VTK", "*.pvd"))
    if not pvd:
        raise SystemExit(f"{case}: no VTK/*.pvd")
    series = readPvd(pvd[0])
    history, launched_path, window = [], {}, []
    first = None
    t_end = series[-1][0]
    for t, path in series:
        a = readVtp(path)[1]
        fluid = a["Material"] == 0
        ids = a["Id"]
        column = fluid & (ids >= args.launched)
        y = a["Points"][:, 1]
        m, v = a["Mass"], a["Velocity"]
        if first is None:
            ys = np.unique(np.round(y[column], 9))
            first = {"spacing": float(np.min(np.diff(ys)))}
            first["per_row"] = int(round(args.width / first["spacing"]))
        ke = 0.5 * np.sum(m[column] * np.sum(v[column] ** 2, axis=1))
        top = layers(y[column], first["per_row"])[0]
        history.append((t, top, ke))
        for i in np.where(fluid & (ids < args.launched))[0]:
            launched_path.setdefault(int(ids[i]), []).append((t, y[i], v[i, 1]))
        if t >= args.average * t_end:
            order = np.argsort(ids[fluid])
            window.append({k: a[k][fluid][order] for k in ("Density", "Pressure", "Mass", "Id")} |
                          {"y": y[fluid][order]})
    # Per-particle averages over the window (the same particles in every output, sorted by Id).
    y = np.mean([w["y"] for w in window], axis=0)
    rho = np.mean([w["Density"] for w in window], axis=0)
    P = np.mean([w["Pressure"] for w in window], axis=0)
    m, ids = window[-1]["Mass"], window[-1]["Id"]
    column = ids >= args.launched
    sigma = mass_above(y, m, args.width, first["spacing"] / 4)
    d = args.P0 / args.g * np.log1p(args.g * sigma / (args.rho0 * args.P0))
    rho_exact = args.rho0 * np.exp(args.g * d / args.P0)
    P_exact = args.g * sigma
    H = d[column].max()
    l1_rho = np.mean(np.abs(rho - rho_exact)[column]) / (args.rho0 * (np.exp(args.g * H / args.P0) - 1))
    l1_P = np.mean(np.abs(P - P_exact)[column]) / (args.g * sigma[column].max())
    upper = column & (d <= 0.9 * H)  # without the rows next to the floor
    l1_rho_upper = np.mean(np.abs(rho - rho_exact)[upper]) / (args.rho0 * (np.exp(args.g * H / args.P0) - 1))
    l1_P_upper = np.mean(np.abs(P - P_exact)[upper]) / (args.g * sigma[column].max())
    hist = np.array(history)
    res = {"t": t_end, "t0": args.average * t_end, "d": d[column], "rho": rho[column], "P": P[column],
           "rho_exact": rho_exact[column], "P_exact": P_exact[column], "l1_rho": l1_rho, "l1_P": l1_P,
           "l1_rho_upper": l1_rho_upper, "l1_P_upper": l1_P_upper,
           "rho_scale": args.rho0 * (np.exp(args.g * H / args.P0) - 1), "P_scale": args.g * sigma[column].max(),
           "history": hist, "spacing": first["spacing"], "per_row": first["per_row"]}
    ly = layers(y[column], first["per_row"])
    gaps = -np.diff(ly)
    mid = 0.5 * (ly[:-1] + ly[1:])
    order = np.argsort(-y[column])
    d_mid = np.interp(-mid, -y[column][order], d[column][order])
    exact_gap = np.mean(m) / (args.rho0 * np.exp(args.g * d_mid / args.P0) * first["spacing"])
    res["gap_ratio"] = gaps / exact_gap
    res["top_gaps"] = res["gap_ratio"][:3]
    bulk = (d_mid > 0.3 * H) & (d_mid < 0.7 * H)
    res["bulk_gap"] = float(np.mean(gaps[bulk] / exact_gap[bulk]))
    # Launched particles: ballistic y0 + v0 t - g t^2 / 2 in free flight.
    dev, ends, lowest = 0.0, [], []
    for pid, path in launched_path.items():
        path = np.array(path)
        t0, y0, v0 = path[0]
        ballistic = y0 + v0 * (path[:, 0] - t0) - 0.5 * args.g * (path[:, 0] - t0) ** 2
        n = len(path)
        free = path[:, 0] <= args.flight
        dev = max(dev, float(np.max(np.abs(path[free, 1] - ballistic[free]))))
        above = path[:, 1] - hist[:n, 1]
        ends.append(above[-1])
        lowest.append(above[~free].min() if np.any(~free) else np.nan)
    res["launched_lowest"] = lowest
    res["launched_dev"], res["launched_end"] = dev, ends
    # The top row: the row's worth of column particles highest up (averaged positions).
    top = np.argsort(-y[column])[: first["per_row"]]
    res["top_row"] = tuple(float(np.mean(q[column][top])) for q in (rho, P, rho_exact, P_exact))
    return res


def markdown(runs, failed):
    """The README's table: errors, layer gaps and the top row of each run; the failed runs' reasons."""
    lines = ["| run | L1 ρ | L1 P | L1 ρ, upper 90 % | L1 P, upper 90 % | gap 1 | gap 2 | gap 3 | bulk | "
             "top row ρ / P (exact) |", "|---|---|---|---|---|---|---|---|---|---|"]
    for label, r in runs:
        g = r["top_gaps"]
        rho, P, rho_x, P_x = r["top_row"]
        lines.append(f"| {label} | {100 * r['l1_rho']:.1f} % | {100 * r['l1_P']:.1f} % | "
                     f"{100 * r['l1_rho_upper']:.1f} % | {100 * r['l1_P_upper']:.1f} % | {g[0]:.3f} | {g[1]:.3f} | "
                     f"{g[2]:.3f} | {r['bulk_gap']:.4f} | {rho:.4f} / {P:.4f} ({rho_x:.6f} / {P_x:.4f}) |")
    for item in failed:
        label, reason = item.split("=", 1)
        lines.append(f"| {label} | {reason} |" + " |" * 8)
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("cases", nargs="+")
    ap.add_argument("--g", type=float, default=1.0)
    ap.add_argument("--P0", type=float, default=100.0)
    ap.add_argument("--rho0", type=float, default=1.0)
    ap.add_argument("--width", type=float, default=0.5)
    ap.add_argument("--launched", type=int, default=4)
    ap.add_argument("--flight", type=float, default=1.0, help="end of free flight of the launched particles")
    ap.add_argument("--average", type=float, default=0.8, help="average over t >= this fraction of the end time")
    ap.add_argument("--markdown", help="write the README's table here")
    ap.add_argument("--failed", action="append", default=[], help="LABEL=REASON of a run that did not finish")
    args = ap.parse_args()
    runs = []
    for item in args.cases:
        label, case = item.split("=", 1)
        runs.append((label, analyse(case, args)))

    print("run,averagedOver,L1rho,L1P,L1rhoUpper90,L1Pupper90,gap1,gap2,gap3,bulkGap,topLayerChange,keEarlyMax,keLateMean,"
          "launchedFreeFlightDeviation,launchedLowestAboveTop,launchedEndAboveTop")
    for label, r in runs:
        h = r["history"]
        gaps = r["top_gaps"]
        late = h[:, 0] >= r["t0"]
        ke_early = h[1:max(2, len(h) // 10), 2].max() if len(h) > 2 else np.nan
        ends = " ".join(f"{e:+.3f}" for e in r["launched_end"])
        low = " ".join(f"{e:+.3f}" for e in r["launched_lowest"])
        print(f"{label},{r['t0']:g}-{r['t']:g},{r['l1_rho']:.4f},{r['l1_P']:.4f},{r['l1_rho_upper']:.4f},"
              f"{r['l1_P_upper']:.4f},{gaps[0]:.3f},{gaps[1]:.3f},"
              f"{gaps[2]:.3f},{r['bulk_gap']:.4f},{h[late, 1].mean() - h[0, 1]:+.4f},{ke_early:.3e},"
              f"{h[late, 2].mean():.3e},{r['launched_dev']:.2e},{low},{ends}")

    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(markdown(runs, args.failed))
        print(f"table: {args.markdown}")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # Row means (rows of one lattice row of particles, ranked by depth) of the errors.
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.5))
    for label, r in runs:
        order = np.argsort(r["d"])
        rows = len(order) // r["per_row"]
        idx = order[: rows * r["per_row"]].reshape(rows, r["per_row"])
        d = r["d"][idx].mean(axis=1)
        drho = ((r["rho"] - r["rho_exact"]) / r["rho_scale"])[idx].mean(axis=1)
        dP = ((r["P"] - r["P_exact"]) / r["P_scale"])[idx].mean(axis=1)
        ax[0].plot(100 * drho, d, ".-", ms=3, lw=0.8, label=label)
        ax[1].plot(100 * dP, d, ".-", ms=3, lw=0.8, label=label)
        ax[2].plot(np.arange(1, 7), r["gap_ratio"][:6], "o-", ms=4, label=label)
    ax[0].set_xlabel("(rho - rho_exact) / (rho_bottom - rho0) [%], row means")
    ax[0].set_xlim(-40, 40)  # standard SPH's top row is off the scale (its summation deficit)
    ax[1].set_xlabel("(P - P_exact) / P_bottom [%], row means")
    for a in ax[:2]:
        a.set_ylabel("depth d of the mass coordinate")
        a.invert_yaxis()
        a.axvline(0, color="k", lw=0.8)
    ax[2].axhline(1, color="k", lw=0.8)
    ax[2].set_xlabel("gap k: between layers k and k+1, from the top")
    ax[2].set_ylabel("layer spacing / exact local spacing")
    ax[0].set_title(f"averaged per particle over t >= {runs[0][1]['t0']:g}", fontsize=9)
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.out + "_profiles.png", dpi=120)

    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for label, r in runs:
        h = r["history"]
        ax[0].plot(h[:, 0], (h[:, 1] - h[0, 1]) / r["spacing"], "-", label=label)
        ax[1].semilogy(h[1:, 0], h[1:, 2], "-", label=label)
    ax[0].set_xlabel("t")
    ax[0].set_ylabel("top layer: y - y(0) [spacings]")
    ax[1].set_xlabel("t")
    ax[1].set_ylabel("kinetic energy of the column")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out + "_history.png", dpi=120)
    print(f"plots: {args.out}_profiles.png, {args.out}_history.png")


if __name__ == "__main__":
    main()
