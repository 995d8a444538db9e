"""The Python API: shapes, validation, failures, optimisation, batch runs and the CLI."""

import csv
import io
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import qvm_rs

ROOT = Path(__file__).resolve().parents[1]


def test_result_arrays_shapes_dtypes_contiguity():
    r = qvm_rs.simulate("semi-active", dt_out=0.01)
    assert r.success and r.status == 0
    n = 401
    for name in qvm_rs.SIGNALS:
        a = getattr(r, name)
        assert isinstance(a, np.ndarray)
        assert a.shape == (n,) and a.dtype == np.float64 and a.flags.c_contiguous, name
        assert np.all(np.isfinite(a)), name
    assert r.y.shape == (4, n) and r.y.flags.c_contiguous
    np.testing.assert_array_equal(r.y[0], r.body_displacement)
    np.testing.assert_array_equal(r.y[3], r.wheel_velocity)
    np.testing.assert_allclose(r.t, np.linspace(0, 4, n), atol=1e-12)
    np.testing.assert_allclose(r.suspension_travel, r.body_displacement - r.wheel_displacement)
    np.testing.assert_allclose(r.contact_force, qvm_rs.Vehicle().static_tire_load - r.tire_force)
    assert r.nfev > 0 and r.naccept > 0 and r.switches > 0 and r.slides >= 1
    assert 0 < r.sliding_time < 0.2
    # No power injected by the semi-active device.
    assert np.all(r.device_force * (r.body_velocity - r.wheel_velocity) <= 1e-9)


def test_states_come_with_the_run_and_the_rest_is_derived_read_only():
    r = qvm_rs.simulate("active", dt_out=0.01, lag=0.005, sample_rate=250.0)
    # The state signals are the rows of y, not copies.
    for row, name in enumerate(("body_displacement", "wheel_displacement", "body_velocity", "wheel_velocity")):
        assert np.shares_memory(getattr(r, name), r.y) and np.array_equal(getattr(r, name), r.y[row])
    # Derived once, then the same arrays.
    assert r.body_acceleration is r.body_acceleration
    assert r.actuator["peak_force"] == float(np.abs(r.device_force).max())
    for name in qvm_rs.SIGNALS:
        a = getattr(r, name)
        assert not a.flags.writeable, name
        with pytest.raises(ValueError):
            a[0] = 1.0


def test_vehicle_and_roads():
    v = qvm_rs.Vehicle(ms=300.0, kt3=0.0)
    assert v.ms == 300.0 and v.kt3 == 0.0 and v.mu == 39.0
    assert qvm_rs.Vehicle().to_dict()["kt1"] == 60063.0
    assert qvm_rs.Vehicle.field_names()[0] == "ms"
    assert qvm_rs.Vehicle() == qvm_rs.Vehicle()
    heavy = qvm_rs.simulate("passive", vehicle=v)
    base = qvm_rs.simulate("passive")
    assert not np.allclose(heavy.body_displacement, base.body_displacement)
    bump = qvm_rs.CosineBump(0.05, 0.5, length=1.39, speed=20 / 3.6)
    assert bump.breakpoints(0, 4) == pytest.approx([0.5, 0.5 + 1.39 / (20 / 3.6)])
    assert qvm_rs.DoubleBump().height([0.625, 2.25, 1.0]) == pytest.approx([0.05, 0.1, 0.0])
    seq = qvm_rs.Bumps([(0.05, 0.5, 0.25), (0.1, 2.0, 0.5)])
    np.testing.assert_array_equal(seq.height(np.linspace(0, 4, 101)), qvm_rs.DoubleBump().height(np.linspace(0, 4, 101)))
    assert qvm_rs.Sine().height([np.pi / 4]) == pytest.approx([0.1])
    flat = qvm_rs.simulate("passive", road=qvm_rs.Flat())
    assert np.all(flat.body_displacement == 0)


