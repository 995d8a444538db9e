"""Measured elements: the dyno table's curve is scipy's PCHIP inside its rows and the line of
its end slope beyond them; a table comes as arrays, a mapping, a DataFrame or a CSV file, in
Python and the CLI alike, and is refused where it is not a damper's or does not apply; the dyno
test gives each element's own law."""

import csv
import subprocess

import numpy as np
import pandas as pd
import pytest
import qvm_rs
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.interpolate import PchipInterpolator
from test_api import _cli

# A damper with a knee in bump and a blow-off in rebound, as a dyno measures one.
VELOCITY = [-1.0, -0.5, -0.2, -0.05, 0.0, 0.05, 0.13, 0.3, 0.6, 1.0]
FORCE = [-1900.0, -1300.0, -800.0, -260.0, 0.0, 420.0, 1100.0, 1800.0, 2300.0, 2600.0]


def reference(x, f, v):
    """scipy's PCHIP inside the rows, the line of its end slope beyond them."""
    p = PchipInterpolator(x, f, extrapolate=False)
    dp = p.derivative()
    out = p(v)
    lo, hi = v < x[0], v > x[-1]
    out[lo] = f[0] + dp(x[0]) * (v[lo] - x[0])
    out[hi] = f[-1] + dp(x[-1]) * (v[hi] - x[-1])
    return out


def test_the_table_is_scipys_pchip_inside_and_its_end_lines_beyond():
    # 0.3 m at 1 Hz reaches 1.88 m/s, far beyond the table's 1 m/s.
    r = qvm_rs.dyno(damper_table=(VELOCITY, FORCE), amplitude=0.3, frequency=1.0, points=2000)
    assert r.velocity.max() > 1.8 and r.velocity.min() < -1.8
    want = reference(np.array(VELOCITY), np.array(FORCE), r.velocity)
    np.testing.assert_allclose(r.force, want, rtol=0, atol=1e-12 * np.abs(want).max())
    # Bump and rebound differ: the table's two sides.
    inside = np.abs(r.velocity) <= 1.0
    assert r.force[inside].max() == pytest.approx(2600, rel=5e-3)
    assert r.force[inside].min() == pytest.approx(-1900, rel=5e-3)


@st.composite
def tables(draw):
    steps = st.lists(st.tuples(st.floats(1e-3, 1.0), st.floats(0.0, 5e3)), min_size=1, max_size=7)
    bump, rebound = draw(steps), draw(steps)
    x, f = [0.0], [0.0]
    for dx, df in bump:
        x.insert(0, x[0] - dx)
        f.insert(0, f[0] - df)
    for dx, df in rebound:
        x.append(x[-1] + dx)
        f.append(f[-1] + df)
    return np.array(x), np.array(f)


@settings(max_examples=60, deadline=None)
@given(tables(), st.floats(0.01, 0.5))
def test_any_monotone_table_is_scipys_pchip_and_dissipative(table, amplitude):
    x, f = table
    r = qvm_rs.dyno(damper_table=(x, f), amplitude=amplitude, points=400)
    with np.errstate(divide="ignore", over="ignore"):  # scipy's slopes of a steep, short row
        want = reference(x, f, r.velocity)
    np.testing.assert_allclose(r.force, want, rtol=0, atol=1e-12 * max(np.abs(want).max(), 1.0))
    assert np.all(r.force * r.velocity >= 0)


def test_a_table_is_the_same_as_arrays_a_mapping_a_dataframe_or_a_file(tmp_path):
    path = tmp_path / "damper.csv"
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["force_N", "velocity_m_s"])
        w.writerows(zip(FORCE, VELOCITY))
    forms = [(VELOCITY, FORCE), {"velocity_m_s": VELOCITY, "force_N": FORCE},
             pd.DataFrame({"velocity_m_s": VELOCITY, "force_N": FORCE}), str(path), path]
    fs = {qvm_rs.objective("passive", damper_table=t) for t in forms}
    assert len(fs) == 1
    # The CLI reads the same file to the same objective.
    out = subprocess.run([_cli(), "objective", "--system", "passive", "--damper-table", str(path)],
                         check=True, capture_output=True, text=True).stdout.splitlines()
    assert float(out[1].split(",")[-1]) == fs.pop()


