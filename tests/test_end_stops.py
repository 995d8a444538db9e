"""End stops against an independent scipy integration with events: the same engagements and
releases at the same times, the same travel; the energy balance closes; a stop the run never
reaches changes nothing."""

import csv
import io
import math
import re
import subprocess

import numpy as np
import pytest
import qvm_rs
from scipy.integrate import solve_ivp
from scipy.interpolate import PchipInterpolator
from test_api import _cli
from test_crosscheck import BREAKS, C1, C2, K1, K2, MS, MU, T1, T2, T3, road
from test_hardware import reference

# A bump stop 20 mm from equilibrium with damping, and an undamped rebound stop at 30 mm.
BUMP = {"gap": 0.02, "k1": 2.0e5, "k3": 4.0e7, "damping": 1500.0}
REBOUND = {"gap": 0.03, "k1": 1.0e5, "k3": 0.0, "damping": 0.0}


def road_rate(t):
    if 0.5 <= t <= 0.75:
        return 0.025 * 8.0 * math.pi * math.sin(8.0 * math.pi * t)
    if 2.0 <= t <= 2.5:
        return 0.05 * 4.0 * math.pi * math.sin(4.0 * math.pi * t)
    return 0.0


# A bump stop whose push is a measured table: progressive, with the same gap and damping.
TABLE_BUMP = {"gap": 0.02, "damping": 1500.0, "penetration_m": [0.0, 0.004, 0.01, 0.02],
              "force_N": [0.0, 600.0, 2600.0, 9000.0]}


def elastic(s, e):
    """A stop's elastic push: its polynomial, or scipy's PCHIP of its table continued by the
    line of its end slope."""
    if "penetration_m" in s:
        return float(reference(np.array(s["penetration_m"]), np.array(s["force_N"]), np.array([e]))[0])
    return s["k1"] * e + s["k3"] * e**3


def push(s, e, rate):
    return max(0.0, elastic(s, e) + s["damping"] * rate)


def stop_force(mode, d, v, bump=BUMP):
    """The stops' force, positive as the spring's."""
    if mode == "bump":
        return -push(bump, -d - bump["gap"], -v)
    if mode == "rebound":
        return push(REBOUND, d - REBOUND["gap"], v)
    return 0.0


def rhs(mode, bump=BUMP):
    def f(t, x):
        zs, zu, vs, vu = x
        d, v, de = zs - zu, vs - vu, zu - road(t)
        fs = K1 * d + K2 * d**3 + stop_force(mode, d, v, bump)
        ft = T1 * de + T2 * de**2 - T3 * de**3
        body = -(C1 * v + C2 * v * abs(v))
        return [vs, vu, (-fs + body) / MS, (fs - body - ft) / MU]

    return f


def events(mode, bump=BUMP):
    """Terminal events that end `mode`: free, reaching either stop; engaged, leaving it."""
    if mode == "free":
        evs = [lambda t, x: bump["gap"] + x[0] - x[1], lambda t, x: REBOUND["gap"] - (x[0] - x[1])]
    elif mode == "bump":
        evs = [lambda t, x: -(x[0] - x[1]) - bump["gap"]]
    else:
        evs = [lambda t, x: (x[0] - x[1]) - REBOUND["gap"]]
    for e in evs:
        e.terminal, e.direction = True, -1
    return evs