@pytest.mark.parametrize(
    "call, field",
    [
        (lambda: qvm_rs.Vehicle(ms=-1.0), "ms"),
        (lambda: qvm_rs.Vehicle(kt=0.0), "kt"),
        (lambda: qvm_rs.Vehicle(mass=1.0), "mass"),
        (lambda: qvm_rs.simulate("hydro"), "system"),
        (lambda: qvm_rs.simulate("active", bs=-5.0), "bs"),
        (lambda: qvm_rs.simulate("active", stiffness=1.0), "stiffness"),
        (lambda: qvm_rs.simulate("active", bu=float("nan")), "bu"),
        (lambda: qvm_rs.simulate(rtol=0.0), "rtol"),
        (lambda: qvm_rs.simulate(rtol=-1.0), "rtol"),
        (lambda: qvm_rs.simulate(t_end=0.0), "t_end"),
        (lambda: qvm_rs.simulate(dt_out=-1.0), "dt_out"),
        (lambda: qvm_rs.simulate(max_step=0.0), "max_step"),
        (lambda: qvm_rs.simulate(y0=[0.0, 0.0, 0.0]), "y0"),
        (lambda: qvm_rs.simulate(y0=np.zeros((2, 2))), "y0"),
        (lambda: qvm_rs.simulate(controller="fuzzy"), "controller"),
        (lambda: qvm_rs.CosineBump(0.05, 0.5, -0.25), "duration"),
        (lambda: qvm_rs.CosineBump(0.05, 0.5), "duration"),
        (lambda: qvm_rs.Sine(omega=0.0), "omega"),
        (lambda: qvm_rs.DoubleBump().height([0.5, float("nan")]), r"t\[1\]"),
        (lambda: qvm_rs.Bumps([(0.05, 0.5, 1.0), (0.1, 1.0, 0.5)]), "bumps"),
        (lambda: qvm_rs.optimize("active", start=(6000.0, 100.0)), "start"),
        (lambda: qvm_rs.optimize("passive"), "system"),
        (lambda: qvm_rs.optimize("active", bounds=((0, 1), (2, 1))), "bounds"),
        (lambda: qvm_rs.optimize("active", shrink=1.5), "shrink"),
        (lambda: qvm_rs.objective_grid("active", [[1.0]], [1.0]), "bs_values"),
        (lambda: qvm_rs.objective_grid("active", [1.0], [1.0], threads=0), "threads"),
    ],
)
def test_bad_input_raises_value_error_naming_the_argument(call, field):
    with pytest.raises(ValueError, match=field):
        call()


@pytest.mark.parametrize("call, field", [
    (lambda: qvm_rs.Vehicle(ms="heavy"), "ms"),
    (lambda: qvm_rs.Vehicle(ms=True), "ms.*bool"),
    (lambda: qvm_rs.HalfCar(mass=True), "mass"),
    (lambda: qvm_rs.HalfCar(a="long"), "a"),
    (lambda: qvm_rs.HalfCar(front={"ms": False}), "front.ms.*bool"),
])
def test_a_value_of_the_wrong_type_is_a_type_error_naming_it(call, field):
    # A bool is refused, not taken as 0 or 1.
    with pytest.raises(TypeError, match=field):
        call()


def test_numerical_failure_returns_partial_result():
    # The paper's printed sign of Eq. (18) is unstable: the run diverges.
    r = qvm_rs.simulate("active-printed-sign")
    assert not r.success and r.status != 0
    assert "diverged" in r.message
    assert 0.5 < r.t_final < 4.0
    assert r.t.size > 0 and r.t[-1] <= r.t_final
    assert all(np.all(np.isfinite(getattr(r, s))) for s in qvm_rs.SIGNALS)
    capped = qvm_rs.simulate("passive", max_steps=40)
    assert not capped.success and "too many steps" in capped.message
    with pytest.raises(RuntimeError, match="diverged"):
        qvm_rs.objective("active-printed-sign", 841, 2512)


