"""Property-based fuzzing of the Python API: for arguments of any type and any value (wrong
types, NaN, infinities, huge, negative, empty), every call either raises ``ValueError`` or
``TypeError`` naming the argument, or returns finite results. Never another exception, and
never NaN out of finite input."""

import math

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
import qvm_rs
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

# Derandomised: CI sees the same examples every run (run with --hypothesis-seed to explore).
SETTINGS = settings(max_examples=60, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow])

#: Values of every kind a user might pass.
ANY = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(min_value=-1e6, max_value=1e6),
    st.sampled_from([0.0, -1.0, 1e-300, 1e300, 1e-12, 0.5, 3.0]),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.booleans(),
    st.text(max_size=5),
    st.none(),
    st.lists(st.floats(allow_nan=False, allow_infinity=False), max_size=3),
)


def _check_raised(err: Exception, *names: str) -> None:
    assert isinstance(err, (ValueError, TypeError)), f"{type(err).__name__}: {err}"
    # The message names the argument (PyO3 names a native argument in a note, which the
    # traceback shows).
    text = " ".join([str(err), *getattr(err, "__notes__", [])])
    assert any(n in text for n in names), f"none of {names} in {text}"


def _finite_run(r) -> None:
    assert np.all(np.isfinite(r.t)) and np.all(np.isfinite(r.y))
    assert np.all(np.isfinite(r.body_acceleration))
    if r.success:
        assert math.isfinite(r.objective)


# A short run that cannot take long whatever the tolerances: the fuzzing is about the inputs.
QUICK = {"t_end": 0.05, "max_steps": 20_000}

SIMULATE_KEYWORDS = ["bs", "bu", "t_end", "dt_out", "rtol", "atol", "alpha", "lag", "force_limit",
                     "sample_rate", "max_step", "first_step", "max_steps", "y0", "road", "vehicle",
                     "tire_contact", "controller", "low_damping", "breakpoints", "law", "c_min", "c_max",
                     "damper_table", "spring_table", "bump_stop", "rebound_stop", "mr_damper", "mr_voltage",
                     "method", "damper_tables", "damper_levels", *qvm_rs.LAW_PARAMETERS]


@SETTINGS
@given(name=st.sampled_from(SIMULATE_KEYWORDS), value=ANY,
       system=st.sampled_from(["passive", "passive-linear", "active", "semi-active"]))
def test_simulate_applies_or_refuses_any_keyword(name, value, system):
    kwargs = dict(QUICK)
    kwargs[name] = value
    try:
        r = qvm_rs.simulate(system, **kwargs)
    except Exception as err:  # noqa: BLE001 - the property is about which exceptions
        _check_raised(err, name)
        return
    _finite_run(r)


HALF_CAR_KEYWORDS = [*SIMULATE_KEYWORDS, "seat", "speed", "rear_system", "rear_law", "model"]


@SETTINGS
@given(name=st.sampled_from(HALF_CAR_KEYWORDS), value=ANY,
       system=st.sampled_from(["passive", "passive-linear", "active", "semi-active"]))
def test_half_car_applies_or_refuses_any_keyword(name, value, system):
    kwargs = {"model": "half-car", **QUICK, name: value}
    try:
        r = qvm_rs.simulate(system, **kwargs)
    except Exception as err:  # noqa: BLE001
        _check_raised(err, name)
        return
    values = np.column_stack([r[s] for s in qvm_rs.HALF_CAR_SIGNALS])
    assert np.isfinite(values).all()
    if r.success:
        assert math.isfinite(r.objective)


FULL_CAR_KEYWORDS = [*HALF_CAR_KEYWORDS, "seat_y", "track", "track_offset", "road_right", "coherence",
                     "corner_system", "corner_law"]


@SETTINGS
@given(name=st.sampled_from(FULL_CAR_KEYWORDS), value=ANY,
       system=st.sampled_from(["passive", "passive-linear", "active", "semi-active"]))
def test_full_car_applies_or_refuses_any_keyword(name, value, system):
    kwargs = {"model": "full-car", **QUICK, name: value}
    try:
        r = qvm_rs.simulate(system, **kwargs)
    except Exception as err:  # noqa: BLE001
        _check_raised(err, name)
        return
    assert np.isfinite(r.values).all()
    if r.success:
        assert math.isfinite(r.report["run"]["objective"])


