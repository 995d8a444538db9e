"""The MR damper against an independent scipy model: Spencer et al.'s Bouc-Wen equations and
the tanh model written here from the paper's form (not from the core), integrated by Radau;
on the dyno and on the quarter car, passive at a fixed voltage and semi-active under the
skyhook through the inverse model. And the refusals."""

import math
import subprocess

import numpy as np
import pytest
import qvm_rs
from scipy.integrate import solve_ivp
from test_api import _cli
from test_crosscheck import BREAKS, K1, K2, MS, MU, T1, T2, T3, road

# Spencer, Dyke, Sain, Carlson (1997), Table 1, from N and cm to SI.
SPENCER = {"c0a": 21.0e2, "c0b": 3.50e2, "k0": 46.9e2, "c1a": 283e2, "c1b": 2.95e2, "k1": 5.00e2, "aa": 140e2, "ab": 695e2,
               "gamma": 363e4, "beta": 363e4, "A": 301.0, "n": 2, "eta": 190.0}
U_MAX = 2.25
Z_MAX = math.sqrt(SPENCER["A"] / (SPENCER["gamma"] + SPENCER["beta"]))
V0 = 0.0387  # the tanh model's fitted v0 (benchmarks/mr_fit.py)


def bw_rates(d, v, u, z, y):
    """(ż, ẏ) and the force of the Bouc-Wen model."""
    p = SPENCER
    alpha, c0, c1 = p["aa"] + p["ab"] * u, p["c0a"] + p["c0b"] * u, p["c1a"] + p["c1b"] * u
    dy = (alpha * z + c0 * v + p["k0"] * (d - y)) / (c0 + c1)
    s = v - dy
    dz = -p["gamma"] * abs(s) * z * abs(z) - p["beta"] * s * z * z + p["A"] * s
    return dz, dy, c1 * dy + p["k1"] * d


def tanh_parts(d, v):
    th = math.tanh(v / V0)
    p = SPENCER
    return (p["c0a"] * v + p["aa"] * Z_MAX * th + p["k1"] * d, p["c0b"] * v + p["ab"] * Z_MAX * th)


def test_the_dyno_follows_scipys_bouc_wen():
    a, f, u = 0.05, 1.5, 1.0
    w = 2 * math.pi * f

    def rhs(t, s):
        z, y = s
        dz, dy, _ = bw_rates(a * math.sin(w * t), a * w * math.cos(w * t), u, z, y)
        return [dz, dy]

    r = qvm_rs.dyno("mr-damper", mr_damper="bouc-wen", levels=[u], cycles=2, points=400)
    sol = solve_ivp(rhs, (0, r.time[-1]), [0.0, 0.0], method="Radau", rtol=1e-11, atol=1e-14, t_eval=r.time)
    assert sol.success
    force = [bw_rates(a * math.sin(w * t), a * w * math.cos(w * t), u, z, y)[2] for t, z, y in zip(sol.t, *sol.y)]
    peak = np.abs(force).max()
    assert peak > 1000.0
    # qvm solves at its default tolerance (rtol 1e-6).
    assert np.abs(r.force - force).max() < 1e-4 * peak
    # Each loop dissipates: the work over the second cycle.
    half = r.time >= 1 / f - 1e-12
    work = np.trapezoid(r.force[half], r.displacement[half])
    assert work > 0.5 * (SPENCER["aa"] + SPENCER["ab"] * u) * Z_MAX * 4 * a


def quarter_car(command):
    """The quarter car (Eq. 12, 13) on an MR damper whose voltage follows `command(x, u)` through
    the filter; state [zs, zu, vs, vu, u, z, y]."""

    def f(t, x):
        zs, zu, vs, vu, u, z, y = x
        d, v, de = zs - zu, vs - vu, zu - road(t)
        fs = K1 * d + K2 * d**3
        ft = T1 * de + T2 * de**2 - T3 * de**3
        dz, dy, fmr = bw_rates(d, v, u, z, y)
        return [vs, vu, (-fs - fmr) / MS, (fs + fmr - ft) / MU, SPENCER["eta"] * (command(x) - u), dz, dy]

    return f