def test_objective_optimize_and_table2():
    f_best = qvm_rs.objective("active", 841.0, 2512.0)
    assert 0.3 < f_best < 0.6
    assert qvm_rs.objective("active", 841.0, 2512.0, alpha=0.0) < f_best
    results = qvm_rs.paper_table2("active")
    assert [r.start for r in results] == [tuple(s) for s in qvm_rs.TABLE2_STARTS]
    for r in results:
        assert r.success
        assert 0 <= r.x[0] <= 5000 and 0 <= r.x[1] <= 2800
        assert r.fun == pytest.approx(qvm_rs.objective("active", *r.x), rel=1e-12)
        assert r.history.shape == (r.nit + 1, 3)
        assert np.all(np.diff(r.history[:, 2]) <= 0)
        np.testing.assert_array_equal(r.history[0, :2], r.start)
        # No better grid neighbour one small step away.
        for dx, dy in [(10, 0), (-10, 0), (0, -10)]:
            p = np.clip(r.x + [dx, dy], [0, 0], [5000, 2800])
            assert qvm_rs.objective("active", *p) >= r.fun - 1e-9
    capped = qvm_rs.optimize("active", max_evaluations=5)
    assert not capped.success and capped.stop_reason == "max_evaluations" and capped.nfev <= 5


def test_grid_and_many_equal_single_runs():
    bs, bu = [0.0, 900.0, 4000.0], [100.0, 2800.0]
    g1 = qvm_rs.objective_grid("semi-active", bs, bu, threads=1)
    g2 = qvm_rs.objective_grid("semi-active", bs, bu, threads=2)
    assert g1.shape == (3, 2)
    np.testing.assert_array_equal(g1, g2)
    for i, b_s in enumerate(bs):
        for j, b_u in enumerate(bu):
            assert g1[i, j] == qvm_rs.objective("semi-active", b_s, b_u)
    params = [{"system": "active", "bs": 500.0}, {"system": "passive-linear"}, {"system": "semi-active"}]
    many = qvm_rs.simulate_many(params, threads=2)
    for p, m in zip(params, many):
        single = qvm_rs.simulate(**p)
        np.testing.assert_array_equal(m.body_acceleration, single.body_acceleration)
        assert m.nfev == single.nfev and m.system == p["system"]


def test_compare_rows():
    rows = qvm_rs.compare()
    peaks = [r for r in rows if r["signal"] == "body_acceleration"]
    assert [r["bump"] for r in peaks] == [1, 2]
    for r in rows:
        if "active_reduction_pct" in r:
            assert list(r) == list(qvm_rs._core.COMPARISON_COLUMNS)
            assert r["active_reduction_pct"] == pytest.approx(100 * (1 - r["active_peak"] / r["passive_peak"]))
    semi = qvm_rs.simulate("semi-active", dt_out=1e-4)
    window = (semi.t >= 2.0)
    assert peaks[1]["semi_active_peak"] == pytest.approx(np.max(np.abs(semi.body_acceleration[window])))
    assert {r["signal"] for r in rows} >= {"comfort_ok", "safety_ok", "tire_force_rms"}


def test_to_pandas():
    pd = pytest.importorskip("pandas")
    df = qvm_rs.simulate(dt_out=0.1).to_pandas()
    assert isinstance(df, pd.DataFrame) and list(df.columns) == list(qvm_rs._core.COLUMNS) and len(df) == 41


def _cli():
    explicit = os.environ.get("QVM_CLI")
    if explicit:
        return explicit
    for profile in ("release", "debug"):
        p = ROOT / "target" / profile / "qvm-cli"
        if p.exists():
            return str(p)
    found = shutil.which("qvm-cli")
    if found:
        return found
    pytest.skip("qvm-cli is not built (cargo build -p qvm-cli, or set QVM_CLI)")


