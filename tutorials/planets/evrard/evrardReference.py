#!/usr/bin/env python3
"""The reference solution of the Evrard (1988) collapse: 1D spherical Lagrangian hydrodynamics.

G = M = R = 1, rho = 1/(2 pi r) inside R, u = 0.05, gamma = 5/3, at rest. The gas is cut into
N concentric shells of equal mass; their edges (nodes) carry the velocities (a staggered grid,
as in Richtmyer & Morton's scheme):

- each node i carries half the mass of the two shells beside it, mu_i, and feels the gravity of
  the mass inside it, -G (M_<i + mu_i / 2) / r_i^2: the exact derivative of the potential energy
  W = -G sum_i mu_i (M_<i + mu_i / 2) / r_i of thin shells at the nodes, so gravity conserves
  energy with the kinetic energy sum 1/2 mu_i v_i^2;
- the pressure force on a node is -4 pi r_i^2 ((P + q)_outer shell - (P + q)_inner shell) / mu_i,
  with P = 0 outside the last shell;
- von Neumann-Richtmyer viscosity in compressed shells: q = rho (c2 dv^2 + c1 c_s |dv|), dv the
  velocity difference across the shell (c2 = 2, c1 = 0.3), added to P in both the momentum and
  the energy equation, so the shock's heat is the kinetic energy it removes;
- kick-drift-kick leapfrog in which each kick's pressure and viscous work on the nodes goes into
  the shells' u (kinetic + thermal energy is exchanged exactly; gravity's work is second order);
  dt = 0.25 min(dr / (c_s + 2 c2 |dv|)), and at most 0.05 sqrt(r / |g|) at any node; steps are
  cut to land on the requested times.

The energies converge at about first order in 1/N (the shock is a few shells wide): their
changes halve with each doubling of N (the convergence table in README.md, N = 1000 to 8000).

Usage as a script: evrardReference.py [--shells N ...] prints the energies at the standard times
and the kinetic-energy peak for each N (a convergence table in Markdown).

evrardReference.py --outer F K [F K ...] [--shells N] solves it again with the outer fraction F
of the mass cut into only K equal shells (the rest into N (1 - F) shells, default N = 2000) and
prints each energy at the standard times as a ratio to the equal-shell solution's minus one: how
much the energies depend on how finely the envelope is resolved, everything else kept fine
(README.md, "Why the energies after the bounce converge slowly"). K >= 2: the viscosity's test
for compression is dv < 0 across a shell, and a single shell spanning the whole diverging
envelope can have dv < 0 while its volume grows, so that q does negative work on it.
"""
import argparse
import math

import numpy as np

GAMMA = 5.0 / 3.0
U0 = 0.05
C2, C1 = 2.0, 0.3
CFL = 0.25


