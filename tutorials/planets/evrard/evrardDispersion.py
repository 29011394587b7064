#!/usr/bin/python3
"""The energies at t = 0.8 and 1.2 against the reference, and the split of the kinetic energy at
t = 1.2 into mean radial flow and velocity dispersion: the README's table of the viscosity's
beta and the switch's alpha_max ("A stronger viscosity at the shock").

For each run (RUNS_DIR/RUN/VTK/RUN.pvd, the output nearest each time):
- kinetic, thermal and potential energy (evrard.py's definitions) against the reference's;
- the kinetic energy split over shells of equal mass about the centre of mass, --shell-particles
  (40) particles each: the mean radial flow sum_s 1/2 M_s <v_r>_s^2 (<v_r>_s mass weighted), the
  radial dispersion sum 1/2 m (v_r - <v_r>_s)^2 and the transverse motions
  sum 1/2 m |v - v_r r^|^2; the last two are the velocity dispersion (particles at one radius
  moving at different velocities); and the largest mass-weighted standard deviation of v_r about
  its shell mean, at the shock;
- the smallest kinetic energy over the outputs from t = 1.0 (the minimum after the bounce, whose
  time says how late the shock crosses the mass).

    evrardDispersion.py RUNS_DIR RUN... [--shells N] [--shell-particles P]

prints a Markdown table.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from evrard import centred, energies  # noqa: E402  (also puts python/shizuku on the path)
from evrardReference import Reference  # noqa: E402
from shizuku import readPvd, readVtp  # noqa: E402

TIMES = (0.8, 1.2)
SPLIT_TIME = 1.2
MINIMUM_AFTER = 1.0   # the kinetic energy's minimum after the bounce, over the outputs from here on


def split(a, shells):
    """(mean radial flow, radial dispersion, transverse) kinetic energies in equal-mass shells, and
    the largest standard deviation of v_r in a shell (the shell the shock is crossing) with its radius."""
    m, v = a["Mass"], a["Velocity"]
    x, r = centred(a)
    vr = (v * x).sum(axis=1) / np.maximum(r, 1e-12)
    order = np.argsort(r)
    mean = dispersion = 0.0
    widest = (0.0, 0.0)
    for s in np.array_split(order, shells):
        ms = m[s].sum()
        vs = float((m[s] * vr[s]).sum() / ms)
        mean += 0.5 * ms * vs ** 2
        spread = float((m[s] * (vr[s] - vs) ** 2).sum())
        dispersion += 0.5 * spread
        widest = max(widest, (np.sqrt(spread / ms), float(np.median(r[s]))))
    transverse = 0.5 * float((m * ((v ** 2).sum(axis=1) - vr ** 2)).sum())
    return mean, dispersion, transverse, widest


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("runs")
    ap.add_argument("names", nargs="+", help="the runs: RUNS_DIR/NAME/VTK/NAME.pvd")
    ap.add_argument("--shells", type=int, default=2000, help="the reference's shells")
    ap.add_argument("--shell-particles", type=int, default=40,
                    help="particles per equal-mass shell of the kinetic energy's split (40: the README's)")
    args = ap.parse_args()
    ref = Reference(args.shells, [], max(TIMES) + 0.1)
    print("| run | t | kinetic / ref - 1 | thermal / ref - 1 | potential / ref - 1 | kinetic | mean radial flow"
          " | radial dispersion | transverse | dispersion (radial + transverse) | largest shell sigma(v_r) (at r)"
          " | kinetic minimum after the bounce (t) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name in args.names:
        run = os.path.join(args.runs, name)
        pvd = readPvd(os.path.join(run, "VTK", name + ".pvd"))
        for t in TIMES:
            tt, path = min(pvd, key=lambda p: abs(p[0] - t))
            if abs(tt - t) > 0.01:
                sys.exit(f"{run}: no output near t = {t} (nearest {tt})")
            a = readVtp(path)[1]
            e = energies(a)
            rel = [e[k] / r - 1 for k, r in enumerate(ref.energies(t))]
            row = f"| {name} | {t:g} | {rel[0]:+.3f} | {rel[1]:+.3f} | {rel[2]:+.3f} | {e[0]:.4f}"
            if t == SPLIT_TIME:
                mean, disp, trans, (sigma, at) = split(a, max(1, len(a["Mass"]) // args.shell_particles))
                tk = [(0.5 * float((b["Mass"] * (b["Velocity"] ** 2).sum(axis=1)).sum()), t_)
                      for t_, b in ((t_, readVtp(p_)[1]) for t_, p_ in pvd if t_ >= MINIMUM_AFTER)]
                kmin, tmin = min(tk)
                row += (f" | {mean:.4f} | {disp:.4f} | {trans:.4f} | {disp + trans:.4f} | {sigma:.2f} ({at:.2f})"
                        f" | {kmin:.4f} ({tmin:.2f}) |")
            else:
                row += " | | | | | | |"
            print(row)
    h = ref.history[ref.history[:, 0] >= MINIMUM_AFTER]
    i = int(np.argmin(h[:, 1]))
    print(f"\nReference ({args.shells} shells): kinetic " + ", ".join(
        f"{ref.energies(t)[0]:.4f} at t = {t:g}" for t in TIMES) + f"; minimum {h[i, 1]:.4f} at t = {h[i, 0]:.3f}")


if __name__ == "__main__":
    main()
