"""A variable damper measured on its dyno: two or more tables, soft to hard. Checked against an
independent scipy integration on scipy's PCHIP, against the linear range it generalises, and
for what it refuses."""

import csv
import io
import re
import subprocess

import numpy as np
import pytest
import qvm_rs
from scipy.integrate import solve_ivp
from scipy.interpolate import PchipInterpolator
from test_api import _cli
from test_crosscheck import K1, K2, MS, MU, T1, T2, T3, by_road_pieces, rel_err, road
from test_hardware import reference

V = [-1.0, -0.3, -0.1, 0.0, 0.1, 0.3, 1.0]
# A digressive soft curve and a harder one with a different knee: not multiples of each other.
SOFT = [-700.0, -330.0, -150.0, 0.0, 260.0, 520.0, 1100.0]
HARD = [-2000.0, -950.0, -420.0, 0.0, 700.0, 1400.0, 2900.0]
BS = 3000.0


def band_rhs(bs, linear=False):
    """The quarter car (Eq. 12-13, or its tangent k_s1, k_t1 where `linear`) with the continuous
    skyhook -bs zs' clipped to the band between scipy's PCHIP curves, written out here."""
    # scipy's PCHIP inside the rows, continued by the line of its end slope (as reference()).
    curves = []
    for force in (SOFT, HARD):
        p = PchipInterpolator(V, force)
        curves.append((p, p.derivative()(V[0]), p.derivative()(V[-1]), force))

    def curve(c, v):
        p, lo, hi, f = c
        if v < V[0]:
            return f[0] + lo * (v - V[0])
        if v > V[-1]:
            return f[-1] + hi * (v - V[-1])
        return float(p(v))

    def rhs(t, x):
        zs, zu, vs, vu = x
        d, v, de = zs - zu, vs - vu, zu - road(t)
        fs = K1 * d + (0.0 if linear else K2 * d**3)
        ft = T1 * de + (0.0 if linear else T2 * de**2 - T3 * de**3)
        ends = -curve(curves[0], v), -curve(curves[1], v)
        body = min(max(-bs * vs, min(ends)), max(ends))
        return [vs, vu, (-fs + body) / MS, (fs - body - ft) / MU]

    return rhs


def scipy_band(t_eval, bs=BS, linear=False):
    return by_road_pieces(band_rhs(bs, linear), np.zeros(4), t_eval)[0]


def test_a_clipped_law_on_the_band_is_scipys_on_the_same_pchip_curves():
    r = qvm_rs.simulate("semi-active", law="skyhook-clipped", bs=BS, damper_tables=[(V, SOFT), (V, HARD)],
                        rtol=1e-10, atol=1e-13, dt_out=2e-3)
    assert r.success
    Y = scipy_band(r.t)
    assert rel_err(r.body_displacement, Y[0]) < 1e-6
    assert rel_err(r.body_velocity, Y[2]) < 1e-6
    assert rel_err(r.wheel_velocity, Y[3]) < 1e-6
    # The band is met: the law's wish is clipped on a good share of the run.
    rel = r.body_velocity - r.wheel_velocity
    hard = -reference(np.array(V), np.array(HARD), rel)
    soft = -reference(np.array(V), np.array(SOFT), rel)
    at_an_end = np.isclose(r.device_force, hard, atol=1e-6) | np.isclose(r.device_force, soft, atol=1e-6)
    assert 0.1 < np.mean(at_an_end[np.abs(rel) > 1e-3]) < 0.9


