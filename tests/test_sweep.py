"""Sweeps: the same numbers as single runs, in process and on a Dask cluster, bit for bit;
pickling of what crosses a process boundary; Pareto fronts; Sobol indices with SALib."""

import pickle

import numpy as np
import pytest
import qvm_rs

GAINS = {"bs": [0.0, 1000.0, 2500.0], "bu": [500.0, 2800.0]}


def test_a_gain_sweep_is_the_objective_grid_in_any_thread_count():
    one = qvm_rs.sweep(GAINS, ["f", "nfev"], system="active", threads=1)
    two = qvm_rs.sweep(GAINS, ["f", "nfev"], system="active", threads=2)
    np.testing.assert_array_equal(one["f"], two["f"])
    grid = qvm_rs.objective_grid("active", GAINS["bs"], GAINS["bu"])
    np.testing.assert_array_equal(one["f"], grid.ravel())
    assert list(one["bs"]) == [0, 0, 1000, 1000, 2500, 2500] and one.success.all()
    df = one.to_pandas()
    assert list(df.columns) == ["bs", "bu", "f", "nfev", "status"] and len(df) == 6
    # An explicit design gives the same rows as the grid.
    points = [{"bs": b, "bu": u} for b in GAINS["bs"] for u in GAINS["bu"]]
    np.testing.assert_array_equal(qvm_rs.sweep(points, ["f"], system="active")["f"], one["f"])


def test_road_law_and_vehicle_parameters_apply_and_failures_are_nan_rows():
    r = qvm_rs.sweep({"class": ["A", "C", "E"]}, ["a_w"], system="semi-active", road=qvm_rs.Iso8608Road(length=80.0))
    assert np.all(np.diff(r["a_w"]) > 0)
    m = qvm_rs.comfort(qvm_rs.simulate("semi-active", road=qvm_rs.Iso8608Road("C", length=80.0)))
    assert r["a_w"][1] == m["a_w"]
    r = qvm_rs.sweep({"ms": [250.0, 295.0], "law": ["hybrid", "add"]}, ["f"], system="semi-active")
    assert r["f"][3] == qvm_rs.objective("semi-active", law="add")
    failed = qvm_rs.sweep({"bs": [100.0, 200.0]}, ["f", "a_w"], system="active", max_steps=20)
    assert np.all(np.isnan(failed["f"])) and not failed.success.any() and "steps" in failed.status[0]
    # A failing point among good ones: NaN with its status, and the rest complete and right.
    mixed = qvm_rs.sweep({"system": ["active", "active-printed-sign", "semi-active"]}, ["f"])
    assert list(mixed.success) == [True, False, True] and np.isnan(mixed["f"][1])
    assert "diverged" in mixed.status[1]
    assert mixed["f"][2] == qvm_rs.objective("semi-active")


@pytest.mark.parametrize("params, metrics, run, error, word", [
    ({"mass": [1.0]}, ["f"], {}, ValueError, "mass"),
    ({"blend": [0.5]}, ["f"], {"system": "active"}, ValueError, "blend"),
    ({"bs": [1.0]}, ["speed"], {}, ValueError, "speed"),
    ({"class": ["A"]}, ["f"], {}, ValueError, "class"),
    ({"bs": [True]}, ["f"], {}, TypeError, "bs"),
    ({"ms": [-1.0]}, ["f"], {}, ValueError, "ms"),
    ([{"bs": 1.0}, {"bu": 2.0}], ["f"], {}, ValueError, "params[1]"),
    ("bs", ["f"], {}, TypeError, "params"),
    # Sizes: refused up front, before a point is built (a 10^10-point grid, an empty one).
    ({"bs": np.zeros(100000), "bu": np.zeros(100000)}, ["f"], {}, ValueError, "at most 16777216"),
    ({}, ["f"], {}, ValueError, "no axes"),
    # Settings that would be ignored, and a client that is not one.
    ({"bs": [1.0]}, ["f"], {"chunk_size": 10}, ValueError, "chunk_size"),
    ({"bs": [1.0]}, ["f"], {"client": "tcp://x"}, TypeError, "client"),
    # A comfort metric on an output too coarse for its weighting: refused up front.
    ({"bs": [1.0]}, ["a_w"], {"dt_out": 0.01}, ValueError, "dt_out"),
])
def test_bad_sweeps_are_refused_naming_the_input(params, metrics, run, error, word):
    with pytest.raises(error, match=word.replace("[", r"\[").replace("]", r"\]")):
        qvm_rs.sweep(params, metrics, **run)


