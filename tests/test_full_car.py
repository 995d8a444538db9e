"""The full car in Python: one road under both tracks gives the half car's numbers without
roll, a road under one track rolls it and its mirror rolls it back, the vehicle's keys apply
at the corners they name, and the CLI prints the same numbers."""

import csv
import io
import pickle
import subprocess

import numpy as np
import pytest
import qvm_rs
from test_api import _cli


def test_both_tracks_give_the_half_cars_numbers_and_no_roll():
    full = qvm_rs.simulate_model("full-car", "semi-active")
    assert full.success and len(full) == 4865
    np.testing.assert_array_equal(full["roll_rad"], 0.0)
    np.testing.assert_array_equal(full["front_left_tire_force_N"], full["front_right_tire_force_N"])
    # Switching alike on both sides, as mirror corners must.
    assert full.report["front_left"]["switches"] == full.report["front_right"]["switches"] > 0
    # The objective is the mean of the corners': the half car's of half the body.
    f_full = qvm_rs.objective("active", model="full-car")
    f_half = qvm_rs.objective("active", model="half-car")
    assert f_full == pytest.approx(f_half, rel=1e-4)


def test_a_road_under_one_track_rolls_the_car_and_its_mirror_rolls_it_back():
    left = qvm_rs.simulate("semi-active", model="full-car", track="left")
    right = qvm_rs.simulate("semi-active", model="full-car", track="right")
    assert left["roll_rad"].max() > 1e-3
    np.testing.assert_array_equal(left["front_right_road_m"], 0.0)
    np.testing.assert_allclose(left["roll_rad"], -right["roll_rad"], atol=1e-9)
    np.testing.assert_allclose(left["front_left_tire_force_N"], right["front_right_tire_force_N"], atol=1e-4)
    # The seat's comfort takes the roll, with ISO 2631-1's seat-surface factor 0.63.
    seat = left.report["seat"]
    combined = np.sqrt(seat["a_w_vertical_m_s2"] ** 2 + (0.40 * seat["a_w_pitch_rad_s2"]) ** 2
                       + (0.63 * seat["a_w_roll_rad_s2"]) ** 2)
    assert seat["a_w_roll_rad_s2"] > 0 and seat["a_v_m_s2"] == pytest.approx(combined, rel=1e-12)


def test_the_right_track_lies_the_track_offset_behind():
    # The double bump at its own speed: 2 m behind, the right wheels meet each bump 2 / v later.
    r = qvm_rs.simulate_model("full-car", "passive", track_offset=2.0)
    left, right, t = r["front_left_road_m"], r["front_right_road_m"], r.t
    first = t[np.argmax(left > 0)]
    assert t[np.argmax(right > 0)] > first
    assert np.abs(r["roll_rad"]).max() > 1e-3
    with pytest.raises(ValueError, match="track_offset"):
        qvm_rs.simulate_model("full-car", track="left", track_offset=1.0)
    with pytest.raises(ValueError, match="track_offset"):
        qvm_rs.simulate(track_offset=1.0)


def test_a_profile_of_two_tracks_runs_each_under_its_wheels(tmp_path):
    x = np.arange(0.0, 40.25, 0.25)

    def bump(height, start):
        inside = (x >= start) & (x < start + 5.0)
        return np.where(inside, 0.5 * height * (1 - np.cos(2 * np.pi * (x - start) / 5.0)), 0.0)

    zl, zr = bump(0.02, 5.0), bump(-0.03, 20.0)
    left = qvm_rs.road("measured", profile=(x, zl), speed=10.0)
    right = qvm_rs.road("measured", profile=(x, zr), speed=10.0)
    r = qvm_rs.simulate_model("full-car", "passive", road=left, road_right=right)
    assert r["front_left_road_m"].max() == pytest.approx(0.02, abs=1e-4)
    assert r["front_right_road_m"].min() == pytest.approx(-0.03, abs=1e-4)
    with pytest.raises(ValueError, match="two tracks"):
        qvm_rs.simulate(road=left, road_right=right)
    with pytest.raises(TypeError, match="road_right"):
        qvm_rs.simulate_model("full-car", road_right="flat")
    # The CLI reads the two tracks from one file's columns and gives the same numbers.
    path = tmp_path / "two.csv"
    path.write_text("distance_m,left_height_m,right_height_m\n"
                    + "".join(f"{d!r},{a!r},{b!r}\n" for d, a, b in zip(x.tolist(), zl.tolist(), zr.tolist())))
    out = subprocess.run([_cli(), "simulate", "--model", "full-car", "--system", "passive", "--road", "measured",
                          "--profile", str(path), "--speed", "10"], check=True, capture_output=True, text=True).stdout
    rows = list(csv.reader(io.StringIO(out)))
    np.testing.assert_array_equal(np.array(rows[1:], dtype=float), r.values)