def scipy_run(t_eval, bump=BUMP):
    """DOP853 restarted at every road breakpoint and every engagement and release; each
    segment's dense output gives the samples in it."""
    y, mode, switches, segments = np.zeros(4), "free", [], []
    for a, b in zip(BREAKS[:-1], BREAKS[1:]):
        t0 = a
        while t0 < b:
            sol = solve_ivp(rhs(mode, bump), (t0, b), y, method="DOP853", rtol=1e-12, atol=1e-14, dense_output=True,
                            events=events(mode, bump))
            assert sol.success
            segments.append((t0, sol.t[-1], sol.sol))
            y, t0 = sol.y[:, -1], sol.t[-1]
            if sol.status == 1:
                d = y[0] - y[1]
                mode = ("bump" if d < 0 else "rebound") if mode == "free" else "free"
                switches.append((t0, mode))
    # Each sample from the first segment that holds it.
    Y = np.empty((4, t_eval.size))
    todo = np.ones(t_eval.size, bool)
    for a, b, f in segments:
        pick = todo & (t_eval >= a) & (t_eval <= b)
        if pick.any():
            Y[:, pick] = f(t_eval[pick])
            todo &= ~pick
    assert not todo.any()
    return Y, switches


def qvm_run(dt_out=1e-3, **kw):
    return qvm_rs.simulate("passive", bump_stop=BUMP, rebound_stop=REBOUND, rtol=1e-10, atol=1e-12, dt_out=dt_out,
                           **kw)


def test_the_stops_engage_and_release_where_scipys_events_do():
    r = qvm_run()
    Y, switches = scipy_run(r.t)
    travel = Y[0] - Y[1]
    assert np.max(np.abs(r.suspension_travel - travel)) < 1e-7 * np.max(np.abs(travel))
    np.testing.assert_allclose(r.body_velocity, Y[2], rtol=0, atol=1e-7 * np.max(np.abs(Y[2])))
    for side in ("bump", "rebound"):
        starts = [te for te, m in switches if m == side]
        assert r.stops[side]["episodes"] == len(starts) > 0
        assert r.stops[side]["first_time"] == pytest.approx(starts[0], abs=1e-8)
    # Each contact's time: from each engagement to the release after it.
    spans = {"bump": 0.0, "rebound": 0.0}
    for (ta, ma), (tb, _) in zip(switches, switches[1:] + [(4.0, "free")]):
        if ma != "free":
            spans[ma] += tb - ta
    for side, total in spans.items():
        assert r.stops[side]["total_time"] == pytest.approx(total, abs=1e-7)
    # The deepest penetration over the samples, and the energy it holds, from scipy's travel.
    e_bump, e_rebound = np.max(-travel - BUMP["gap"]), np.max(travel - REBOUND["gap"])
    assert r.stops["bump"]["peak_penetration"] == pytest.approx(e_bump, rel=1e-5)
    assert r.stops["bump"]["peak_energy"] == pytest.approx(
        0.5 * BUMP["k1"] * e_bump**2 + 0.25 * BUMP["k3"] * e_bump**4, rel=1e-5)
    assert r.stops["rebound"]["peak_energy"] == pytest.approx(0.5 * REBOUND["k1"] * e_rebound**2, rel=1e-5)


def test_at_the_default_tolerance_the_stops_still_engage_where_scipys_events_do():
    r = qvm_rs.simulate("passive", bump_stop=BUMP, rebound_stop=REBOUND)
    Y, switches = scipy_run(r.t)
    travel = Y[0] - Y[1]
    # rtol 1e-6: the travel to 1e-4 of its peak, every engagement and release to 10 us.
    assert np.max(np.abs(r.suspension_travel - travel)) < 1e-4 * np.max(np.abs(travel))
    for side in ("bump", "rebound"):
        starts = [te for te, m in switches if m == side]
        assert r.stops[side]["episodes"] == len(starts)
        assert r.stops[side]["first_time"] == pytest.approx(starts[0], abs=1e-5)
    # Table 2's tuned gains on the semi-active car: the stops are reached and the run holds.
    semi = qvm_rs.simulate("semi-active", bs=1256.2, bu=2800.0, bump_stop=BUMP, rebound_stop=REBOUND)
    assert semi.success and semi.stops["bump"]["episodes"] > 0
    # The stop holds the compression short of the free run's, past its gap.
    free = qvm_rs.simulate("passive", rtol=1e-10, atol=1e-12)
    assert free.suspension_travel.min() + 5e-3 < r.suspension_travel.min() < -BUMP["gap"]


