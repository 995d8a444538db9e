"""The control laws: the registry, LQR against scipy's Riccati solver, dissipativity, the
refusals, and the CLI and Python giving the same numbers."""

import math

import numpy as np
import pytest
import qvm_rs
import scipy.linalg
from test_api import _cli_rows

LAWS = {law["name"]: law for law in qvm_rs.laws()}


def test_the_registry_lists_every_law_with_its_parameters():
    assert next(iter(LAWS)) == "skyhook"
    assert {"groundhook", "hybrid", "lqr", "skyhook-on-off", "skyhook-clipped", "groundhook-on-off",
            "add", "sh-add"} <= set(LAWS)
    for law in LAWS.values():
        assert law["systems"] and law["summary"]
        for p in law["parameters"]:
            assert p["lower"] <= p["default"] <= p["upper"], (law["name"], p)
            assert p["name"] in qvm_rs.LAW_PARAMETERS or p["name"] in ("bs", "bu")


@pytest.mark.parametrize("name", [n for n in LAWS if n != "skyhook"])
def test_every_law_runs_on_each_of_its_systems(name):
    for system in LAWS[name]["systems"]:
        r = qvm_rs.simulate(system, law=name)
        assert r.success, (name, system, r.message)
        assert np.all(np.isfinite(r.body_acceleration)) and math.isfinite(r.objective)


def _lqr_gain_of(linearisation, vehicle):
    """K of D = -K [z_s - z_u, ż_s, z_u - z_r, ż_u] from the closed loop's (A, b)."""
    a, b = linearisation
    ms, ks = vehicle.ms, vehicle.ks1
    k = ms * a[2, :] + np.array([ks, -ks, 0.0, 0.0])   # D = k · [z_s, z_u, ż_s, ż_u] + k_r z_r
    k_r = ms * b[2]
    return np.array([-k[0], -k[2], k_r, -k[3]]), k


@pytest.mark.parametrize("q_travel, q_tire, r_force, alpha", [(1000.0, 0.0, 0.0, 5.0), (50.0, 2e4, 1e-4, 1.0),
                                                               (1e4, 0.0, 1e-3, 10.0)])
def test_lqr_gain_matches_scipy_solve_continuous_are(q_travel, q_tire, r_force, alpha):
    v = qvm_rs.Vehicle()
    ms, mu, ks, kt = v.ms, v.mu, v.ks1, v.kt1
    a = np.array([[0, 1, 0, -1], [-ks / ms, 0, 0, 0], [0, 0, 0, 1], [ks / mu, 0, -kt / mu, 0]])
    b = np.array([[0], [1 / ms], [0], [-1 / mu]])
    c = np.array([[-ks / ms, 0, 0, 0], [ks / mu, 0, -kt / mu, 0]])
    d = np.array([[1 / ms], [-1 / mu]])
    w = np.diag([1.0, alpha])
    q = c.T @ w @ c + np.diag([q_travel, 0, q_tire, 0])
    n = c.T @ w @ d
    r = d.T @ w @ d + r_force
    x = scipy.linalg.solve_continuous_are(a, b, q, r, s=n)
    expected = np.linalg.solve(r, b.T @ x + n.T).ravel()
    lin = qvm_rs.linearisation("active", law="lqr", q_travel=q_travel, q_tire=q_tire, r_force=r_force, alpha=alpha)
    got, _k = _lqr_gain_of(lin, v)
    np.testing.assert_allclose(got, expected, rtol=1e-9, atol=1e-9 * np.abs(expected).max())
    # The same law's force in a run: D = -K x at every sample.
    run = qvm_rs.simulate("active", law="lqr", q_travel=q_travel, q_tire=q_tire, r_force=r_force, alpha=alpha,
                          dt_out=0.01)
    state = np.vstack([run.body_displacement - run.wheel_displacement, run.body_velocity,
                       run.wheel_displacement - run.road, run.wheel_velocity])
    np.testing.assert_allclose(run.device_force, -expected @ state, rtol=1e-9, atol=1e-6)
    # And the closed loop is stable.
    assert np.all(np.linalg.eigvals(lin[0]).real < 0)


