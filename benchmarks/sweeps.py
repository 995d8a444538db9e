"""Sweeps, side by side in one run: the sweep machinery against single evaluations, threads,
and a Dask LocalCluster against in-process.

    python benchmarks/sweeps.py [--points 100000] [--out benchmarks/sweeps.md]

Timings belong here, never in pass/fail tests; read the ratios, measured in the same run.
Needs the dask extra (pip install ".[dask]").
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

import qvm_rs  # noqa: E402


def timed(fn):
    t = time.perf_counter()
    out = fn()
    return time.perf_counter() - t, out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--points", type=int, default=100_000)
    p.add_argument("--out", default=str(Path(__file__).with_name("sweeps.md")))
    a = p.parse_args(argv)
    n_bs = int(round(np.sqrt(a.points * 5000 / 2800)))
    n_bu = max(1, a.points // n_bs)
    params = {"bs": np.linspace(0, 5000, n_bs), "bu": np.linspace(0, 2800, n_bu)}
    n = n_bs * n_bu
    lines = ["# Sweeps: side-by-side timings", "",
             f"- machine: {platform.platform()}, {os.cpu_count()} logical CPUs; qvm_rs {qvm_rs.__version__}",
             f"- {n} gain points ({n_bs} x {n_bu}) of the active system on the double bump, metric `f`", ""]

    t_single, singles = timed(lambda: [qvm_rs.objective("active", b, u) for b in params["bs"] for u in params["bu"]])
    t1, one = timed(lambda: qvm_rs.sweep(params, ["f"], system="active", threads=1))
    t2, two = timed(lambda: qvm_rs.sweep(params, ["f"], system="active", threads=2))
    assert np.array_equal(one["f"], np.array(singles)) and np.array_equal(one["f"], two["f"])
    lines += ["## In process", "",
              "| single `objective` calls, 1 thread | sweep, 1 thread | sweep / singles | sweep, 2 threads | 2-thread speed-up |",
              "|---|---|---|---|---|",
              f"| {t_single:.2f} s | {t1:.2f} s | {t1 / t_single:.3f} | {t2:.2f} s | {t1 / t2:.2f}x |", ""]

    from distributed import Client, LocalCluster

    rows = []
    for workers in (1, 2):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as c, \
                Client(c) as client:
            qvm_rs.sweep({"bs": [1.0]}, ["f"], system="active", client=client)  # warm the workers
            t, r = timed(lambda: qvm_rs.sweep(params, ["f"], system="active", client=client))
            assert np.array_equal(r["f"], one["f"])
            size = max(-(-n // 100), min(n, 2000), 1)
            chunks = -(-n // size)
            rows.append((workers, t, chunks))
    (w1, t_w1, chunks), (w2, t_w2, _) = rows
    size = -(-n // chunks)
    per_task = (t_w2 - t2) / chunks
    lines += ["## Dask LocalCluster (processes, one thread per worker)", "",
              "| 1 worker | 2 workers | 2-worker speed-up | in process, 2 threads | Dask overhead over in-process | chunks | overhead per task |",
              "|---|---|---|---|---|---|---|",
              f"| {t_w1:.2f} s | {t_w2:.2f} s | {t_w1 / t_w2:.2f}x | {t2:.2f} s | {100 * (t_w2 / t2 - 1):.0f} % | {chunks} |"
              f" {1e3 * per_task:.1f} ms |", "",
              "Past one machine the sweep scales with the workers' cores: each chunk is one task, and the",
              "overhead per task above is what a chunk must outweigh (at about 45 µs a point, a chunk of",
              f"{size} points takes {45e-6 * size * 1e3:.0f} ms; on a 500 m ISO road, at about 5 ms a point,",
              "the same chunk takes seconds and the overhead vanishes)."]
    text = "\n".join(lines) + "\n"
    Path(a.out).write_text(text)
    print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
