#!/usr/bin/env python3
"""Square test diagnostics (tutorials/contact/squareTest).

usage: squareTest.py RUNS_DIR FORMULATION...

For each RUNS_DIR/<formulation>/VTK/*.pvd: at every output time the pressure deviation
|P - 2.5| / 2.5 (mean and max over particles) and two shape measures of the square:
  inside  = fraction of inner-material particles still inside the original square |x|,|y| < 1/4
  corners = inner-material particles in the four corner boxes 0.1875 < |x|,|y| < 0.25, relative to t = 0
Prints a markdown table and writes squareTest_<formulation>.png (particles coloured by material
at the last time) and squareTest_history.png (the measures against time).
"""
import os
import sys

import numpy as np

# The reader python/shizuku: share/shizuku/python when installed, <repo>/python from etc/plot.
sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), d) for d in ("../python", "../../python")]
from shizuku import readPvd, readVtp  # noqa: E402


def measures(a, inner_id, corners0=None):
    x = a["Points"][:, :2]
    x = (x + 0.5) % 1.0 - 0.5
    P = a["Pressure"]
    dev = np.abs(P - 2.5) / 2.5
    inner = a["Material"] == inner_id
    xi = np.abs(x[inner])
    inside = np.mean((xi[:, 0] < 0.25) & (xi[:, 1] < 0.25))
    corner = np.sum((xi[:, 0] > 0.1875) & (xi[:, 0] < 0.25) & (xi[:, 1] > 0.1875) & (xi[:, 1] < 0.25))
    return dev.mean(), dev.max(), inside, corner, x, inner


def main():
    runs, forms = sys.argv[1], sys.argv[2:]
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    hist = {}
    print("| formulation | t | mean abs(P-2.5)/2.5 | max abs(P-2.5)/2.5 | inside | corners |")
    print("|---|---|---|---|---|---|")
    for f in forms:
        pvds = [p for p in os.listdir(os.path.join(runs, f, "VTK")) if p.endswith(".pvd")]
        files = readPvd(os.path.join(runs, f, "VTK", pvds[0]))
        a0 = readVtp(files[0][1])[1]
        inner_id = 0  # 'inner' is the first material in constant/materials
        c0 = measures(a0, inner_id)[3]
        rows = []
        for t, path in files:
            mean, mx, inside, corner, x, inner = measures(readVtp(path)[1], inner_id)
            rows.append((t, mean, mx, inside, corner / c0))
            print(f"| {f} | {t:g} | {mean:.3e} | {mx:.3e} | {inside:.4f} | {corner / c0:.3f} |")
        hist[f] = np.array(rows)
        fig, ax = plt.subplots(figsize=(5, 5))
        ax.scatter(x[~inner, 0], x[~inner, 1], s=1, c="tab:blue", lw=0)
        ax.scatter(x[inner, 0], x[inner, 1], s=1, c="tab:red", lw=0)
        ax.plot([-0.25, 0.25, 0.25, -0.25, -0.25], [-0.25, -0.25, 0.25, 0.25, -0.25], "k--", lw=0.5)
        ax.set_xlim(-0.5, 0.5)
        ax.set_ylim(-0.5, 0.5)
        ax.set_aspect("equal")
        ax.set_title(f"square test, {f}, t = {files[-1][0]:g}")
        fig.savefig(f"squareTest_{f}.png", dpi=150, bbox_inches="tight")
        plt.close(fig)
    fig, axs = plt.subplots(1, 3, figsize=(14, 4))
    for f, h in hist.items():
        axs[0].semilogy(h[:, 0], h[:, 1], "o-", label=f + " mean")
        axs[0].semilogy(h[:, 0], h[:, 2], "s--", label=f + " max")
        axs[1].plot(h[:, 0], h[:, 3], "o-", label=f)
        axs[2].plot(h[:, 0], h[:, 4], "o-", label=f)
    axs[0].set_ylabel("|P - 2.5| / 2.5")
    axs[1].set_ylabel("inner particles inside the square")
    axs[2].set_ylabel("corner occupation / initial")
    for ax in axs:
        ax.set_xlabel("t")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig("squareTest_history.png", dpi=120)


if __name__ == "__main__":
    main()