def test_the_energy_balance_closes_with_elastic_stops():
    undamped = {**BUMP, "damping": 0.0}
    dt = 1e-4
    r = qvm_rs.simulate("passive", bump_stop=undamped, rebound_stop=REBOUND, rtol=1e-11, atol=1e-13, dt_out=dt)
    d, de = r.suspension_travel, r.tire_deflection
    pen_b, pen_r = np.maximum(-d - undamped["gap"], 0.0), np.maximum(d - REBOUND["gap"], 0.0)
    energy = (0.5 * MS * r.body_velocity**2 + 0.5 * MU * r.wheel_velocity**2
              + 0.5 * K1 * d**2 + 0.25 * K2 * d**4
              + 0.5 * T1 * de**2 + T2 * de**3 / 3.0 - 0.25 * T3 * de**4
              + 0.5 * undamped["k1"] * pen_b**2 + 0.25 * undamped["k3"] * pen_b**4
              + 0.5 * REBOUND["k1"] * pen_r**2)
    # The damper's power and the road's: d/dt E = D v - F_t dz_r/dt.
    v = r.body_velocity - r.wheel_velocity
    power = r.device_force * v - r.tire_force * np.array([road_rate(t) for t in r.t])
    work = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * dt)])
    assert r.stops["bump"]["episodes"] > 0
    assert np.max(np.abs(energy - energy[0] - work)) < 1e-5 * np.max(energy)


def test_a_stop_the_run_never_reaches_changes_nothing():
    free = qvm_rs.simulate("semi-active")
    far = qvm_rs.simulate("semi-active", bump_stop=(0.5, 1e6), rebound_stop=(0.5, 1e6, 0.0, 1e4))
    assert far.stops["bump"]["episodes"] == far.stops["rebound"]["episodes"] == 0
    np.testing.assert_array_equal(far.y, free.y)
    assert far.objective == free.objective and far.nfev == free.nfev


def test_a_stop_is_refused_naming_its_value():
    with pytest.raises(ValueError, match=r"bump_stop.k1 = -1: must be"):
        qvm_rs.simulate("passive", bump_stop=(0.02, -1.0))
    with pytest.raises(ValueError, match="bump_stop.k1: and k3 are both 0"):
        qvm_rs.simulate("passive", bump_stop={"gap": 0.02, "k1": 0.0})
    with pytest.raises(ValueError, match="bump_stop.k1: and k3 are both 0 or not given"):
        qvm_rs.simulate("passive", bump_stop={"gap": 0.02})
    with pytest.raises(ValueError, match="unknown value"):
        qvm_rs.simulate("passive", bump_stop={"gap": 0.02, "k": 1.0})
    with pytest.raises(ValueError, match="takes 1 to 4 values"):
        qvm_rs.simulate("passive", rebound_stop=(0.02, 1e5, 0.0, 0.0, 1.0))
    with pytest.raises(TypeError, match="rebound_stop must be a dict"):
        qvm_rs.simulate("passive", rebound_stop=0.02)
    r = subprocess.run([_cli(), "simulate", "--bump-stop", "0.02,-5"], capture_output=True, text=True, check=False)
    assert r.returncode == 2 and "--bump-stop (its K1) = -5" in r.stderr


def test_the_cli_reports_the_contacts_as_python_does():
    r = subprocess.run([_cli(), "simulate", "--system", "passive", "--bump-stop", "0.02,2e5,4e7,1500", "--stats"],
                       capture_output=True, text=True, check=True)
    line = next(x for x in r.stderr.splitlines() if x.startswith("bump_stop_contacts"))
    stats = dict(kv.split("=") for kv in line.split())
    p = qvm_rs.simulate("passive", bump_stop=(0.02, 2e5, 4e7, 1500))
    assert int(stats["bump_stop_contacts"]) == p.stops["bump"]["episodes"] > 0
    assert float(stats["bump_stop_s"]) == p.stops["bump"]["total_time"]
    assert float(stats["bump_stop_energy_J"]) == p.stops["bump"]["peak_energy"] > 0