@SETTINGS
@given(key=st.sampled_from([*qvm_rs.Vehicle().to_dict(), "mass", "roll_inertia", "track_front", "arb_rear", "arb_rear_play", "ms",
                            "front.ks1", "rear_left.csh1", "middle.ks1"]), value=ANY)
def test_full_car_vehicle_keys_are_checked(key, value):
    try:
        r = qvm_rs.simulate_model("full-car", vehicle={key: value}, **QUICK)
    except Exception as err:  # noqa: BLE001
        _check_raised(err, key.split(".")[0], key.split(".")[-1])
        return
    assert np.isfinite(r.values).all()


@SETTINGS
@given(name=st.sampled_from(["mass", "pitch_inertia", "a", "b", "front", "rear"]), value=ANY,
       key=st.sampled_from(["ks1", "mu", "kt3", "csh2", "ms", "k"]))
def test_half_car_parameters_are_checked(name, value, key):
    arg = {key: value} if name in ("front", "rear") else value
    try:
        h = qvm_rs.HalfCar(**{name: arg})
    except Exception as err:  # noqa: BLE001
        _check_raised(err, name, f"{name}.{key}" if name in ("front", "rear") else name)
        return
    assert math.isfinite(h.mass * h.pitch_inertia * h.wheelbase)


@SETTINGS
@given(name=st.sampled_from(["mass", "roll_inertia", "track_rear", "arb_front", "arb_front_play", "ks1", "ms",
                             "front", "rear_left", "middle", "colour"]), value=ANY,
       key=st.sampled_from(["ks1", "mu", "kt3", "ms", "k"]))
def test_full_car_parameters_are_checked(name, value, key):
    tables = ("front", "rear_left", "middle")
    arg = {key: value} if name in tables else value
    try:
        car = qvm_rs.FullCar(**{name: arg})
    except Exception as err:  # noqa: BLE001
        _check_raised(err, name, f"{name}.{key}" if name in tables else name)
        return
    assert math.isfinite(car.mass * car.roll_inertia * car.wheelbase)
    # What it took is what a run reads, and what it says it is.
    again = qvm_rs.FullCar(**car.to_dict())
    assert again == car


LAW_PARAMETER_PAIRS = [(law["name"], p["name"], system) for law in qvm_rs.laws() for p in law["parameters"]
                       for system in law["systems"] if system != "active-printed-sign"]


@SETTINGS
@given(pair=st.sampled_from(LAW_PARAMETER_PAIRS), value=ANY)
def test_every_law_parameter_is_applied_or_refused(pair, value):
    law, name, system = pair
    try:
        r = qvm_rs.simulate(system, law=law, **{name: value}, **QUICK)
    except Exception as err:  # noqa: BLE001
        _check_raised(err, name)
        return
    _finite_run(r)


VEHICLE_KEYS = ["ms", "mu", "csh", "csh1", "csh2", "ks", "ks1", "ks2", "kt", "kt1", "kt2", "kt3"]


@SETTINGS
@given(name=st.sampled_from(VEHICLE_KEYS), value=ANY)
def test_vehicle_parameters_are_checked(name, value):
    try:
        v = qvm_rs.Vehicle(**{name: value})
    except Exception as err:  # noqa: BLE001
        _check_raised(err, name)
        return
    assert math.isfinite(getattr(v, name))


@SETTINGS
@given(name=st.sampled_from(["speed", "length", "seed", "gd_n0", "waviness", "n_min", "n_max", "speed_end"]),
       value=ANY)
def test_iso_road_arguments_are_checked(name, value):
    try:
        road = qvm_rs.Iso8608Road("C", **{name: value})
    except Exception as err:  # noqa: BLE001
        _check_raised(err, name)
        return
    assert math.isfinite(road.rms_height)
    assert len(repr(road)) < 200


#: Every (kind, parameter) of the road registry, and a parameter of no kind.
ROAD_PARAMETER_PAIRS = [(k["name"], p["name"]) for k in qvm_rs.roads() for p in k["parameters"]] + [("sine", "ramp_height")]