def scipy_run(command, t_eval, u0, rtol=1e-10):
    """Radau from rest over the run's road pieces up to t_eval's end."""
    y = np.array([0, 0, 0, 0, u0, 0, 0], float)
    out = []
    ends = [b for b in BREAKS if b < t_eval[-1]] + [t_eval[-1]]
    for a, b in zip(ends[:-1], ends[1:]):
        ts = t_eval[(t_eval >= a) & (t_eval < b)] if b < ends[-1] else t_eval[t_eval >= a]
        sol = solve_ivp(quarter_car(command), (a, b), y, method="Radau", rtol=rtol, atol=rtol * 1e-3, t_eval=ts,
                        dense_output=True)
        assert sol.success
        out.append(sol.y)
        y = sol.sol(b)
    return np.hstack(out)


def test_a_passive_run_at_a_fixed_voltage_is_scipys():
    r = qvm_rs.simulate("passive", mr_damper="bouc-wen", mr_voltage=1.0, dt_out=0.01, t_end=3.0, rtol=1e-9,
                        atol=1e-12)
    assert r.success
    ref = scipy_run(lambda x: 1.0, r.t, 1.0, rtol=1e-9)
    peak = np.abs(ref[0]).max()
    assert np.abs(r.body_displacement - ref[0]).max() < 1e-6 * peak
    assert np.abs(r.wheel_displacement - ref[1]).max() < 1e-6 * np.abs(ref[1]).max()
    force = np.array([bw_rates(zs - zu, vs - vu, u, z, y)[2] for zs, zu, vs, vu, u, z, y in ref.T])
    assert np.abs(r.device_force + force).max() < 1e-6 * np.abs(force).max()
    assert np.allclose(r.device_on, 1.0 / U_MAX)
    # The stiff method on the same run.
    ro = qvm_rs.simulate("passive", mr_damper="bouc-wen", mr_voltage=1.0, dt_out=0.01, t_end=3.0, rtol=1e-9,
                         atol=1e-12, method="rodas4")
    assert ro.success
    assert np.abs(ro.body_displacement - ref[0]).max() < 1e-6 * peak
    assert np.abs(ro.device_force + force).max() < 1e-6 * np.abs(force).max()


def test_the_skyhook_commands_the_damper_through_the_tanh_inverse():
    bs, bu = 841.0, 2512.0

    def command(x):
        zs, zu, vs, vu = x[:4]
        wanted = -(-bs * vs + bu * vu)  # the damper resists with the law's force's opposite
        f0, f1 = tanh_parts(zs - zu, vs - vu)
        return 0.0 if f1 == 0 else min(max((wanted - f0) / f1, 0.0), U_MAX)

    # Both bumps and the settling after them, to 3 s.
    r = qvm_rs.simulate("semi-active", mr_damper="bouc-wen", dt_out=0.01, t_end=3.0, rtol=1e-9, atol=1e-12)
    assert r.success
    ref = scipy_run(command, r.t, command(np.zeros(7)), rtol=1e-9)
    peak = np.abs(ref[0]).max()
    assert np.abs(r.body_displacement - ref[0]).max() < 1e-5 * peak
    assert np.abs(r.device_on * U_MAX - ref[4]).max() < 1e-4 * U_MAX
    # The law drives the whole range.
    assert r.device_on.max() > 0.99 and r.device_on.min() < 0.01


