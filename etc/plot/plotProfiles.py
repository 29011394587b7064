#!/usr/bin/python3
"""Plot particle values against the exact solution from a sphSample profile CSV.

usage: plotProfiles.py PROFILE.csv OUT.png [--title TITLE] [--fields Density,Velocity,...]
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# The reader python/shizuku: share/shizuku/python when installed, <repo>/python from etc/plot.
sys.path[:0] = [os.path.join(os.path.dirname(os.path.abspath(__file__)), d) for d in ("../python", "../../python")]
from shizuku import readCsv  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("profile")
    ap.add_argument("out")
    ap.add_argument("--title", default="")
    ap.add_argument("--fields", default="")
    args = ap.parse_args()
    columns = readCsv(args.profile)
    if not columns or len(next(iter(columns.values()))) == 0:
        raise SystemExit(f"{args.profile}: no rows")
    fields = args.fields.split(",") if args.fields else [k for k in columns if k + "Exact" in columns]
    order = np.argsort(columns["x"], kind="stable")
    x = columns["x"][order]
    fig, axes = plt.subplots(len(fields), 1, figsize=(7, 2.3 * len(fields)), sharex=True)
    if len(fields) == 1:
        axes = [axes]
    for ax, name in zip(axes, fields):
        ax.plot(x, columns[name][order], ".", ms=2.5, label="Shizuku")
        ax.plot(x, columns[name + "Exact"][order], "-", lw=1, color="k", label="exact")
        ax.set_ylabel(name)
        ax.grid(alpha=0.3)
    axes[0].legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("x")
    if args.title:
        axes[0].set_title(args.title)
    fig.tight_layout()
    fig.savefig(args.out, dpi=130)
    print(f"Plot: {args.out}")


if __name__ == "__main__":
    main()
