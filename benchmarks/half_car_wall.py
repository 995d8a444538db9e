"""The half and the full car's wall time against the quarter car's, side by side in one run:
Python's ``simulate`` with samples at the default 1 ms grid, and the objective without samples.
The notes below the table in the output file (from its first ``## `` heading) are kept.

    python benchmarks/half_car_wall.py [--rounds 7] [--out benchmarks/half_car_wall.md]

Each figure is the median over rounds of the mean over a batch of calls; the ratios are of
figures measured in the same round. Timings belong here, never in pass/fail tests.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import qvm_rs


def per_call(fn, calls: int) -> float:
    fn()
    t = time.perf_counter()
    for _ in range(calls):
        fn()
    return (time.perf_counter() - t) / calls


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--rounds", type=int, default=7)
    p.add_argument("--calls", type=int, default=50)
    p.add_argument("--out", default=str(Path(__file__).with_name("half_car_wall.md")))
    a = p.parse_args(argv)
    hc = qvm_rs.HalfCar()
    cases = {
        "simulate": (lambda s: (lambda: qvm_rs.simulate(s)), lambda s: (lambda: qvm_rs.simulate(s, vehicle=hc)),
                     lambda s: (lambda: qvm_rs.simulate(s, model="full-car"))),
        "objective": (lambda s: (lambda: qvm_rs.objective(s)), lambda s: (lambda: qvm_rs.objective(s, vehicle=hc)),
                      lambda s: (lambda: qvm_rs.objective(s, model="full-car"))),
    }
    lines = ["# The half and the full car's wall time against the quarter car's", "",
             f"- machine: {platform.platform()}, {os.cpu_count()} logical CPUs; Python {platform.python_version()}",
             f"- {a.rounds} rounds of {a.calls} calls; the paper's double bump, the default vehicles, 1 ms output",
             "- bars (issue 28, the half car): simulate at most 3x, the objective at most 2.5x", "",
             "| system | what | quarter car | half car | full car | half / quarter | rounds' ratios | full / quarter |",
             "|---|---|---|---|---|---|---|---|"]
    for system in ("passive", "active", "semi-active"):
        for what, (quarter, half, full) in cases.items():
            q, h, f, r, rf = [], [], [], [], []
            for _ in range(a.rounds):
                tq = per_call(quarter(system), a.calls)
                th = per_call(half(system), a.calls)
                tf = per_call(full(system), max(1, a.calls // 4))
                q.append(tq)
                h.append(th)
                f.append(tf)
                r.append(th / tq)
                rf.append(tf / tq)
            lines.append(f"| {system} | {what} | {statistics.median(q) * 1e3:.3f} ms | {statistics.median(h) * 1e3:.3f} ms "
                         f"| {statistics.median(f) * 1e3:.3f} ms | {statistics.median(r):.2f}x | {min(r):.2f}-{max(r):.2f}x "
                         f"| {statistics.median(rf):.1f}x |")
    out = Path(a.out)
    old = out.read_text() if out.exists() else ""
    notes = old[old.index("\n## ") :] if "\n## " in old else ""
    text = "\n".join(lines) + "\n" + notes
    out.write_text(text)
    print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
