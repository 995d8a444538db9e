"""The clairvoyant optimum against an independent finite-horizon LQ with the road known in
advance (scipy's matrix exponential, a Riccati recursion and a backward sweep for the road)."""

import numpy as np
import pytest
import scipy.linalg

import qvm_rs

G = 9.81


def _interval(vehicle, alpha, h):
    """Φ and the exact interval cost M of the plant with [x; u; w] held over h (Van Loan)."""
    ms, mu, ks, kt = vehicle.ms, vehicle.mu, vehicle.ks1, vehicle.kt1
    a = np.zeros((6, 6))
    a[:4, :4] = [[0, 1, 0, -1], [-ks / ms, 0, 0, 0], [0, 0, 0, 1], [ks / mu, 0, -kt / mu, 0]]
    a[:4, 4] = [0, 1 / ms, 0, -1 / mu]
    a[:4, 5] = [0, 0, -1, 0]
    # The accelerations [z̈_s, z̈_u] = C [x; u; w].
    c = np.array([[-ks / ms, 0, 0, 0, 1 / ms, 0], [ks / mu, 0, -kt / mu, 0, -1 / mu, 0]])
    q = c.T @ np.diag([1.0, alpha]) @ c
    big = np.zeros((12, 12))
    big[:6, :6], big[:6, 6:], big[6:, 6:] = -a.T * h, q * h, a * h
    e = scipy.linalg.expm(big)
    phi = e[6:, 6:]
    return phi[:4], phi[:4].copy(), phi.T @ e[:6, 6:]


def _preview_lq(vehicle, alpha, road_heights, h):
    """The optimal held forces for the known road by dynamic programming, and their cost."""
    phi, _, m = _interval(vehicle, alpha, h)
    A, B, E = phi[:, :4], phi[:, 4:5], phi[:, 5:6]
    w = np.diff(road_heights) / h
    n = w.size
    P, p = np.zeros((4, 4)), np.zeros((4, 1))
    gains = []
    Mxx, Mxu, Mxw = m[:4, :4], m[:4, 4:5], m[:4, 5:6]
    Muu, Muw = m[4, 4], m[4, 5]
    for k in reversed(range(n)):
        g = Muu + (B.T @ P @ B).item()
        lx = Mxu.T + B.T @ P @ A                  # the u-x coupling, 1 x 4
        lw = Muw + (B.T @ P @ E).item()
        lp = (B.T @ p).item()
        K, kff = lx / g, (lw * w[k] + lp) / g      # u = -K x - kff
        gains.append((K, kff))
        P_next = Mxx + A.T @ P @ A - lx.T @ lx / g
        p = Mxw * w[k] + A.T @ P @ E * w[k] + A.T @ p - lx.T * (lw * w[k] + lp) / g
        P = 0.5 * (P_next + P_next.T)
    gains.reverse()
    x = np.zeros((4, 1))
    cost, forces = 0.0, []
    for k in range(n):
        K, kff = gains[k]
        u = (-K @ x).item() - kff
        z = np.vstack([x, [[u]], [[w[k]]]])
        cost += (z.T @ m @ z).item()
        forces.append(u)
        x = A @ x + B * u + E * w[k]
    return np.array(forces), cost / (h * n * G * G)


def test_the_qp_and_the_preview_lq_find_the_same_optimum():
    v = qvm_rs.Vehicle()
    r = qvm_rs.clairvoyant(travel_limit=None, contact=False)
    road = qvm_rs.DoubleBump().height(r.t)
    forces, f_lq = _preview_lq(v, 5.0, road, r.t[1] - r.t[0])
    assert abs(r.f_star - f_lq) / f_lq < 5e-3, (r.f_star, f_lq)
    # The same trajectory, not only the same cost.
    assert np.max(np.abs(r.force - forces)) < 1e-3 * np.max(np.abs(forces))


def test_the_limits_bind_and_the_replay_reproduces_the_optimum():
    free = qvm_rs.clairvoyant(travel_limit=None, contact=False)
    r = qvm_rs.clairvoyant()
    assert r.travel_limit == pytest.approx(qvm_rs.simulate("passive").suspension_travel.__abs__().max(), rel=1e-2)
    assert np.abs(r.suspension_travel).max() <= r.travel_limit * (1 + 1e-6)
    assert np.abs(free.suspension_travel).max() > r.travel_limit   # the limit binds
    assert r.f_star >= free.f_star
    static = qvm_rs.Vehicle().static_tire_load
    assert np.all(static - qvm_rs.Vehicle().kt1 * r.tire_deflection >= -1e-6 * static)
    assert abs(r.linear_replay["f"] / r.f_star - 1) < 5e-3
    assert r.nonlinear_replay["success"] and r.nonlinear_replay["f"] > r.f_star
    df = r.to_pandas()
    assert list(df.columns)[0] == "t_s" and len(df) == r.t.size


def test_the_optimum_bounds_every_law_on_the_linear_plant():
    linear = qvm_rs.Vehicle(ks2=0.0, kt2=0.0, kt3=0.0)
    best = qvm_rs.clairvoyant(vehicle=linear, travel_limit=None, contact=False).f_star
    for law in qvm_rs.laws():
        if "active" in law["systems"]:
            assert best <= qvm_rs.objective("active", law=law["name"], vehicle=linear), law["name"]


@pytest.mark.parametrize("kwargs, match", [
    ({"travel_limit": 0.001, "force_limit": 10.0, "contact": False, "t_end": 1.0, "dt": 2e-3},
     "travel limit 0.001 m with the force limit 10 N"),
    ({"travel_limit": 0.0}, "travel_limit"),
    ({"travel_limit": "tight"}, "travel_limit"),
    ({"dt": 1e-7}, "dt"),
    ({"dt": -1.0}, "dt"),
])
def test_bad_clairvoyant_input_is_refused_naming_it(kwargs, match):
    with pytest.raises(ValueError, match=match):
        qvm_rs.clairvoyant(**kwargs)
    with pytest.raises(TypeError, match="dt"):
        qvm_rs.clairvoyant(dt="0.001")
