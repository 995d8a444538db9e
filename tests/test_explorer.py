"""The design explorer (``python -m qvm_rs.explore``): its settings are refused or applied, the
command and the call it gives reproduce its numbers, its front is the sweep's Pareto front, and
in a real browser a slider's move shows ``qvm_rs.objective`` of the moved settings."""

from __future__ import annotations

import csv
import io
import json
import os
import shlex
import shutil
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import numpy as np
import pytest
import qvm_rs
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from qvm_rs.explore import Explorer, Settings, options
from qvm_rs.explore.compute import decimated, non_dominated, objective_of

ROOT = Path(__file__).resolve().parents[1]
CLI = os.environ.get("QVM_CLI", str(ROOT / "target" / "debug" / "qvm-cli"))
ISO = {"kind": "iso8608", "class": "C", "speed": 12.5, "length": 60.0, "seed": 3}

CASES = [
    {"system": "semi-active", "law": "skyhook-clipped", "params": {"bs": 3000.0}, "c_max": 8000.0},
    {"system": "active", "law": "lqr", "params": {"q_travel": 5e4}, "road": ISO, "vehicle": {"ms": 320.0}},
    {"model": "half-car", "system": "semi-active", "law": "hybrid", "params": {"blend": 0.4},
     "vehicle": {"kt1": 70000.0}, "body": {"mass": 650.0, "a": 1.1}},
    {"system": "semi-active", "law": "sh-add", "c_min": 1200.0},
    {"system": "passive", "road": ISO},
    # c_sh1 is the passive reference's only: the active run has no damper.
    {"system": "active", "law": "skyhook", "vehicle": {"csh1": 4000.0, "ks1": 20000.0}},
    {"model": "full-car", "system": "semi-active", "law": "skyhook-clipped", "params": {"bs": 3000.0},
     "vehicle": {"ks1": 20000.0}, "body": {"roll_inertia": 500.0, "track_rear": 1.6}},
]


@pytest.fixture(scope="module")
def explorer():
    return Explorer()


def test_the_controls_offer_the_registries_bounds_and_defaults():
    o = options()
    assert o["laws"] == [{**law, "variable_damper": law["semi_active_device"].startswith("variable damper")}
                         for law in qvm_rs.laws()]
    assert o["default_system"] == qvm_rs.simulate.__defaults__[0]
    assert (o["damper_range"]["c_min"], o["damper_range"]["c_max"]) == qvm_rs.Vehicle().damper_range
    v = qvm_rs.Vehicle()
    assert [p["name"] for p in o["vehicle"]["quarter-car"]] == list(v.field_names())
    assert all(p["default"] == getattr(v, p["name"]) for p in o["vehicle"]["quarter-car"])
    # Each slider's unit is the core's (the spring's cubic part in N/m³, as Eq. 12 makes it).
    units = {p["name"]: p["unit"] for p in o["vehicle"]["quarter-car"]}
    assert units == dict(qvm_rs.Vehicle.units()) and units["ks2"] == "N/m³" and units["csh2"] == "N s²/m²"
    # A half car's sprung mass is its body's: no corner slider sets it.
    assert "ms" not in [p["name"] for p in o["vehicle"]["half-car"]]


@pytest.mark.parametrize("bad, says", [
    ({"system": "passive", "law": "add"}, "law: a passive system has no control law"),
    ({"system": "semi-active", "law": "skyhook", "c_min": 3.0}, "c_min: the variable damper's range does not apply"),
    ({"system": "active", "law": "lqr", "params": {"bs": 3.0}}, "params of lqr: bs does not apply"),
    ({"system": "active", "law": "skyhook", "params": {"bs": 9e9}}, r"params.bs: .* outside the law's bounds"),
    ({"model": "half-car", "vehicle": {"ms": 300.0}}, "vehicle of the half-car: ms does not apply"),
    ({"vehicle": {"ks1": -5.0}}, "ks1"),
    ({"road": {"kind": "iso8608", "seed": -1}}, "road.seed"),
    ({"road": {"kind": "double-bump", "seed": 2}}, "road: seed does not apply"),
    ({"model": "truck"}, "model: expected one of"),
    ({"model": "full-car", "vehicle": {"ms": 300.0}}, "vehicle of the full-car: ms does not apply"),
    ({"body": {"mass": 600.0}}, "body of the quarter-car: mass does not apply"),
    ({"model": "half-car", "body": {"roll_inertia": 3.0}}, "body of the half-car: roll_inertia does not apply"),
    ({"model": "half-car", "body": {"mass": 1e6}}, r"body.mass: 1000000.0 is outside the explorer's range"),
    ({"speed": 3.0}, "settings: speed does not apply"),
    ({"system": "active", "vehicle": {"ks": 60000.0}}, "vehicle.ks: neither the active run nor its passive reference"),
    ({"system": "semi-active", "law": "add", "c_min": 5000.0, "c_max": 4000.0}, "c_min <= c_max"),
    ({"system": "passive", "c_min": 0}, "c_min: a passive system has no control law"),
    ({"system": "passive", "law": ""}, "law: a passive system has no control law"),
    ({"road": {**ISO, "speed": 1000.0}}, r"road.speed: 1000.0 is outside the explorer's range"),
    ({"road": {**ISO, "length": 5.0}}, r"road.length: 5.0 is outside"),
    ({"vehicle": {"ms": 1e9}}, r"vehicle.ms: 1000000000.0 is outside the explorer's range \[147.5, 590.0\]"),
])
def test_a_setting_that_does_not_apply_is_refused_by_name(explorer, bad, says):
    with pytest.raises(ValueError, match=says):
        explorer.run(bad)