class _FakeClient:
    """Has a client's map and gather, so that only the threads setting is at fault."""

    def map(self, *args, **kwargs):
        raise AssertionError("no task may be sent")

    gather = map


@pytest.mark.parametrize("problem, n, run, error, word", [
    ({"names": ["bs"], "bounds": [[0.0, 1.0]]}, 2**40, {}, ValueError, "at most 16777216"),
    ({"names": ["bs"], "bounds": [[0.0, 1.0]]}, 15, {}, ValueError, "power of 2"),
    ({"names": ["bs", "bs"], "bounds": [[0.0, 1.0], [0.0, 2.0]]}, 8, {}, ValueError, "more than once"),
    ({"names": ["bs"], "bounds": [[1.0, 0.0]]}, 8, {}, ValueError, "lower < upper"),
    ({"names": ["bs"], "bounds": [["a", 1.0]]}, 8, {}, TypeError, "bounds"),
    ({"names": ["mass"], "bounds": [[0.0, 1.0]]}, 8, {}, ValueError, "mass"),
    ({"names": ["bs"], "bounds": [[0.0, 1.0]]}, 8, {"client": _FakeClient(), "threads": 2}, ValueError, "threads"),
])
def test_bad_sensitivity_studies_are_refused_before_any_run(problem, n, run, error, word):
    pytest.importorskip("SALib")
    with pytest.raises(error, match=word):
        qvm_rs.sensitivity(problem, "f", n, system="active", **run)


def test_every_public_class_and_the_exceptions_pickle():
    sim = qvm_rs.simulate("semi-active", dt_out=0.01)
    for obj in [sim, qvm_rs.optimize("active", start=(2500, 1400), max_iterations=3),
                qvm_rs.clairvoyant(t_end=1.0, dt=0.01, travel_limit=None)]:
        back = pickle.loads(pickle.dumps(obj))
        assert type(back) is type(obj) and repr(back) == repr(obj)
    np.testing.assert_array_equal(pickle.loads(pickle.dumps(sim)).body_acceleration, sim.body_acceleration)
    public = [getattr(qvm_rs, n) for n in qvm_rs.__all__ if isinstance(getattr(qvm_rs, n), type)]
    assert {c.__name__ for c in public} >= {"Vehicle", "DoubleBump", "Iso8608Road", "SweepResult"}
    for exc in [ValueError("invalid ms = -1: must be positive"), TypeError("bs must be a real number"),
                RuntimeError("the simulation failed")]:
        back = pickle.loads(pickle.dumps(exc))
        assert type(back) is type(exc) and str(back) == str(exc)
    for make in [lambda: qvm_rs.simulate("passive", ms=-1.0), lambda: qvm_rs.simulate("active", bs="1")]:
        with pytest.raises((ValueError, TypeError)) as err:
            make()
        back = pickle.loads(pickle.dumps(err.value))
        assert str(back) == str(err.value)


def test_what_crosses_a_process_boundary_pickles():
    for obj in [qvm_rs.Flat(), qvm_rs.DoubleBump(height2=0.2), qvm_rs.CosineBump(0.1, 1.0, 0.3),
                qvm_rs.Bumps([(0.1, 0.5, 0.2), (0.05, 1.0, 0.3)]), qvm_rs.Sine(0.2, 3.0, 0.1),
                qvm_rs.Iso8608Road("D", 10.0, 80.0, seed=4), qvm_rs.ProfileRoad([0, 1, 2], [0, 0.1, 0], 5.0, speed_end=8.0),
                qvm_rs.Vehicle(ms=300.0)]:
        back = pickle.loads(pickle.dumps(obj))
        assert type(back) is type(obj) and repr(back) == repr(obj)
        if isinstance(obj, qvm_rs.Road):
            t = np.linspace(0, 3, 41)
            np.testing.assert_array_equal(back.height(t), obj.height(t))
    r = qvm_rs.sweep({"bs": [1.0, 2.0]}, ["f"], system="active")
    back = pickle.loads(pickle.dumps(r))
    np.testing.assert_array_equal(back["f"], r["f"])