@pytest.mark.parametrize("law, tol", [
    # The clip's kinks are not events: the step sizes follow the curves' last bits, so the runs
    # agree to the solver's accuracy, at a tight tolerance.
    ("skyhook-clipped", 1e-7),
    ("skyhook-on-off", 1e-9),
    ("groundhook-on-off", 1e-9),
])
def test_a_band_of_two_lines_is_the_range_they_draw(law, tol):
    # PCHIP through collinear rows is the line, so c_min v and c_max v as tables are the range:
    # switching and sliding included.
    c_min, c_max = 1741.0, 6964.0
    v = [-1.0, 0.0, 1.0]
    tables = [(v, [-c_min, 0.0, c_min]), (v, [-c_max, 0.0, c_max])]
    solver = {"rtol": 1e-10, "atol": 1e-13} if tol > 1e-9 else {}
    a = qvm_rs.simulate("semi-active", law=law, damper_tables=tables, **solver)
    b = qvm_rs.simulate("semi-active", law=law, c_min=c_min, c_max=c_max, **solver)
    assert a.success and b.success
    assert a.switches == b.switches and a.slides == b.slides
    # The command, a ratio of forces, is compared where the velocity is not near 0.
    moving = np.abs(b.body_velocity - b.wheel_velocity) > 1e-2
    for name in ("body_acceleration", "wheel_velocity", "device_force", "device_on"):
        x, y = getattr(a, name), getattr(b, name)
        if name == "device_on":
            x, y = x[moving], y[moving]
        assert np.max(np.abs(x - y)) <= tol * np.max(np.abs(y)), name
    assert abs(a.objective - b.objective) < tol * b.objective


@pytest.mark.parametrize("law", ["skyhook-clipped", "add", "groundhook-on-off"])
def test_the_command_is_read_off_the_curves_at_their_levels(law):
    # Three lines at the levels 0, 1 and 3 A: a force between the first two is at a level in
    # (0, 1), between the last two in (1, 3); device_on is the level over the span 3, while a
    # law clips, switches or slides.
    c = [1000.0, 3000.0, 4000.0]
    levels = [0.0, 1.0, 3.0]
    v = [-1.0, 0.0, 1.0]
    tables = [(v, [-k, 0.0, k]) for k in c]
    r = qvm_rs.simulate("semi-active", law=law, damper_tables=tables, damper_levels=levels)
    assert r.success
    rel = r.body_velocity - r.wheel_velocity
    pick = np.abs(rel) > 1e-3
    damping = -r.device_force[pick] / rel[pick]
    level = np.interp(damping, c, levels)
    np.testing.assert_allclose(r.device_on[pick], level / 3.0, rtol=0, atol=1e-9)
    # Levels inside both spans: the clipped law's force, the on-off laws' sliding force.
    assert np.any((level > 0.05) & (level < 0.95)) and np.any((level > 1.05) & (level < 2.95))


@pytest.mark.parametrize("law", ["skyhook-clipped", "skyhook-on-off", "add"])
def test_the_band_only_dissipates_at_every_sample(law):
    # At the default tolerance, densely sampled: D v <= 0 wherever the damper acts.
    r = qvm_rs.simulate("semi-active", law=law, damper_tables=[(V, SOFT), (V, HARD)], dt_out=2e-4)
    assert r.success
    rel = r.body_velocity - r.wheel_velocity
    power = r.device_force * rel
    assert np.max(power) <= 1e-9 * np.max(np.abs(power))


def _table_files(folder):
    """The soft and the hard table as CSV files in `folder`, as a dyno writes them."""
    files = []
    for name, force in (("soft", SOFT), ("hard", HARD)):
        p = folder / f"{name}.csv"
        p.write_text("velocity_m_s,force_N\n" + "".join(f"{x},{f}\n" for x, f in zip(V, force)))
        files.append(str(p))
    return files


