"""qvm_rs against independent solutions: scipy on the same equations written here, the
closed form of the linear model, and a chattering fixed-step reference for the semi-active
system."""

import math

import numpy as np
import pytest
import qvm_rs
import scipy
from scipy.integrate import solve_ivp
from scipy.linalg import expm

# Table 1, written out independently of the package.
MS, MU = 295.0, 39.0
CSH, KS, KT = 5230.0, 55227.0, 201441.0
C1, C2 = 3482.0, 580.0
K1, K2 = 15302.0, 2728.0
T1, T2, T3 = 60063.0, 42509.0, 22875.0
BREAKS = [0.0, 0.5, 0.75, 2.0, 2.5, 4.0]


def road(t):
    if 0.5 <= t <= 0.75:
        return 0.025 * (1.0 - math.cos(8.0 * math.pi * t))
    if 2.0 <= t <= 2.5:
        return 0.05 * (1.0 - math.cos(4.0 * math.pi * t))
    return 0.0


def rhs_factory(system, bs=841.0, bu=2512.0, zr=road):
    def rhs(t, x):
        zs, zu, vs, vu = x
        d, v, de = zs - zu, vs - vu, zu - zr(t)
        if system == "passive-linear":
            fs, ft, body = KS * d, KT * de, -CSH * v
        elif system == "passive-tangent":
            fs, ft, body = K1 * d, T1 * de, -C1 * v
        elif system == "active-tangent":
            fs, ft, body = K1 * d, T1 * de, -bs * vs + bu * vu
        else:
            fs = K1 * d + K2 * d**3
            ft = T1 * de + T2 * de**2 - T3 * de**3
            if system == "passive":
                body = -(C1 * v + C2 * v * abs(v))
            elif system == "active":
                body = -bs * vs + bu * vu
            else:
                raise ValueError(system)
        return [vs, vu, (-fs + body) / MS, (fs - body - ft) / MU]

    return rhs


def scipy_reference(system, t_eval, **kw):
    """solve_ivp restarted at every road breakpoint, tight tolerances."""
    rhs = rhs_factory(system, **kw)
    y = np.zeros(4)
    ts, ys = [], []
    for a, b in zip(BREAKS[:-1], BREAKS[1:]):
        sel = t_eval[(t_eval >= a) & ((t_eval < b) | (b == BREAKS[-1]))]
        sol = solve_ivp(rhs, (a, b), y, method="DOP853", rtol=1e-12, atol=1e-14, t_eval=sel, dense_output=True)
        assert sol.success
        ts.append(sol.t)
        ys.append(sol.y)
        y = sol.sol(b)
    t = np.concatenate(ts)
    Y = np.concatenate(ys, axis=1)
    acc = np.array([rhs(ti, Y[:, i])[2] for i, ti in enumerate(t)])
    return t, Y, acc


def rel_err(a, b):
    return np.max(np.abs(a - b)) / np.max(np.abs(b))


@pytest.mark.parametrize("system", ["passive-linear", "passive", "active"])
def test_smooth_systems_match_scipy(system):
    r = qvm_rs.simulate(system, rtol=1e-10, atol=1e-13, dt_out=2e-3)
    assert r.success
    t, Y, acc = scipy_reference(system, r.t)
    np.testing.assert_allclose(t, r.t, rtol=0, atol=1e-12)
    assert rel_err(r.body_displacement, Y[0]) < 1e-6
    assert rel_err(r.body_velocity, Y[2]) < 1e-6
    assert rel_err(r.body_acceleration, acc) < 1e-6
    assert rel_err(r.wheel_displacement, Y[1]) < 1e-6


@pytest.mark.parametrize("system, reference", [("passive", "passive-tangent"), ("active", "active-tangent")])
def test_the_linear_plant_is_the_tangent_written_out(system, reference):
    # plant="linear": k_s1 d, c_sh1 v, k_t1 delta (the plant of the bound), not Eq. 7-9's rates.
    r = qvm_rs.simulate(system, rtol=1e-10, atol=1e-13, dt_out=2e-3, plant="linear")
    _t, Y, acc = scipy_reference(reference, r.t)
    assert rel_err(r.body_displacement, Y[0]) < 1e-6
    assert rel_err(r.body_acceleration, acc) < 1e-6
    with pytest.raises(ValueError, match="plant"):
        qvm_rs.simulate("passive-linear", plant="linear")
    with pytest.raises(ValueError, match="plant"):
        qvm_rs.simulate(system, plant="rigid")


