"""The half car from Python: its linearisation against python-control and a hand-built model,
its runs against scipy's RK45 on the same eight equations, its inputs and its results."""

import pickle

import control
import numpy as np
import pytest
import qvm_rs
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

P = qvm_rs.Vehicle()  # Table 1


def hand_built(h, seat=0.0):
    """The passive linear half car written out from its equations, in the states
    [z, theta, z_uf, z_ur, dz, dtheta, dz_uf, dz_ur], with (B) the front and rear roads."""
    m, iy, a, b = h.mass, h.pitch_inertia, h.a, h.b
    ks, kt, c, mu = P.ks, P.kt, P.csh, P.mu
    A = np.zeros((8, 8))
    B = np.zeros((8, 2))
    A[:4, 4:] = np.eye(4)
    for i, x in enumerate((a, -b)):
        # The axle's force on the body: -ks (z + x th - z_u) - c (dz + x dth - dz_u).
        f = np.zeros(8)
        f[0], f[1], f[2 + i] = -ks, -ks * x, ks
        f[4], f[5], f[6 + i] = -c, -c * x, c
        A[4] += f / m
        A[5] += x * f / iy
        A[6 + i] = -f / mu
        A[6 + i, 2 + i] -= kt / mu
        B[6 + i, i] = kt / mu
    return A, B