def test_cli_and_python_give_the_same_numbers():
    out = subprocess.run(
        [_cli(), "simulate", "--system", "semi-active", "--bs", "2500", "--bu", "1400", "--dt-out", "0.002"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    rows = list(csv.reader(io.StringIO(out)))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    assert header == list(qvm_rs._core.COLUMNS)
    r = qvm_rs.simulate("semi-active", bs=2500, bu=1400, dt_out=0.002)
    for k, name in enumerate(qvm_rs.SIGNALS):
        # Shortest round-trip text: the numbers are identical.
        np.testing.assert_array_equal(data[:, k], getattr(r, name), err_msg=name)


def _cli_rows(*args):
    out = subprocess.run([_cli(), *args], check=True, capture_output=True, text=True).stdout
    rows = list(csv.reader(io.StringIO(out)))
    return rows[0], rows[1:]


def test_cli_and_python_comfort_are_identical():
    # 100 m at 15 m/s ends off the 1 ms grid: both leave that last sample out, in the core.
    header, rows = _cli_rows("comfort", "--road", "iso8608", "--length", "100", "--seed", "3")
    road = qvm_rs.Iso8608Road("C", 15.0, 100.0, seed=3)
    keys = {"a_w_m_s2": "a_w", "vdv_m_s1_75": "vdv", "mtvv_m_s2": "mtvv", "crest_factor": "crest_factor",
            "rms_dynamic_tire_load_N": "rms_dynamic_tire_load", "dynamic_load_ratio": "dynamic_load_ratio",
            "max_suspension_travel_m": "max_suspension_travel"}
    assert [r[0] for r in rows] == ["passive-linear", "passive", "active", "semi-active"]
    for row in rows:
        m = qvm_rs.comfort(qvm_rs.simulate(row[0], road=road))
        for column, key in keys.items():
            # Shortest round-trip text: the numbers are identical.
            assert float(row[header.index(column)]) == m[key], (row[0], key)
        assert row[header.index("comfort_band")] == m["comfort_band"]


def test_cli_and_python_compare_share_one_schema():
    header, rows = _cli_rows("compare", "--bs", "2500", "--bu", "1400")
    assert header == list(qvm_rs._core.COMPARISON_COLUMNS)
    ours = qvm_rs.compare(bs=2500, bu=1400)
    assert len(ours) == len(rows)
    for cli_row, row in zip(rows, ours):
        assert cli_row[0] == row["signal"] and int(cli_row[1]) == row["bump"]
        for column, cell in zip(header[2:], cli_row[2:]):
            if cell == "":
                assert column not in row
            else:
                assert float(cell) == float(row[column]), (row["signal"], column)


def test_cli_and_python_optimize_are_identical():
    header, rows = _cli_rows("optimize", "--system", "semi-active", "--start", "2500,1400")
    r = qvm_rs.optimize("semi-active", start=(2500, 1400))
    row = rows[0]
    assert [float(row[header.index(k)]) for k in ("bs", "bu", "f")] == [r.x[0], r.x[1], r.fun]
    assert int(row[header.index("evaluations")]) == r.nfev
    assert int(row[header.index("iterations")]) == r.nit
    with pytest.raises(ValueError, match="active or semi-active"):
        qvm_rs.optimize("active-printed-sign")


def test_figures_command_writes_files(tmp_path):
    pytest.importorskip("matplotlib")
    env = dict(os.environ, MPLBACKEND="Agg")
    out = subprocess.run(
        [sys.executable, "-m", "qvm_rs.figures", str(tmp_path), "--grid", "8", "6", "--laws", "skyhook,lqr"],
        check=True,
        capture_output=True,
        text=True,
        env=env,
    )
    names = [Path(p).name for p in out.stdout.split()]
    for expected in [
        "fig11_road.png",
        "fig12_body_acceleration.png",
        "fig13_body_velocity.png",
        "fig14_body_displacement.png",
        "fig15_vertical_tire_force.png",
        "comparison.png",
        "landscape.png",
        "random_road.png",
        "bode.png",
        "comfort.csv",
        "table2.csv",
        "compare.csv",
        "landscape.csv",
        "controllers.png",
        "controllers.csv",
        "clairvoyant.png",
        "pareto.png",
        "full_car.png",
        "anti_roll_bars.png",
        "anti_roll_bars.csv",
    ]:
        assert expected in names
        p = tmp_path / expected
        assert p.stat().st_size > 100
        if expected.endswith(".png"):
            assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    table = list(csv.DictReader((tmp_path / "table2.csv").open()))
    assert len(table) == 3 and table[1]["paper_bs"] == "841.0"
    laws = list(csv.DictReader((tmp_path / "controllers.csv").open()))
    assert laws[0]["law"] == "passive" and laws[-1]["law"] == "clairvoyant" and float(laws[-1]["gap_closed"]) == 1.0
    land = list(csv.DictReader((tmp_path / "landscape.csv").open()))
    assert len(land) == 48 and all(np.isfinite(float(x["f"])) for x in land)
    bad = subprocess.run([sys.executable, "-m", "qvm_rs.figures", str(tmp_path), "--grid", "1", "1"], check=False,
                         capture_output=True, text=True, env=env)
    assert bad.returncode == 2 and "grid" in bad.stderr


def test_plot_helpers_return_what_they_drew():
    plt = pytest.importorskip("matplotlib.pyplot")
    from qvm_rs import plotting

    runs = {"passive": qvm_rs.simulate("passive", dt_out=0.01), "active": qvm_rs.simulate("active", dt_out=0.01)}
    _, ax = plt.subplots()
    assert plotting.time_responses(runs, "body_acceleration", ax=ax, limits=(-4, 4)) is ax
    lines = ax.get_lines()
    assert len(lines) == 4
    np.testing.assert_array_equal(lines[0].get_ydata(), runs["passive"].body_acceleration)
    # Without ax, a new figure's axes.
    fresh = plotting.time_responses(runs, "body_acceleration")
    assert fresh is not ax and len(fresh.get_lines()) == 2
    with pytest.raises(ValueError, match="signal"):
        plotting.time_responses(runs, "speed", ax=ax)
    # Labelled limits are named in the legend once per label; unlabelled ones are not.
    _, ax = plt.subplots()
    plotting.time_responses(runs, "body_acceleration", ax=ax, limits=((-4, "comfort"), (4, "comfort"), 1.0))
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["passive", "active", "comfort"]
    bs, bu = np.linspace(0, 5000, 4), np.linspace(0, 2800, 3)
    _fig, ax = plt.subplots()
    assert plotting.landscape(bs, bu, qvm_rs.objective_grid("active", bs, bu), ax=ax, optima=[(841, 2800), (10, 10)]) is ax
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["optimum"]
    with pytest.raises(ValueError, match="shape"):
        plotting.landscape(bs, bu, np.zeros((3, 4)), ax=ax)
    plt.close("all")


def test_frequency_response_matches_the_linearisation():
    f = np.array([0.3, 1.0, 4.0, 12.0])
    r = qvm_rs.frequency_response("active", f, bs=1000.0, bu=2000.0)
    A, b = qvm_rs.linearisation("active", bs=1000.0, bu=2000.0)
    for k, fk in enumerate(f):
        x = np.linalg.solve(2j * np.pi * fk * np.eye(4) - A, b)
        assert r["body_displacement"][k] == pytest.approx(x[0], rel=1e-10)
        assert r["suspension_travel"][k] == pytest.approx(x[0] - x[1], rel=1e-10)
    assert r["body_displacement"].dtype == np.complex128
    (f1, z1), (f2, z2) = r["modes"]
    assert f1 < f2 and z1 > 0 and z2 > 0
    eig = np.linalg.eigvals(A)
    assert min(np.abs(eig) / (2 * np.pi)) == pytest.approx(f1, rel=1e-9)
    with pytest.raises(ValueError, match="linearisation needs a passive system .* this is semi-active"):
        qvm_rs.frequency_response("semi-active")
    # The passive system's response is its elements' tangent: the linear parts ks1, csh1, kt1.
    p = qvm_rs.Vehicle()
    tangent = qvm_rs.Vehicle(ks=p.ks1, csh=p.csh1, kt=p.kt1)
    r = qvm_rs.frequency_response("passive", f)
    lin = qvm_rs.frequency_response("passive-linear", f, vehicle=tangent)
    np.testing.assert_allclose(r["tire_force"], lin["tire_force"], rtol=1e-12)


def test_unilateral_tire_lifts_off_where_the_bilateral_one_pulls():
    bil = qvm_rs.simulate("passive-linear")
    uni = qvm_rs.simulate("passive-linear", tire_contact="unilateral")
    assert uni.success
    assert bil.contact_loss["episodes"] == 2 and np.any(bil.contact_force < 0)
    assert uni.airborne["episodes"] >= 1 and uni.contact_loss["episodes"] == 0
    assert uni.airborne["first_time"] == pytest.approx(bil.contact_loss["first_time"], abs=1e-6)
    assert np.all(uni.contact_force >= 0)
    flying = uni.contact_force == 0
    assert flying.sum() > 10
    with pytest.raises(ValueError, match="tire_contact"):
        qvm_rs.simulate(tire_contact="sticky")


def test_real_actuator_options():
    ideal = qvm_rs.simulate("active", dt_out=1e-4)
    sat = qvm_rs.simulate("active", force_limit=300.0, dt_out=1e-4)
    assert np.max(np.abs(sat.device_force)) <= 300.0 + 1e-9
    assert sat.actuator["peak_force"] == pytest.approx(300.0)
    errs = []
    for fs in (200.0, 2000.0, 20000.0):
        r = qvm_rs.simulate("active", sample_rate=fs, dt_out=1e-4)
        errs.append(np.max(np.abs(r.body_displacement - ideal.body_displacement)))
    assert errs[0] > errs[1] > errs[2]
    semi = qvm_rs.simulate("semi-active", low_damping=(1500.0, 0.0), dt_out=1e-4)
    a = semi.actuator
    assert a["injected"] < 1e-9 * a["dissipated"] and a["energy"] < 0
    p = semi.device_force * (semi.body_velocity - semi.wheel_velocity)
    assert a["energy"] == pytest.approx(np.trapezoid(p, semi.t) if hasattr(np, "trapezoid") else np.trapz(p, semi.t), rel=1e-9)
    with pytest.raises(ValueError, match="force_limit"):
        qvm_rs.simulate(force_limit=0.0)
    lagged = [qvm_rs.simulate("active", lag=tau, dt_out=1e-4) for tau in (1e-2, 1e-3)]
    e = [np.max(np.abs(r.body_displacement - ideal.body_displacement)) for r in lagged]
    assert e[1] < e[0] / 4
    with pytest.raises(ValueError, match="lag"):
        qvm_rs.simulate("active", lag=-1.0)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: qvm_rs.simulate("passive", lag=0.01), "lag: applies to the active and semi-active"),
        (lambda: qvm_rs.simulate("passive-linear", force_limit=100.0), "force_limit"),
        (lambda: qvm_rs.simulate("passive", sample_rate=100.0), "sample_rate"),
        (lambda: qvm_rs.simulate("active", low_damping=(1.0, 1.0)), "low_damping: applies to the semi-active"),
        (lambda: qvm_rs.simulate("passive", bs=100.0), "bs: applies to the active and semi-active"),
        (lambda: qvm_rs.simulate("passive-linear", bu=100.0), "bu"),
        (lambda: qvm_rs.objective("passive", 841.0, 2512.0), "bs"),
        (lambda: qvm_rs.linearisation("passive-linear", bs=100.0), "bs"),
        (lambda: qvm_rs.frequency_response("passive-linear", [1.0], bu=100.0), "bu"),
        (lambda: qvm_rs.objective_grid("active", np.zeros(100_000), np.zeros(100_000)), "grid"),
    ],
)
def test_keywords_that_do_not_apply_are_refused(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_keywords_that_apply_change_the_run():
    assert qvm_rs.objective("passive") == qvm_rs.simulate("passive").objective
    plain = qvm_rs.simulate("active", dt_out=0.01)
    for kw in ({"lag": 0.01}, {"force_limit": 300.0}, {"bs": 100.0}):
        assert not np.array_equal(qvm_rs.simulate("active", dt_out=0.01, **kw).y, plain.y), kw


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: qvm_rs.simulate("active", bs="841"), "bs"),
        (lambda: qvm_rs.simulate("active", bs="soft"), "bs"),
        (lambda: qvm_rs.simulate("active", lag=True), "lag"),
        (lambda: qvm_rs.simulate(road="bumpy"), "road"),
        (lambda: qvm_rs.simulate(breakpoints=1), "breakpoints"),
        (lambda: qvm_rs.simulate(max_steps=2.5), "max_steps"),
        (lambda: qvm_rs.weight("abc", 1000.0), "signal"),
        (lambda: qvm_rs.simulate(dt_out=[0.001]), "dt_out"),
        (lambda: qvm_rs.simulate(t_end="4"), "t_end"),
        (lambda: qvm_rs.objective("active", "841", 2512.0), "bs"),
    ],
)
def test_a_wrong_type_is_a_type_error_naming_the_argument(call, name):
    with pytest.raises(TypeError, match=name):
        call()