def rk4_semi_active(bs, bu, h, t_end, every, c1=C1):
    """Fixed-step RK4 that applies the on-off rule at every stage (it chatters on sliding
    phases, averaging to the Filippov solution as h -> 0); ``c1`` is the damper's c_sh1."""

    def f(t, zs, zu, vs, vu):
        d, v, de = zs - zu, vs - vu, zu - road(t)
        fs = K1 * d + K2 * d * d * d
        ft = de * (T1 + de * (T2 - T3 * de))
        fsh = c1 * v + C2 * v * abs(v)
        fa = -bs * vs + bu * vu
        body = fa if fa * fsh <= 0 else -fsh
        return vs, vu, (-fs + body) / MS, (fs - body - ft) / MU

    n = round(t_end / h)
    x = [0.0, 0.0, 0.0, 0.0]
    out = []
    for i in range(n + 1):
        t = i * h
        if i % every == 0:
            out.append((t, *x))
        if i == n:
            break
        a = f(t, *x)
        b = f(t + h / 2, *[x[j] + h / 2 * a[j] for j in range(4)])
        c = f(t + h / 2, *[x[j] + h / 2 * b[j] for j in range(4)])
        d = f(t + h, *[x[j] + h * c[j] for j in range(4)])
        x = [x[j] + h / 6 * (a[j] + 2 * b[j] + 2 * c[j] + d[j]) for j in range(4)]
    return np.array(out)


def test_semi_active_matches_a_chattering_fixed_step_reference():
    # h = 1e-5: the chatter across the sliding surface perturbs the velocities by about
    # h * (jump in acceleration) ~ 1e-4 m/s, and each switch instant is resolved to O(h) in
    # time, so the reference vouches for about 1e-4 of the peak on the body and, the wheel's
    # acceleration jumps being 7.6 times larger (m_s / m_u), about 1e-3 on the wheel.
    # Measured: 1.6e-5, 2.3e-5 and 2.1e-4.
    h, every = 1e-5, 100
    ref = rk4_semi_active(841.0, 2512.0, h, 4.0, every)
    r = qvm_rs.simulate("semi-active", rtol=1e-9, atol=1e-12, dt_out=h * every)
    assert r.success and r.slides == 3
    assert r.t.shape == ref[:, 0].shape
    assert rel_err(r.body_displacement, ref[:, 1]) < 2e-4
    assert rel_err(r.body_velocity, ref[:, 3]) < 2e-4
    assert rel_err(r.wheel_velocity, ref[:, 4]) < 2e-3


def test_the_paper_device_leaves_rest_where_its_two_forces_agree():
    # With b_u = 0 at rest both factors of the rule (F_a = -b_s z_s', v) start from zero, where
    # the ON and OFF forces agree; the probe just after the bump's start cannot tell the modes
    # apart, which ended in Zeno at t = 0.5 before (c_sh1 = 8000). The run leaves rest OFF and
    # matches the chattering reference as the paper's own gains do.
    h, every = 1e-5, 100
    ref = rk4_semi_active(5000.0, 0.0, h, 4.0, every, c1=8000.0)
    r = qvm_rs.simulate("semi-active", bs=5000.0, bu=0.0, vehicle=qvm_rs.Vehicle(csh1=8000.0), rtol=1e-9,
                        atol=1e-12, dt_out=h * every)
    assert r.success and r.slides > 0
    assert rel_err(r.body_displacement, ref[:, 1]) < 2e-4
    assert rel_err(r.body_velocity, ref[:, 3]) < 2e-4
    assert rel_err(r.wheel_velocity, ref[:, 4]) < 2e-3
    # At the default tolerance too.
    assert qvm_rs.simulate("semi-active", bs=5000.0, bu=0.0, vehicle=qvm_rs.Vehicle(csh1=8000.0)).success


def test_step_counts_equal_scipy_live():
    """Passive linear, double bump, rtol 1e-6, atol 1e-9, max_step 0.01, no breakpoints."""
    rhs = rhs_factory("passive-linear")
    sol = solve_ivp(rhs, (0.0, 4.0), np.zeros(4), method="RK45", rtol=1e-6, atol=1e-9, max_step=0.01)
    assert sol.success
    accepted = sol.t.size - 1
    rejected = (sol.nfev - 2) // 6 - accepted
    r = qvm_rs.simulate("passive-linear", rtol=1e-6, atol=1e-9, max_step=0.01, breakpoints=False)
    assert (r.nfev, r.naccept, r.nreject) == (sol.nfev, accepted, rejected), scipy.__version__