def test_vehicle_keys_apply_at_the_corners_they_name():
    base = qvm_rs.simulate_model("full-car", "passive", dt_out=0.01)
    rear = qvm_rs.simulate_model("full-car", "passive", dt_out=0.01, vehicle={"rear": {"ks1": 30000.0}})
    one = qvm_rs.simulate_model("full-car", "passive", dt_out=0.01, vehicle={"rear_left": {"ks1": 30000.0}})
    front = qvm_rs.simulate_model("full-car", "passive", dt_out=0.01, vehicle={"front": {"ks1": 30000.0}})
    assert not np.array_equal(front["front_left_suspension_travel_m"], base["front_left_suspension_travel_m"])
    np.testing.assert_array_equal(front["front_left_suspension_travel_m"], front["front_right_suspension_travel_m"])
    assert not np.array_equal(rear["rear_left_suspension_travel_m"], base["rear_left_suspension_travel_m"])
    np.testing.assert_array_equal(rear["rear_left_suspension_travel_m"], rear["rear_right_suspension_travel_m"])
    # One corner's stiffer spring rolls the body.
    assert np.abs(one["roll_rad"]).max() > 0
    with pytest.raises(ValueError, match="ms"):
        qvm_rs.simulate_model("full-car", vehicle={"ms": 300.0})
    with pytest.raises(ValueError, match="middle"):
        qvm_rs.simulate_model("full-car", vehicle={"middle": {"ks1": 1.0}})


def test_what_a_model_does_not_have_is_refused_naming_it():
    with pytest.raises(TypeError, match="dict of its keys"):
        qvm_rs.simulate(model="full-car", vehicle=qvm_rs.HalfCar())
    with pytest.raises(ValueError, match="invalid track"):
        qvm_rs.simulate(track="left")
    with pytest.raises(ValueError, match="two tracks"):
        qvm_rs.simulate(vehicle=qvm_rs.HalfCar(), seat_y=0.2)
    with pytest.raises(ValueError, match="seat_y"):
        qvm_rs.objective("active", model="full-car", seat_y=0.2)
    with pytest.raises(ValueError, match="seat_y"):
        qvm_rs.simulate_model("full-car", seat_y=5.0)


def test_the_generic_run_is_the_half_cars_own_and_the_clis():
    # The door's run of the half car gives the numbers of its own result, bit for bit.
    door = qvm_rs.simulate_model("half-car", "semi-active")
    own = qvm_rs.simulate("semi-active", vehicle=qvm_rs.HalfCar())
    assert door.columns == own.columns
    np.testing.assert_array_equal(door.values, own.to_pandas().to_numpy())
    out = subprocess.run([_cli(), "simulate", "--model", "full-car", "--system", "active", "--track", "right",
                          "--dt-out", "0.01"], check=True, capture_output=True, text=True).stdout
    rows = list(csv.reader(io.StringIO(out)))
    r = qvm_rs.simulate_model("full-car", "active", track="right", dt_out=0.01)
    assert rows[0] == list(r.columns)
    np.testing.assert_array_equal(np.array(rows[1:], dtype=float), r.values)