def test_non_finite_signals_and_frequencies_are_refused():
    with pytest.raises(ValueError, match=r"signal\[0\]"):
        qvm_rs.weight([float("nan")] * 10, 1000.0, "Wk")
    with pytest.raises(ValueError, match=r"f\[1\]"):
        qvm_rs.weighting_gain("Wk", [1.0, float("inf")])


def test_reprs_are_short_and_name_the_parameters():
    assert repr(qvm_rs.Iso8608Road("C", speed=15.0, length=500.0, seed=1)) == (
        "Iso8608Road(class='C', speed=15.0, length=500.0, seed=1)"
    )
    assert repr(qvm_rs.Iso8608Road(gd_n0=3e-5, length=100.0)).startswith("Iso8608Road(gd_n0=3e-05")
    assert repr(qvm_rs.DoubleBump()) == "DoubleBump([(0.05, 0.5, 0.25), (0.1, 2.0, 0.5)])"
    assert repr(qvm_rs.Flat()) == "Flat()"
    assert repr(qvm_rs.Sine()) == "Sine(amplitude=0.1, omega=2.0, phase=0.0)"
    profile = repr(qvm_rs.ProfileRoad([0.0, 10.0, 20.0], [0.0, 0.01, 0.0], 10.0))
    assert profile == "ProfileRoad(points=3, length=20.0, speed=10.0, duration=2.0)"
    r = qvm_rs.optimize("active", start=(2500, 1400), max_iterations=2)
    assert "history" not in repr(r) and len(repr(r)) < 400