@pytest.mark.parametrize("processes", [True, False])
def test_a_dask_cluster_gives_the_same_sweep_bit_for_bit(processes):
    distributed = pytest.importorskip("distributed")
    params = {"bs": np.linspace(0, 5000, 6), "bu": [500.0, 2800.0]}
    run = {"system": "semi-active", "road": qvm_rs.Iso8608Road(length=40.0)}
    local = qvm_rs.sweep(params, ["f", "a_w", "nfev"], **run)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=processes,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        chunks = []
        remote = qvm_rs.sweep(params, ["f", "a_w", "nfev"], client=client, chunk_size=5,
                              progress=lambda *a: chunks.append(a), **run)
        # 12 points in chunks of 5: three tasks, each reported as it is done.
        assert chunks == [(1, 3, "chunks"), (2, 3, "chunks"), (3, 3, "chunks")]
        with pytest.raises(ValueError, match="point 1"):
            qvm_rs.sweep({"ms": [-1.0]}, ["f"], client=client)
        # A setting given for every point need reach only one of the whole sweep, not of each
        # chunk; one that reaches none is refused before any chunk is sent.
        mixed = qvm_rs.sweep({"system": ["passive", "active"]}, ["f"], client=client, chunk_size=1, bs=100.0)
        # A half car's sweep crosses to the workers with its vehicle and seat.
        half = {"vehicle": qvm_rs.HalfCar(a=1.0, b=1.4), "seat": 0.3, "system": "semi-active"}
        half_remote = qvm_rs.sweep({"bs": [300.0, 2000.0, 4000.0]}, ["f", "a_w", "max_travel"], client=client,
                                   chunk_size=2, **half)
        with pytest.raises(ValueError, match="bs: reaches no point"):
            qvm_rs.sweep({"system": ["passive"]}, ["f"], client=client, bs=100.0)
    np.testing.assert_array_equal(mixed["f"], qvm_rs.sweep({"system": ["passive", "active"]}, ["f"], bs=100.0)["f"])
    half_local = qvm_rs.sweep({"bs": [300.0, 2000.0, 4000.0]}, ["f", "a_w", "max_travel"], **half)
    assert list(half_remote.metrics) == ["f", "a_w", "front_max_travel", "rear_max_travel"]
    for m in half_local.metrics:
        np.testing.assert_array_equal(half_remote.metrics[m], half_local.metrics[m])
    for m in local.metrics:
        np.testing.assert_array_equal(remote.metrics[m], local.metrics[m])
    assert list(remote.status) == list(local.status)


def test_the_settings_given_for_every_point_reach_the_points_they_fit_or_are_refused():
    f = lambda params, **run: qvm_rs.sweep(params, ["f"], **run)["f"]
    # A law axis keeps the given parameters of the laws that have them.
    assert f({"law": ["hybrid", "add"]}, system="semi-active", blend=0.9)[0] == \
        f({"blend": [0.9]}, system="semi-active", law="hybrid")[0]
    assert f({"law": ["skyhook", "lqr"]}, bs=100.0)[0] == f({"bs": [100.0]})[0]
    assert f({"law": ["skyhook", "add"]}, system="semi-active", c_max=5000.0)[1] == \
        f({"c_max": [5000.0]}, system="semi-active", law="add")[0]
    for params, run, name in [
        ({"system": ["passive"]}, {"bs": 100.0}, "bs"),
        ({"law": ["skyhook", "add"]}, {"system": "semi-active", "law": "add"}, "law"),
        ({"law": ["skyhook"]}, {"system": "semi-active", "c_max": 5000.0}, "c_max"),
        ({"bs": [1.0, 2.0]}, {"bs": 100.0}, "bs"),
        ({"ms": [250.0]}, {"blend": 0.5}, "blend"),
        ({"law": ["add", "skyhook"]}, {"system": "semi-active", "blend": 0.5}, "blend"),
    ]:
        with pytest.raises(ValueError, match=f"invalid {name}: reaches no point"):
            qvm_rs.sweep(params, ["f"], **run)


def test_a_hand_made_set_has_its_known_front():
    a = np.array([1.0, 2.0, 3.0, 2.0, 4.0, 1.0, 2.5])
    b = np.array([5.0, 3.0, 1.0, 4.0, 1.0, 6.0, 3.0])
    fake = qvm_rs.SweepResult(params={"k": np.arange(7.0)}, metrics={"a": a, "b": b},
                              status=np.array(["success"] * 7, dtype=object))
    # (1, 5), (2, 3) and (3, 1) are the front; (2, 4), (4, 1), (1, 6), (2.5, 3) are dominated.
    assert list(qvm_rs.pareto(fake, ["a", "b"])["k"]) == [0.0, 1.0, 2.0]


