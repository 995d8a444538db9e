"""The clairvoyant optimum against an independent finite-horizon LQ with the road known in
advance (scipy's matrix exponential, a Riccati recursion and a backward sweep for the road)."""

import numpy as np
import pytest
import qvm_rs
import scipy.linalg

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
    assert next(iter(df.columns)) == "t_s" and len(df) == r.t.size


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
    # Held only at the nodes by chattering forces: 1 m of travel between them.
    ({"travel_limit": 0.001}, "travel_limit = 0.001: is held only at the optimum's nodes"),
    ({"travel_limit": "tight"}, "travel_limit"),
    ({"dt": 1e-7}, "dt"),
    ({"dt": -1.0}, "dt"),
])
def test_bad_clairvoyant_input_is_refused_naming_it(kwargs, match):
    with pytest.raises(ValueError, match=match):
        qvm_rs.clairvoyant(**kwargs)
    with pytest.raises(TypeError, match="dt"):
        qvm_rs.clairvoyant(dt="0.001")


# The semi-active optimum.

def _ipopt_semi_active(vehicle, alpha, road_heights, h, c_min, c_max, travel, tire, c0, substeps):
    """The semi-active problem written out in CasADi: c held per interval in the box, RK4 on
    `substeps` equal substeps with the cost as a fifth state, travel and tire deflection limits
    at the nodes; IPOPT from `c0`. Returns the optimal c and its objective."""
    import casadi as ca

    ms, mu, ks, kt = vehicle.ms, vehicle.mu, vehicle.ks1, vehicle.kt1
    w = np.diff(road_heights) / h
    n = w.size
    T = n * h

    def rate(x, c, wk):
        v = x[1] - x[3]
        a_s = (-ks * x[0] - c * v) / ms
        a_u = (ks * x[0] + c * v - kt * x[2]) / mu
        dx = ca.vertcat(x[1] - x[3], a_s, x[3] - wk, a_u)
        return dx, (a_s ** 2 + alpha * a_u ** 2) / (G * G * T)

    c = ca.SX.sym("c", n)
    x = ca.SX.zeros(4)
    q = 0
    nodes = []
    dt = h / substeps
    for k in range(n):
        for _ in range(substeps):
            k1, q1 = rate(x, c[k], w[k])
            k2, q2 = rate(x + dt / 2 * k1, c[k], w[k])
            k3, q3 = rate(x + dt / 2 * k2, c[k], w[k])
            k4, q4 = rate(x + dt * k3, c[k], w[k])
            x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            q = q + dt / 6 * (q1 + 2 * q2 + 2 * q3 + q4)
        nodes.append(x)
    g = ca.vertcat(*[ca.vertcat(xk[0], xk[2]) for xk in nodes])
    lbg = np.tile([-travel, -np.inf], n)
    ubg = np.tile([travel, tire], n)
    solver = ca.nlpsol("s", "ipopt", {"x": c, "f": q, "g": g},
                       {"ipopt.print_level": 0, "print_time": False, "ipopt.tol": 1e-10,
                        "ipopt.max_iter": 3000})
    sol = solver(x0=c0, lbx=c_min, ubx=c_max, lbg=lbg, ubg=ubg)
    assert solver.stats()["success"], solver.stats()["return_status"]
    return np.asarray(sol["x"]).ravel(), float(sol["f"])


@pytest.fixture(scope="module")
def short_semi_active():
    """The semi-active optimum on the first 1.2 s of the double bump at 10 ms."""
    v = qvm_rs.Vehicle()
    return v, qvm_rs.clairvoyant(device="semi-active", t_end=1.2, dt=1e-2)


def test_ipopt_from_the_semi_active_optimum_finds_nothing_better(short_semi_active):
    pytest.importorskip("casadi")
    v, r = short_semi_active
    road = qvm_rs.DoubleBump()
    heights = np.asarray(road.height(r.t))
    tire = v.static_tire_load / v.kt1
    args = (v, 5.0, heights, r.t[1] - r.t[0], r.c_min, r.c_max, r.travel_limit, tire)
    _c_ip, f_ip = _ipopt_semi_active(*args, r.damping, qvm_rs._core.SEMI_ACTIVE_SUBSTEPS)
    # Ours is a local optimum of the same discrete problem: IPOPT from it stays there.
    assert f_ip == pytest.approx(r.f, rel=1e-5)
    assert f_ip >= r.f * (1 - 1e-5)
    # IPOPT from the mid-range constant reaches no better optimum than ours.
    mid = np.full(r.damping.size, 0.5 * (r.c_min + r.c_max))
    _, f_mid = _ipopt_semi_active(*args, mid, qvm_rs._core.SEMI_ACTIVE_SUBSTEPS)
    assert r.f <= f_mid * (1 + 1e-4)


def test_the_semi_active_optimum_replays_halves_and_keeps_its_limits(short_semi_active):
    _v, r = short_semi_active
    assert r.violation <= 1e-6
    assert np.all((r.damping >= r.c_min) & (r.damping <= r.c_max))
    # The adaptive replay of the held c(t) (on the true road, not its velocity held per 10 ms
    # interval) and the solve at dt/2 agree with the optimum to the interval's O(dt^2).
    assert r.linear_replay["success"]
    assert r.linear_replay["f"] == pytest.approx(r.f, rel=2e-2)
    assert r.halved_f == pytest.approx(r.f, rel=2e-2)
    # Between the nodes the travel overshoots its limit by at most 0.5 %, and F_z stays >= 0.
    assert r.linear_replay["peak_travel"] <= 1.005 * r.travel_limit
    assert r.linear_replay["min_contact_force"] >= 0.0
    # The damper only dissipates, and the optimum is no worse than any start.
    assert np.all(r.force * (r.body_velocity - r.wheel_velocity) <= 1e-9)
    assert all(r.f <= s["f_start"] * (1 + 1e-9) for s in r.starts if s["violation_start"] <= 1e-6)
    # Every variable-damper law of the library is a start, or says why it is not.
    dampers = {law["name"] for law in qvm_rs.laws()
               if "semi-active" in law["systems"] and str(law["semi_active_device"]).startswith("variable")}
    labels = {s["label"] for s in r.starts} | {why.split(":")[0] for why in r.skipped_starts}
    assert dampers <= labels, dampers - labels


def test_the_semi_active_optimum_lies_between_the_active_optimum_and_passive():
    v = qvm_rs.Vehicle()
    semi = qvm_rs.clairvoyant(device="semi-active", t_end=1.2, dt=5e-3, c_min=0.1 * v.csh1, c_max=5 * v.csh1)
    active = qvm_rs.clairvoyant(t_end=1.2, dt=5e-3)
    passive = qvm_rs.objective("passive", t_end=1.2, plant="linear")
    assert active.f_star < semi.f < passive


@pytest.mark.parametrize("kwargs, error, match", [
    ({"device": "hydraulic"}, ValueError, "device"),
    ({"c_min": 1000.0}, ValueError, "semi-active"),
    ({"device": "semi-active", "c_min": 5000.0, "c_max": 3000.0}, ValueError, "c_min"),
    ({"device": "semi-active", "c_max": "big"}, TypeError, "c_max"),
])
def test_bad_semi_active_input_is_refused_naming_it(kwargs, error, match):
    with pytest.raises(error, match=match):
        qvm_rs.clairvoyant(t_end=0.5, **kwargs)