def on_off_run(t_eval, rate=None, rtol=1e-10):
    """The on-off skyhook on the Bouc-Wen damper by Radau: the voltage's filter heads for U_MAX
    while z_s' (z_s' - z_u') > 0, else for 0; each switch an event of solve_ivp (or, at
    `rate`, the decision taken at each sample and held)."""

    def product(t, x):
        return x[2] * (x[2] - x[3])

    y, t, on, out = np.zeros(7), 0.0, False, []
    ends = sorted(set(BREAKS + ([k / rate for k in range(1, int(t_eval[-1] * rate))] if rate else [])))
    ends = [b for b in ends if 0 < b < t_eval[-1]] + [t_eval[-1]]
    for b in ends:
        while t < b:
            f = quarter_car(lambda x, on=on: U_MAX if on else 0.0)
            event = None
            if rate is None:
                def event(t, x):
                    return product(t, x)
                event.terminal, event.direction = True, (-1 if on else 1)
            sol = solve_ivp(f, (t, b), y, method="Radau", rtol=rtol, atol=rtol * 1e-3, dense_output=True,
                            events=event)
            assert sol.success
            end = sol.t_events[0][0] if event is not None and len(sol.t_events[0]) else b
            if end <= t + 1e-12:
                # A product that rests at zero (before the road moves) is no crossing.
                sol = solve_ivp(f, (t, b), y, method="Radau", rtol=rtol, atol=rtol * 1e-3, dense_output=True)
                end = b
            out.append((t, end, sol.sol))
            y, t = sol.sol(end), end
            if end < b:
                on = not on
        if rate is not None:
            on = product(t, y) > 0.0
    return np.column_stack([next(s for a, e, s in out if a <= ti <= e)(ti) for ti in t_eval])


def test_the_on_off_skyhook_switches_the_voltage_as_scipy_with_events():
    # The first bump and the settling after it.
    r = qvm_rs.simulate("semi-active", law="skyhook-on-off", mr_damper="bouc-wen", dt_out=0.01, t_end=1.5,
                        rtol=1e-9, atol=1e-12)
    assert r.success and r.switches > 10
    ref = on_off_run(r.t)
    peak = np.abs(ref[0]).max()
    assert np.abs(r.body_displacement - ref[0]).max() < 1e-5 * peak
    assert np.abs(r.device_on * U_MAX - ref[4]).max() < 1e-4 * U_MAX
    assert r.device_on.max() > 0.99 and r.device_on.min() < 1e-6


def test_a_sampled_on_off_skyhook_decides_at_its_samples_as_scipy():
    r = qvm_rs.simulate("semi-active", law="skyhook-on-off", mr_damper="tanh", sample_rate=200.0, dt_out=0.01,
                        t_end=1.5, rtol=1e-9, atol=1e-12)
    assert r.success and r.switches > 5
    # The tanh model: the force algebraic in the voltage, so the independent model's own.
    def tanh_car(command):
        def f(t, x):
            zs, zu, vs, vu, u = x[:5]
            d, v, de = zs - zu, vs - vu, zu - road(t)
            f0, f1 = tanh_parts(d, v)
            fs, ft = K1 * d + K2 * d**3, T1 * de + T2 * de**2 - T3 * de**3
            return [vs, vu, (-fs - f0 - f1 * u) / MS, (fs + f0 + f1 * u - ft) / MU, SPENCER["eta"] * (command(x) - u),
                    0.0, 0.0]
        return f
    global quarter_car
    kept = quarter_car
    try:
        quarter_car = tanh_car
        ref = on_off_run(r.t, rate=200.0)
    finally:
        quarter_car = kept
    peak = np.abs(ref[0]).max()
    assert np.abs(r.body_displacement - ref[0]).max() < 1e-5 * peak
    assert np.abs(r.device_on * U_MAX - ref[4]).max() < 1e-4 * U_MAX


def test_a_continuous_groundhook_on_the_mr_damper_says_it_chatters():
    # The wheel held at rest by the voltage's rate, two derivatives away from the switch.
    r = qvm_rs.simulate("semi-active", law="groundhook-on-off", mr_damper="tanh")
    assert not r.success and "chatter" in r.message
    assert qvm_rs.simulate("semi-active", law="groundhook-on-off", mr_damper="tanh", sample_rate=1000.0).success


def test_the_energy_account_of_a_run():
    r = qvm_rs.simulate("passive", mr_damper="bouc-wen", mr_voltage=2.25)
    e = r.actuator
    assert e["dissipated"] > 100.0
    assert 0.0 <= e["injected"] < 1e-3 * e["dissipated"]
    power = r.device_force * (r.body_velocity - r.wheel_velocity)
    assert np.trapezoid(power, r.t) == pytest.approx(e["energy"], rel=1e-9)