def test_a_sweep_runs_the_full_car_through_the_door():
    r = qvm_rs.sweep({"arb_front": [0.0, 30000.0]}, ["f", "a_w", "max_travel"], model="full-car", system="passive",
                     track="left", seat_y=0.3)
    assert list(r.metrics) == ["f", "a_w", "front_left_max_travel", "front_right_max_travel", "rear_left_max_travel",
                               "rear_right_max_travel"]
    for k, bar in enumerate((0.0, 30000.0)):
        own = qvm_rs.simulate_model("full-car", "passive", track="left", seat_y=0.3, vehicle={"arb_front": bar})
        assert r.metrics["f"][k] == own.report["run"]["objective"]
        assert r.metrics["a_w"][k] == own.report["seat"]["a_w_vertical_m_s2"]
        assert r.metrics["rear_left_max_travel"][k] == own.report["rear_left"]["peak_travel_m"]
    # Two tracks' keywords need the model with two, and a model takes its own vehicle.
    with pytest.raises(ValueError, match="invalid track: applies to a model with two tracks"):
        qvm_rs.sweep({"bs": [900.0]}, track="left")
    with pytest.raises(TypeError, match="vehicle"):
        qvm_rs.sweep({"bs": [900.0]}, model="full-car", vehicle=qvm_rs.HalfCar())
    # A FullCar vehicle implies the model.
    car = qvm_rs.sweep({"bs": [900.0]}, system="active", vehicle=qvm_rs.FullCar())
    assert car.metrics["f"][0] == qvm_rs.objective("active", bs=900.0, model="full-car")


def test_a_full_car_sweep_takes_one_axles_law_parameter():
    r = qvm_rs.sweep({"front_bs": [300.0, 3000.0], "rear_bs": [300.0, 3000.0]}, ["f"], model="full-car",
                     system="active")
    same = qvm_rs.sweep({"bs": [300.0, 3000.0]}, ["f"], model="full-car", system="active")
    # Equal axles are the run-wide gain; unequal ones are not interchangeable (the rear
    # wheels meet the bumps later). Each corner's force follows its axle's gain exactly: the
    # core's test checks it sample by sample.
    assert r.metrics["f"][0] == same.metrics["f"][0] and r.metrics["f"][3] == same.metrics["f"][1]
    assert r.metrics["f"][1] != r.metrics["f"][2]
    with pytest.raises(ValueError, match="front_bs.*applies to no corner"):
        qvm_rs.sweep({"front_bs": [300.0]}, ["f"], model="full-car", system="passive")


def test_an_axle_or_corner_may_take_its_own_law_parameter():
    r = qvm_rs.simulate_model("full-car", "active", corner_params={"front": {"bs": 300.0}, "rear_left": {"bs": 3000.0}})
    # Each corner's actuator force is the skyhook of its own gain, sample by sample.
    for corner, bs in [("front_left", 300.0), ("front_right", 300.0), ("rear_left", 3000.0), ("rear_right", 841.0)]:
        want = -bs * r[f"{corner}_body_velocity_m_s"] + 2512.0 * r[f"{corner}_wheel_velocity_m_s"]
        np.testing.assert_array_equal(r[f"{corner}_device_force_N"], want)
    # The same through a sweep's axle axes, and the half car's axles take it too.
    s = qvm_rs.sweep({"front_bs": [300.0], "rear_bs": [3000.0]}, ["f"], model="full-car", system="active")
    both = qvm_rs.simulate_model("full-car", "active", corner_params={"front": {"bs": 300.0}, "rear": {"bs": 3000.0}})
    assert s.metrics["f"][0] == both.report["run"]["objective"]
    half = qvm_rs.simulate("active", vehicle=qvm_rs.HalfCar(), corner_params={"rear": {"bu": 100.0}})
    assert half.objective != qvm_rs.simulate("active", vehicle=qvm_rs.HalfCar()).objective
    for bad, error, says in [({"middle": {"bs": 1.0}}, ValueError, "middle"),
                             ({"front": {"bs": "x"}}, TypeError, r"corner_params\['front'\]\['bs'\]"),
                             ({"front": 3}, TypeError, r"corner_params\['front'\]"),
                             ({"front": {"blend": 0.3}}, ValueError, "corner_params")]:
        with pytest.raises(error, match=says):
            qvm_rs.simulate_model("full-car", "active", corner_params=bad)
    with pytest.raises(ValueError, match="applies to no corner"):
        qvm_rs.simulate_model("full-car", "passive", corner_params={"front": {"bs": 1.0}})
    with pytest.raises(ValueError, match="corner_params"):
        qvm_rs.simulate("active", corner_params={"front": {"bs": 1.0}})
    # A search or grid sets every corner's parameters itself: it refuses them.
    with pytest.raises(ValueError, match="corner_params.*start"):
        qvm_rs.optimize("active", model="full-car", corner_params={"front": {"bs": 1.0}})
    with pytest.raises(ValueError, match="corner_params: the grid"):
        qvm_rs.objective_grid("active", [100.0], [100.0], model="full-car", corner_params={"front": {"bs": 1.0}})
    for bad, says in [({"front": {"bs": 300.0}, "front_left": {"bs": -1.0}}, r"corner_params\['front_left'\]\['bs'\] = -1"),
                      ({"front": {"ks1": 1.0}}, "no law's parameter")]:
        with pytest.raises(ValueError, match=says):
            qvm_rs.simulate_model("full-car", "active", corner_params=bad)