def test_the_pareto_front_is_exactly_the_non_dominated_points():
    rng = np.random.default_rng(3)
    f = rng.random((60, 2))
    fake = qvm_rs.SweepResult(params={"k": np.arange(60.0)}, metrics={"a": f[:, 0], "b": f[:, 1]},
                              status=np.array(["success"] * 60, dtype=object))
    front = qvm_rs.pareto(fake, ["a", "b"])
    kept = set(front["k"].astype(int))
    dominated = lambda i: any(np.all(f[j] <= f[i]) and np.any(f[j] < f[i]) for j in range(60))
    assert kept == {i for i in range(60) if not dominated(i)}
    assert np.all(np.diff(front["a"]) >= 0)
    # On a real sweep: the passive damping trade-off between comfort and road holding.
    r = qvm_rs.sweep({"csh1": np.linspace(500, 8000, 12)}, ["a_w", "tire_load_ratio"], system="passive",
                     road=qvm_rs.Iso8608Road(length=60.0))
    front = qvm_rs.pareto(r)
    assert 1 <= len(front) <= len(r)
    with pytest.raises(ValueError, match="f"):
        qvm_rs.pareto(r, ["f"])


def test_sobol_indices_find_the_parameter_that_matters():
    pytest.importorskip("SALib")
    problem = {"names": ["ms", "alpha"], "bounds": [[250.0, 350.0], [1.0, 10.0]]}
    s = qvm_rs.sensitivity(problem, "a_w", n=32, system="passive", road=qvm_rs.Iso8608Road(length=40.0))
    # a_w does not depend on the objective's weight at all: the body mass alone drives it.
    assert s["ST"][0] > 0.95 and abs(s["ST"][1]) < 0.05 and abs(s["S1"][1]) < 0.05
    with pytest.raises(ValueError, match="power of 2"):
        qvm_rs.sensitivity(problem, "a_w", n=30)


@pytest.mark.parametrize("law, params", [("skyhook", {}), ("skyhook", {"bs": 3000.0, "bu": 200.0}),
                                         ("groundhook", {}), ("hybrid", {"blend": 0.8}),
                                         ("lqr", {}), ("lqr", {"q_tire": 1e5, "r_force": 1e-3})])
def test_every_linear_law_passes_through_the_invariant_point(law, params):
    # Hedrick & Butsuen: the suspension force is internal, so at w = sqrt(k_t / m_u) the body's
    # transmissibility is m_u / m_s and its acceleration gain k_t / m_s, whatever the law.
    v = qvm_rs.Vehicle()
    a, b = qvm_rs.linearisation("active", law=law, **params)
    w = np.sqrt(v.kt1 / v.mu)
    z = np.linalg.solve(1j * w * np.eye(4) - a, b)
    assert abs(abs(z[0]) - v.mu / v.ms) < 1e-9 * v.mu / v.ms
    assert abs(abs(w**2 * z[0]) - v.kt1 / v.ms) < 1e-9 * v.kt1 / v.ms
    # And off that frequency the law matters.
    z2 = np.linalg.solve(1j * 2 * w * np.eye(4) - a, b)
    passive = qvm_rs.linearisation("passive")
    z3 = np.linalg.solve(1j * 2 * w * np.eye(4) - passive[0], passive[1])
    assert abs(abs(z2[0]) - abs(z3[0])) > 1e-6


def test_long_calls_report_progress():
    steps = []
    r = qvm_rs.sweep({"bs": np.linspace(0, 3000, 600)}, ["f"], progress=lambda *a: steps.append(a))
    # One report per block of the core's, the last at every point done.
    assert steps[-1] == (600, 600, "points") and [s[0] for s in steps] == sorted(s[0] for s in steps)
    assert len(r) == 600
    seen = []
    qvm_rs.clairvoyant(t_end=0.5, dt=0.01, progress=lambda *a: seen.append(a))
    assert [s[:2] for s in seen] == [(0, 1), (1, 1)] and seen[1][2].startswith("f* = ")
    with pytest.raises(TypeError, match="progress"):
        qvm_rs.sweep({"bs": [1.0]}, ["f"], progress=3)