def _csv(text):
    rows = list(csv.DictReader(io.StringIO(text)))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


@pytest.mark.parametrize("case", CASES, ids=lambda c: f"{c.get('model', 'quarter-car')}-{c['system']}-{c.get('law')}")
def test_the_copied_call_and_command_give_the_shown_numbers(explorer, case):
    out = explorer.run(case)
    kw = Settings.parse(case).keywords()
    # The shown objective is qvm_rs.objective's for the same settings, to its printed digits.
    objective = qvm_rs.objective(case["system"], **{k: v for k, v in kw.items() if k != "dt_out"})
    assert out["f_text"] == f"{objective:.6g}" and out["f"] == pytest.approx(objective, rel=1e-12)
    # The copied Python is the run itself.
    scope: dict = {}
    exec(out["python"], scope)  # noqa: S102 (the copied snippet is what is under test)
    assert objective_of(scope["r"]) == out["f"]
    # The copied command gives the same samples (CSV: 6 significant digits, as the CLI prints).
    words = shlex.split(out["command"])
    assert words[:2] == ["qvm-cli", "simulate"]
    got = _csv(subprocess.run([CLI, *words[1:]], check=True, capture_output=True, text=True).stdout)
    r = scope["r"]
    model = case.get("model", "quarter-car")
    column = "body_acceleration_m_s2" if model == "quarter-car" else "seat_acceleration_m_s2"
    ours = {"quarter-car": lambda: r.body_acceleration, "half-car": lambda: r.seat_acceleration,
            "full-car": lambda: r.values[:, list(r.columns).index(column)]}[model]()
    assert len(got[column]) == len(ours)
    np.testing.assert_allclose(got[column], ours, rtol=1e-5, atol=1e-6 * np.abs(ours).max())


def test_a_key_only_the_passive_reference_reads_moves_only_it(explorer):
    case = next(c for c in CASES if "csh1" in c.get("vehicle", {}))
    out = explorer.run(case)
    assert "--csh1" not in out["command"] and "csh1" not in out["python"] and "--ks1 20000.0" in out["command"]
    assert out["f"] == qvm_rs.objective("active", vehicle=qvm_rs.Vehicle(ks1=20000.0))
    assert out["f_passive"] == qvm_rs.objective("passive", vehicle=qvm_rs.Vehicle(csh1=4000.0, ks1=20000.0))
    # The sliders know it: what each system and law reads is the core's own list.
    reads = options()["reads"]["quarter-car"]
    assert "csh1" not in reads["active"]["skyhook"] and "csh1" in reads["passive"][""]
    assert reads["passive-linear"][""] == ["ms", "mu", "csh", "ks", "kt"]


def test_a_run_that_fails_shows_no_objective(explorer):
    case = {"system": "active", "law": "hybrid", "params": {"gain": 8000.0, "blend": 0.0}}
    with pytest.raises(RuntimeError):
        qvm_rs.objective("active", law="hybrid", gain=8000.0, blend=0.0)
    out = explorer.run(case)
    assert not out["success"] and out["f_text"] == "n/a" and out["a_w"] is None and out["point"] is None