class Reference:
    """The solved collapse: energies at every step and profiles at the requested times."""

    def __init__(self, shells, times, t_end, edges=None):
        """`shells` equal-mass shells, or the shells between the mass coordinates `edges`
        (0 = e_0 < e_1 < ... < e_n = 1) when they are given."""
        if edges is None:
            edges, masses = np.arange(shells + 1) / shells, np.full(shells, 1.0 / shells)
        else:
            edges = np.asarray(edges, dtype=float)
            masses = np.diff(edges)
        self.shells = len(masses)
        self.history = None  # columns t, kinetic, thermal, potential
        self.profiles = {}   # t -> dict(r, rho, v, u, entropy, m) at the shell centres
        self._solve(edges, masses, sorted(set(times)), t_end)

    def energies(self, t):
        """Kinetic, thermal, potential at time t (linear between the steps)."""
        h = self.history
        return tuple(float(np.interp(t, h[:, 0], h[:, k])) for k in (1, 2, 3))

    def kineticPeak(self):
        """(time, value) of the largest kinetic energy, refined by a parabola through the top three steps."""
        h = self.history
        i = int(np.argmax(h[:, 1]))
        if 0 < i < len(h) - 1:
            t3, k3 = h[i - 1:i + 2, 0], h[i - 1:i + 2, 1]
            a, b, c = np.polyfit(t3, k3, 2)
            if a < 0:
                tp = -b / (2 * a)
                return float(tp), float(np.polyval((a, b, c), tp))
        return float(h[i, 0]), float(h[i, 1])

    def _solve(self, m_edge, dm, times, t_end):
        n = len(dm)                                   # m_edge: the mass inside each node, dm each shell's mass
        r = np.sqrt(m_edge)                           # rho = 1/(2 pi r): m = r^2
        v = np.zeros(n + 1)
        u = np.full(n, U0)
        mu = np.empty(n + 1)                          # node masses
        mu[0] = 0.5 * dm[0]
        mu[1:-1] = 0.5 * (dm[:-1] + dm[1:])
        mu[-1] = 0.5 * dm[-1]
        inside = np.concatenate(([0.0], np.cumsum(mu)[:-1]))
        pull = inside[1:] + 0.5 * mu[1:]              # G (M_<i + mu_i/2) for nodes 1..n (node 0 stays at r = 0)

        def volume(r):
            return 4.0 * math.pi / 3.0 * (r[1:] ** 3 - r[:-1] ** 3)

        def forces(r, v, u):
            """Accelerations of the nodes and P + q of the shells at positions r, velocities v, energies u."""
            rho = dm / volume(r)
            P = (GAMMA - 1) * rho * u
            cs = np.sqrt(GAMMA * P / rho)
            dv = v[1:] - v[:-1]
            Pq = P + np.where(dv < 0, rho * (C2 * dv * dv + C1 * cs * np.abs(dv)), 0.0)
            a = np.zeros_like(r)
            outer = np.append(Pq[1:], 0.0)            # P + q on the outer side of nodes 1..n
            a[1:] = -4.0 * math.pi * r[1:] ** 2 * (outer - Pq) / mu[1:] - pull / r[1:] ** 2
            return a, Pq, rho, P, cs, dv

        def heat(u, r, Pq, w, dt):
            """u after the work that each shell's P + q does on its two nodes moving at w for dt."""
            area = 4.0 * math.pi * r ** 2
            return u - dt * Pq * (area[1:] * w[1:] - area[:-1] * w[:-1]) / dm

        def potential(r):
            return -float(np.sum(mu[1:] * pull / r[1:]))

        t = 0.0
        history = []
        pending = [x for x in times if x <= t_end]

        def record():
            history.append((t, 0.5 * float(np.sum(mu * v * v)), float(np.sum(dm * u)), potential(r)))

        def profile():
            rho = dm / volume(r)
            P = (GAMMA - 1) * rho * u
            self.profiles[round(t, 12)] = dict(r=0.5 * (r[1:] + r[:-1]), rho=rho, v=0.5 * (v[1:] + v[:-1]),
                                               u=u.copy(), entropy=P / rho ** GAMMA, m=0.5 * (m_edge[1:] + m_edge[:-1]))

        record()
        if pending and pending[0] == 0.0:
            profile()
            pending.pop(0)
        a, Pq, rho, P, cs, dv = forces(r, v, u)
        while t < t_end * (1 - 1e-12):
            dt = CFL * float(np.min((r[1:] - r[:-1]) / (cs + 2 * C2 * np.abs(dv) + 1e-300)))
            dt = min(dt, 0.05 * float(np.min(np.sqrt(r[1:] ** 3 / pull))))  # 0.05 sqrt(r / g)
            target = pending[0] if pending else t_end
            if t + dt >= target * (1 - 1e-12):
                dt = target - t
            # Kick, drift, kick; each kick's pressure and viscous work goes into the shells' u
            # (the forces times the mean of the node's velocities before and after the kick), so
            # kinetic + thermal energy is exchanged exactly and only gravity's work is approximate.
            vh = v + 0.5 * dt * a
            u = heat(u, r, Pq, 0.5 * (v + vh), 0.5 * dt)
            r = r + dt * vh
            if np.any(r[1:] <= r[:-1]):
                raise RuntimeError(f"shells crossed at t = {t:.6g} (N = {n}): take a smaller CFL")
            a, Pq, rho, P, cs, dv = forces(r, vh, u)
            v = vh + 0.5 * dt * a
            u = heat(u, r, Pq, 0.5 * (vh + v), 0.5 * dt)
            if not np.all(u > 0):
                raise RuntimeError(f"u <= 0 at t = {t:.6g} (N = {n}): take a smaller CFL")
            a, Pq, rho, P, cs, dv = forces(r, v, u)
            t += dt
            record()
            if pending and abs(t - pending[0]) < 1e-12 * max(1.0, t):
                t = pending.pop(0)
                profile()
        self.history = np.array(history)
        self.steps = len(history) - 1