@SETTINGS
@given(pair=st.sampled_from(ROAD_PARAMETER_PAIRS), value=ANY)
def test_every_road_parameter_is_applied_or_refused(pair, value):
    kind, name = pair
    # (An ISO 8608 road of 50 m realises quickly; a measured road takes a short profile.)
    extra = {"length": 50.0} if kind == "iso8608" and name != "length" else {}
    if kind == "measured":
        extra["profile"] = ([0.0, 1.0, 2.0], [0.0, 0.01, 0.0])
    try:
        road = qvm_rs.road(kind, **extra, **{name: value})
    except Exception as err:  # noqa: BLE001
        _check_raised(err, name)
        return
    assert np.all(np.isfinite(road.height(np.linspace(0.0, 3.0, 31))))
    assert repr(road).startswith(f"road('{kind}'") and len(repr(road)) < 400


@SETTINGS
@given(kind=st.sampled_from(["bumps", "distance", "height", "t"]), value=ANY)
def test_road_sequences_are_checked(kind, value):
    try:
        if kind == "bumps":
            road = qvm_rs.Bumps(value)
        elif kind == "distance":
            road = qvm_rs.ProfileRoad(value, [0.0, 0.1, 0.0], 10.0)
        elif kind == "height":
            road = qvm_rs.ProfileRoad([0.0, 1.0, 2.0], value, 10.0)
        else:
            out = qvm_rs.DoubleBump().height(value)
            assert np.all(np.isfinite(out)) or not np.all(np.isfinite(value))
            return
    except Exception as err:  # noqa: BLE001
        _check_raised(err, kind)
        assert "Can't extract" not in str(err), str(err)
        return
    assert len(repr(road)) < 200


@SETTINGS
@given(signal=st.lists(st.floats(allow_nan=True, allow_infinity=True), min_size=0, max_size=50), fs=ANY)
def test_weighting_refuses_or_returns_finite(signal, fs):
    try:
        out = qvm_rs.weight(signal, fs, "Wk")
    except Exception as err:  # noqa: BLE001
        _check_raised(err, "signal", "fs")
        return
    assert np.all(np.isfinite(out))


@SETTINGS
@given(bs=ANY, bu=ANY)
def test_objective_refuses_or_returns_finite(bs, bu):
    try:
        f = qvm_rs.objective("active", bs, bu, **QUICK)
    except RuntimeError:
        return  # a numerical failure, named as such
    except Exception as err:  # noqa: BLE001
        assert isinstance(err, (ValueError, TypeError)), err
        assert "bs" in str(err) or "bu" in str(err), err
        return
    assert math.isfinite(f)


@SETTINGS
@given(name=st.sampled_from(list(qvm_rs.SWEEP_PARAMETERS)), values=st.lists(ANY, min_size=1, max_size=3),
       system=st.sampled_from(["passive", "active", "semi-active"]))
def test_sweep_applies_or_refuses_any_axis(name, values, system):
    # A failed run is a NaN row with its status (never an exception); a bad point a
    # ValueError or TypeError naming it.
    road = qvm_rs.Iso8608Road(length=20.0) if name in ("class", "seed", "speed", "length", "gd_n0") else None
    run = {"system": system, **QUICK, **({"road": road} if road is not None else {})}
    try:
        r = qvm_rs.sweep({name: values}, ["f", "a_w"], **run)
    except Exception as err:  # noqa: BLE001
        _check_raised(err, name)
        return
    assert len(r) == len(values)
    ok = r.success
    assert np.all(np.isfinite(r["f"][ok])) and np.all(np.isnan(r["f"][~ok]))


# The study entry points: each keyword, of any type and value, is applied or refused naming it.
SWEEP_KEYWORDS = ["metrics", "threads", "chunk_size", "client", "progress", "law", "c_min", "c_max", "bs",
                  "blend", "system"]


@SETTINGS
@given(name=st.sampled_from(SWEEP_KEYWORDS), value=ANY)
def test_sweep_applies_or_refuses_any_keyword(name, value):
    kwargs = {"system": "semi-active", **QUICK, name: value}
    metrics = kwargs.pop("metrics", ["f"])
    try:
        r = qvm_rs.sweep({"ms": [250.0, 300.0]}, metrics, **kwargs)
    except Exception as err:  # noqa: BLE001
        _check_raised(err, name, "metric", "law", "point")
        return
    assert len(r) == 2