def test_the_shown_a_w_and_gap_are_the_librarys(explorer):
    case = CASES[0]
    out = explorer.run(case)
    r = qvm_rs.simulate("semi-active", **Settings.parse(case).keywords())
    assert out["a_w"] == qvm_rs.comfort(r)["a_w"]
    passive = qvm_rs.simulate("passive", dt_out=0.004)
    assert out["f_passive"] == passive.objective and out["a_w_passive"] == qvm_rs.comfort(passive)["a_w"]
    assert explorer.bound(case)["f_star"] == qvm_rs.clairvoyant().f_star
    # The half car's a_w is the seat's vertical one.
    half = explorer.run(CASES[2])
    kw = Settings.parse(CASES[2]).keywords()
    assert half["a_w"] == qvm_rs.simulate("semi-active", **kw).seat["a_w_vertical"]


def test_the_front_is_the_sweeps_pareto_front(explorer):
    case = {"system": "semi-active", "law": "hybrid", "c_max": 8000.0}
    front = explorer.front(case)
    assert front["axes"] == ["gain", "blend"] and front["failed"] == 0 and front["size"] == 400
    # The same grid through qvm_rs.sweep and qvm_rs.pareto gives the same points.
    gains = np.linspace(0.0, 8000.0, 20)
    blends = np.linspace(0.0, 1.0, 20)
    s = qvm_rs.sweep({"gain": gains, "blend": blends}, ("a_w", "tire_load_ratio"), system="semi-active",
                     law="hybrid", c_max=8000.0, dt_out=0.004)
    p = qvm_rs.pareto(s)
    np.testing.assert_array_equal(front["front"]["a_w"], p.metrics["a_w"])
    np.testing.assert_array_equal(front["front"]["road_holding"], p.metrics["tire_load_ratio"])
    # The design's own point is measured as the front's points are.
    point = explorer.run({**case, "params": {"gain": gains[3], "blend": blends[5]}})["point"]
    i = 3 * 20 + 5
    assert point == {"a_w": s.metrics["a_w"][i], "road_holding": s.metrics["tire_load_ratio"][i]}


def test_non_dominated_keeps_exactly_the_points_nothing_beats():
    rng = np.random.default_rng(4)
    x, y = rng.random(300), rng.random(300)
    x[7] = np.nan
    keep = set(non_dominated(x, y).tolist())
    for i in range(300):
        beaten = np.any((x <= x[i]) & (y <= y[i]) & ((x < x[i]) | (y < y[i])))
        assert (i in keep) == (np.isfinite(x[i]) and not beaten)


def test_decimation_keeps_every_buckets_peaks():
    t = np.linspace(0.0, 10.0, 10001)
    y = np.sin(37 * t) * np.exp(-t / 4)
    y[4321] = 5.0
    xs, ys = decimated(t, y, 500)
    assert len(xs) <= 500 and max(ys) == 5.0 and min(ys) == y.min() and xs == sorted(xs)
    assert decimated(t[:10], y[:10]) == (t[:10].tolist(), y[:10].tolist())