def test_the_cli_dyno_is_the_python_dyno(tmp_path):
    path = tmp_path / "damper.csv"
    path.write_text("velocity_m_s,force_N\n" + "".join(f"{v},{f}\n" for v, f in zip(VELOCITY, FORCE)))
    out = subprocess.run([_cli(), "device", "--damper-table", str(path), "--amplitude", "0.2", "--points", "50"],
                         check=True, capture_output=True, text=True).stdout.splitlines()
    assert out[0] == "time_s,displacement_m,velocity_m_s,force_N"
    rows = np.array([[float(c) for c in line.split(",")] for line in out[1:]])
    r = qvm_rs.dyno(damper_table=str(path), amplitude=0.2, points=50)
    np.testing.assert_array_equal(rows[:, 3], r.force)
    np.testing.assert_array_equal(rows[:, 2], r.velocity)


def test_the_dyno_gives_each_elements_own_law():
    v = qvm_rs.Vehicle()
    r = qvm_rs.dyno()
    np.testing.assert_allclose(r.force, v.csh1 * r.velocity + v.csh2 * r.velocity * np.abs(r.velocity), rtol=1e-14,
                               atol=1e-9)
    s = qvm_rs.dyno("spring", amplitude=0.08)
    np.testing.assert_allclose(s.force, v.ks1 * s.displacement + v.ks2 * s.displacement**3, rtol=1e-14, atol=1e-9)
    lin = qvm_rs.dyno("damper", system="passive-linear")
    np.testing.assert_allclose(lin.force, v.csh * lin.velocity, rtol=1e-14, atol=1e-9)
    vd = qvm_rs.dyno("variable-damper", levels=[2000.0, 5000.0], cycles=2)
    assert vd.levels == [2000.0, 5000.0] and vd.time.size == 2 * 401
    for c in vd.levels:
        pick = vd.level == c
        np.testing.assert_allclose(vd.force[pick], c * vd.velocity[pick], rtol=1e-15)
    # The default levels are the range's ends.
    assert qvm_rs.dyno("variable-damper").levels == [0.5 * v.csh1, 2.0 * v.csh1]
    assert "levels=[2000.0, 5000.0]" in repr(vd)


def test_the_loops_plot_one_curve_per_level():
    import matplotlib

    matplotlib.use("Agg")
    ax_d, ax_v = qvm_rs.dyno("variable-damper", levels=[2000.0, 3000.0, 6000.0]).plot()
    for ax in (ax_d, ax_v):
        assert [t.get_text() for t in ax.get_legend().get_texts()] == ["2000 N s/m", "3000 N s/m", "6000 N s/m"]
    assert ax_v.get_xlabel().startswith("velocity")
    r = qvm_rs.dyno(damper_table=(VELOCITY, FORCE))
    ax_d, ax_v = r.plot()
    # The loop and the zero line.
    assert len(ax_d.lines) == 2 and ax_d.get_legend() is None
    np.testing.assert_array_equal(ax_v.lines[0].get_ydata(), r.force)


def test_a_table_applies_where_its_element_is_and_is_refused_elsewhere():
    table = (VELOCITY, FORCE)
    with pytest.raises(ValueError, match="damper_table: applies to the passive damper .* no passive damper"):
        qvm_rs.simulate("active", damper_table=table)
    with pytest.raises(ValueError, match="low_damping replaces the passive damper"):
        qvm_rs.simulate("semi-active", damper_table=table, low_damping=(500, 0))
    with pytest.raises(ValueError, match="variable damper"):
        qvm_rs.simulate("semi-active", law="groundhook-on-off", damper_table=table)
    # The semi-active OFF state is the table's damper, the half car takes it at both axles.
    f_off = qvm_rs.objective("semi-active", damper_table=table)
    assert f_off != qvm_rs.objective("semi-active")
    half = qvm_rs.simulate("passive", model="half-car", damper_table=table)
    assert half.success and qvm_rs.simulate("passive", model="half-car").objective != half.objective
    # The vehicle's table fits the corners with a passive damper: the front, not the active rear.
    mixed = qvm_rs.simulate("passive", model="half-car", rear_system="active", damper_table=table)
    plain = qvm_rs.simulate("passive", model="half-car", rear_system="active")
    assert mixed.success and np.max(np.abs(mixed.front_suspension_travel - plain.front_suspension_travel)) > 1e-3
    with pytest.raises(ValueError, match="damper_table: .* no corner of the half car has one"):
        qvm_rs.simulate("active", model="half-car", damper_table=table)
    with pytest.raises(ValueError, match="damper_table: .* no corner of the full car has one"):
        qvm_rs.simulate("active", model="full-car", damper_table=table)
    # A half car's comparison takes it too.
    rows = qvm_rs.compare(vehicle=qvm_rs.HalfCar(), damper_table=table)
    assert rows != qvm_rs.compare(vehicle=qvm_rs.HalfCar())
    with pytest.raises(ValueError, match="invalid damper_table: the damper's table applies to the damper; the dyno "
                                         "drives the spring"):
        qvm_rs.dyno("spring", damper_table=table)
    with pytest.raises(ValueError, match="invalid c_max: the variable damper's range applies to the variable-damper"):
        qvm_rs.dyno("damper", c_max=3000.0)
    # The range sets the variable damper's default levels, in Python as in the CLI.
    assert qvm_rs.dyno("variable-damper", c_min=1000.0, c_max=5000.0).levels == [1000.0, 5000.0]
    out = subprocess.run([_cli(), "device", "--element", "variable-damper", "--c-min", "1000", "--c-max", "5000",
                          "--points", "4"], check=True, capture_output=True, text=True).stdout.splitlines()
    assert sorted({float(line.split(",")[-1]) for line in out[1:]}) == [1000.0, 5000.0]
    for args, flag in ((["--bump-stop", "0.02,1e5"], "--bump-stop"), (["--element", "spring", "--damper-table", "x.csv"],
                                                                        "--damper-table")):
        r = subprocess.run([_cli(), "device", *args], capture_output=True, text=True, check=False)
        assert r.returncode == 2 and flag in r.stderr
    with pytest.raises(ValueError, match="levels"):
        qvm_rs.dyno("damper", levels=[1000.0])
    with pytest.raises(ValueError, match="levels\\[0\\]"):
        qvm_rs.dyno("variable-damper", levels=[1e6])


