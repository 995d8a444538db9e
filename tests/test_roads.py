"""Roads by their registered kind: the registry, building, describing and pickling each kind,
and the ramp, a kind that lives in one file of the core."""

import pickle
import subprocess

import numpy as np
import pytest
import qvm_rs
from test_api import _cli


def test_the_registry_lists_every_kind_with_its_parameters():
    kinds = {k["name"]: k for k in qvm_rs.roads()}
    assert list(kinds) == ["double-bump", "sine", "flat", "iso8608", "measured", "ramp"]
    assert [p["name"] for p in kinds["sine"]["parameters"]] == ["amplitude", "omega", "phase"]
    assert kinds["iso8608"]["by_distance"] and not kinds["ramp"]["by_distance"]
    speed_end = next(p for p in kinds["iso8608"]["parameters"] if p["name"] == "speed_end")
    assert speed_end["default"] is None and speed_end["unit"] == "m/s"
    # A span for studies and sliders, around the default where there is one.
    assert speed_end["span"] == (1.0, 40.0)
    for k in kinds.values():
        for p in k["parameters"]:
            lo, hi = p["span"]
            assert lo < hi and (p["default"] is None or lo <= p["default"] <= hi), (k["name"], p)
    gd = next(p for p in kinds["iso8608"]["parameters"] if p["name"] == "gd_n0")
    assert gd["span"] == (qvm_rs.iso8608_class_limits("A")[1], qvm_rs.iso8608_class_limits("H")[1])


def test_each_kind_at_its_defaults_is_the_roads_own():
    t = np.linspace(0.0, 4.0, 801)
    np.testing.assert_array_equal(qvm_rs.road("double-bump").height(t), qvm_rs.DoubleBump().height(t))
    np.testing.assert_array_equal(qvm_rs.road("sine").height(t), qvm_rs.Sine().height(t))
    np.testing.assert_array_equal(qvm_rs.road("iso8608", length=80.0).height(t),
                                  qvm_rs.Iso8608Road(length=80.0).height(t))
    assert not qvm_rs.road("flat").height(t).any()


@pytest.mark.parametrize("road", [
    qvm_rs.road("ramp", ramp_height=-0.03, ramp_start=1.0),
    qvm_rs.road("sine", amplitude=0.05, phase=0.25),
    qvm_rs.road("flat"),
    qvm_rs.road("double-bump", height2=0.08),
    qvm_rs.road("iso8608", length=60.0, seed=7, speed_end=20.0),
    qvm_rs.road("measured", profile=([0.0, 1.0, 2.0, 3.0], [0.0, 0.01, -0.005, 0.0]), speed=2.0),
])
def test_a_registered_road_pickles_and_describes_itself_by_its_kind(road):
    back = pickle.loads(pickle.dumps(road))
    t = np.linspace(0.0, 1.4, 141)
    np.testing.assert_array_equal(back.height(t), road.height(t))
    assert repr(back) == repr(road) and repr(road).startswith("road('")


def test_a_parameter_of_another_kind_or_an_unknown_kind_is_refused():
    with pytest.raises(ValueError, match="speed: applies to the iso8608 and measured roads, not to sine"):
        qvm_rs.road("sine", speed=3.0)
    with pytest.raises(ValueError, match="unknown road 'cobbles': expected one of double-bump"):
        qvm_rs.road("cobbles")
    with pytest.raises(ValueError, match="ramp_duration"):
        qvm_rs.road("ramp", ramp_duration=0.0)
    with pytest.raises(ValueError, match="profile: applies to the measured road"):
        qvm_rs.road("sine", profile=([0.0, 1.0], [0.0, 0.0]))
    with pytest.raises(ValueError, match="seed"):
        qvm_rs.road("iso8608", seed=1.5)