@pytest.fixture(scope="module")
def served():
    """``python -m qvm_rs.explore`` on a free loopback port, as a user starts it."""
    proc = subprocess.Popen([sys.executable, "-m", "qvm_rs.explore", "--port", "0"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    line = proc.stdout.readline()
    assert line.startswith("qvm explorer at http://127.0.0.1:"), (line, proc.stderr.read() if proc.poll() else "")
    url = line.split()[3]
    yield url
    proc.terminate()
    proc.wait(timeout=10)


def _post(url, path, body):
    req = urllib.request.Request(url + path.lstrip("/"), json.dumps(body).encode(),
                                 {"Content-Type": "application/json"})
    try:
        with urllib.request.urlopen(req, timeout=60) as resp:
            return resp.status, json.load(resp)
    except urllib.error.HTTPError as e:
        return e.code, json.load(e)


def test_the_server_answers_on_loopback_and_refuses_bad_settings_with_400(served):
    with urllib.request.urlopen(served, timeout=10) as resp:
        assert resp.status == 200 and b"qvm explorer" in resp.read()
    with urllib.request.urlopen(served + "plotly.min.js", timeout=10) as resp:
        assert resp.status == 200 and len(resp.read()) > 1_000_000
    status, out = _post(served, "/api/run", {"system": "passive", "law": "add"})
    assert status == 400 and out["error"] == "law: a passive system has no control law"
    status, out = _post(served, "/api/run", {"system": "active", "params": {"bs": 900.0}})
    assert status == 200 and out["f_text"] == f"{qvm_rs.objective('active', bs=900.0):.6g}"
    assert _post(served, "/api/nothing", {})[0] == 404


def test_the_launcher_refuses_a_bad_port():
    # As a module, and as the installed script.
    script = shutil.which("qvm-explore", path=str(Path(sys.executable).parent))
    assert script, "the qvm-explore script is not installed beside the interpreter"
    for launcher in ([sys.executable, "-m", "qvm_rs.explore"], [script]):
        r = subprocess.run([*launcher, "--port", "70000"], capture_output=True, text=True, check=False)
        assert r.returncode == 2 and "--port: 70000 is not a port" in r.stderr


# In a real browser.

def _wait(driver, what, timeout=60.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value = what(driver)
        if value:
            return value
        time.sleep(0.02)
    raise AssertionError("the page did not get there in time")


def _updates(driver):
    return int(driver.find_element("tag name", "body").get_attribute("data-updates"))


def _move(driver, slider_id, presses):
    """Moves a slider as a user does, with the arrow keys, one update at a time; returns the
    update times the page measured (ms, from the key press to the figures drawn)."""
    from selenium.webdriver.common.keys import Keys

    times = []
    for _ in range(presses):
        before = _updates(driver)
        driver.find_element("id", slider_id).send_keys(Keys.ARROW_RIGHT)
        _wait(driver, lambda d, before=before: _updates(d) > before)
        times.append(float(driver.find_element("tag name", "body").get_attribute("data-last-update-ms")))
    return times


def _text(driver, element_id):
    return driver.find_element("id", element_id).text


def test_in_a_browser_a_slider_shows_the_objective_of_its_settings(browser, served, tmp_path):
    from selenium.webdriver.support.ui import Select

    browser.get(served)
    _wait(browser, lambda d: _updates(d) >= 1)
    assert _text(browser, "f") == f"{qvm_rs.objective('active'):.6g}"
    # The default law is the paper's skyhook: its gain bs has a slider with the registry's bounds.
    times = _move(browser, "param-bs", 5)
    bs = float(_text(browser, "param-bs-value"))
    assert bs != 841.0
    assert _text(browser, "f") == f"{qvm_rs.objective('active', bs=bs):.6g}"
    assert _text(browser, "python").endswith(f"bs={bs!r}, dt_out=0.004)")
    # The gap to the optimum arrives once per road.
    _wait(browser, lambda d: _text(d, "gap").endswith("%"))
    f, f_passive, f_star = qvm_rs.objective("active", bs=bs), qvm_rs.objective("passive"), qvm_rs.clairvoyant().f_star
    assert _text(browser, "gap") == f"{100 * (f_passive - f) / (f_passive - f_star):#.3g} %"
    # The half car: its slider, its objective.
    before = _updates(browser)
    Select(browser.find_element("id", "model")).select_by_value("half-car")
    _wait(browser, lambda d: _updates(d) > before)
    half_times = _move(browser, "param-bu", 5)
    bu = float(_text(browser, "param-bu-value"))
    assert _text(browser, "f") == f"{qvm_rs.objective('active', model='half-car', bs=bs, bu=bu):.6g}"
    _wait(browser, lambda d: int(d.find_element("tag name", "body").get_attribute("data-fronts") or 0) >= 2)
    # The full car, through the same door.
    before = _updates(browser)
    Select(browser.find_element("id", "model")).select_by_value("full-car")
    _wait(browser, lambda d: _updates(d) > before)
    assert _text(browser, "f") == f"{qvm_rs.objective('active', model='full-car', bs=bs, bu=bu):.6g}"
    assert "front left" in browser.execute_script(
        "return document.getElementById('responses').data.map(t => t.name).join(',')")
    before = _updates(browser)
    Select(browser.find_element("id", "model")).select_by_value("half-car")
    _wait(browser, lambda d: _updates(d) > before)
    # The page has logged no error so far (a refused setting below logs its 400).
    severe = [e["message"] for e in browser.get_log("browser") if e["level"] == "SEVERE"]
    assert not severe, severe
    # An untouched slider shows the value that runs, exactly; a refused setting leaves the
    # views marked as the last accepted ones', with no number.
    assert browser.find_element("id", "vehicle-ks-value").get_attribute("textContent") == "55227"
    assert not browser.find_element("id", "vehicle-ks").is_enabled()  # no run here reads k_s
    assert browser.find_element("id", "vehicle-ks1").is_enabled()
    before = _updates(browser)
    Select(browser.find_element("id", "road-kind")).select_by_value("iso8608")
    _wait(browser, lambda d: _updates(d) > before)
    errors = int(browser.find_element("tag name", "body").get_attribute("data-errors") or 0)
    seed = browser.find_element("id", "road-seed")
    seed.clear()
    seed.send_keys("2.5")
    _wait(browser, lambda d: int(d.find_element("tag name", "body").get_attribute("data-errors") or 0) > errors)
    assert "road.seed: expected an integer, got '2.5'" in _text(browser, "error")
    assert _text(browser, "f") == "n/a" and "stale" in browser.find_element("id", "views").get_attribute("class")
    shot = tmp_path / "explorer.png"
    browser.save_screenshot(str(shot))
    assert shot.stat().st_size > 50_000
    # The update times are measured here and reported against their bars (100 ms, 200 ms) by
    # benchmarks/explorer.py; a shared machine's timings do not pass or fail a test.
    print(f"update ms: quarter car {times}, half car {half_times}; screenshot {shot}")
    assert all(t > 0 for t in times + half_times)


# Fuzzed settings: the explorer answers every one with its views or a refusal naming the field.

_names = st.sampled_from
_numbers = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**6, 10**6),
                     st.sampled_from([0.0, -1.0, 1e-9, 1e9]))
_values = st.one_of(_numbers, st.text(max_size=4), st.none(), st.booleans())
_law_params = st.dictionaries(_names(["bs", "bu", "bg", "gain", "blend", "q_travel", "r_force", "alpha_x", "x"]),
                              st.one_of(st.floats(0, 1), st.floats(0, 10000), _values), max_size=2)
_roads = st.one_of(
    st.fixed_dictionaries({"kind": st.just("double-bump")}),
    st.fixed_dictionaries({"kind": st.just("iso8608"), "class": _names(["A", "C", "E", "H", 3]),
                           "speed": st.one_of(st.floats(1, 40), _values), "length": st.floats(20, 300),
                           "seed": st.one_of(st.integers(0, 9), _values)}),
    st.dictionaries(st.text(max_size=6), _values, max_size=2))
_settings = st.fixed_dictionaries(
    # Mostly valid choices, so that most examples run; a few of every kind of wrong one.
    {"model": _names(["quarter-car"] * 6 + ["half-car"] * 3 + ["full-car", "truck", 7]),
     "system": _names(["passive-linear", "passive"] + ["active", "semi-active"] * 5 + ["active-printed-sign", "x"])},
    optional={"law": _names([law["name"] for law in qvm_rs.laws()] * 3 + ["nope", None]),
              "params": _law_params, "c_min": st.one_of(st.floats(0, 20000), _values),
              "c_max": st.one_of(st.floats(0, 20000), _values), "road": _roads,
              "body": st.dictionaries(_names(["mass", "a", "roll_inertia", "x"]),
                                      st.one_of(st.floats(0.6, 1.9), _values), max_size=2),
              "vehicle": st.dictionaries(_names(["ms", "mu", "ks1", "csh1", "kt3", "ks", "mass"]),
                                         st.one_of(st.floats(0.6, 1.9), _values), max_size=2).map(
                  # Factors of Table 1's values, so that many are in the sliders' ranges.
                  lambda d: {k: v * getattr(qvm_rs.Vehicle(), k, 1.0) if isinstance(v, float) and 0.6 <= v <= 1.9
                             else v for k, v in d.items()})})


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(case=_settings)
def test_every_fuzzed_setting_gets_its_views_or_a_refusal_by_name(explorer, case):
    try:
        out = explorer.run(case)
    except (ValueError, TypeError) as e:
        assert str(e) and ":" in str(e), f"{case}: a refusal must name its field: {e!r}"
        return
    # What the server sends must be JSON; a run's numbers are finite where it succeeded.
    json.dumps(out, allow_nan=False)
    if out["success"]:
        assert np.isfinite(out["f"]) and out["f_text"] != "n/a"
    else:
        assert out["f_text"] == "n/a" and out["message"]


def test_concurrent_asks_for_one_key_compute_it_once_and_an_unexpected_error_releases_them():
    import threading

    e, calls = Explorer(), []

    def slow():
        calls.append(1)
        time.sleep(0.2)
        return 42.0

    out = []
    threads = [threading.Thread(target=lambda: out.append(e._once(("k",), slow))) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(5)
    assert out == [42.0] * 4 and len(calls) == 1

    def broken():
        raise KeyError("x")

    with pytest.raises(KeyError):
        e._once(("bad",), broken)
    # Nothing kept, nothing left busy: the next ask computes again.
    assert e._once(("bad",), lambda: 1.0) == 1.0