def test_each_axle_reports_its_stops_contacts():
    h = qvm_rs.simulate("passive", model="half-car", bump_stop=(0.02, 2e5))
    for axle in (h.front, h.rear):
        assert axle["stops"]["bump"]["episodes"] > 0 and axle["stops"]["rebound"]["episodes"] == 0
    plain = qvm_rs.simulate("passive", model="half-car")
    assert plain.front["stops"]["bump"] == {"episodes": 0, "total_time": 0.0, "first_time": None,
                                            "peak_penetration": 0.0, "peak_energy": 0.0, "dissipated": 0.0}
    e = max(0.0, float(np.max(-h.front_suspension_travel - 0.02)))
    assert h.front["stops"]["bump"]["peak_penetration"] == e > 0
    assert h.front["stops"]["bump"]["peak_energy"] == pytest.approx(0.5 * 2e5 * e**2, rel=1e-14)
    r = subprocess.run([_cli(), "simulate", "--model", "full-car", "--system", "passive", "--bump-stop", "0.02,2e5", "--stats",
                        "--dt-out", "0.01"], capture_output=True, text=True, check=True)
    lines = {x.split(":")[0]: dict(kv.split("=") for kv in x.split(": ", 1)[1].split())
             for x in r.stderr.splitlines() if x.startswith(("front_left:", "rear_right:"))}
    f = qvm_rs.simulate("passive", model="full-car", bump_stop=(0.02, 2e5), dt_out=0.01)
    for corner in ("front_left", "rear_right"):
        assert int(lines[corner]["bump_stop_contacts"]) == f.report[corner]["bump_stop_contacts"] > 0


def test_a_linearisation_refuses_the_stops():
    with pytest.raises(TypeError, match="bump_stop"):
        qvm_rs.frequency_response("passive-linear", bump_stop=(0.02, 2e5))
    with pytest.raises(ValueError, match="rebound_stop: acts beyond its gap"):
        qvm_rs.half_car_linearisation(rebound_stop=(0.02, 2e5))


def test_the_energy_a_stop_dissipates_is_scipys():
    """The work done on each stop less the elastic energy it keeps: its damping's dissipation,
    against the same integral over scipy's solution on a grid ten times finer than qvm's."""
    r = qvm_run(dt_out=1e-4)
    t = np.linspace(0.0, 4.0, 200_001)
    Y, _ = scipy_run(t)
    d, v = Y[0] - Y[1], Y[2] - Y[3]
    for side, stop in (("bump", BUMP), ("rebound", REBOUND)):
        e, rate = (-d - stop["gap"], -v) if side == "bump" else (d - stop["gap"], v)
        engaged = e > 0
        power = np.where(engaged, np.maximum(0.0, stop["k1"] * e + stop["k3"] * e**3 + stop["damping"] * rate) * rate,
                         0.0)
        held = stop["k1"] * max(e[-1], 0) ** 2 / 2 + stop["k3"] * max(e[-1], 0) ** 4 / 4
        expected = np.trapezoid(power, t) - held
        got = r.stops[side]["dissipated"]
        if stop["damping"] > 0:
            assert expected > 1.0
            assert got == pytest.approx(expected, rel=3e-3)
        else:
            # An undamped stop gives back what it takes.
            assert abs(got) < 1e-5 * r.stops[side]["peak_energy"]
            assert abs(expected) < 1e-5 * r.stops[side]["peak_energy"]
    # At the default output step (1 ms) the trapezoids straddle the damping's jump at each
    # engagement: within 3 %.
    coarse = qvm_rs.simulate("passive", bump_stop=BUMP, rebound_stop=REBOUND).stops["bump"]["dissipated"]
    assert coarse == pytest.approx(r.stops["bump"]["dissipated"], rel=3e-2)


