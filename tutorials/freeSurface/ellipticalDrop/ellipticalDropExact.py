#!/usr/bin/python3
"""The incompressible elliptical drop (Monaghan 1994, J. Comput. Phys. 110, 399), standard
library only.

A drop with the linear velocity field u = -A(t) x, v = A(t) y keeps an elliptical boundary
x²/a² + y²/b² = 1 with da/dt = -A a, db/dt = A b (so a b = 1 for the unit disc). Euler's equation
with the free-surface pressure p = p_c (1 - x²/a² - y²/b²) gives, in x and y,
    -dA/dt + A² = 2 p_c / (rho a²),    dA/dt + A² = 2 p_c / (rho b²),
hence
    dA/dt = A² (a² - b²) / (a² + b²),    p_c = rho A² a² b² / (a² + b²).
The three ODEs are integrated with the classical 4th-order Runge-Kutta method. Two invariants
that the integration does not impose check it: the area, a b = 1, and the kinetic energy,
rho pi a b A² (a² + b²) / 8 (the pressure does no work: incompressible, p = 0 on the surface).

    ellipticalDropExact.py [END_TIME [STEPS]]   prints t, a, b, A, p_c as CSV
    ellipticalDropExact.py --check [END_TIME]   exits 1 unless both invariants hold to 1e-9
"""
import sys

RHO0, A0 = 1000.0, 100.0


def rates(state):
    a, b, A = state
    return (-A * a, A * b, A * A * (a * a - b * b) / (a * a + b * b))


def centrePressure(a, b, A, rho=RHO0):
    return rho * A * A * a * a * b * b / (a * a + b * b)


def solve(endTime, steps=20000, a0=1.0, b0=1.0, A0=A0):
    """[(t, a, b, A)] at steps + 1 equally spaced times from 0 to endTime (RK4)."""
    dt = endTime / steps
    state = (a0, b0, A0)
    out = [(0.0,) + state]
    for n in range(steps):
        k1 = rates(state)
        k2 = rates(tuple(s + 0.5 * dt * k for s, k in zip(state, k1)))
        k3 = rates(tuple(s + 0.5 * dt * k for s, k in zip(state, k2)))
        k4 = rates(tuple(s + dt * k for s, k in zip(state, k3)))
        state = tuple(s + dt / 6 * (p + 2 * q + 2 * r + w) for s, p, q, r, w in zip(state, k1, k2, k3, k4))
        out.append(((n + 1) * dt,) + state)
    return out


def at(solution, t):
    """(a, b, A) at time t, linearly interpolated between the solution's steps."""
    dt = solution[1][0] - solution[0][0]
    k = min(max(int(t / dt), 0), len(solution) - 2)
    w = (t - solution[k][0]) / dt
    return tuple((1 - w) * p + w * q for p, q in zip(solution[k][1:], solution[k + 1][1:]))


def invariantErrors(solution):
    """Largest relative drift of the area a b and of A² (a² + b²) (the kinetic energy over area)."""
    t0, a0, b0, A0 = solution[0]
    energy0 = A0 * A0 * (a0 * a0 + b0 * b0)
    area = max(abs(a * b / (a0 * b0) - 1) for _, a, b, _ in solution)
    energy = max(abs(A * A * (a * a + b * b) / energy0 - 1) for _, a, b, A in solution)
    return area, energy


def check(endTime):
    area, energy = invariantErrors(solve(endTime))
    print(f"exact drop to t = {endTime:g}: area a b drifts by {area:.1e}, kinetic energy by {energy:.1e}")
    if max(area, energy) > 1e-9:
        sys.exit("the exact drop's invariants drift by more than 1e-9: the ODE or its integration is wrong")


def main():
    if sys.argv[1:2] == ["--check"]:
        check(float(sys.argv[2]) if len(sys.argv) > 2 else 0.0076)
        return
    endTime = float(sys.argv[1]) if len(sys.argv) > 1 else 0.0076
    steps = int(sys.argv[2]) if len(sys.argv) > 2 else 76
    print("t,a,b,A,pCentre")
    for t, a, b, A in solve(endTime, 200 * steps)[::200]:
        print(f"{t:.6g},{a:.8f},{b:.8f},{A:.6f},{centrePressure(a, b, A):.6g}")


if __name__ == "__main__":
    main()