@pytest.mark.parametrize("name", [n for n, law in LAWS.items() if "semi-active" in law["systems"]])
def test_semi_active_laws_never_inject_power(name):
    c_min, c_max = 1000.0, 5000.0
    kw = {} if name == "skyhook" else {"c_min": c_min, "c_max": c_max}
    r = qvm_rs.simulate("semi-active", law=name, dt_out=5e-4, **kw)
    v = r.body_velocity - r.wheel_velocity
    d = r.device_force
    assert np.all(d * v <= 1e-9 * (1 + np.abs(d))), name
    if name != "skyhook":
        moving = np.abs(v) > 1e-9
        c = -d[moving] / v[moving]
        assert c.min() >= c_min * (1 - 1e-9) and c.max() <= c_max * (1 + 1e-9), (name, c.min(), c.max())
    assert r.actuator["injected"] <= 1e-9 * r.actuator["dissipated"]


def test_on_off_laws_switch_between_the_ends_and_slide():
    # On-off skyhook: c_max exactly where ż_s v > 0, c_min where ż_s v < 0, off the sliding arcs.
    r = qvm_rs.simulate("semi-active", law="skyhook-on-off", dt_out=5e-4)
    c_min, c_max = qvm_rs.Vehicle().damper_range
    v = r.body_velocity - r.wheel_velocity
    d = r.device_force
    on = (r.body_velocity * v > 1e-6) & (r.device_on == 1.0)
    off = (r.body_velocity * v < -1e-6) & (r.device_on == 0.0)
    np.testing.assert_allclose(d[on], -c_max * v[on], rtol=1e-12)
    np.testing.assert_allclose(d[off], -c_min * v[off], rtol=1e-12)
    assert on.sum() > 100 and off.sum() > 100 and r.slides > 0
    # ADD slides on z̈_s = 0: while sliding the body does not accelerate.
    add = qvm_rs.simulate("semi-active", law="add", dt_out=5e-4)
    sliding = (add.device_on > 0.0) & (add.device_on < 1.0)
    assert add.slides > 0 and sliding.sum() > 100
    assert np.abs(add.body_acceleration[sliding]).max() < 1e-9


@pytest.mark.parametrize("kwargs, words", [
    ({"law": "karnopp"}, ["law", "skyhook-on-off"]),
    ({"law": "add", "blend": 0.5}, ["blend", "hybrid"]),
    ({"law": "add", "c_min": 6000.0, "c_max": 5000.0}, ["c_min", "c_max"]),
    ({"c_min": 100.0}, ["c_min", "variable damper"]),
    ({"law": "hybrid", "blend": 2.0}, ["blend"]),
    ({"law": "lqr", "q_travel": 0.0}, ["q_travel"]),
])
def test_law_settings_that_do_not_apply_are_refused_naming_them(kwargs, words):
    with pytest.raises(ValueError) as err:
        qvm_rs.simulate("semi-active", **kwargs)
    assert all(w in str(err.value) for w in words), str(err.value)
    with pytest.raises(ValueError, match="law"):
        qvm_rs.simulate("passive", law="add")
    with pytest.raises(TypeError, match="blend"):
        qvm_rs.simulate("active", law="hybrid", blend="0.5")


def test_cli_and_python_give_the_same_law_objective_and_tuning():
    header, rows = _cli_rows("objective", "--system", "semi-active", "--law", "hybrid", "--blend", "0.4")
    # On the variable damper the row says its range (Table 1's c_sh1 / 2 to 2 c_sh1).
    assert header == ["system", "law", "gain", "blend", "c_min", "c_max", "alpha", "f"]
    assert [float(rows[0][header.index(k)]) for k in ("c_min", "c_max")] == [1741.0, 6964.0]
    f = qvm_rs.objective("semi-active", law="hybrid", blend=0.4)
    assert float(rows[0][-1]) == f
    header, rows = _cli_rows("optimize", "--system", "active", "--law", "hybrid", "--start", "4000,0.5")
    r = qvm_rs.optimize("active", law="hybrid", start=(4000, 0.5))
    assert [float(rows[0][header.index(k)]) for k in ("gain", "blend", "f")] == [*r.x, r.fun]
    assert r.history.shape[1] == 3 and r.start == (4000.0, 0.5) and r.names == ("gain", "blend")
    assert qvm_rs.optimize("active", max_iterations=1).names == ("bs", "bu")
    # Tuning beats the law's defaults.
    assert r.fun <= qvm_rs.objective("active", law="hybrid")