def test_the_cli_and_a_vehicle_file_give_pythons_band(tmp_path):
    files = _table_files(tmp_path)
    levels = [0.0, 2.0]
    py = qvm_rs.objective("semi-active", law="skyhook-on-off", damper_tables=[(V, SOFT), (V, HARD)],
                          damper_levels=levels)
    base = [_cli(), "objective", "--system", "semi-active", "--law", "skyhook-on-off"]
    out = subprocess.run([*base, "--damper-tables", ",".join(files), "--damper-levels", "0,2"],
                         check=True, capture_output=True, text=True).stdout.splitlines()
    assert out[0] == "system,law,alpha,f"  # no c_min, c_max: the band replaces them
    assert float(out[1].split(",")[-1]) == py
    toml = tmp_path / "car.toml"
    toml.write_text("".join(
        f"[[damper_tables]]\nlevel = {lv}\nvelocity_m_s = {V}\nforce_N = {f}\n"
        for lv, f in zip(levels, (SOFT, HARD))))
    out = subprocess.run([*base, "--vehicle", str(toml)], check=True, capture_output=True, text=True).stdout
    assert float(out.splitlines()[1].split(",")[-1]) == py
    # The levels reach the command: three lines at uneven levels, whose device_on the Python
    # test above holds to an independent interpolation.
    c, uneven = [1000.0, 3000.0, 4000.0], [0.0, 1.0, 3.0]
    lines = []
    for k in c:
        p = tmp_path / f"line{k:.0f}.csv"
        p.write_text(f"velocity_m_s,force_N\n-1,{-k}\n0,0\n1,{k}\n")
        lines.append(str(p))
    sim = [_cli(), "simulate", "--system", "semi-active", "--law", "skyhook-clipped", "--damper-tables", ",".join(lines)]
    rows = [subprocess.run(sim + extra, check=True, capture_output=True, text=True).stdout.splitlines()
            for extra in (["--damper-levels", "0,1,3"], [])]
    column = rows[0][0].split(",").index("device_on")
    on = [np.array([float(r.split(",")[column]) for r in out[1:]]) for out in rows]
    tables = [([-1.0, 0.0, 1.0], [-k, 0.0, k]) for k in c]
    py_on = qvm_rs.simulate("semi-active", law="skyhook-clipped", damper_tables=tables, damper_levels=uneven).device_on
    np.testing.assert_allclose(on[0], py_on, rtol=0, atol=1e-12)
    assert np.max(np.abs(on[0] - on[1])) > 0.05  # the default levels 0, 1, 2 read other commands


def test_the_clis_dyno_of_the_band_is_pythons(tmp_path):
    files = _table_files(tmp_path)
    out = subprocess.run([_cli(), "device", "--element", "damper-band", "--damper-tables", ",".join(files),
                          "--levels", "0,0.25,1", "--points", "40"], check=True, capture_output=True,
                         text=True).stdout.splitlines()
    assert out[0] == "time_s,displacement_m,velocity_m_s,force_N,level"
    rows = np.array([[float(c) for c in line.split(",")] for line in out[1:]])
    r = qvm_rs.dyno("damper-band", damper_tables=[(V, SOFT), (V, HARD)], levels=[0.0, 0.25, 1.0], points=40)
    np.testing.assert_array_equal(rows[:, 3], r.force)
    np.testing.assert_array_equal(rows[:, 4], r.level)


def test_the_dyno_draws_the_curves_and_between_them():
    r = qvm_rs.dyno("damper-band", damper_tables=[(V, SOFT), (V, HARD)], levels=[0.0, 0.25, 1.0])
    assert r.levels == [0.0, 0.25, 1.0]
    for level, weight in ((0.0, 0.0), (0.25, 0.25), (1.0, 1.0)):
        pick = r.level == level
        v = r.velocity[pick]
        soft, hard = reference(np.array(V), np.array(SOFT), v), reference(np.array(V), np.array(HARD), v)
        np.testing.assert_allclose(r.force[pick], soft + weight * (hard - soft), rtol=1e-12, atol=1e-9)


@pytest.mark.parametrize("kw, field", [
    ({"damper_tables": [(V, HARD), (V, SOFT)]}, "damper_tables[1]"),
    ({"damper_tables": [(V, SOFT)]}, "damper_tables"),
    ({"damper_tables": [(V, SOFT), (V, HARD)], "damper_levels": [0.0]}, "damper_levels"),
    ({"damper_tables": [(V, SOFT), (V, HARD)], "damper_levels": [1.0, 1.0]}, "damper_levels[1]"),
    ({"damper_tables": [(V, SOFT), (V, HARD)], "c_min": 1000.0}, "c_min"),
    ({"damper_tables": [(V, SOFT), (V, [-1, 0, -1, 0, 1, 2, 3])]}, "damper_tables[1].force[2]"),
    ({"damper_tables": [(V, SOFT), (V, HARD)], "mr_damper": "tanh"}, "damper_tables"),
])
def test_a_band_is_refused_naming_the_field(kw, field):
    with pytest.raises(ValueError, match="invalid " + re.escape(field) + r"(:| =)"):
        qvm_rs.simulate("semi-active", law="skyhook-clipped", **kw)


@pytest.mark.parametrize("system, law", [("passive", None), ("active", None), ("semi-active", None)])
def test_a_band_is_refused_where_the_run_has_no_variable_damper(system, law):
    with pytest.raises(ValueError, match="damper_tables: are a variable damper's curves"):
        qvm_rs.simulate(system, law=law, damper_tables=[(V, SOFT), (V, HARD)])