@pytest.mark.parametrize(("kwargs", "field"), [
    ({"system": "active", "mr_damper": "tanh"}, "mr_damper"),
    ({"system": "semi-active", "mr_damper": "tanh", "mr_voltage": 1.0}, "mr_voltage"),
    ({"system": "semi-active", "law": "add", "mr_damper": "tanh"}, "mr_damper"),
    ({"system": "semi-active", "law": "sh-add", "mr_damper": "tanh"}, "mr_damper"),
    ({"system": "semi-active", "law": "skyhook-on-off", "mr_damper": "tanh", "c_min": 100.0}, "c_min"),
    ({"system": "passive", "mr_damper": "tanh", "mr_voltage": 3.0}, "mr_voltage"),
    ({"system": "passive", "mr_voltage": 1.0}, "mr_voltage"),
    ({"system": "passive", "mr_damper": "bingham"}, "MR damper model"),
    ({"system": "semi-active", "mr_damper": "tanh", "lag": 0.01}, "lag"),
])
def test_refusals_name_the_field(kwargs, field):
    with pytest.raises(ValueError, match=field):
        qvm_rs.objective(**kwargs)


def test_the_half_car_refuses_the_mr_damper():
    with pytest.raises(ValueError, match="mr_damper"):
        qvm_rs.simulate("passive", model="half-car", mr_damper="tanh")


def test_rodas4_takes_fewer_evaluations_and_refuses_events():
    # At the default tolerance, far fewer evaluations than the explicit method.
    dp, ro = (qvm_rs.simulate("passive", mr_damper="bouc-wen", method=m) for m in ("dopri5", "rodas4"))
    assert ro.nfev < 0.5 * dp.nfev
    assert ro.objective == pytest.approx(dp.objective, rel=1e-5)
    with pytest.raises(ValueError, match="method"):
        qvm_rs.simulate("passive", bump_stop=(0.02, 2e5), method="rodas4")
    with pytest.raises(ValueError, match="method"):
        qvm_rs.simulate("passive", method="radau")


def test_the_clis_objective_reports_no_range_the_mr_damper_does_not_have():
    out = subprocess.run([_cli(), "objective", "--system", "semi-active", "--law", "skyhook-clipped",
                          "--mr-damper", "tanh"], check=True, capture_output=True, text=True).stdout.splitlines()
    assert out[0] == "system,law,bs,alpha,f"
    f = qvm_rs.objective("semi-active", law="skyhook-clipped", mr_damper="tanh")
    assert float(out[1].split(",")[-1]) == f


def test_a_vehicle_file_carries_the_mr_damper_as_the_flags_do(tmp_path):
    car = tmp_path / "car.toml"
    car.write_text('ms = 300.0\n[mr_damper]\nmodel = "tanh"\nvoltage = 1.0\n')
    base = [_cli(), "objective", "--system", "passive"]
    by_file = subprocess.run([*base, "--vehicle", str(car)], check=True, capture_output=True, text=True).stdout
    by_flags = subprocess.run([*base, "--ms", "300", "--mr-damper", "tanh", "--mr-voltage", "1.0"], check=True,
                              capture_output=True, text=True).stdout
    assert by_file == by_flags
    f = qvm_rs.objective("passive", mr_damper="tanh", mr_voltage=1.0, vehicle=qvm_rs.Vehicle(ms=300.0))
    assert float(by_file.splitlines()[1].split(",")[-1]) == f
    car.write_text('[mr_damper]\nmodel = "tanh"\ncurrent = 1.0\n')
    bad = subprocess.run([*base, "--vehicle", str(car)], check=False, capture_output=True, text=True)
    assert bad.returncode == 2
    assert "[mr_damper]: unknown key current: the section takes model (bouc-wen or tanh) and voltage" in bad.stderr


def test_a_busy_switching_run_is_no_chatter():
    # Four corners switching and sliding on a rough road at a loose tolerance: many steps end at
    # guards, none at one guard 10 000 times in a row.
    r = qvm_rs.simulate("semi-active", law="skyhook-on-off", model="full-car",
                        road=qvm_rs.Iso8608Road("E", 20.0, 100.0, seed=1), rtol=1e-3)
    assert r.success, r.message
    assert sum(r.report[c]["switches"] for c in ("front_left", "front_right", "rear_left", "rear_right")) > 200