def test_the_ramp_lifts_the_car_by_its_height_and_the_rear_wheel_meets_it_a_wheelbase_later():
    ramp = qvm_rs.road("ramp", ramp_height=0.04, ramp_start=0.5, ramp_duration=0.2)
    # Closed form: z_r = 0.04 (t - 0.5) / 0.2 on the rise, then level.
    np.testing.assert_allclose(ramp.height([0.4, 0.55, 0.6, 0.7, 2.0]), [0.0, 0.01, 0.02, 0.04, 0.04], atol=1e-15)
    assert ramp.breakpoints(0.0, 4.0) == [0.5, 0.7]
    # Static equilibrium on the raised road: the linear car settles 4 cm up.
    r = qvm_rs.simulate("passive-linear", road=ramp, t_end=8.0)
    assert r.success
    assert r.body_displacement[-1] == pytest.approx(0.04, abs=1e-6)
    assert r.wheel_displacement[-1] == pytest.approx(0.04, abs=1e-6)
    h = qvm_rs.simulate("passive", vehicle=qvm_rs.HalfCar(), road=ramp, speed=5.0)
    delay = qvm_rs.HalfCar().wheelbase / 5.0
    np.testing.assert_allclose(h.rear_road, ramp.height(h.t - delay), atol=1e-15)
    with pytest.raises(ValueError, match="ramp is given in time"):
        qvm_rs.simulate("passive", vehicle=qvm_rs.HalfCar(), road=ramp)


def test_the_cli_takes_every_kind_and_its_parameters_from_the_registry():
    out = subprocess.run([_cli(), "simulate", "--system", "passive-linear", "--road", "ramp", "--ramp-height", "0.04",
                          "--ramp-duration", "0.2", "--t-end", "8", "--dt-out", "0.5"],
                         check=True, capture_output=True, text=True).stdout.splitlines()
    header, last = out[0].split(","), out[-1].split(",")
    assert float(last[header.index("body_displacement_m")]) == pytest.approx(0.04, abs=1e-6)
    bad = subprocess.run([_cli(), "simulate", "--road", "sine", "--ramp-height", "0.04"], check=False,
                         capture_output=True, text=True)
    assert bad.returncode == 2 and "--ramp-height applies to --road ramp, not to the road here (sine)" in bad.stderr
    sine = subprocess.run([_cli(), "simulate", "--road", "sine", "--amplitude", "0.05", "--t-end", "1",
                           "--dt-out", "0.25"], check=True, capture_output=True, text=True).stdout.splitlines()
    header = sine[0].split(",")
    road = [float(row.split(",")[header.index("road_m")]) for row in sine[1:]]
    np.testing.assert_allclose(road, 0.05 * np.sin(2.0 * np.array([0.0, 0.25, 0.5, 0.75, 1.0])), atol=1e-12)


def test_a_sweep_varies_any_road_kinds_parameters_and_each_point_is_the_lone_run():
    # The default road (the paper's double bump) and a ramp, each varied by its own parameters.
    r = qvm_rs.sweep({"height2": [0.05, 0.1]}, ["f"], system="active")
    for h, f in zip([0.05, 0.1], r.metrics["f"]):
        assert f == qvm_rs.objective("active", road=qvm_rs.road("double-bump", height2=h))
    ramp = qvm_rs.road("ramp", ramp_start=0.3)
    r = qvm_rs.sweep({"ramp_height": [0.02, 0.06]}, ["f"], system="active", road=ramp)
    assert r.metrics["f"][1] == qvm_rs.objective("active", road=qvm_rs.road("ramp", ramp_start=0.3,
                                                                           ramp_height=0.06))
    with pytest.raises(ValueError, match="speed.*not to double-bump"):
        qvm_rs.sweep({"speed": [10.0]}, ["f"], system="active")
    # A given end time holds for every point whose road is built again.
    r = qvm_rs.sweep({"height2": [0.08]}, ["f"], system="active", t_end=6.0)
    assert r.metrics["f"][0] == qvm_rs.objective("active", road=qvm_rs.road("double-bump", height2=0.08), t_end=6.0)
    assert r.metrics["f"][0] != qvm_rs.objective("active", road=qvm_rs.road("double-bump", height2=0.08))
    # The classes that are one kind at their values sweep as that kind.
    r = qvm_rs.sweep({"height2": [0.08]}, ["f"], system="active", road=qvm_rs.DoubleBump(height1=0.03))
    assert r.metrics["f"][0] == qvm_rs.objective("active", road=qvm_rs.DoubleBump(height1=0.03, height2=0.08))
    r = qvm_rs.sweep({"amplitude": [0.02]}, ["f"], system="active", road=qvm_rs.Sine(omega=3.0), t_end=3.0)
    assert r.metrics["f"][0] == qvm_rs.objective("active", road=qvm_rs.Sine(0.02, 3.0), t_end=3.0)
    with pytest.raises(ValueError, match="run on a road of a registered kind"):
        qvm_rs.sweep({"height2": [0.08]}, ["f"], system="active", road=qvm_rs.Bumps([(0.05, 0.5, 0.25)]))
    # A measured road's samples are not among its values: its speed is not swept.
    measured = qvm_rs.road("measured", profile=([0.0, 10.0, 20.0], [0.0, 0.01, 0.0]), speed=5.0)
    with pytest.raises(ValueError, match="run on a road of a registered kind"):
        qvm_rs.sweep({"speed": [4.0]}, ["f"], system="active", road=measured)