@SETTINGS
@given(key=st.sampled_from(["names", "bounds", "n", "metric", "seed", "progress"]), value=ANY)
def test_sensitivity_applies_or_refuses_any_argument(key, value):
    problem = {"names": ["ms", "bs"], "bounds": [[250.0, 350.0], [0.0, 3000.0]]}
    args = {"metric": "f", "n": 4, "seed": 0, "progress": None}
    if key in problem:
        problem[key] = value
    else:
        args[key] = value
    try:
        s = qvm_rs.sensitivity(problem, args.pop("metric"), system="active", t_end=0.8, max_steps=20_000, **args)
    except Exception as err:  # noqa: BLE001
        _check_raised(err, key, "problem", "metric", "ImportError")
        return
    assert len(s["S1"]) == 2


_FRONT = qvm_rs.sweep({"bs": [0.0, 1000.0, 3000.0]}, ["f", "max_travel"], system="active", **QUICK)


@SETTINGS
@given(objectives=st.one_of(ANY, st.lists(st.sampled_from(["f", "max_travel", "a_w", ""]), max_size=3)))
def test_pareto_applies_or_refuses_any_objectives(objectives):
    try:
        front = qvm_rs.pareto(_FRONT, objectives)
    except Exception as err:  # noqa: BLE001
        _check_raised(err, "objectives")
        return
    assert 1 <= len(front) <= 3


@SETTINGS
@given(name=st.sampled_from(["vehicle", "alpha", "road", "t_end", "dt", "travel_limit", "contact", "force_limit",
                             "device", "c_min", "c_max", "progress", "damper_tables", "damper_levels"]), value=ANY)
def test_clairvoyant_applies_or_refuses_any_keyword(name, value):
    kwargs = {"t_end": 0.5, "dt": 0.01, name: value}
    try:
        r = qvm_rs.clairvoyant(**kwargs)
    except Exception as err:  # noqa: BLE001
        _check_raised(err, name, "travel_limit", "dt", "infeasible")
        return
    assert math.isfinite(r.f) if hasattr(r, "f") else math.isfinite(r.f_star)


# A force limit no trajectory meets ends each comparison quickly, once its inputs are checked.
QUICK_LAWS = {"plants": ["linear"], "dt": 0.02, "force_limit": 1.0}