def exact_sine(t):
    """Closed form of Eq. (21) under z_r = 0.1 sin(2t) from rest, with scipy's expm."""
    A = np.array(
        [
            [0, 0, 1, 0],
            [0, 0, 0, 1],
            [-KS / MS, KS / MS, -CSH / MS, CSH / MS],
            [KS / MU, -(KS + KT) / MU, CSH / MU, -CSH / MU],
        ]
    )
    b = np.array([0, 0, 0, KT / MU]) * 0.1
    w = 2.0
    # x_p = S sin(wt) + C cos(wt): A S + w C = -b, A C - w S = 0.
    M = np.block([[A, w * np.eye(4)], [-w * np.eye(4), A]])
    sc = np.linalg.solve(M, np.concatenate([-b, np.zeros(4)]))
    S, C = sc[:4], sc[4:]
    return np.array([S * np.sin(w * ti) + C * np.cos(w * ti) + expm(A * ti) @ (-C) for ti in t])


def test_sine_verification_against_the_closed_form():
    errors = []
    for rtol in (1e-4, 1e-6, 1e-8):
        r = qvm_rs.simulate("passive-linear", road=qvm_rs.Sine(), t_end=10.0, dt_out=0.05, rtol=rtol, atol=rtol * 1e-4)
        X = exact_sine(r.t)
        errors.append(max(np.max(np.abs(r.body_displacement - X[:, 0])), np.max(np.abs(r.wheel_displacement - X[:, 1]))))
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 1e-7
    # The package's own verification agrees with this independent closed form.
    rows = qvm_rs.verify([1e-8])
    assert rows[0]["max_abs_error_body"] < 1e-7


def test_linearisation_matches_eq21():
    A, b = qvm_rs.linearisation("passive-linear")
    assert A.shape == (4, 4)
    np.testing.assert_allclose(A[2], [-KS / MS, KS / MS, -CSH / MS, CSH / MS])
    np.testing.assert_allclose(b, [0, 0, 0, KT / MU])
    A_act, _ = qvm_rs.linearisation("active", bs=841, bu=2512)
    A_printed, _ = qvm_rs.linearisation("active-printed-sign", bs=841, bu=2512)
    assert np.linalg.eigvals(A_act).real.max() < 0
    assert np.linalg.eigvals(A_printed).real.max() > 30


def _sh_add_reference(alpha_x, c_min, c_max, t_eval):
    """SH-ADD on the non-linear quarter car written out as its Filippov solution: the damper
    force that holds s = ż_s + α_x z̈_s at zero, D_eq = F_s - m_s ż_s / α_x, projected onto
    [-c_max v, -c_min v] (continuous, so no event is needed), with the objective's integrand
    as a fifth state."""
    g = 9.81

    def rhs(t, x):
        zs, zu, vs, vu, _ = x
        d, v, de = zs - zu, vs - vu, zu - road(t)
        fs = K1 * d + K2 * d**3
        ft = T1 * de + T2 * de**2 - T3 * de**3
        lo, hi = sorted((-c_max * v, -c_min * v))
        force = min(max(fs - MS * vs / alpha_x, lo), hi)
        a_s, a_u = (-fs + force) / MS, (fs - force - ft) / MU
        return [vs, vu, a_s, a_u, (a_s / g) ** 2 + 5.0 * (a_u / g) ** 2]

    Y, y = by_road_pieces(rhs, np.zeros(5), t_eval)
    return Y, y[4] / BREAKS[-1]


def by_road_pieces(rhs, y, t_eval):
    """DOP853 at tight tolerances restarted at every road breakpoint: the states at t_eval and
    at the end."""
    ys = []
    for a, b in zip(BREAKS[:-1], BREAKS[1:]):
        sel = t_eval[(t_eval >= a) & ((t_eval < b) | (b == BREAKS[-1]))]
        sol = solve_ivp(rhs, (a, b), y, method="DOP853", rtol=1e-11, atol=1e-13, t_eval=sel, dense_output=True)
        assert sol.success
        ys.append(sol.y)
        y = sol.sol(b)
    return np.concatenate(ys, axis=1), y


@pytest.mark.parametrize("alpha_x", [0.1, 0.2378, 1.0])
def test_sh_add_matches_its_projection_written_out_in_scipy(alpha_x):
    c_min, c_max = qvm_rs.Vehicle().damper_range
    t = np.linspace(0.0, 4.0, 4001)
    y, f = _sh_add_reference(alpha_x, c_min, c_max, t)
    r = qvm_rs.simulate("semi-active", law="sh-add", alpha_x=alpha_x, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(r.t, t, atol=1e-12)
    for i, got in enumerate([r.body_displacement, r.wheel_displacement, r.body_velocity, r.wheel_velocity]):
        scale = np.abs(y[i]).max()
        assert np.abs(got - y[i]).max() < 1e-7 * scale, (i, np.abs(got - y[i]).max() / scale)
    assert abs(r.objective - f) < 1e-7 * f, (r.objective, f)
    assert r.slides > 0