def test_a_comparison_fits_the_table_to_the_systems_with_a_damper(tmp_path):
    path = tmp_path / "damper.csv"
    path.write_text("velocity_m_s,force_N\n" + "".join(f"{v},{f}\n" for v, f in zip(VELOCITY, FORCE)))
    out = subprocess.run([_cli(), "compare", "--damper-table", str(path)], check=True, capture_output=True,
                         text=True).stdout.splitlines()
    rows = qvm_rs.compare(damper_table=(VELOCITY, FORCE))
    header = out[0].split(",")
    first = dict(zip(header, out[1].split(",")))
    assert float(first["passive_peak"]) == rows[0]["passive_peak"]
    assert float(first["semi_active_peak"]) == rows[0]["semi_active_peak"]
    plain = qvm_rs.compare()
    for r, p in zip(rows, plain):
        assert r["active_peak"] == p["active_peak"]
    assert any(r["passive_peak"] != p["passive_peak"] for r, p in zip(rows, plain))
    assert any(r["semi_active_peak"] != p["semi_active_peak"] for r, p in zip(rows, plain))


def test_a_table_that_is_not_a_dampers_is_refused_naming_its_row(tmp_path):
    with pytest.raises(ValueError, match=r"damper_table.force\[3\] = 700: is less than the previous row's 800 N"):
        qvm_rs.simulate("passive", damper_table=([-1, 0, 0.5, 1], [-900, 0, 800, 700]))
    with pytest.raises(ValueError, match=r"damper_table.force\[0\] = 100: has the sign opposite"):
        qvm_rs.simulate("passive", damper_table=([-1, 0, 1], [100, 0, 800]))
    with pytest.raises(ValueError, match="add the row velocity 0, force 0"):
        qvm_rs.simulate("passive", damper_table=([-1, 1], [-900, 700]))
    with pytest.raises(ValueError, match="must have the columns velocity_m_s and force_N"):
        qvm_rs.simulate("passive", damper_table={"v": [0, 1], "force_N": [0, 1]})
    with pytest.raises(TypeError, match="damper_table must be a pair"):
        qvm_rs.simulate("passive", damper_table=3.0)
    with pytest.raises(TypeError, match="damper_table.force_N must be"):
        qvm_rs.simulate("passive", damper_table=([0, 1], ["a", "b"]))
    # The CLI names the file's line.
    bad = tmp_path / "bad.csv"
    bad.write_text("velocity_m_s,force_N\n-1,-900\n0,0\n0.5,800\n1,700\n")
    r = subprocess.run([_cli(), "simulate", "--damper-table", str(bad)], capture_output=True, text=True, check=False)
    assert r.returncode == 2 and f"--damper-table {bad}: line 5: force = 700" in r.stderr
    spring = tmp_path / "spring.csv"
    spring.write_text("displacement_m,force_N\n-0.1,-1500\n0,0\n0.1,1500\n")
    r = subprocess.run([_cli(), "simulate", "--spring-table", str(spring), "--ks1", "2e4"], capture_output=True,
                       text=True, check=False)
    assert r.returncode == 2 and "invalid --ks1" in r.stderr
    r = subprocess.run([_cli(), "simulate", "--spring-table", str(bad)], capture_output=True, text=True, check=False)
    assert r.returncode == 2 and "the header must name the columns displacement_m and force_N" in r.stderr