def test_a_sweep_point_on_the_band_is_its_lone_run():
    tables = [(V, SOFT), (V, HARD)]
    r = qvm_rs.sweep({"bs": [1000.0, 2000.0]}, system="semi-active", law="skyhook-clipped", damper_tables=tables)
    lone = [qvm_rs.objective("semi-active", law="skyhook-clipped", bs=b, damper_tables=tables) for b in (1000.0, 2000.0)]
    assert list(r["f"]) == lone
    # The band is checked at each point: one whose law runs on the paper's device is refused.
    with pytest.raises(ValueError, match="point 1: invalid damper_tables"):
        qvm_rs.sweep({"bs": [1000.0]}, system="semi-active", damper_tables=tables)


@pytest.mark.parametrize("model", ["half-car", "full-car"])
def test_the_models_of_several_corners_take_the_band_through_the_door(model):
    c_min, c_max = 1741.0, 6964.0
    v = [-1.0, 0.0, 1.0]
    lines = [(v, [-c_min, 0.0, c_min]), (v, [-c_max, 0.0, c_max])]
    a = qvm_rs.simulate_model(model, "semi-active", law="skyhook-on-off", damper_tables=lines)
    b = qvm_rs.simulate_model(model, "semi-active", law="skyhook-on-off", c_min=c_min, c_max=c_max)
    f = [r.report["run"]["objective"] for r in (a, b)]
    assert abs(f[0] - f[1]) <= 1e-9 * f[1]
    with pytest.raises(ValueError, match=f"damper_tables: are a variable damper's curves; no corner of the {model[:4]}"):
        qvm_rs.simulate_model(model, "passive", damper_tables=lines)


def _column(rows, name):
    return [r[name] for r in rows if not r["signal"].endswith("_ok")]


def test_a_comparison_runs_each_system_on_its_own_hardware():
    # One hardware: the passive run on its dyno damper, the semi-active on its band, whatever
    # the law's system; a piece is refused only where no compared run has its device.
    table = (V, SOFT)
    band = [(V, SOFT), (V, HARD)]
    both = qvm_rs.compare(law="skyhook-on-off", damper_table=table, damper_tables=band)
    passive_only = qvm_rs.compare(damper_table=table)
    band_only = qvm_rs.compare(law="skyhook-on-off", damper_tables=band)
    plain = qvm_rs.compare(law="skyhook-on-off")
    assert _column(both, "passive_peak") == _column(passive_only, "passive_peak")
    assert _column(both, "semi_active_peak") == _column(band_only, "semi_active_peak")
    assert _column(both, "passive_peak") != _column(plain, "passive_peak")
    assert _column(both, "semi_active_peak") != _column(plain, "semi_active_peak")
    # An actuator-only law's comparison keeps the table at passive.
    lqr = qvm_rs.compare(law="lqr", damper_table=table)
    assert _column(lqr, "passive_peak") == _column(passive_only, "passive_peak")
    with pytest.raises(ValueError, match="damper_tables: are a variable damper's curves; the skyhook law"):
        qvm_rs.compare(damper_tables=band)


def test_the_clis_comparisons_fit_the_hardware_as_pythons_do(tmp_path):
    files = _table_files(tmp_path)
    args = ["--law", "skyhook-on-off", "--damper-table", files[0], "--damper-tables", ",".join(files)]
    out = subprocess.run([_cli(), "compare", *args], check=True, capture_output=True, text=True).stdout
    rows = out.splitlines()
    header = rows[0].split(",")
    py = qvm_rs.compare(law="skyhook-on-off", damper_table=(V, SOFT), damper_tables=[(V, SOFT), (V, HARD)])
    first = dict(zip(header, rows[1].split(",")))
    assert float(first["passive_peak"]) == py[0]["passive_peak"]
    assert float(first["semi_active_peak"]) == py[0]["semi_active_peak"]
    for command in ("comfort", "report"):
        extra = ["--out", str(tmp_path / "r.md")] if command == "report" else args[:2]
        done = subprocess.run([_cli(), command, *extra, "--damper-table", files[0]], check=False, capture_output=True,
                              text=True)
        assert done.returncode == 0, done.stderr