def test_a_tabular_stop_engages_and_pushes_as_scipys_pchip():
    r = qvm_rs.simulate("passive", bump_stop=TABLE_BUMP, rebound_stop=REBOUND, rtol=1e-10, atol=1e-12, dt_out=1e-3)
    assert r.success
    Y, switches = scipy_run(r.t, TABLE_BUMP)
    travel = Y[0] - Y[1]
    assert np.max(np.abs(r.suspension_travel - travel)) < 1e-7 * np.max(np.abs(travel))
    starts = [te for te, m in switches if m == "bump"]
    assert r.stops["bump"]["episodes"] == len(starts) > 0
    assert r.stops["bump"]["first_time"] == pytest.approx(starts[0], abs=1e-8)
    # The energy it holds at its deepest: the area under scipy's PCHIP of the table.
    e = np.max(-travel - TABLE_BUMP["gap"])
    assert 0.004 < e < 0.02  # inside the table, past its first row
    area = PchipInterpolator(TABLE_BUMP["penetration_m"], TABLE_BUMP["force_N"]).integrate(0.0, e)
    assert r.stops["bump"]["peak_energy"] == pytest.approx(area, rel=1e-5)


def test_a_tabular_stop_of_a_line_is_the_linear_stop():
    # PCHIP through collinear rows is the line k1 e, beyond the rows too.
    line = {"gap": 0.02, "damping": 1500.0, "penetration_m": [0.0, 0.001, 0.003], "force_N": [0.0, 200.0, 600.0]}
    a = qvm_rs.simulate("passive", bump_stop=line)
    b = qvm_rs.simulate("passive", bump_stop={"gap": 0.02, "k1": 2e5, "damping": 1500.0})
    assert a.stops["bump"]["peak_penetration"] > 0.003  # beyond the rows
    assert np.max(np.abs(a.body_acceleration - b.body_acceleration)) < 1e-9 * np.max(np.abs(b.body_acceleration))
    assert a.stops["bump"]["peak_energy"] == pytest.approx(b.stops["bump"]["peak_energy"], rel=1e-12)


@pytest.mark.parametrize("stop, field", [
    ({"gap": 0.02, "penetration_m": [0.0, 0.01]}, "bump_stop"),
    ({"gap": 0.02, "k1": 1e5, "penetration_m": [0.0, 0.01], "force_N": [0.0, 1e3]}, "bump_stop.k1"),
    ({"gap": 0.02, "penetration_m": [0.001, 0.01], "force_N": [0.0, 1e3]}, "bump_stop.table"),
    ({"gap": 0.02, "penetration_m": [0.0, 0.01, 0.02], "force_N": [0.0, 1e3, 500.0]}, "bump_stop.force_N[2]"),
    ({"gap": 0.02}, "bump_stop.k1"),
    ({"gap": -0.02, "penetration_m": [0.0, 0.01], "force_N": [0.0, 1e3]}, "bump_stop.gap"),
    # PCHIP's end slope is 0 here: beyond its rows the stop would push no harder.
    ({"gap": 0.02, "penetration_m": [0.0, 0.01, 0.02], "force_N": [0.0, 1e3, 1.1e3]}, "bump_stop.table"),
])
def test_a_tabular_stop_is_refused_naming_its_field(stop, field):
    with pytest.raises(ValueError, match=re.escape(field)):
        qvm_rs.simulate("passive", bump_stop=stop)


