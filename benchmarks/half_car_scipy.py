"""The half car's eight equations for scipy's RK45: the passive non-linear half car of
docs/half-car.md on the paper's double bump, the rear wheel meeting each bump a wheelbase later
at the bump's speed, written as a user would (plain floats, the states
[z_f, z_r, z_uf, z_ur, dz_f, dz_r, dz_uf, dz_ur] of the body at each axle and the wheels)."""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp


def make(half_car):
    """The right-hand side, the two roads and the breakpoints of ``half_car`` (a qvm_rs.HalfCar
    with identical passive non-linear axles)."""
    h = half_car.to_dict()
    m, iy, a, b = h["mass"], h["pitch_inertia"], h["a"], h["b"]
    q = h["front"]
    mu = q["mu"]
    ks1, ks2, kt1, kt2, kt3, c1, c2 = (q[k] for k in ("ks1", "ks2", "kt1", "kt2", "kt3", "csh1", "csh2"))
    inv_f, inv_r, cross = 1 / m + a * a / iy, 1 / m + b * b / iy, 1 / m - a * b / iy
    wheelbase = a + b
    d1, d2 = wheelbase / (20 / 3.6), wheelbase / (10 / 3.6)

    def bump(t, start, duration, height):
        if start <= t <= start + duration:
            return 0.5 * height * (1.0 - math.cos(2 * math.pi * (t - start) / duration))
        return 0.0

    def front(t):
        return bump(t, 0.5, 0.25, 0.05) + bump(t, 2.0, 0.5, 0.1)

    def rear(t):
        return bump(t, 0.5 + d1, 0.25, 0.05) + bump(t, 2.0 + d2, 0.5, 0.1)

    def rhs(t, y):
        zf, zr, uf, ur, vf, vr, wf, wr = y
        out = []
        for z, u, v, w, road in ((zf, uf, vf, wf, front(t)), (zr, ur, vr, wr, rear(t))):
            d, rel, de = z - u, v - w, u - road
            fs = ks1 * d + ks2 * d**3
            ft = kt1 * de + kt2 * de**2 - kt3 * de**3
            damper = c1 * rel + c2 * rel * abs(rel)
            out.append((-fs - damper, (fs + damper - ft) / mu))
        (bf, af), (br, ar) = out
        return [vf, vr, wf, wr, inv_f * bf + cross * br, cross * bf + inv_r * br, af, ar]

    breaks = sorted({0.0, 0.5, 0.75, 2.0, 2.5, 0.5 + d1, 0.75 + d1, 2.0 + d2, 2.5 + d2, 4.0})
    return rhs, [t for t in breaks if t <= 4.0]


def scipy_run(half_car):
    """RK45 restarted at both wheels' breakpoints, rtol 1e-6, atol 1e-9, 1 ms output: the states
    on the grid and the RHS evaluations."""
    rhs, breaks = make(half_car)
    y = np.zeros(8)
    t_eval = np.linspace(0.0, 4.0, 4001)
    out, nfev = [], 0
    for lo, hi in zip(breaks[:-1], breaks[1:]):
        last = hi == breaks[-1]
        sel = t_eval[(t_eval >= lo) & ((t_eval < hi) | last)]
        te = sel if last else np.append(sel, hi)
        sol = solve_ivp(rhs, (lo, hi), y, method="RK45", rtol=1e-6, atol=1e-9, t_eval=te)
        y = sol.y[:, -1]
        out.append(sol.y if last else sol.y[:, :-1])
        nfev += sol.nfev
    return np.concatenate(out, axis=1), nfev