@pytest.fixture(scope="module")
def fair():
    """The fair comparison on the linear plant, with both optima at 5 ms."""
    return qvm_rs.compare_laws(plants=["linear"], dt=5e-3)


def test_cli_controllers_and_python_compare_laws_agree(fair):
    header, rows = _cli_rows("controllers", "--plant", "linear", "--dt", "0.005")
    assert header == list(qvm_rs._core.LAW_COMPARISON_COLUMNS)
    assert [r[0] for r in rows] == [r["law"] for r in fair]
    for cli, py in zip(rows, fair):
        for column in ("f", "gap_closed", "peak_body_acceleration_m_s2", "max_suspension_travel_m",
                       "min_contact_force_N"):
            assert float(cli[header.index(column)]) == py[column], (py["law"], column)
        assert cli[header.index("active_constraints")] == ";".join(py["active_constraints"])


def test_the_comparison_is_like_for_like(fair):
    by = {(r["law"], r["system"]): r for r in fair}
    passive, semi, active = by[("passive", "passive")], by[("clairvoyant-semi-active", "semi-active")], \
        by[("clairvoyant", "active")]
    limit = qvm_rs.simulate("passive", dt_out=1e-3).suspension_travel
    limit = float(np.max(np.abs(limit)))
    box = (0.1 * qvm_rs.Vehicle().csh1, 5 * qvm_rs.Vehicle().csh1)
    bounds = {l["name"]: {p["name"]: (p["lower"], p["upper"], p["log_reference"]) for p in l["parameters"]}
              for l in qvm_rs.laws()}
    for r in fair:
        assert r["plant"] == "linear"
        # The shares are those of the row's plant.
        assert r["gap_closed"] == pytest.approx((passive["f"] - r["f"]) / (passive["f"] - active["f"]), rel=1e-12)
        if r["law"] in ("passive", "clairvoyant", "clairvoyant-semi-active"):
            continue
        # One rattle space and contact: a row is feasible, or says it is not.
        feasible = r["max_suspension_travel_m"] <= limit * (1 + 1e-12) and r["min_contact_force_N"] >= 0
        assert feasible == ("violates" not in r["note"]), r["law"]
        if "travel" in r["active_constraints"]:
            assert r["max_suspension_travel_m"] >= 0.99 * limit
        # The edges flagged are the box's own.
        own = dict(bounds[r["law"]], c_min=(*box, None), c_max=(*box, None))
        for name, value in r["parameters"].items():
            lo, hi, ref = own[name]
            assert lo <= value <= hi, (r["law"], name)
            # Within 1e-4 of the box's width (the core's EDGE_SHARE), on log10(1 + x / ref)
            # for a parameter searched on its decades.
            u = (lambda x: x) if ref is None else (lambda x, ref=ref: math.log10(1 + x / ref))
            edge = r["at_edge"].get(name)
            assert (edge == "lower") == (u(value) <= u(lo) + 1e-4 * (u(hi) - u(lo))), (r["law"], name)
            assert (edge == "upper") == (u(value) >= u(hi) - 1e-4 * (u(hi) - u(lo))), (r["law"], name)
        # One hardware: every semi-active law but the paper's own runs on the variable damper,
        # its range tuned within the box, and only dissipates.
        if r["system"] == "semi-active":
            if r["law"] == "skyhook":
                assert "own device" in r["note"] and r["semi_active_gap_closed"] is None
                assert r["injected_J"] <= 1e-6 * r["dissipated_J"]
                continue
            assert r["device"] == "variable damper"
            assert r["parameters"]["c_min"] <= r["parameters"]["c_max"]
            assert r["injected_J"] <= 1e-12 * r["dissipated_J"]
            # The semi-active optimum started from the row's own c(t): no worse than it, up
            # to the 5 ms interval's discretisation.
            if feasible:
                assert semi["f"] <= r["f"] * (1 + 5e-3), r["law"]
                assert r["semi_active_gap_closed"] == pytest.approx(
                    (passive["f"] - r["f"]) / (passive["f"] - semi["f"]), rel=1e-12)
        # No law beats the active bound on its plant.
        if feasible:
            assert r["f"] >= active["f"], r["law"]
    assert active["f"] < semi["f"] < passive["f"]
    assert semi["parameters"] == pytest.approx({"c_min": box[0], "c_max": box[1]})


