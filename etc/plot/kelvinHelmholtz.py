#!/usr/bin/python3
"""Kelvin-Helmholtz mode amplitude (tutorials/instability/kelvinHelmholtz).

usage: kelvinHelmholtz.py OUT.png LABEL=RUN_DIR...

For each RUN_DIR/VTK/*.pvd, the mode-amplitude diagnostic of McNally, Lyra & Passy (2012,
eqs. 9-12) at every output time, with the particle volume V_i = m_i / rho_i as the weight:

    s_i = v_y,i V_i sin(4 pi x_i) e_i,   c_i = v_y,i V_i cos(4 pi x_i) e_i,   d_i = V_i e_i,
    e_i = exp(-4 pi |y_i - 1/4|) for y_i < 1/2, exp(-4 pi |(1 - y_i) - 1/4|) otherwise,
    M   = 2 sqrt((sum s / sum d)^2 + (sum c / sum d)^2).

Prints a markdown table (M at t = 0, 0.5, 1, 1.5, 2 and the growth M(1.5)/M(0)) and plots
M(t) on a log axis, one line per run (line style by resolution if the label ends in _<n>);
OUT_density.png shows the density of each run at the finest resolution at t = 1.5 (or its
last output).
"""
import os
import sys

import numpy as np

# The reader python/shizuku: share/shizuku/python when installed, <repo>/python from etc/plot.
sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), d) for d in ("../python", "../../python")]
from shizuku import readPvd, readVtp  # noqa: E402


def modeAmplitude(a):
    x, y = a["Points"][:, 0], a["Points"][:, 1]
    vy = a["Velocity"][:, 1]
    V = a["Mass"] / a["Density"]
    e = np.where(y < 0.5, np.exp(-4 * np.pi * np.abs(y - 0.25)), np.exp(-4 * np.pi * np.abs((1 - y) - 0.25)))
    d = np.sum(V * e)
    s = np.sum(vy * V * np.sin(4 * np.pi * x) * e)
    c = np.sum(vy * V * np.cos(4 * np.pi * x) * e)
    return 2 * np.sqrt((s / d) ** 2 + (c / d) ** 2)


def history(run):
    pvd = [f for f in os.listdir(os.path.join(run, "VTK")) if f.endswith(".pvd")]
    if not pvd:
        raise SystemExit(f"{run}: no .pvd in {run}/VTK")
    out = []
    for t, path in readPvd(os.path.join(run, "VTK", pvd[0])):
        out.append((t, modeAmplitude(readVtp(path)[1])))
    return np.array(out)


def at(h, t):
    """M at the output time closest to t (nan if the run stopped before t)."""
    if h[-1, 0] < t - 1e-9:
        return float("nan")
    return h[np.argmin(np.abs(h[:, 0] - t)), 1]


def main():
    if len(sys.argv) < 3:
        raise SystemExit(__doc__)
    png, runs = sys.argv[1], [a.split("=", 1) for a in sys.argv[2:]]
    histories = {label: history(run) for label, run in runs}
    times = [0, 0.5, 1, 1.5, 2]
    print("| run | end t | " + " | ".join(f"M({t:g})" for t in times) + " | M(1.5)/M(0) |")
    print("|---|---|" + "---|" * (len(times) + 1))
    for label, h in histories.items():
        cells = " | ".join(f"{at(h, t):.4f}" for t in times)
        print(f"| {label} | {h[-1, 0]:.3g} | {cells} | {at(h, 1.5) / h[0, 1]:.2f} |")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not found: no plot")
        return
    fig, ax = plt.subplots(figsize=(7, 4.5))
    def resolution(label):
        tail = label.rsplit("_", 1)[-1]
        return int(tail) if tail.isdigit() else 0
    finest = max(resolution(label) for label in histories)
    for label, h in histories.items():
        ax.semilogy(h[:, 0], h[:, 1], "-" if resolution(label) == finest else "--", label=label)
    ax.set_xlabel("t")
    ax.set_ylabel("mode amplitude M (McNally et al. 2012)")
    ax.set_title("Kelvin-Helmholtz, smooth initial conditions")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print(f"wrote {png}")
    snapshots(png.replace(".png", "_density.png"), runs, finest, resolution, plt)


def snapshots(png, runs, finest, resolution, plt):
    chosen = [(label, run) for label, run in runs if resolution(label) == finest]
    fig, axes = plt.subplots(1, len(chosen), figsize=(3.2 * len(chosen), 3.4), squeeze=False)
    for ax, (label, run) in zip(axes[0], chosen):
        pvd = [f for f in os.listdir(os.path.join(run, "VTK")) if f.endswith(".pvd")][0]
        series = readPvd(os.path.join(run, "VTK", pvd))
        t, path = min(series, key=lambda e: abs(e[0] - 1.5))
        a = readVtp(path)[1]
        ax.scatter(a["Points"][:, 0], a["Points"][:, 1], c=a["Density"], s=0.3, vmin=0.9, vmax=2.1, cmap="viridis")
        ax.set_title(f"{label}, t = {t:.2f}", fontsize=8)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
