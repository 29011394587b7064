#!/usr/bin/env python3
"""Plots probe files of a run against time, one panel per file, and prints each column's peak.

    probes.py OUT.png CASE/postProcessing/<name>/<t0>/<Field>.csv [more files ...]

Files are those the `probes` function writes (libraries/simulation/README.md, "Probes"): a
`time` column, then one column per probe (probe0, probe0_x, ...) or gauge (gauge0, ...). The
legend gives each point's coordinates from locations.csv / gauges.csv next to the file. Needs
numpy and matplotlib (Debian's /usr/bin/python3 has both).
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

UNITS = {"Pressure": "Pa", "depth": "m", "Density": "kg/m^3", "Velocity": "m/s"}


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array([[float(v) for v in r] for r in rows[1:]], dtype=float)
    return header, data.reshape(-1, len(header))


def points(folder, kind):
    """{index: 'x, y, z'} from locations.csv (probes) or gauges.csv (gauges)."""
    path = os.path.join(folder, "locations.csv" if kind == "probe" else "gauges.csv")
    if not os.path.exists(path):
        return {}
    header, data = read(path)
    return {int(r[0]): ", ".join(f"{v:g}" for v in r[1:]) for r in data}


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out, files = sys.argv[1], sys.argv[2:]
    fig, axes = plt.subplots(len(files), 1, figsize=(8, 3.2 * len(files)), sharex=True, squeeze=False)
    for ax, path in zip(axes[:, 0], files):
        header, data = read(path)
        field = os.path.splitext(os.path.basename(path))[0]
        folder = os.path.dirname(path)
        print(f"{path}: {len(data)} rows, t = {data[0, 0]:g} .. {data[-1, 0]:g}")
        for c, name in enumerate(header[1:], start=1):
            kind = "probe" if name.startswith("probe") else "gauge"
            index = int(name[len(kind):].split("_")[0])
            where = points(folder, kind).get(index, "")
            ax.plot(data[:, 0], data[:, c], lw=1, label=f"{name} ({where})" if where else name)
            column = data[:, c]
            if np.all(np.isnan(column)):
                print(f"  {name:<10} ({where}): no value (no particle in reach)")
                continue
            k = int(np.nanargmax(column))
            print(f"  {name:<10} ({where}): max {column[k]:.6g} at t = {data[k, 0]:.4g}, "
                  f"last {column[-1]:.6g}")
        ax.set_ylabel(f"{field} [{UNITS.get(field, '')}]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[-1, 0].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