def test_the_cli_and_a_vehicle_file_take_the_stops_table_as_python_does(tmp_path):
    table = tmp_path / "push.csv"
    table.write_text("penetration_m,force_N\n" + "".join(
        f"{x},{f}\n" for x, f in zip(TABLE_BUMP["penetration_m"], TABLE_BUMP["force_N"])))
    py = qvm_rs.objective("passive", bump_stop=TABLE_BUMP)
    base = [_cli(), "objective", "--system", "passive"]
    out = subprocess.run([*base, "--bump-stop", "0.02,0,0,1500", "--bump-stop-table", str(table)], check=True,
                         capture_output=True, text=True).stdout
    assert float(out.splitlines()[1].split(",")[-1]) == py
    car = tmp_path / "car.toml"
    car.write_text("[bump_stop]\ngap = 0.02\ndamping = 1500.0\n"
                   f"penetration_m = {TABLE_BUMP['penetration_m']}\nforce_N = {TABLE_BUMP['force_N']}\n")
    out = subprocess.run([*base, "--vehicle", str(car)], check=True, capture_output=True, text=True).stdout
    assert float(out.splitlines()[1].split(",")[-1]) == py


def test_with_stops_the_law_comparisons_rattle_space_is_theirs():
    # The optima keep inside the stops' free travel, each side its own stop's gap; the laws'
    # runs meet the stops, unconstrained.
    stops = {"bump_stop": (0.03, 2e5), "rebound_stop": (0.04, 2e5)}
    rows = qvm_rs.compare_laws(laws=["skyhook-clipped"], plants=["linear"], dt=0.004, **stops)
    by = {r["law"]: r for r in rows}
    assert by["clairvoyant"]["max_suspension_travel_m"] == pytest.approx(0.04, rel=1e-6)
    assert by["clairvoyant-semi-active"]["max_suspension_travel_m"] <= 0.04 * (1 + 1e-6)
    assert "end stops' free travel 0.03 m in compression and 0.04 m in extension" in by["clairvoyant"]["note"]
    # Looser than the smaller gap on both sides, tighter than the larger.
    sym = {gap: qvm_rs.clairvoyant(travel_limit=gap, dt=0.004).f_star for gap in (0.03, 0.04)}
    assert sym[0.04] < by["clairvoyant"]["f"] < sym[0.03]
    for name in ("passive", "skyhook-clipped"):
        r = by[name]
        assert r["max_suspension_travel_m"] > 0.03  # into the bump stop
        assert not any("travel" in c for c in r["active_constraints"])
    # The row is its lone run with the stops fitted, at its tuned parameters.
    p = by["skyhook-clipped"]["parameters"]
    lone = qvm_rs.objective("semi-active", law="skyhook-clipped", plant="linear", **p, **stops)
    assert by["skyhook-clipped"]["f"] == pytest.approx(lone, rel=1e-12)
    with pytest.raises(ValueError, match="travel_limit: is set by the end stops"):
        qvm_rs.compare_laws(laws=["skyhook-clipped"], travel_limit=0.05, **stops)
    # The CLI's controllers take the stops as Python does.
    out = subprocess.run([_cli(), "controllers", "--laws", "skyhook-clipped", "--plant", "linear", "--dt", "0.004",
                          "--bump-stop", "0.03,2e5", "--rebound-stop", "0.04,2e5"], check=True, capture_output=True,
                         text=True).stdout
    cli = {r["law"]: float(r["f"]) for r in csv.DictReader(io.StringIO(out))}
    assert cli["skyhook-clipped"] == by["skyhook-clipped"]["f"]
    assert cli["clairvoyant"] == by["clairvoyant"]["f"]
    # Through the door: the half car's bound keeps inside the stops too.
    half = {r["law"]: r for r in qvm_rs.compare_laws(vehicle=qvm_rs.HalfCar(), laws=["skyhook-clipped"], dt=0.004,
                                                      **stops)}
    assert half["clairvoyant"]["max_suspension_travel_m"] == pytest.approx(0.04, rel=1e-6)
    assert "end stops' free travel 0.03 m in compression and 0.04 m in extension" in half["clairvoyant"]["note"]
    assert half["passive"]["max_suspension_travel_m"] > 0.03
    # No free travel is the stop's fault, not the travel limit's.
    with pytest.raises(ValueError, match="bump_stop.gap = 0: leaves no free travel"):
        qvm_rs.compare_laws(laws=["skyhook-clipped"], bump_stop=(0.0, 2e5))