@settings(max_examples=25, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(name=st.sampled_from(["alpha", "vehicle", "travel_limit", "contact", "c_min", "c_max", "c_box_min", "laws",
                             "c_box_max", "rtol", "atol", "progress", "damper_tables", "damper_levels"]),
       value=ANY)
def test_compare_laws_applies_or_refuses_any_keyword(name, value):
    try:
        rows = qvm_rs.compare_laws(**{**QUICK_LAWS, name: value})
    except RuntimeError as err:
        # A setting no run can succeed with (atol = 0 from rest) fails its runs, naming it.
        assert name in str(err), err
        return
    except Exception as err:  # noqa: BLE001
        _check_raised(err, name, "force_limit", "infeasible", "travel_limit", "dt")
        return
    assert rows


# The half car through the door: each entry point's keywords, of any type and value, are
# applied or refused naming them.
@SETTINGS
@given(name=st.sampled_from(["speed", "seat", "bs", "bu", "f"]), value=ANY,
       system=st.sampled_from(["passive-linear", "active", "semi-active"]))
def test_half_car_frequency_response_applies_or_refuses_any_keyword(name, value, system):
    kwargs = {"f": [0.5, 2.0], name: value}
    try:
        h = qvm_rs.frequency_response(system, vehicle=qvm_rs.HalfCar(), **kwargs)
    except Exception as err:  # noqa: BLE001
        _check_raised(err, name, "frequenc", "linear")
        return
    gains = [np.asarray(v) for k, v in h.items() if k != "f" and np.iscomplexobj(np.asarray(v))]
    assert gains and all(np.isfinite(g).all() for g in gains)


HALF_SWEEP_AXES = ["front_bs", "rear_bu", "front_ks1", "rear_mu", "mass", "pitch_inertia", "a", "b", "bs", "seat",
                   "speed", "ms", "y0", "plant"]


@SETTINGS
@given(name=st.sampled_from(HALF_SWEEP_AXES), values=st.lists(ANY, min_size=1, max_size=2),
       system=st.sampled_from(["passive", "active", "semi-active"]))
def test_half_car_sweep_applies_or_refuses_any_axis(name, values, system):
    try:
        r = qvm_rs.sweep({name: values}, ["f", "max_travel"], vehicle=qvm_rs.HalfCar(), system=system, **QUICK)
    except Exception as err:  # noqa: BLE001
        _check_raised(err, name)
        return
    assert len(r) == len(values)
    ok = r.success
    assert np.all(np.isfinite(r["f"][ok])) and np.all(np.isnan(r["f"][~ok]))


@SETTINGS
@given(name=st.sampled_from(["seat", "speed", "bs", "law", "rear_law", "rear_system", "threads", "metrics"]),
       value=ANY)
def test_half_car_sweep_applies_or_refuses_any_keyword(name, value):
    kwargs = {"system": "active", **QUICK, name: value}
    metrics = kwargs.pop("metrics", ["f", "a_w"])
    try:
        r = qvm_rs.sweep({"front_bs": [500.0, 2000.0]}, metrics, vehicle=qvm_rs.HalfCar(), **kwargs)
    except Exception as err:  # noqa: BLE001
        _check_raised(err, name, "metric", "law", "point")
        return
    assert len(r) == 2


@settings(max_examples=20, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(name=st.sampled_from(["seat", "bs", "bu", "law", "dt_out", "rear_law", "speed"]), value=ANY)
def test_half_car_compare_applies_or_refuses_any_keyword(name, value):
    kwargs = {"dt_out": 2e-3, name: value}
    try:
        rows = qvm_rs.compare(vehicle=qvm_rs.HalfCar(), **kwargs)
    except RuntimeError as err:
        # A law that destabilises the half car (the skyhook without b_s) fails its run.
        assert "run failed" in str(err), err
        return
    except Exception as err:  # noqa: BLE001
        _check_raised(err, name, "peaks")
        return
    assert all(math.isfinite(r["passive_peak"]) for r in rows if "passive_peak" in r and not isinstance(
        r["passive_peak"], bool))


@settings(max_examples=20, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(name=st.sampled_from(["alpha", "contact", "c_min", "c_max", "plants", "rtol", "c_box_min", "laws"]), value=ANY)
def test_half_car_compare_laws_applies_or_refuses_any_keyword(name, value):
    # One law without parameters to tune keeps each comparison short (the quarter car's test
    # fuzzes the shared travel_limit and dt).
    kwargs = {"dt": 0.005, "laws": ["skyhook-on-off"], name: value}
    try:
        rows = qvm_rs.compare_laws(vehicle=qvm_rs.HalfCar(), **kwargs)
    except Exception as err:  # noqa: BLE001
        _check_raised(err, name, "force_limit", "infeasible", "travel_limit", "dt")
        return
    assert rows


@SETTINGS
@given(height=ANY, speed=ANY)
def test_a_callable_profile_applies_or_refuses_what_it_returns(height, speed):
    try:
        road = qvm_rs.road("measured", profile=lambda x: height, speed=speed)
        r = qvm_rs.simulate("passive", road=road, **QUICK)
    except Exception as err:  # noqa: BLE001
        _check_raised(err, "profile", "speed", "height", "road")
        return
    _finite_run(r)


DYNO_KEYWORDS = ["amplitude", "frequency", "cycles", "points", "levels", "vehicle", "c_min", "c_max", "system",
                 "damper_table", "spring_table", "mr_damper", "damper_tables", "damper_levels"]


@SETTINGS
@given(name=st.sampled_from(DYNO_KEYWORDS), value=ANY, element=st.sampled_from(list(qvm_rs.DYNO_ELEMENTS)))
def test_the_dyno_applies_or_refuses_any_keyword(name, value, element):
    # The MR damper's element needs its damper; a keyword that conflicts with it may be refused
    # under either name.
    mr = {"mr_damper": "tanh"} if element == "mr-damper" and name != "mr_damper" else {}
    if element == "damper-band" and name != "damper_tables":
        mr = {"damper_tables": [([-1, 0, 1], [-1e3, 0, 1e3]), ([-1, 0, 1], [-3e3, 0, 3e3])]}
    try:
        r = qvm_rs.dyno(element, **mr, **{name: value})
    except Exception as err:  # noqa: BLE001 - the property is about which exceptions
        _check_raised(err, name, *mr)
        return
    assert np.isfinite(r.force).all() and np.isfinite(r.velocity).all()