def test_each_corner_may_run_its_own_system_and_law():
    every = {c: "sh-add" for c in ("front_left", "front_right", "rear_left", "rear_right")}
    own = qvm_rs.simulate_model("full-car", "semi-active", corner_law=every)
    same = qvm_rs.simulate_model("full-car", "semi-active", law="sh-add")
    np.testing.assert_array_equal(own.values, same.values)
    # One corner passive, one on its own law: the others keep the run's.
    mixed = qvm_rs.simulate_model("full-car", "semi-active", track="left", law="skyhook-on-off",
                                  corner_system={"front_left": "passive"}, corner_law={"rear_right": "add"})
    assert mixed.success
    assert mixed.report["front_left"]["switches"] == 0
    assert mixed.report["rear_left"]["switches"] > 0
    alone = qvm_rs.simulate_model("full-car", "semi-active", track="left", law="skyhook-on-off")
    assert not np.array_equal(mixed["front_left_device_force_N"], alone["front_left_device_force_N"])
    # A corner the model does not have, a law that does not run on its corner's system, and a
    # model of one axle per law are refused, naming them.
    for kwargs, says in [({"corner_law": {"middle": "add"}}, "middle"),
                         ({"corner_system": {"front_left": "active"}, "corner_law": {"front_left": "add"}},
                          "front_left"),
                         ({"corner_system": {"front_left": 3}}, "corner_system")]:
        with pytest.raises((ValueError, TypeError), match=says):
            qvm_rs.simulate_model("full-car", "semi-active", **kwargs)
    with pytest.raises(ValueError, match="front_left"):
        qvm_rs.simulate_model("half-car", "semi-active", corner_law={"front_left": "add"})
    # A run's law that every corner overrides, and the rear given twice, are refused.
    with pytest.raises(ValueError, match="law: applies to no corner"):
        qvm_rs.simulate_model("full-car", "semi-active", law="add", corner_law=every)
    with pytest.raises(ValueError, match="given twice"):
        qvm_rs.simulate_model("full-car", "semi-active", rear_system="passive", corner_system={"rear": "active"})


def test_a_full_car_vehicle_is_its_keys():
    car = qvm_rs.FullCar(mass=1300.0, arb_front=2e4, ks1=2e4, front_left={"ks1": 2.5e4}, rear={"mu": 45.0})
    # The more specific table wins, whatever the keywords' order.
    assert car == qvm_rs.FullCar(front_left={"ks1": 2.5e4}, rear={"mu": 45.0}, ks1=2e4, arb_front=2e4, mass=1300.0)
    assert (car.corner("front_left").ks1, car.corner("front_right").ks1, car.corner("rear_left").mu) == (2.5e4, 2e4, 45.0)
    # Its ms is the body's static share at the corner.
    assert car.corner("front_left").ms == pytest.approx(1300.0 * car.b / car.wheelbase / 2)
    assert pickle.loads(pickle.dumps(car)) == car
    assert repr(car).startswith("FullCar(mass=1300.0, a=1.2, b=1.2")
    # It implies the full car, and runs as its keys do.
    r = qvm_rs.simulate("passive", vehicle=car, track="left")
    same = qvm_rs.simulate_model("full-car", "passive", track="left", vehicle=car.to_dict())
    np.testing.assert_array_equal(r.values, same.values)
    with pytest.raises(TypeError, match="FullCar"):
        qvm_rs.simulate("passive", model="half-car", vehicle=car)
    with pytest.raises(ValueError, match="'colour': expected one of mass, pitch_inertia"):
        qvm_rs.FullCar(colour=1.0)