def test_linearisation_is_the_hand_built_model():
    h = qvm_rs.HalfCar(mass=640.0, pitch_inertia=700.0, a=1.1, b=1.4)
    lin = qvm_rs.half_car_linearisation("passive-linear", h)
    A, B = hand_built(h)
    np.testing.assert_allclose(lin["A"], A, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(lin["B"], B, rtol=1e-12, atol=1e-9)


@pytest.mark.parametrize("seat", [0.0, 0.7, -1.0])
def test_frequency_response_matches_python_control_with_the_wheelbase_delay(seat):
    h = qvm_rs.HalfCar(mass=640.0, pitch_inertia=700.0, a=1.1, b=1.4)
    speed = 12.0
    f = np.logspace(-1, 1.5, 40)
    lin = qvm_rs.half_car_linearisation("passive-linear", h, f=f, speed=speed, seat=seat)
    A, B = lin["A"], lin["B"]
    # Outputs: bounce, pitch, and the seat's acceleration (rows 4 and 5 of the state equation).
    C = np.vstack([np.eye(8)[0], np.eye(8)[1], A[4] + seat * A[5]])
    D = np.vstack([np.zeros(2), np.zeros(2), B[4] + seat * B[5]])
    sys = control.ss(A, B, C, D)
    w = 2 * np.pi * f
    resp = control.frequency_response(sys, w)
    H = resp.magnitude * np.exp(1j * resp.phase)  # (outputs, inputs, frequencies)
    rear = np.exp(-1j * w * h.wheelbase / speed)
    total = H[:, 0, :] + H[:, 1, :] * rear
    for k, name in enumerate(("bounce", "pitch", "seat_acceleration")):
        np.testing.assert_allclose(lin[name], total[k], rtol=1e-9, atol=1e-12 * np.abs(total[k]).max())


def test_every_corner_output_of_the_frequency_response_matches_python_control():
    h = qvm_rs.HalfCar(mass=640.0, pitch_inertia=700.0, a=1.1, b=1.4)
    speed, seat = 9.0, 0.4
    f = np.logspace(-1, 1.5, 30)
    r = qvm_rs.frequency_response("passive-linear", f, vehicle=h, speed=speed, seat=seat)
    A, B = hand_built(h)
    rows, feed, names = [], [], []
    for i, (corner, x) in enumerate((("front", h.a), ("rear", -h.b))):
        body = np.eye(8)[0] + x * np.eye(8)[1]
        wheel = np.eye(8)[2 + i]
        road = np.eye(2)[i]
        # Displacement, acceleration (from the state equation), travel, and the tire force.
        rows += [body, A[4] + x * A[5], body - wheel, P.kt * wheel]
        feed += [np.zeros(2), B[4] + x * B[5], np.zeros(2), -P.kt * road]
        names += [f"{corner}_{n}" for n in ("body_displacement", "body_acceleration", "suspension_travel",
                                            "tire_force")]
    sys = control.ss(A, B, np.vstack(rows), np.vstack(feed))
    w = 2 * np.pi * f
    resp = control.frequency_response(sys, w)
    H = resp.magnitude * np.exp(1j * resp.phase)
    total = H[:, 0, :] + H[:, 1, :] * np.exp(-1j * w * h.wheelbase / speed)
    for k, name in enumerate(names):
        np.testing.assert_allclose(r[name], total[k], rtol=1e-9, atol=1e-12 * np.abs(total[k]).max())
    # Two body modes below the two wheel hops, as the eigenvalues of A give them.
    modes = r["modes"]
    assert len(modes) == 4 and modes[1][0] < 5.0 < modes[2][0]
    lowest = min(abs(np.linalg.eigvals(A))) / (2 * np.pi)
    assert modes[0][0] == pytest.approx(lowest, rel=1e-9)


def test_half_car_objective_grid_is_its_objective_at_each_cell():
    h = qvm_rs.HalfCar()
    bs, bu = [300.0, 1800.0], [900.0, 2500.0]
    grid = qvm_rs.objective_grid("semi-active", bs, bu, vehicle=h, threads=2)
    assert grid.shape == (2, 2)
    for i, b_s in enumerate(bs):
        for j, b_u in enumerate(bu):
            assert grid[i, j] == qvm_rs.objective("semi-active", b_s, b_u, vehicle=h)


def test_frequency_response_refuses_what_the_model_lacks():
    h = qvm_rs.HalfCar()
    for call, exc, says in [
        (lambda: qvm_rs.frequency_response("passive-linear", [1.0], speed=10.0), ValueError, "speed: applies"),
        (lambda: qvm_rs.frequency_response("passive-linear", [1.0], seat=0.2), ValueError, "seat: applies"),
        (lambda: qvm_rs.frequency_response("passive-linear", [1.0], vehicle=h), ValueError, "speed"),
        (lambda: qvm_rs.frequency_response("semi-active", [1.0], vehicle=h, speed=5.0), ValueError,
         "front.system"),
        (lambda: qvm_rs.frequency_response("passive-linear", [1.0], vehicle=h, speed="fast"), TypeError, "speed"),
        (lambda: qvm_rs.objective_grid("active", [1.0], [1.0], vehicle=h, seat=0.3), ValueError, "seat"),
        (lambda: qvm_rs.objective_grid("passive", [1.0], [1.0], vehicle=h), ValueError, "bs"),
    ]:
        with pytest.raises(exc, match=says):
            call()


def test_passive_linear_run_matches_scipy_on_the_same_equations():
    h = qvm_rs.HalfCar()
    r = qvm_rs.simulate("passive-linear", vehicle=h, rtol=1e-10, atol=1e-12)
    A, B = hand_built(h)
    front, rear = qvm_rs.DoubleBump(), None
    # The rear wheel meets each bump a wheelbase later at the bump's speed (20, then 10 km/h).
    delays = (h.wheelbase / (20 / 3.6), h.wheelbase / (10 / 3.6))
    rear = qvm_rs.Bumps([(0.05, 0.5 + delays[0], 0.25), (0.1, 2.0 + delays[1], 0.5)])
    # The run ends 1.5 s after the rear wheel leaves bump 2, as the quarter car's 4 s after bump 2.
    end = 2.0 + delays[1] + 0.5 + 1.5
    assert r.t[-1] == pytest.approx(end, abs=1e-12)
    breaks = sorted(set(front.breakpoints(0, end)) | set(rear.breakpoints(0, end)))
    y = np.zeros(8)
    t_all, y_all = [], []
    edges = [0.0, *breaks, end]
    for t0, t1 in zip(edges[:-1], edges[1:]):
        sol = solve_ivp(lambda t, y: A @ y + B @ np.array([front.height([t])[0], rear.height([t])[0]]),
                        (t0, t1), y, rtol=1e-11, atol=1e-13, dense_output=True)
        inside = (r.t >= t0) & (r.t <= t1)
        t_all.append(r.t[inside])
        y_all.append(sol.sol(r.t[inside]))
        y = sol.y[:, -1]
    t_ref = np.concatenate(t_all)
    y_ref = np.concatenate(y_all, axis=1)
    _, first = np.unique(t_ref, return_index=True)
    y_ref = y_ref[:, first]
    np.testing.assert_allclose(r.bounce, y_ref[0], atol=1e-8 * np.abs(y_ref[0]).max())
    np.testing.assert_allclose(r.pitch, y_ref[1], atol=1e-8 * np.abs(y_ref[1]).max())
    np.testing.assert_allclose(r.rear_wheel_displacement, y_ref[3], atol=1e-8 * np.abs(y_ref[3]).max())


def test_result_fields_columns_and_pickling():
    h = qvm_rs.HalfCar(a=1.0, b=1.5, rear={"ks1": 20000.0})
    r = qvm_rs.simulate("semi-active", vehicle=h, law="add", seat=0.4)
    # A 2.5 m wheelbase: the rear wheel leaves bump 2 at 2 + 2.5 / (10 / 3.6) + 0.5 = 3.4 s.
    assert r.success and r.t.shape == (4901,)
    assert r.columns == tuple(qvm_rs._core.HALF_CAR_COLUMNS)
    np.testing.assert_allclose(r.seat_acceleration, r.bounce_acceleration + 0.4 * r.pitch_acceleration, rtol=1e-12,
                               atol=1e-12)
    # The body at each axle is bounce plus the axle's position times the pitch.
    np.testing.assert_allclose(r.front_body_displacement, r.bounce + 1.0 * r.pitch, atol=1e-12)
    np.testing.assert_allclose(r.rear_body_displacement, r.bounce - 1.5 * r.pitch, atol=1e-12)
    assert r.front["switches"] > 0 and r.rear["switches"] > 0
    assert r.front["actuator"]["injected"] < 1e-9 * r.front["actuator"]["dissipated"]
    assert set(r.seat) == {"a_w_vertical", "a_w_pitch", "a_v", "band"}
    # The axles report as a quarter car does.
    assert set(r.front["contact_loss"]) == set(qvm_rs.simulate("passive").contact_loss)
    assert set(r.rear["actuator"]) == set(qvm_rs.simulate("passive").actuator)
    assert np.copysign(1.0, r.front["airborne"]["total_time"]) == 1.0
    assert r.seat["a_v"] == pytest.approx(np.hypot(r.seat["a_w_vertical"], 0.4 * r.seat["a_w_pitch"]))
    assert r.to_pandas().columns[3] == "bounce_acceleration_m_s2"
    back = pickle.loads(pickle.dumps(r))
    np.testing.assert_array_equal(back.pitch, r.pitch)
    assert pickle.loads(pickle.dumps(h)) == h
    assert "HalfCar(mass=590.0" in repr(h) and "differ" in repr(h)
    assert repr(r).startswith("HalfCarResult(n=4901, success=True")
    with pytest.raises(AttributeError):
        r.pitch = 0


def test_roads_under_both_wheels():
    h = qvm_rs.HalfCar()
    # The paper's double bump, given explicitly, is the default road: its bumps keep the paper's
    # lengths, so the rear wheel meets them at 20 and 10 km/h.
    np.testing.assert_array_equal(qvm_rs.simulate("passive", vehicle=h, road=qvm_rs.DoubleBump()).pitch,
                                  qvm_rs.simulate("passive", vehicle=h).pitch)
    # A bump crossed at a speed keeps it through pickling, and the rear meets it L / v later.
    bump = qvm_rs.CosineBump(0.05, 0.5, length=1.0, speed=8.0)
    back = pickle.loads(pickle.dumps(bump))
    assert repr(back) == repr(bump) == "CosineBump([(0.05, 0.5, 0.125)], speed=8.0)"
    r = qvm_rs.simulate("passive", vehicle=h, road=back, t_end=1.5)
    lag = r.t[np.argmax(r.rear_road)] - r.t[np.argmax(r.front_road)]
    assert lag == pytest.approx(h.wheelbase / 8.0, abs=1e-3)
    # A longer paper bump is crossed more slowly: 0.5 s for the 1.39 m of bump 1 is 10 km/h.
    slow = qvm_rs.simulate("passive", vehicle=h, road=qvm_rs.DoubleBump(duration1=0.5), t_end=1.8)
    start = slow.t[np.argmax(slow.rear_road > 0)] - slow.t[1]
    assert start == pytest.approx(0.5 + h.wheelbase / (10 / 3.6), abs=2e-3)
    # A vehicle speed drives a sine road and bumps given by their durations.
    r = qvm_rs.simulate("passive", vehicle=h, road=qvm_rs.Bumps([(0.05, 0.5, 0.25)]), speed=5.0, t_end=1.5)
    assert r.t[np.argmax(r.rear_road)] - r.t[np.argmax(r.front_road)] == pytest.approx(h.wheelbase / 5.0, abs=1e-3)


def test_model_keyword_as_the_cli_names_it():
    default = qvm_rs.simulate("passive", model="half-car", t_end=1.0)
    assert isinstance(default, qvm_rs.HalfCarResult)
    np.testing.assert_array_equal(default.pitch, qvm_rs.simulate("passive", vehicle=qvm_rs.HalfCar(), t_end=1.0).pitch)
    assert isinstance(qvm_rs.simulate("passive", model="quarter-car", t_end=1.0), qvm_rs.SimulationResult)
    with pytest.raises(ValueError, match="unknown model 'truck'"):
        qvm_rs.simulate("passive", model="truck")
    with pytest.raises(TypeError, match="half car's vehicle is a qvm_rs.HalfCar"):
        qvm_rs.simulate("passive", model="half-car", vehicle=qvm_rs.Vehicle())
    with pytest.raises(TypeError, match="model"):
        qvm_rs.simulate("passive", model=2)
    with pytest.raises(TypeError, match="quarter car's vehicle is a qvm_rs.Vehicle"):
        qvm_rs.simulate("passive", model="quarter-car", vehicle=qvm_rs.HalfCar())


def test_objective_and_optimize_take_the_half_car():
    h = qvm_rs.HalfCar()
    f = qvm_rs.objective("active", 841.0, 2512.0, vehicle=h)
    assert f == qvm_rs.simulate("active", vehicle=h).objective
    assert qvm_rs.objective("active", model="half-car") == f
    r = qvm_rs.optimize("active", model="half-car", max_iterations=15)
    assert r.names == ("front_bs", "front_bu", "rear_bs", "rear_bu")
    assert r.start == (2500.0, 1400.0, 2500.0, 1400.0)
    assert r.x.shape == (4,) and r.history.shape[1] == 5
    assert r.fun < qvm_rs.objective("active", *r.start[:2], vehicle=h)
    assert qvm_rs.simulate("active", vehicle=h).objective > r.fun
    with pytest.raises(ValueError, match="start must be"):
        qvm_rs.optimize("active", model="half-car", start=(1.0, 2.0))
    with pytest.raises(ValueError, match="'bump'"):
        qvm_rs.optimize("active", model="half-car", objective="weighted")
    for run in (lambda: qvm_rs.objective("active", model="half-car", seat=0.4),
                lambda: qvm_rs.optimize("active", model="half-car", seat=0.4)):
        with pytest.raises(ValueError, match="invalid seat"):
            run()
    with pytest.raises(TypeError, match=r"\.seat"):
        qvm_rs.comfort(qvm_rs.simulate("passive", model="half-car", t_end=0.5))


def test_compare_takes_the_half_car():
    rows = qvm_rs.compare(model="half-car", dt_out=1e-3, seat=0.5)
    cli_columns = set(qvm_rs._core.COMPARISON_COLUMNS)
    assert set(rows[0]) == cli_columns
    signals = {r["signal"] for r in rows}
    assert {"seat_acceleration", "pitch_rms", "rear_tire_force", "front_safety_ok", "comfort_ok"} <= signals
    peak = next(r for r in rows if r["signal"] == "pitch" and r["bump"] == 2)
    run = qvm_rs.simulate("passive", vehicle=qvm_rs.HalfCar(), dt_out=1e-3)
    assert peak["passive_peak"] == pytest.approx(np.abs(run.pitch[run.t >= 2.0]).max(), rel=1e-12)


def test_bad_inputs_are_named():
    h = qvm_rs.HalfCar()
    cases = [
        ({"seat": 0.3}, ValueError, "seat"),
        ({"rear_system": "active"}, ValueError, "rear_system"),
        ({"vehicle": h, "y0": [0, 0, 0, 0]}, ValueError, "y0"),
        ({"vehicle": h, "seat": 2.0}, ValueError, "seat"),
        ({"vehicle": h, "seat": "front"}, TypeError, "seat"),
        ({"vehicle": h, "road": qvm_rs.Sine()}, ValueError, "speed"),
        ({"vehicle": h, "road": qvm_rs.Flat(), "speed": 3.0}, ValueError, "speed"),
        # The paper's bumps carry their speeds: a vehicle speed would move the rear's alone.
        ({"vehicle": h, "speed": 8.0}, ValueError, "speed: bump 1 is crossed at its own speed"),
        ({"vehicle": h, "road": qvm_rs.Bumps([(0.05, 0.5, 0.25)])}, ValueError, "bump 1"),
        ({"vehicle": h, "rear_system": "hover"}, ValueError, "rear_system"),
        ({"vehicle": h, "blend": 0.4}, ValueError, "blend: applies to neither axle"),
        ({"vehicle": h, "rear_law": "add"}, ValueError, "rear"),
        ({"vehicle": h, "rear_law": 3}, TypeError, "rear_law"),
        ({"vehicle": h, "c_max": "x"}, TypeError, "c_max"),
    ]
    for kw, exc, says in cases:
        with pytest.raises(exc, match=says):
            qvm_rs.simulate("passive", **kw)
    with pytest.raises(TypeError, match="quarter car's qvm_rs.Vehicle; a qvm_rs.HalfCar runs through"):
        qvm_rs.simulate_many([{"system": "passive", "vehicle": h}])
    with pytest.raises(ValueError, match="front.ms"):
        qvm_rs.HalfCar(front={"ms": 300.0})
    with pytest.raises(ValueError, match="rear.kt1"):
        qvm_rs.HalfCar(rear={"kt1": -1.0})
    with pytest.raises(TypeError, match="front"):
        qvm_rs.HalfCar(front=qvm_rs.Vehicle())
    with pytest.raises(ValueError, match="pitch_inertia"):
        qvm_rs.HalfCar(pitch_inertia=0.0)
    # The linear plant is the quarter car's, as the CLI says.
    with pytest.raises(ValueError, match="plant"):
        qvm_rs.simulate("active", vehicle=qvm_rs.HalfCar(), plant="linear")
    # Implausible bodies are refused up front with the plausible range, not run into a stall.
    with pytest.raises(ValueError, match="pitch_inertia.*plausible 0.2 to 5"):
        qvm_rs.HalfCar(pitch_inertia=1e-9)
    with pytest.raises(ValueError, match="wheelbase.*plausible 0.5 to 20 m"):
        qvm_rs.HalfCar(a=1e6, b=1e6)
    with pytest.raises(ValueError, match="front.system"):
        qvm_rs.half_car_linearisation("semi-active", speed=5.0, f=[1.0])
    with pytest.raises(ValueError, match="rear.system"):
        qvm_rs.half_car_linearisation("passive-linear", speed=5.0, f=[1.0], rear_system="semi-active")
    with pytest.raises(ValueError, match="speed"):
        qvm_rs.half_car_linearisation("passive-linear", f=[1.0])


def test_each_axle_takes_its_own_law_and_the_settings_that_apply_to_it():
    h = qvm_rs.HalfCar()
    r = qvm_rs.simulate("semi-active", vehicle=h, law="hybrid", rear_law="add", blend=0.3, c_max=5000.0)
    assert r.success
    # Hybrid wants a force, clipped to the damper (its weight moves continuously); ADD switches
    # between the ends.
    front_on, rear_on = r.front_device_on, r.rear_device_on
    assert r.rear["switches"] > 0 and r.front["switches"] == 0
    assert ((front_on > 0.01) & (front_on < 0.99)).any()
    # c_max reached both variable dampers: the high end is 5000 v.
    v = r.rear_body_velocity - r.rear_wheel_velocity
    on = rear_on == 1.0
    np.testing.assert_allclose(r.rear_device_force[on], -5000.0 * v[on], rtol=1e-12, atol=1e-9)
    # A force limit reaches the active front only.
    r = qvm_rs.simulate("active", vehicle=h, rear_system="passive", force_limit=300.0)
    assert np.abs(r.front_device_force).max() == pytest.approx(300.0)
    assert np.abs(r.rear_device_force).max() > 300.0


@settings(max_examples=25, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(a=st.floats(0.5, 2.0), b=st.floats(0.5, 2.0), index=st.floats(0.4, 1.6),
       seat=st.floats(-1.0, 1.0), system=st.sampled_from(["passive", "semi-active", "active"]))
def test_any_half_car_runs_and_its_contact_forces_balance(a, b, index, seat, system):
    seat = seat * (a if seat > 0 else b)
    h = qvm_rs.HalfCar(a=a, b=b, pitch_inertia=index * 590.0 * a * b)
    r = qvm_rs.simulate(system, vehicle=h, seat=seat, t_end=1.5, dt_out=0.005)
    assert r.success
    assert np.isfinite(r.to_pandas().to_numpy()).all()
    # At rest the axles carry the body's weight split by a and b, plus their wheels.
    g = 9.81
    assert r.front_contact_force[0] == pytest.approx(g * (590.0 * b / (a + b) + P.mu), rel=1e-12)
    assert r.rear_contact_force[0] == pytest.approx(g * (590.0 * a / (a + b) + P.mu), rel=1e-12)


def test_plotting_takes_the_half_cars_signals():
    import matplotlib

    matplotlib.use("Agg")
    from qvm_rs import plotting

    r = qvm_rs.simulate("passive", vehicle=qvm_rs.HalfCar(), t_end=1.0)
    ax = plotting.time_responses({"half car": r}, "pitch")
    assert ax.get_ylabel() == "pitch, nose up [rad]"
    np.testing.assert_array_equal(ax.lines[0].get_ydata(), r.pitch)
    assert plotting.time_responses({"half car": r}, "rear_tire_force").get_ylabel() == "rear dynamic tire force [N]"
    with pytest.raises(ValueError, match="has no signal 'pitch'"):
        plotting.time_responses({"quarter": qvm_rs.simulate("passive")}, "pitch")


def test_half_car_clairvoyant_is_its_quarter_cars_at_dynamic_index_one():
    m, a, b = 600.0, 1.0, 1.5
    h = qvm_rs.HalfCar(mass=m, pitch_inertia=m * a * b, a=a, b=b)
    r = qvm_rs.clairvoyant(vehicle=h, dt=0.005, travel_limit=0.06)
    assert "intervals=980" in repr(r) and r.travel_limit == 0.06
    # The rear wheel meets each bump a wheelbase later at the bump's speed (20, then 10 km/h).
    delays = (h.wheelbase / (20 / 3.6), h.wheelbase / (10 / 3.6))
    end = 2.0 + delays[1] + 0.5 + 1.5
    rear_road = qvm_rs.Bumps([(0.05, 0.5 + delays[0], 0.25), (0.1, 2.0 + delays[1], 0.5)])
    quarters = [qvm_rs.clairvoyant(vehicle=qvm_rs.Vehicle(ms=ms), road=road, t_end=end, dt=0.005, travel_limit=0.06)
                for ms, road in ((m * b / (a + b), qvm_rs.DoubleBump()), (m * a / (a + b), rear_road))]
    assert r.f_star == pytest.approx(0.5 * (quarters[0].f_star + quarters[1].f_star), rel=1e-7)
    for axle, q in zip(("front", "rear"), quarters):
        np.testing.assert_allclose(r[f"{axle}_force"], q.force, atol=1e-4 * np.abs(q.force).max())
        # (After the bumps a static offset costs nothing: the solvers' ends differ by a micrometre.)
        np.testing.assert_allclose(r[f"{axle}_suspension_travel"], q.suspension_travel, atol=1e-5)
    with pytest.raises(ValueError, match="semi-active optimum is the quarter car's"):
        qvm_rs.clairvoyant(vehicle=h, device="semi-active")
    with pytest.raises(ValueError, match="speed: applies to a half car"):
        qvm_rs.clairvoyant(speed=5.0)


def test_half_car_clairvoyant_matches_least_squares_on_the_coupled_body():
    """At dynamic index 0.8 (the default half car, coupled), the unconstrained optimum is a
    least-squares problem: written here from the equations with scipy's expm on a grid five
    times finer and the trapezoid rule, and solved by numpy."""
    from scipy.linalg import expm

    h = qvm_rs.HalfCar()
    p = qvm_rs.Vehicle()
    m, iy, a, b, L = h.mass, h.pitch_inertia, h.a, h.b, h.wheelbase
    ks, kt, mu, alpha, g = p.ks1, p.kt1, p.mu, 5.0, 9.81
    # Bump 1 under both wheels, and their settling.
    t_end = 1.6
    r = qvm_rs.clairvoyant(vehicle=h, dt=0.005, t_end=t_end, travel_limit=None, contact=False)
    n_int = int(np.ceil(t_end / 0.005 - 1e-9))
    dt = t_end / n_int
    assert r.t.size == n_int + 1 and r.t[-1] == pytest.approx(t_end)

    def road(t, delays):
        z = np.zeros_like(t)
        for (height, start, duration), d in zip(((0.05, 0.5, 0.25), (0.1, 2.0, 0.5)), delays):
            s = (t - start - d) / duration
            on = (s >= 0) & (s <= 1)
            z[on] += 0.5 * height * (1 - np.cos(2 * np.pi * s[on]))
        return z

    nodes = np.arange(n_int + 1) * dt
    roads = [road(nodes, (0.0, 0.0)), road(nodes, (L / (20 / 3.6), L / (10 / 3.6)))]
    np.testing.assert_allclose(r.front_road, roads[0], atol=1e-15)
    np.testing.assert_allclose(r.rear_road, roads[1], atol=1e-12)
    # States [z, th, zuf, zur, dz, dth, duf, dur, zrf, zrr]; inputs [uf, ur, wf, wr].
    A = np.zeros((10, 10))
    B = np.zeros((10, 4))
    A[:4, 4:8] = np.eye(4)
    acc = np.zeros((4, 14))  # rows: body at front, body at rear, wheel front, wheel rear
    for i, x in enumerate((a, -b)):
        f = np.zeros(10)  # the spring's force on the body at the axle
        f[0], f[1], f[2 + i] = -ks, -ks * x, ks
        A[4] += f / m
        A[5] += x * f / iy
        A[6 + i] = -f / mu
        A[6 + i, 2 + i] -= kt / mu
        A[6 + i, 8 + i] += kt / mu
        B[4, i] += 1 / m
        B[5, i] += x / iy
        B[6 + i, i] = -1 / mu
        B[8 + i, 2 + i] = 1.0
    for i, x in enumerate((a, -b)):
        acc[i, :10] = A[4] + x * A[5]
        acc[i, 10:] = B[4] + x * B[5]
        acc[2 + i, :10] = A[6 + i]
        acc[2 + i, 10:] = B[6 + i]
    weights = np.array([1.0, 1.0, alpha, alpha]) / (2 * g * g)
    slopes = np.diff(np.array(roads), axis=1) / dt  # (2, n_int)

    def least_squares(fine):
        """f* and the forces of the optimum with the cost by the trapezoid rule on a grid
        `fine` times finer than the intervals (exact between its points)."""
        hf = dt / fine
        big = expm(np.block([[A, B], [np.zeros((4, 14))]]) * hf)
        Ad, Bd = big[:10, :10], big[:10, 10:]

        def trajectory(u):
            """The accelerations at the start and end of each fine step, forces u (n_int, 2)."""
            x = np.zeros(10)
            out = np.empty((n_int * fine, 2, 4))
            for k in range(n_int):
                v = np.concatenate([u[k], slopes[:, k]])
                for j in range(fine):
                    y0 = acc[:, :10] @ x + acc[:, 10:] @ v
                    x = Ad @ x + Bd @ v
                    out[k * fine + j] = (y0, acc[:, :10] @ x + acc[:, 10:] @ v)
            return out

        # Affine in the forces; by time invariance the response to a force held in interval
        # k is the response to one held in interval 0, shifted by k intervals.
        zero = trajectory(np.zeros((n_int, 2)))
        w = np.sqrt(np.tile(weights, n_int * fine * 2) * 0.5 * hf / t_end)
        G = np.zeros((n_int * fine * 2 * 4, 2 * n_int))
        for i in range(2):
            unit = np.zeros((n_int, 2))
            unit[0, i] = 1.0
            single = (trajectory(unit) - zero).reshape(n_int * fine, 8)
            for k in range(n_int):
                shifted = np.zeros_like(single)
                shifted[k * fine:] = single[: (n_int - k) * fine]
                G[:, 2 * k + i] = shifted.reshape(-1) * w
        y0 = zero.reshape(-1) * w
        u, *_ = np.linalg.lstsq(G, -y0, rcond=None)
        return float(((G @ u + y0) ** 2).sum()), u.reshape(n_int, 2)

    # The trapezoid rule's error falls as the step squared: Richardson's extrapolation of
    # the two grids is the exact cost's optimum.
    f5, _ = least_squares(5)
    f10, forces = least_squares(10)
    assert abs(f10 - r.f_star) < 0.5 * abs(f5 - r.f_star)
    assert r.f_star == pytest.approx(f10 + (f10 - f5) / 3, rel=1e-4)
    peak = np.abs(forces).max()
    for i, axle in enumerate(("front", "rear")):
        np.testing.assert_allclose(r[f"{axle}_force"], forces[:, i], atol=0.02 * peak)


def test_linearisation_takes_a_half_car():
    h = qvm_rs.HalfCar(mass=640.0, pitch_inertia=700.0, a=1.1, b=1.4)
    A, B = qvm_rs.linearisation("passive-linear", vehicle=h)
    want_a, want_b = hand_built(h)
    np.testing.assert_allclose(A, want_a, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(B, want_b, rtol=1e-12, atol=1e-9)
    A, _ = qvm_rs.linearisation("active", vehicle=h, bs=1000.0, bu=2000.0)
    assert A.shape == (8, 8)
    with pytest.raises(ValueError, match="system"):
        qvm_rs.linearisation("semi-active", vehicle=h)


def test_compare_laws_tunes_each_law_on_both_axles_under_the_rattle_space():
    rows = qvm_rs.compare_laws(vehicle=qvm_rs.HalfCar(), laws=["skyhook-clipped"], progress=False)
    assert [(r["law"], r["system"]) for r in rows] == [
        ("passive", "passive"), ("skyhook-clipped", "semi-active"), ("clairvoyant", "active")]
    passive, optimum = rows[0], rows[-1]
    assert (passive["law"], optimum["law"], optimum["gap_closed"]) == ("passive", "clairvoyant", 1.0)
    # The passive row is the half car's own objective, and its peak travel is the limit.
    assert passive["f"] == pytest.approx(qvm_rs.objective("passive", vehicle=qvm_rs.HalfCar()), rel=1e-9)
    limit = passive["max_suspension_travel_m"]
    assert set(rows[1]["parameters"]) == {"front_bs", "rear_bs"}
    for r in rows[1:-1]:
        assert r["f"] > optimum["f"], r
        if r["feasible"]:
            assert r["max_suspension_travel_m"] <= limit * (1 + 1e-9), r
            assert r["gap_closed"] == pytest.approx((passive["f"] - r["f"]) / (passive["f"] - optimum["f"]))


@pytest.mark.parametrize("kw", [{"plants": ["linear"]}, {"c_box_max": 9000.0}])
def test_compare_laws_refuses_what_only_the_quarter_car_has(kw):
    with pytest.raises(ValueError, match="quarter car"):
        qvm_rs.compare_laws(vehicle=qvm_rs.HalfCar(), **kw)


def test_compare_laws_applies_a_fixed_damper_range_to_both_axles():
    # skyhook-on-off has nothing to tune: its row is the half car's run on the range given.
    hc = qvm_rs.HalfCar()
    rows = qvm_rs.compare_laws(vehicle=hc, laws=["skyhook-on-off"], c_min=500.0, c_max=3000.0, progress=False)
    row = rows[1]
    own = qvm_rs.objective("semi-active", vehicle=hc, law="skyhook-on-off", c_min=500.0, c_max=3000.0)
    assert row["f"] == pytest.approx(own, rel=1e-9)
    default = qvm_rs.objective("semi-active", vehicle=hc, law="skyhook-on-off")
    assert abs(own - default) > 1e-3 * default