def test_a_half_car_results_times_and_states_are_read_only():
    r = qvm_rs.simulate("passive", vehicle=qvm_rs.HalfCar())
    with pytest.raises(ValueError, match="read-only"):
        r.t[0] = 1.0
    assert r.pitch.shape == r.t.shape


def test_a_profile_given_as_a_callable_is_the_same_road_as_its_samples():
    def f(x):
        return 0.03 * np.sin(2 * np.pi * x / 9.0) * np.exp(-x / 60.0)

    x = np.linspace(0.0, 120.0, 4801)
    samples = qvm_rs.road("measured", profile=(x, f(x)), speed=8.0)
    function = qvm_rs.road("measured", profile=f, speed=8.0)
    assert repr(function).startswith("road('measured', profile=<function") and "speed=8.0" in repr(function)
    np.testing.assert_allclose(function.height([0.0, 1.0, 5.0]), f(8.0 * np.array([0.0, 1.0, 5.0])), rtol=1e-15)
    a = qvm_rs.simulate("passive", road=samples, t_end=4.0)
    b = qvm_rs.simulate("passive", road=function, t_end=4.0)
    assert a.success and b.success
    # The spline of 2.5 cm samples is the function to about 1e-9 m.
    np.testing.assert_allclose(b.body_displacement, a.body_displacement, atol=1e-7)
    # The half car's rear wheel reads it a wheelbase behind, and f(0) before its start.
    h = qvm_rs.simulate("passive", road=function, t_end=2.0, vehicle=qvm_rs.HalfCar())
    delay = qvm_rs.HalfCar().wheelbase / 8.0
    later = h.t >= delay
    np.testing.assert_allclose(h.rear_road[later], f(8.0 * (h.t[later] - delay)), rtol=1e-12, atol=1e-15)
    assert np.all(h.rear_road[~later] == f(0.0))


def test_a_callable_profile_is_checked_and_its_failure_fails_the_run(monkeypatch):
    for profile, kw, error, says in [
        (lambda x: np.nan, {}, ValueError, "finite"),
        (lambda x: "flat", {}, TypeError, "not a number"),
        (lambda x: 0.0, {"speed_end": 5.0}, ValueError, "speed_end"),
        (lambda x: 0.0, {"speed": -1.0}, ValueError, "speed"),
        (3.0, {}, TypeError, "profile"),
    ]:
        with pytest.raises(error, match=says):
            qvm_rs.road("measured", profile=profile, **kw)
    with pytest.raises(ValueError, match="applies to the measured road"):
        qvm_rs.road("sine", profile=lambda x: 0.0)
    with pytest.raises(TypeError, match="does not pickle"):
        pickle.dumps(qvm_rs.road("measured", profile=lambda x: 0.0))
    seen = []
    monkeypatch.setattr("sys.unraisablehook", lambda u: seen.append(u.exc_value))

    def off_the_map(x):
        if 20.0 < x < 90.0:
            raise KeyError("no survey here")
        return 0.0

    r = qvm_rs.simulate("passive", road=qvm_rs.road("measured", profile=off_the_map, speed=10.0), t_end=4.0)
    assert not r.success and r.t_final < 2.01
    assert len(seen) == 1 and isinstance(seen[0], KeyError)