def test_the_seed_is_a_non_negative_integer():
    with pytest.raises(ValueError, match="seed"):
        qvm_rs.Iso8608Road("C", seed=-1)
    with pytest.raises(TypeError, match="seed"):
        qvm_rs.Iso8608Road("C", seed=1.5)


def test_unwrapped_phase_starts_within_half_a_turn():
    from qvm_rs import plotting

    f = np.geomspace(0.1, 50.0, 200)
    for system in ("passive-linear", "active"):
        ph = plotting.unwrapped_phase(qvm_rs.frequency_response(system, f)["body_displacement"])
        assert -180.0 < ph[0] <= 180.0
        # The body follows the road at low frequencies: the phase starts near 0.
        assert abs(ph[0]) < 10.0
    # Body acceleration starts near +-180 degrees; near another phase it takes that branch.
    h = qvm_rs.frequency_response("active", f)["body_acceleration"]
    assert abs(plotting.unwrapped_phase(h, near=179.0)[0] - 180.0) < 20.0
    assert abs(plotting.unwrapped_phase(h, near=-179.0)[0] + 180.0) < 20.0


def test_a_tire_past_its_laws_range_is_named():
    # Table 1's tire law stiffens for -0.5026 <= delta <= 1.7415 m; class H compresses it beyond.
    r = qvm_rs.simulate("passive", road=qvm_rs.Iso8608Road(road_class="H"))
    assert not r.success
    assert "outside the -0.5026 to 1.7415 m" in r.message and r.range_exit in r.message
    assert qvm_rs.simulate("passive").range_exit is None


def test_the_stub_matches_the_native_module():
    # mypy's stubtest: every export is declared, with the runtime's parameters and defaults.
    r = subprocess.run([sys.executable, "-m", "mypy.stubtest", "qvm_rs._core"], check=False,
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stdout[-4000:]