STANDARD_TIMES = (0.0, 0.8, 1.2, 1.6, 2.0, 2.4, 3.0)


def coarsenedEnvelope(shells, fraction, envelopeShells):
    """Mass coordinates of shell edges: round(shells (1 - fraction)) equal shells inside
    1 - fraction, then `envelopeShells` equal shells holding the outer `fraction` of the mass."""
    if not 0 < fraction < 1:
        raise ValueError(f"the envelope's mass fraction must lie in (0, 1), not {fraction:g}")
    if envelopeShells < 2:
        raise ValueError(f"the envelope needs at least 2 shells, not {envelopeShells} (see the module's docstring)")
    inner = np.linspace(0.0, 1.0 - fraction, max(1, round(shells * (1.0 - fraction))) + 1)
    return np.concatenate((inner, np.linspace(1.0 - fraction, 1.0, envelopeShells + 1)[1:]))


def envelopeTable(shells, envelopes, end):
    """Markdown rows: each coarsened envelope's energies at the standard times against `shells` equal shells."""
    times = [t for t in STANDARD_TIMES if 0 < t <= end]
    fine = Reference(shells, [], end)
    print("| outer mass | its shells | " + " | ".join(f"K, U, W at t = {t:g}" for t in times) + " | energy change |")
    print("|---|---|" + "---|" * (len(times) + 1))
    for fraction, k in envelopes:
        ref = Reference(0, [], end, edges=coarsenedEnvelope(shells, fraction, k))
        cells = []
        for t in times:
            ratios = (a / b - 1 for a, b in zip(ref.energies(t), fine.energies(t)))
            cells.append(", ".join(f"{x:+.3f}" for x in ratios))
        e0, e1 = sum(ref.history[0, 1:]), sum(ref.history[-1, 1:])
        print(f"| {fraction:g} | {k} | " + " | ".join(cells) + f" | {e1 / e0 - 1:.1e} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--shells", type=int, nargs="+", default=None)
    ap.add_argument("--end", type=float, default=3.0)
    ap.add_argument("--outer", type=float, nargs="+", metavar="F K",
                    help="pairs: the outer mass fraction F in K shells")
    args = ap.parse_args()
    if args.outer is not None:
        if len(args.outer) % 2 or any(k != int(k) for k in args.outer[1::2]):
            ap.error("--outer takes pairs F K: a mass fraction and a whole number of shells")
        if args.shells is not None and len(args.shells) != 1:
            ap.error("--outer compares with one equal-shell solution: give one --shells N")
        pairs = [(f, int(k)) for f, k in zip(args.outer[::2], args.outer[1::2])]
        for f, k in pairs:
            try:
                coarsenedEnvelope(100, f, k)
            except ValueError as e:
                ap.error(str(e))
        envelopeTable(args.shells[0] if args.shells else 2000, pairs, args.end)
        return
    args.shells = args.shells or [1000, 2000, 4000, 8000]
    print("| N shells | steps | t | kinetic | thermal | potential | total |")
    print("|---|---|---|---|---|---|---|")
    peaks = []
    for n in args.shells:
        ref = Reference(n, [], args.end)
        for t in STANDARD_TIMES:
            if t > args.end:
                continue
            k, th, w = ref.energies(t)
            print(f"| {n} | {ref.steps} | {t:g} | {k:.4f} | {th:.4f} | {w:.4f} | {k + th + w:.5f} |")
        peaks.append((n, ref.kineticPeak()))
    print()
    print("| N shells | kinetic peak time | kinetic peak |")
    print("|---|---|---|")
    for n, (tp, kp) in peaks:
        print(f"| {n} | {tp:.4f} | {kp:.4f} |")


if __name__ == "__main__":
    main()