def test_the_full_cars_optimum_on_identical_tracks_is_the_half_cars():
    # Symmetric and without anti-roll bars, on the same road under both tracks, each side is
    # the half car with half the body: the best forces at the four corners are the half car's.
    full = qvm_rs.clairvoyant(vehicle=qvm_rs.FullCar(), dt=0.005, travel_limit=0.06)
    half = qvm_rs.clairvoyant(vehicle=qvm_rs.HalfCar(), dt=0.005, travel_limit=0.06)
    assert full.f_star == pytest.approx(half.f_star, rel=1e-7)
    assert full.travel_limit == 0.06 and repr(full).startswith("ModelOptimumResult(f_star=")
    with pytest.raises(ValueError, match="device: the semi-active optimum is the quarter car's"):
        qvm_rs.clairvoyant(vehicle=qvm_rs.FullCar(), device="semi-active")


def test_the_clis_vehicle_key_sets_a_body_or_corner_key_as_python_does():
    # --vehicle-key KEY=VALUE is a vehicle file's key on the command line.
    def f(*args):
        out = subprocess.run([_cli(), "objective", *args], check=True, capture_output=True, text=True).stdout
        return float(out.splitlines()[1].split(",")[-1])

    half = f("--model", "half-car", "--vehicle-key", "mass=600", "--vehicle-key", "front.ks1=30000")
    assert half == qvm_rs.objective("active", vehicle=qvm_rs.HalfCar(mass=600.0, front={"ks1": 30000.0}))
    full = f("--model", "full-car", "--vehicle-key", "roll_inertia=400", "--vehicle-key", "rear_left.ks1=20000")
    assert full == qvm_rs.objective("active", model="full-car",
                                    vehicle={"roll_inertia": 400.0, "rear_left": {"ks1": 20000.0}})
    for args, says in ((["--vehicle-key", "mass=600"], "--vehicle-key mass=... (or the vehicle file's mass): is a half car's key"),
                       (["--model", "half-car", "--vehicle-key", "mass"], "invalid --vehicle-key 'mass': expected KEY=VALUE"),
                       (["--model", "half-car", "--vehicle-key", "mass=heavy"], "its value is not a number"),
                       (["--model", "half-car", "--vehicle-key", "bogus=1"], "unknown vehicle parameter 'bogus'"),
                       # A key no run reads is refused as its flag is (the active car has no k_s).
                       (["--vehicle-key", "ks=60000"], "invalid --vehicle-key ks=...: no run of this command reads it"),
                       (["--model", "half-car", "--vehicle-key", "front.ks=1"],
                        "invalid --vehicle-key front.ks=...: no run of this command reads it")):
        r = subprocess.run([_cli(), "objective", *args], capture_output=True, text=True, check=False)
        assert r.returncode == 2 and says in r.stderr, (args, r.stderr)


def test_a_vehicle_dicts_key_that_no_run_reads_is_refused_naming_it():
    # A dict gives its keys one by one, as the CLI's --vehicle-key does; a FullCar is a whole vehicle.
    with pytest.raises(ValueError, match=r"rear_left\.csh1: no run of this call reads it"):
        qvm_rs.objective("active", model="full-car", vehicle={"rear_left": {"csh1": 1500.0}})
    with pytest.raises(ValueError, match=r"front\.csh2"):
        qvm_rs.simulate_model("full-car", "active", vehicle={"front": {"csh2": 100.0}}, t_end=0.5)
    passive = qvm_rs.objective("passive", model="full-car", vehicle={"rear_left": {"csh1": 1500.0}})
    assert passive != qvm_rs.objective("passive", model="full-car")
    assert qvm_rs.objective("active", model="full-car", vehicle=qvm_rs.FullCar()) > 0
