"""SIMD lanes through the front ends: every width gives the lone runs' bits, in the grid, the
sweep, the Dask path and the CLI; a width where no run can take lanes is refused."""

from __future__ import annotations

import csv
import io
import subprocess

import numpy as np
import pytest
import qvm_rs
from test_api import _cli

BS = np.linspace(0, 5000, 7)
BU = np.linspace(0, 5000, 5)


def test_the_grid_is_the_same_bits_at_every_width():
    alone = qvm_rs.objective_grid("active", BS, BU, lanes=1)
    for lanes in ("auto", 4, 8):
        got = qvm_rs.objective_grid("active", BS, BU, lanes=lanes)
        assert got.tobytes() == alone.tobytes(), lanes
    # ... and each cell is the lone objective.
    assert alone[2, 3] == qvm_rs.objective("active", bs=BS[2], bu=BU[3])


def test_a_sweep_is_the_same_bits_at_every_width():
    params = {"bs": np.linspace(0, 5000, 9), "bu": [500.0, 2512.0, 4000.0], "ms": [250.0, 295.0]}
    alone = qvm_rs.sweep(params, ["f", "nfev"], system="active", lanes=1)
    for lanes in (4, 8):
        got = qvm_rs.sweep(params, ["f", "nfev"], system="active", lanes=lanes)
        assert got.metrics["f"].tobytes() == alone.metrics["f"].tobytes()
        assert np.array_equal(got.metrics["nfev"], alone.metrics["nfev"])
        assert list(got.status) == list(alone.status)
    # The law library on the actuator.
    for law, axis in [("groundhook", "bg"), ("hybrid", "blend"), ("lqr", "q_tire")]:
        values = {"bg": [500.0, 4000.0], "blend": [0.1, 0.9], "q_tire": [0.0, 1e5]}[axis]
        alone = qvm_rs.sweep({axis: values}, ["f"], system="active", law=law, lanes=1)
        got = qvm_rs.sweep({axis: values}, ["f"], system="active", law=law, lanes=4)
        assert got.metrics["f"].tobytes() == alone.metrics["f"].tobytes(), law
    # The passive car over its vehicle's parameters.
    vehicle = {"ms": [220.0, 295.0, 380.0], "csh1": [600.0, 1385.4, 2500.0]}
    alone = qvm_rs.sweep(vehicle, ["f", "contact_loss_time"], system="passive", lanes=1)
    got = qvm_rs.sweep(vehicle, ["f", "contact_loss_time"], system="passive", lanes=4)
    assert got.metrics["f"].tobytes() == alone.metrics["f"].tobytes()
    # A sweep that measures samples, or a switching system, runs alone: a width given is refused.
    with pytest.raises(ValueError, match="lanes"):
        qvm_rs.sweep(params, ["a_w"], system="active", lanes=4)
    with pytest.raises(ValueError, match="lanes"):
        qvm_rs.sweep(params, ["f"], system="active", lanes=4, lag=0.01)


def test_the_dask_path_runs_its_chunks_in_lanes():
    distributed = pytest.importorskip("distributed")
    params = {"bs": np.linspace(0, 5000, 12), "bu": [2512.0]}
    alone = qvm_rs.sweep(params, ["f"], system="active", lanes=1)
    with distributed.Client(n_workers=1, threads_per_worker=1, processes=False) as client:
        got = qvm_rs.sweep(params, ["f"], system="active", client=client, chunk_size=5, lanes=4)
    assert got.metrics["f"].tobytes() == alone.metrics["f"].tobytes()


@pytest.mark.parametrize("bad, error", [(2.5, TypeError), (True, TypeError), (3, ValueError), ("wide", ValueError)])
def test_a_bad_width_names_the_keyword(bad, error):
    with pytest.raises(error, match="lanes"):
        qvm_rs.objective_grid("active", BS, BU, lanes=bad)


def test_a_width_where_no_run_takes_lanes_is_refused():
    with pytest.raises(ValueError, match="lanes.*on-off damper"):
        qvm_rs.objective_grid("active", BS, BU, lanes=4, lag=0.01)
    with pytest.raises(ValueError, match="lanes"):
        qvm_rs.objective_grid("active", BS, BU, lanes=8, vehicle=qvm_rs.HalfCar())
    # 'auto' and 1 apply everywhere.
    qvm_rs.objective_grid("active", BS[:2], BU[:2], lanes="auto", vehicle=qvm_rs.HalfCar())


def test_the_cli_landscape_is_the_same_bytes_at_every_width():
    def landscape(*extra):
        return subprocess.run([_cli(), "landscape", "--bs-steps", "5", "--bu-steps", "4", *extra],
                              check=True, capture_output=True, text=True).stdout
    alone = landscape("--lanes", "1")
    assert landscape("--lanes", "4") == alone
    assert landscape("--lanes", "8") == alone
    assert landscape() == alone
    rows = list(csv.reader(io.StringIO(alone)))
    assert rows[0] == ["bs", "bu", "f"] and len(rows) == 21
    refused = subprocess.run([_cli(), "landscape", "--model", "half-car", "--lanes", "4"],
                             check=False, capture_output=True, text=True)
    assert refused.returncode == 2 and "--lanes" in refused.stderr


def test_the_cli_sweep_is_the_same_bytes_at_every_width():
    def sweep(*extra):
        return subprocess.run([_cli(), "sweep", "--system", "active", "--param", "bs=0:5000:6", "--param",
                               "bu=2512", "--metric", "f,nfev", *extra],
                              check=True, capture_output=True, text=True).stdout
    assert sweep("--lanes", "4") == sweep("--lanes", "1")


def test_any_lanes_value_is_applied_or_refused_naming_it():
    from hypothesis import given, settings
    from hypothesis import strategies as st

    alone = qvm_rs.objective_grid("active", BS[:3], BU[:2], lanes=1)

    @settings(max_examples=40, deadline=None)
    @given(st.one_of(st.sampled_from(["auto", 1, 4, 8, "4"]), st.integers(-3, 20), st.floats(allow_nan=True),
                     st.text(max_size=4), st.booleans(), st.none()))
    def check(lanes):
        try:
            got = qvm_rs.objective_grid("active", BS[:3], BU[:2], lanes=lanes)
        except (ValueError, TypeError) as e:
            assert "lanes" in str(e)
            return
        assert got.tobytes() == alone.tobytes(), lanes

    check()