def test_multi_system_commands_run_a_law_where_it_runs():
    # compare: the law on both controlled columns it runs on, the same numbers as the CLI.
    header, rows = _cli_rows("compare", "--law", "hybrid", "--blend", "0.5")
    ours = qvm_rs.compare(law="hybrid", blend=0.5)
    for cli, row in zip(rows, ours):
        for column, cell in zip(header[2:], cli[2:]):
            if cell:
                assert float(cell) == float(row[column]), (row["signal"], column)
    assert ours != qvm_rs.compare()
    # comfort: a law column names what each system ran; ADD runs on the semi-active system only.
    header, rows = _cli_rows("comfort", "--law", "add", "--length", "100")
    assert header[:2] == ["system", "law"]
    assert [r[1] for r in rows] == ["", "", "skyhook", "add"]
    road = qvm_rs.Iso8608Road(length=100.0)
    m = qvm_rs.comfort(qvm_rs.simulate("semi-active", law="add", road=road))
    assert float(rows[3][header.index("a_w_m_s2")]) == m["a_w"]


def test_settings_that_do_not_apply_to_gain_grids_and_comparisons_are_refused_or_applied():
    # The gain grid varies the skyhook's gains: another law is refused, not silently fed bs, bu.
    with pytest.raises(ValueError, match="law"):
        qvm_rs.objective_grid("active", [0.0, 1.0], [0.0, 1.0], law="hybrid")
    # A fixed range reaches every variable-damper law of compare_laws and only them; a box
    # bounds a tuned range, and the two together are refused.
    steps = []
    rows = qvm_rs.compare_laws(plants=["linear"], dt=1e-2, c_max=3000.0, progress=lambda *a: steps.append(a))
    fixed = {(r["law"], r["system"]): r for r in rows}
    # The progress callback sees every law row done, in order of completion, then the bound.
    n = steps[0][1]
    assert len(rows) == n + 3  # passive, the law rows, and the two optima
    assert [s[0] for s in steps] == list(range(1, n + 1)) + [n]
    assert all(s[1] == n for s in steps) and steps[-1][2].startswith("clairvoyant-semi-active")
    with pytest.raises(TypeError, match="progress"):
        qvm_rs.compare_laws(progress="yes")
    assert fixed[("add", "semi-active")]["parameters"] == {"c_min": 1741.0, "c_max": 3000.0}
    assert "c_min" not in fixed[("skyhook", "semi-active")]["parameters"]
    with pytest.raises(ValueError, match="c_min"):
        qvm_rs.compare_laws(c_min=5000.0, c_max=3000.0)
    with pytest.raises(ValueError, match="c_box_min"):
        qvm_rs.compare_laws(c_max=3000.0, c_box_min=500.0)
    with pytest.raises(ValueError, match="plant"):
        qvm_rs.compare_laws(plants=["rigid"])
    with pytest.raises(TypeError, match="plants"):
        qvm_rs.compare_laws(plants="linear")


def test_the_damper_range_follows_the_vehicle():
    soft = qvm_rs.Vehicle(csh1=1000.0)
    assert soft.damper_range == (500.0, 2000.0)
    assert qvm_rs.Vehicle().damper_range == (1741.0, 6964.0)
    for kw, (lo, hi) in [({}, (500.0, 2000.0)), ({"c_max": 3000.0}, (500.0, 3000.0))]:
        r = qvm_rs.simulate("semi-active", law="skyhook-on-off", vehicle=soft, dt_out=5e-4, **kw)
        v = r.body_velocity - r.wheel_velocity
        moving = np.abs(v) > 1e-6
        c = -r.device_force[moving] / v[moving]
        np.testing.assert_allclose([c.min(), c.max()], [lo, hi], rtol=1e-9)
    with pytest.raises(ValueError, match="c_min.*2000"):
        qvm_rs.simulate("semi-active", law="add", vehicle=soft, c_min=2500.0)
