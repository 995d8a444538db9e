"""The sweep's overhead for both vehicle models, side by side in one run: a one-thread sweep
of N gain points against N single `objective` calls, for the quarter car and the half car.

    python benchmarks/sweep_overhead.py [--points 2000] [--rounds 5] [--out benchmarks/sweep_overhead.md]

Issue 28's bar: the sweep overhead stays at most 1.1x, for both models. Timings belong here,
never in pass/fail tests; read the ratios, measured in the same run.
"""

from __future__ import annotations

import argparse
import os
import platform
import time
from pathlib import Path

import numpy as np

import qvm_rs


def timed(fn):
    t = time.perf_counter()
    out = fn()
    return time.perf_counter() - t, out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--points", type=int, default=2000)
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--out", default=str(Path(__file__).with_name("sweep_overhead.md")))
    a = p.parse_args(argv)
    bs = np.linspace(0, 5000, a.points)
    models = {"quarter car": {}, "half car": {"vehicle": qvm_rs.HalfCar()}}
    lines = ["# The sweep's overhead for both vehicle models", "",
             f"- machine: {platform.platform()}, {os.cpu_count()} logical CPUs; qvm_rs {qvm_rs.__version__}",
             f"- {a.points} values of `bs` (0-5000, `bu` at the paper's) of the semi-active system on the double bump, "
             f"metric `f`, one thread; {a.rounds} rounds, the median",
             "- bar (issue 28): sweep / single calls at most 1.1x for both models", "",
             "| model | single `objective` calls | sweep | sweep / singles | rounds' ratios |",
             "|---|---|---|---|---|"]
    for name, kw in models.items():
        ratios, singles_t, sweep_t = [], [], []
        for _ in range(a.rounds):
            t_single, singles = timed(lambda: [qvm_rs.objective("semi-active", b, None, **kw) for b in bs])
            t_sweep, r = timed(lambda: qvm_rs.sweep({"bs": bs}, ["f"], system="semi-active", threads=1, **kw))
            assert np.array_equal(r["f"], np.array(singles)), name
            ratios.append(t_sweep / t_single)
            singles_t.append(t_single)
            sweep_t.append(t_sweep)
        lines.append(f"| {name} | {np.median(singles_t):.3f} s | {np.median(sweep_t):.3f} s | "
                     f"{np.median(ratios):.3f} | {min(ratios):.3f}-{max(ratios):.3f} |")
    lines += ["", "Each point of a sweep is one objective run, as each single call is; what the sweep adds",
              "is the check of every point before any runs and the point's configuration, and what it",
              "saves is Python's call per point."]
    text = "\n".join(lines) + "\n"
    Path(a.out).write_text(text)
    print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