def test_a_band_is_refused_where_no_run_can_have_it_and_read_where_it_is(tmp_path):
    band = [(V, SOFT), (V, HARD)]
    # On the linear plant the band stays the device: the tangents are the spring's and the tire's.
    r = qvm_rs.simulate("semi-active", law="skyhook-clipped", bs=BS, plant="linear", damper_tables=band,
                        rtol=1e-10, atol=1e-13, dt_out=2e-3)
    assert r.success
    Y = scipy_band(r.t, linear=True)
    assert rel_err(r.body_displacement, Y[0]) < 1e-6 and rel_err(r.wheel_velocity, Y[3]) < 1e-6
    files = _table_files(tmp_path)
    for command in (["report", "--out", str(tmp_path / "r.md")], ["landscape", "--bs-steps", "2", "--bu-steps", "2"]):
        done = subprocess.run([_cli(), *command, "--damper-tables", ",".join(files)], check=False,
                              capture_output=True, text=True)
        assert done.returncode == 2 and "runs the paper's skyhook" in done.stderr, done.stderr
    # The LQR's design reads c_sh1 on a band too: the flag is applied, not refused.
    lqr = [_cli(), "objective", "--system", "semi-active", "--law", "lqr", "--damper-tables", ",".join(files)]
    f = [float(subprocess.run(lqr + extra, check=True, capture_output=True, text=True).stdout.splitlines()[1]
               .split(",")[-1]) for extra in ([], ["--csh1", "1000"])]
    assert f[0] != f[1]


def test_the_band_optimum_replays_in_scipy_and_beats_its_constant_shares():
    """The semi-active optimum on the band: its shares held per interval, written out here on the
    linear plant (k_s1, k_t1) with scipy's PCHIP curves, give the core's replayed objective; and
    no constant share of the band that keeps the limits does better."""
    t_end, h, alpha = 1.0, 2e-3, 5.0
    r = qvm_rs.clairvoyant(device="semi-active", damper_tables=[(V, SOFT), (V, HARD)], t_end=t_end, dt=h)
    assert r.c_min is None and "band" in repr(r)
    assert ((r.damping >= 0) & (r.damping <= 1)).all()
    assert "band_share" in r.to_pandas().columns
    v = qvm_rs.Vehicle()
    curves = [PchipInterpolator(V, f) for f in (SOFT, HARD)]

    def band_force(vel, s):
        def at(p, f):
            d = p.derivative()
            if vel < V[0]:
                return f[0] + float(d(V[0])) * (vel - V[0])
            if vel > V[-1]:
                return f[-1] + float(d(V[-1])) * (vel - V[-1])
            return float(p(vel))
        soft, hard = at(curves[0], SOFT), at(curves[1], HARD)
        return soft + s * (hard - soft)

    def replay(shares):
        """(f, peak travel, least contact force) of the shares held per interval."""
        y, travel, contact = np.zeros(5), 0.0, np.inf
        for k, s in enumerate(shares):
            def rhs(t, x, s=s):
                zs, zu, vs, vu, _ = x
                fd = band_force(vs - vu, s)
                a_s = (-v.ks1 * (zs - zu) - fd) / v.ms
                a_u = (v.ks1 * (zs - zu) + fd - v.kt1 * (zu - road(t))) / v.mu
                return [vs, vu, a_s, a_u, (a_s**2 + alpha * a_u**2) / 9.81**2]
            sol = solve_ivp(rhs, (k * h, (k + 1) * h), y, method="DOP853", rtol=1e-10, atol=1e-13)
            assert sol.success
            y = sol.y[:, -1]
            travel = max(travel, abs(y[0] - y[1]))
            contact = min(contact, v.static_tire_load - v.kt1 * (y[1] - road((k + 1) * h)))
        return y[4] / t_end, travel, contact

    f, travel, contact = replay(r.damping)
    assert f == pytest.approx(r.linear_replay["f"], rel=1e-6)
    assert travel <= r.travel_limit * (1 + 1e-3) and contact >= -1e-6 * v.static_tire_load
    feasible = 0
    for s in (0.0, 0.5, 1.0):
        fc, tc, cc = replay(np.full(r.damping.size, s))
        if tc <= r.travel_limit and cc >= 0:
            feasible += 1
            assert r.linear_replay["f"] <= fc * (1 + 1e-4), s
    assert feasible > 0