def test_sweep_checks_what_its_runs_read_before_any_run():
    # A law's own check is an input error before any run, not a numerical failure per point.
    with pytest.raises(ValueError, match="blend = 1.5"):
        qvm_rs.sweep({"gain": [1.0, 2.0]}, ["f"], law="hybrid", blend=1.5)
    # A vehicle parameter no point's run reads would give the same row at every value.
    with pytest.raises(ValueError, match="ks: no point's run reads it"):
        qvm_rs.sweep({"ks": [1000.0, 50000.0]}, ["f"])
    with pytest.raises(ValueError, match="alpha weighs the wheel acceleration"):
        qvm_rs.optimize("active", objective="weighted", alpha=50.0)
    with pytest.raises(ValueError, match="airborne_time measures the flights of a unilateral tire"):
        qvm_rs.sweep({"bs": [1.0]}, ["airborne_time"])
    flights = qvm_rs.sweep({"kt": [40000.0]}, ["airborne_time"], system="passive-linear", tire_contact="unilateral",
                           vehicle=qvm_rs.Vehicle(ms=150.0))
    assert flights["airborne_time"][0] > 0.0
    with pytest.raises(ValueError, match="metric: f is named twice"):
        qvm_rs.sweep({"bs": [1.0]}, ["f", "f"])
    # A point that names nothing would be no column of the batch: it is refused, not dropped.
    with pytest.raises(ValueError, match="params\\[0\\] names no parameter"):
        qvm_rs.sweep([{}], ["f"], system="passive")
    with pytest.raises(TypeError, match="progress must be a callable progress"):
        qvm_rs.sweep({"bs": [1.0]}, ["f"], progress=lambda done: None)
    # Progress moves during a small sweep too (blocks of 16 points at least).
    steps = []
    qvm_rs.sweep({"bs": np.linspace(0, 3000, 40)}, ["f"], progress=lambda *a: steps.append(a))
    assert [s[0] for s in steps] == [16, 32, 40]


def test_a_dataframe_of_points_keeps_its_index():
    pd = pytest.importorskip("pandas")
    design = pd.DataFrame({"bs": [0.0, 1000.0, 3000.0]}, index=[5, 7, 9])
    r = qvm_rs.sweep(design, ["f", "max_travel"], system="active")
    assert list(r.to_pandas().index) == [5, 7, 9]
    front = qvm_rs.pareto(r, ["f", "max_travel"])
    assert set(front.to_pandas().index) <= {5, 7, 9}


def test_a_half_car_sweep_is_its_runs_point_by_point():
    h = qvm_rs.HalfCar(mass=620.0, a=1.1, b=1.3)
    points = {"bs": [400.0, 2600.0], "ks1": [15302.0, 21000.0]}
    r = qvm_rs.sweep(points, ["f", "a_w", "max_travel", "device_energy"], system="semi-active", vehicle=h,
                     seat=0.4, threads=2)
    assert list(r.metrics) == ["f", "a_w", "front_max_travel", "rear_max_travel", "front_device_energy",
                               "rear_device_energy"]
    for k, (bs, ks1) in enumerate(zip(r.params["bs"], r.params["ks1"])):
        axles = {"ks1": float(ks1)}
        v = qvm_rs.HalfCar(mass=620.0, a=1.1, b=1.3, front=axles, rear=axles)
        run = qvm_rs.simulate("semi-active", vehicle=v, bs=float(bs), seat=0.4)
        assert r["f"][k] == run.objective
        assert r["a_w"][k] == pytest.approx(run.seat["a_w_vertical"], rel=1e-12)
        for i, axle in enumerate(("front", "rear")):
            assert r[f"{axle}_max_travel"][k] == np.abs(run[f"{axle}_suspension_travel"]).max()
    # The body's keys are a model with a body's; speed and seat are refused on a quarter car.
    for call, says in [(lambda: qvm_rs.sweep({"mass": [500.0]}, ["f"]), "sweep it on a model with a body"),
                       (lambda: qvm_rs.sweep({"bs": [1.0]}, ["f"], system="active", seat=0.2), "seat"),
                       (lambda: qvm_rs.sweep({"bs": [1.0]}, ["f", "max_travel"], vehicle=h, seat=0.2),
                        "seat: places the seat of the comfort metrics"),
                       (lambda: qvm_rs.sweep({"ms": [300.0]}, ["f"], vehicle=h), "ms"),
                       (lambda: qvm_rs.sweep({"bs": [1.0]}, ["f"], vehicle=h, y0=[0.01, 0, 0, 0]), "y0"),
                       (lambda: qvm_rs.sweep({"bs": [1.0]}, ["f"], vehicle=h, plant="linear"), "plant")]:
        with pytest.raises(ValueError, match=says):
            call()


def test_a_half_car_sweeps_each_axle_on_its_own():
    h = qvm_rs.HalfCar()
    r = qvm_rs.sweep({"front_bs": [500.0, 2500.0], "rear_bs": [500.0, 2500.0]}, ["f"], system="active", vehicle=h)
    both = qvm_rs.sweep({"bs": [500.0, 2500.0]}, ["f"], system="active", vehicle=h)
    # Equal gains on the two axles are the gain of both; unequal ones differ from either.
    assert r["f"][0] == both["f"][0] and r["f"][3] == both["f"][1]
    assert len({*r["f"]}) == 4
    with pytest.raises(ValueError, match="front axle's bs"):
        qvm_rs.sweep({"front_bs": [1.0]}, ["f"], system="active")