def test_a_vehicle_file_carries_the_tables_and_stops_as_the_flags_do(tmp_path):
    car = tmp_path / "car.toml"
    car.write_text("ms = 300.0\n[damper_table]\nvelocity_m_s = " + str(VELOCITY) + "\nforce_N = " + str(FORCE)
                   + "\n[rebound_stop]\ngap = 0.02\nk1 = 2e5\ndamping = 800\n")
    damper = tmp_path / "damper.csv"
    damper.write_text("velocity_m_s,force_N\n" + "".join(f"{v},{f}\n" for v, f in zip(VELOCITY, FORCE)))

    def f(*args):
        out = subprocess.run([_cli(), "objective", "--system", "passive", *args], check=True, capture_output=True,
                             text=True).stdout.splitlines()
        return float(out[1].split(",")[-1])

    from_file = f("--vehicle", str(car))
    assert from_file == f("--ms", "300", "--damper-table", str(damper), "--rebound-stop", "0.02,2e5,0,800")
    assert from_file == qvm_rs.objective("passive", vehicle=qvm_rs.Vehicle(ms=300.0), damper_table=(VELOCITY, FORCE),
                                         rebound_stop={"gap": 0.02, "k1": 2e5, "damping": 800})
    # A flag wins over the file.
    assert f("--vehicle", str(car), "--rebound-stop", "0.5,2e5") == f("--ms", "300", "--damper-table", str(damper))
    # A command that does not take hardware refuses the file's.
    r = subprocess.run([_cli(), "frequency", "--vehicle", str(car), "--frequencies", "5"],
                       capture_output=True, text=True, check=False)
    assert r.returncode == 2 and "[damper_table]: measured hardware applies to" in r.stderr
    car.write_text("[bump_stop]\ngap = 0.02\nk4 = 1.0\n")
    r = subprocess.run([_cli(), "simulate", "--vehicle", str(car)], capture_output=True, text=True, check=False)
    assert r.returncode == 2 and "[bump_stop]" in r.stderr and "k4" in r.stderr


def test_the_clis_grid_and_sweep_take_the_table_as_pythons_do(tmp_path):
    path = tmp_path / "damper.csv"
    path.write_text("velocity_m_s,force_N\n" + "".join(f"{v},{f}\n" for v, f in zip(VELOCITY, FORCE)))
    out = subprocess.run([_cli(), "sweep", "--system", "semi-active", "--param", "bs=500,2500", "--metric", "f",
                          "--damper-table", str(path)], check=True, capture_output=True, text=True).stdout.splitlines()
    f_cli = [float(line.split(",")[1]) for line in out[1:]]
    r = qvm_rs.sweep({"bs": [500, 2500]}, ["f"], system="semi-active", damper_table=(VELOCITY, FORCE))
    assert f_cli == list(r.metrics["f"])
    # A softer damper, whose knee's 8000 N s/m near v = 0 makes (5000, 0) leave rest where the
    # ON and OFF forces agree (as Table 1's damper does with c_sh1 = 8000): every cell runs.
    soft = [0.5 * f for f in FORCE]
    path.write_text("velocity_m_s,force_N\n" + "".join(f"{v},{f}\n" for v, f in zip(VELOCITY, soft)))
    out = subprocess.run([_cli(), "landscape", "--system", "semi-active", "--bs-steps", "2", "--bu-steps", "2",
                          "--damper-table", str(path)], check=True, capture_output=True, text=True).stdout.splitlines()
    grid = qvm_rs.objective_grid("semi-active", [0.0, 5000.0], [0.0, 2800.0], damper_table=(VELOCITY, soft))
    cells = {(float(b), float(u)): float(f) for b, u, f in (line.split(",") for line in out[1:])}
    assert cells[(0.0, 2800.0)] == grid[0, 1] != qvm_rs.objective_grid("semi-active", [0.0], [2800.0])[0, 0]
    assert np.all(np.isfinite(grid)) and cells[(5000.0, 0.0)] == grid[1, 0]