def test_the_band_optimum_is_refused_where_no_band_fits(tmp_path):
    band = [(V, SOFT), (V, HARD)]
    with pytest.raises(ValueError, match="damper_tables"):
        qvm_rs.clairvoyant(damper_tables=band)
    with pytest.raises(ValueError, match="damper_tables"):
        qvm_rs.clairvoyant(device="semi-active", damper_tables=band, vehicle=qvm_rs.HalfCar())
    with pytest.raises(ValueError, match="c_min"):
        qvm_rs.clairvoyant(device="semi-active", damper_tables=band, c_min=1000.0)
    paths = []
    for name, force in (("soft", SOFT), ("hard", HARD)):
        paths.append(tmp_path / f"{name}.csv")
        paths[-1].write_text("velocity_m_s,force_N\n" + "".join(f"{x},{f}\n" for x, f in zip(V, force)))
    tables = ",".join(map(str, paths))
    for args, why in ((["--damper-tables", tables], "--device semi-active"),
                      (["--device", "semi-active", "--damper-table", str(paths[0])], "invalid --damper-table")):
        p = subprocess.run([_cli(), "clairvoyant", *args], capture_output=True, text=True, check=False)
        assert p.returncode == 2 and why in p.stderr, p.stderr


def test_the_law_comparison_on_a_band_of_the_ranges_lines_is_the_ranges(tmp_path):
    """The laws on the band tune their own parameters alone, and the bound is the band's optimum:
    on a band of the lines c_min v and c_max v, every row and both bounds are the fixed range's."""
    c_min, c_max = qvm_rs.Vehicle().damper_range
    lines = [([-1.0, 0.0, 1.0], [-c, 0.0, c]) for c in (c_min, c_max)]
    quick = {"laws": ["skyhook-on-off", "skyhook-clipped"], "plants": ["linear"], "dt": 0.01,
             "travel_limit": None, "contact": False}
    on_band = qvm_rs.compare_laws(damper_tables=lines, **quick)
    on_range = qvm_rs.compare_laws(c_min=c_min, c_max=c_max, **quick)
    assert [r["law"] for r in on_band] == [r["law"] for r in on_range]
    for b, r in zip(on_band, on_range):
        assert b["f"] == pytest.approx(r["f"], rel=1e-7), b["law"]
    semi = next(r for r in on_band if r["law"] == "clairvoyant-semi-active")
    assert "measured band" in semi["note"] and ((semi["trajectory"]["damping"] >= 0) & (semi["trajectory"]["damping"] <= 1)).all()
    assert next(r for r in on_band if r["law"] == "skyhook-on-off")["note"] == "nothing to tune: the band decides"
    with pytest.raises(ValueError, match="c_box_min"):
        qvm_rs.compare_laws(damper_tables=lines, c_box_min=500.0, **quick)
    # The CLI's controllers on the same band: the same rows.
    files = []
    for k, (v, f) in enumerate(lines):
        files.append(tmp_path / f"line{k}.csv")
        files[-1].write_text("velocity_m_s,force_N\n" + "".join(f"{x},{y}\n" for x, y in zip(v, f)))
    out = subprocess.run([_cli(), "controllers", "--laws", "skyhook-on-off,skyhook-clipped", "--plant", "linear",
                          "--dt", "0.01", "--no-travel-limit", "--no-contact", "--damper-tables",
                          ",".join(map(str, files))], check=True, capture_output=True, text=True).stdout
    header, *rows = list(csv.reader(io.StringIO(out)))
    cli = {(r[0], r[1]): float(r[header.index("f")]) for r in rows}
    for r in on_band:
        assert cli[(r["law"], r["system"])] == r["f"], r["law"]


def test_levels_that_nothing_reads_are_refused_by_the_optimum_and_the_comparison():
    band = [(V, SOFT), (V, HARD)]
    with pytest.raises(ValueError, match="damper_levels"):
        qvm_rs.clairvoyant(device="semi-active", damper_tables=band, damper_levels=[0.0, 2.0])
    with pytest.raises(ValueError, match="damper_levels"):
        qvm_rs.compare_laws(damper_tables=band, damper_levels=[0.0, 2.0], laws=[], plants=["linear"])
