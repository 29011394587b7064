#!/usr/bin/python3
"""The Evrard tutorial's 1D reference solution (tutorials/planets/evrard/evrardReference.py) with
unequal shells: they conserve the total energy, and coarsening only the envelope (the outer 12 %
of the mass) leaves the energies before the bounce as they were and lowers the kinetic energy
after it, by less as the envelope is cut finer: the measurement behind the tutorial README's
"Why the energies after the bounce converge slowly".

    check_evrard_reference.py EVRARD_TUTORIAL_DIR
"""
import sys

import numpy as np

sys.path.insert(0, sys.argv[1])
from evrardReference import Reference, coarsenedEnvelope  # noqa: E402

N, END = 400, 2.0
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


fine = Reference(N, [], END)

for k in (3, 12):
    coarse = Reference(0, [], END, edges=coarsenedEnvelope(N, 0.12, k))
    e = coarse.history[:, 1:].sum(axis=1)
    change = float(np.max(np.abs(e / e[0] - 1)))
    check(change < 1e-4, f"outer 12 % in {k} shells: total energy changes by {change:.1e} (bound 1e-4)")
    before = max(abs(a / b - 1) for a, b in zip(coarse.energies(0.8), fine.energies(0.8)))
    check(before < 2e-3, f"outer 12 % in {k} shells: energies at t = 0.8 within {before:.1e} of the fine run's "
                         "(bound 2e-3: the shock has not reached the envelope)")
    late = coarse.energies(2.0)[0] / fine.energies(2.0)[0] - 1
    if k == 3:
        check(late < -0.08, f"outer 12 % in 3 shells: kinetic energy at t = 2 {late:+.3f} against the fine run's "
                            "(bound below -0.08)")
    else:
        check(abs(late) < 0.05, f"outer 12 % in 12 shells: kinetic energy at t = 2 {late:+.3f} (bound 0.05)")

for bad in ((1.2, 3), (0.12, 1)):
    try:
        coarsenedEnvelope(N, *bad)
        check(False, f"coarsenedEnvelope{bad} refused")
    except ValueError as err:
        check(True, f"coarsenedEnvelope{bad} refused: {err}")

if failures:
    sys.exit(1)
print("evrard reference ok")
