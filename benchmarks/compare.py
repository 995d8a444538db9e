"""Side-by-side timings of qvm and scipy, in one run on one machine.

    python benchmarks/compare.py [--out benchmarks/results.md] [--repeats 51] [--cli PATH]
                                 [--reference PATH]

Writes a markdown table of medians and ratios (plus the machine and versions) to ``--out`` and
prints it. Timings belong here, never in pass/fail tests: the machines are shared and noisy, so
read the ratios, which are measured side by side. It needs the release builds of qvm-cli and of
the minimal Dormand-Prince reference: ``cargo build --release -p qvm-cli`` and
``cargo build --release -p qvm-core --example minimal_dopri``.
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

# One BLAS thread: numpy's OpenBLAS pool otherwise keeps a thread busy on the second core, which
# the two-thread landscape and every timing would share. (Set before numpy is imported.)
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import scipy  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

import qvm_rs  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
# Table 1 as plain floats, bound once: an attribute of the extension's Vehicle is a call into
# Rust (about 1 µs), which would slow the scipy right-hand side down by far more than its
# arithmetic.
P = qvm_rs.Vehicle().to_dict()
MS, MU = P["ms"], P["mu"]
BREAKS = [0.0, 0.5, 0.75, 2.0, 2.5, 4.0]
BS, BU = 841.0, 2512.0


def road(t):
    if 0.5 <= t <= 0.75:
        return 0.025 * (1.0 - math.cos(8.0 * math.pi * t))
    if 2.0 <= t <= 2.5:
        return 0.05 * (1.0 - math.cos(4.0 * math.pi * t))
    return 0.0


def make_rhs(system):
    ks, kt, csh = P["ks"], P["kt"], P["csh"]
    ks1, ks2, kt1, kt2, kt3, csh1, csh2 = (P[k] for k in ("ks1", "ks2", "kt1", "kt2", "kt3", "csh1", "csh2"))

    def rhs(t, x):
        zs, zu, vs, vu = x
        d, v, de = zs - zu, vs - vu, zu - road(t)
        if system == "passive-linear":
            fs, ft, body = ks * d, kt * de, -csh * v
        else:
            fs = ks1 * d + ks2 * d**3
            ft = kt1 * de + kt2 * de**2 - kt3 * de**3
            fsh = csh1 * v + csh2 * v * abs(v)
            fa = -BS * vs + BU * vu
            if system == "passive":
                body = -fsh
            elif system == "active":
                body = fa
            else:  # semi-active on-off skyhook, the rule evaluated at every call
                body = fa if fa * fsh <= 0 else -fsh
        return [vs, vu, (-fs + body) / MS, (fs - body - ft) / MU]

    return rhs


def scipy_run(system, count_steps=False):
    """RK45 restarted at each road breakpoint (so that it sees the bumps), 1 ms output.

    Returns the states on the output grid, the RHS evaluations and, with ``count_steps`` (which
    asks scipy for its dense output, untimed), the accepted and rejected steps."""
    rhs = make_rhs(system)
    y = np.zeros(4)
    nfev = naccept = nreject = 0
    t_eval = np.linspace(0.0, 4.0, 4001)
    out = []
    for a, b in zip(BREAKS[:-1], BREAKS[1:]):
        last = b == BREAKS[-1]
        sel = t_eval[(t_eval >= a) & ((t_eval < b) | last)]
        # The segment's end joins the output times (and leaves the output) so that the next
        # segment starts from it.
        te = sel if last else np.append(sel, b)
        sol = solve_ivp(rhs, (a, b), y, method="RK45", rtol=1e-6, atol=1e-9, t_eval=te, dense_output=count_steps)
        y = sol.y[:, -1]
        out.append(sol.y if last else sol.y[:, :-1])
        nfev += sol.nfev
        if count_steps:
            acc = len(sol.sol.ts) - 1
            naccept += acc
            nreject += (sol.nfev - 2) // 6 - acc
    return np.concatenate(out, axis=1), nfev, naccept, nreject


def median_time(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def fmt_s(t):
    if t < 1e-3:
        return f"{t * 1e6:.1f} µs"
    if t < 1:
        return f"{t * 1e3:.2f} ms"
    return f"{t:.2f} s"


def current_rss():
    """Resident memory of this process now, bytes (Linux)."""
    with open("/proc/self/statm") as fh:
        return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def cli_peak_memory(cmd):
    """Run cmd with stdout counted line by line; return (peak RSS in kB from /proc, rows)."""
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE)
    rows = -1
    peak = 0
    status = f"/proc/{proc.pid}/status"
    for i, _ in enumerate(proc.stdout):
        rows += 1
        if i % 100_000 == 0:
            try:
                with open(status) as fh:
                    for line in fh:
                        if line.startswith("VmHWM:"):
                            peak = max(peak, int(line.split()[1]))
            except FileNotFoundError:
                pass
    proc.wait()
    return peak, rows


def reference_path(explicit):
    if explicit:
        return explicit
    p = ROOT / "target" / "release" / "examples" / "minimal_dopri"
    if p.exists():
        return str(p)
    raise SystemExit(
        "the minimal Dormand-Prince reference is not built: cargo build --release -p qvm-core"
        " --example minimal_dopri, or pass --reference"
    )


def reference_run(path, repeats):
    """The minimal compiled Dormand-Prince (crates/qvm-core/examples/minimal_dopri.rs): its
    counts and its median times in seconds without outputs and with the 1 ms grid."""
    out = subprocess.run([path, str(repeats)], check=True, capture_output=True, text=True).stdout
    nfev, nacc, nrej, samples, none_us, grid_us = out.split()
    return int(nfev), int(nacc), int(nrej), int(samples), float(none_us) * 1e-6, float(grid_us) * 1e-6


def cli_path(explicit):
    if explicit:
        return explicit
    for profile in ("release", "debug"):
        p = ROOT / "target" / profile / "qvm-cli"
        if p.exists():
            return str(p)
    raise SystemExit("qvm-cli not found: cargo build --release -p qvm-cli, or pass --cli")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", default=str(ROOT / "benchmarks" / "results.md"))
    p.add_argument("--repeats", type=int, default=51)
    p.add_argument("--scipy-repeats", type=int, default=5)
    p.add_argument("--cli", default=None)
    p.add_argument("--reference", default=None, help="the minimal_dopri example binary")
    p.add_argument("--section", choices=("all", "half-car"), default="all",
                   help="half-car: only section 7 (with --out benchmarks/half_car.md)")
    a = p.parse_args(argv)
    lines = []
    emit = lines.append
    if a.section == "half-car":
        half_car_section(emit, a)
        return finish(lines, a)

    emit("# qvm vs scipy: side-by-side timings\n")
    emit(f"- machine: {platform.platform()}, {os.cpu_count()} logical CPUs, {platform.processor() or platform.machine()}")
    emit(f"- Python {platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__}, qvm_rs {qvm_rs.__version__}")
    emit(f"- medians of {a.repeats} runs (qvm) and {a.scipy_repeats} runs (scipy), measured in the same process; OPENBLAS_NUM_THREADS={os.environ['OPENBLAS_NUM_THREADS']}\n")

    emit("## 1. One 4 s double-bump simulation, rtol 1e-6, atol 1e-9, 1 ms output\n")
    emit("| system | qvm_rs.simulate | scipy RK45 | speed-up | rounds' speed-ups | simulate + all 14 signals | speed-up | qvm RHS evals | scipy RHS evals | qvm accepted/rejected | scipy accepted/rejected |")
    emit("|---|---|---|---|---|---|---|---|---|---|---|")
    scipy_times = {}
    # Per system: the solve alone (2 output samples) and what the other samples add, from two
    # runs that both pass the output interval as a keyword (which the wrapper checks).
    split = {}
    reference = reference_path(a.reference)
    ref_rounds = []
    for system in ("passive-linear", "passive", "active", "semi-active"):
        r = qvm_rs.simulate(system)
        _, nfev, nacc, nrej = scipy_run(system, count_steps=True)
        # Rounds alternate one scipy run with a batch of qvm runs, so that both see the same
        # machine; the speed-up is the median of the rounds' ratios.
        rounds = {"scipy": [], "qvm": [], "all": [], "solve": [], "sampled": []}
        for _ in range(a.scipy_repeats):
            rounds["scipy"].append(median_time(lambda: scipy_run(system), 1))
            rounds["qvm"].append(median_time(lambda: qvm_rs.simulate(system), a.repeats))
            rounds["all"].append(median_time(lambda: qvm_rs.simulate(system).body_acceleration, a.repeats))
            rounds["solve"].append(median_time(lambda: qvm_rs.simulate(system, dt_out=4.0), a.repeats))
            rounds["sampled"].append(median_time(lambda: qvm_rs.simulate(system, dt_out=1e-3), a.repeats))
            if system == "passive-linear":
                ref_rounds.append((rounds["scipy"][-1], rounds["qvm"][-1], reference_run(reference, a.repeats)))
        ts, tq, t_all = (statistics.median(rounds[k]) for k in ("scipy", "qvm", "all"))
        t_solve = statistics.median(rounds["solve"])
        ratio_solve = statistics.median(s / q for s, q in zip(rounds["scipy"], rounds["solve"]))
        t_samples = statistics.median(b - s for s, b in zip(rounds["solve"], rounds["sampled"]))
        extra = len(r.t) - 2
        split[system] = (t_solve, ratio_solve, t_samples, t_samples / extra)
        ratios = [s / q for s, q in zip(rounds["scipy"], rounds["qvm"])]
        ratio = statistics.median(ratios)
        ratio_all = statistics.median(s / q for s, q in zip(rounds["scipy"], rounds["all"]))
        scipy_times[system] = ts
        emit(
            f"| {system} | {fmt_s(tq)} | {fmt_s(ts)} | {ratio:.0f}x | {min(ratios):.0f}-{max(ratios):.0f}x"
            f" | {fmt_s(t_all)} | {ratio_all:.0f}x"
            f" | {r.nfev} | {nfev} | {r.naccept}/{r.nreject} | {nacc}/{nrej} |"
        )
    emit("")
    emit(f"Each of {a.scipy_repeats} rounds times one scipy run, then the median of {a.repeats} qvm"
         " runs of each kind; the table gives the medians over the rounds, each speed-up is the"
         " median of the rounds' ratios, and the fifth column their range.\n")
    emit("`qvm_rs.simulate` returns what `solve_ivp` returns, the times and the four states on the"
         " 1 ms grid; the other nine signals (accelerations, forces, road, travel, device) and the actuator"
         " report are derived from the states on first access, which the sixth column includes.\n")
    emit("scipy's semi-active run evaluates the on-off rule at every stage, as a user would write it: it"
         " chatters on the sliding phases, which is why its count is high; qvm integrates them with"
         " Filippov's equivalent force.\n")
    emit("Where qvm's time goes, from the same rounds: the same simulation with a 4 s output interval"
         f" (two samples, at 0 and 4 s: the solve alone), and what the other {extra} samples of a 1 ms"
         " interval add (the median of the rounds' differences). Both runs pass the interval as a"
         " keyword, which the Python wrapper checks, so the solve alone includes that check.\n")
    emit(f"| system | solve alone | its speed-up over scipy | the {extra} samples | per sample |")
    emit("|---|---|---|---|---|")
    for system, (t_solve, ratio_solve, t_samples, per) in split.items():
        emit(f"| {system} | {fmt_s(t_solve)} | {ratio_solve:.0f}x | {fmt_s(t_samples)} | {per * 1e9:.1f} ns |")
    emit("")
    nfev_ref, nacc_ref, nrej_ref, samples_ref = ref_rounds[0][2][:4]
    emit("A reference from the same rounds: the passive-linear run as a minimal compiled Dormand-Prince"
         " (`crates/qvm-core/examples/minimal_dopri.rs`: scipy's RK45 line for line on plain arrays,"
         " restarted at the breakpoints like the scipy run, with none of qvm's solver), without outputs"
         f" and with the {samples_ref} samples from scipy's dense output. It takes {nfev_ref} evaluations"
         f" and {nacc_ref}/{nrej_ref} steps.\n")
    emit("| passive-linear | time | speed-up over scipy | rounds | qvm_rs.simulate's speed-up over it | rounds |")
    emit("|---|---|---|---|---|---|")
    for label, col in (("minimal Dormand-Prince, no outputs", 4), (f"minimal Dormand-Prince, {samples_ref} samples", 5)):
        t_ref = statistics.median(r[2][col] for r in ref_rounds)
        over_scipy = [s / r[col] for s, _, r in ref_rounds]
        qvm_over = [r[col] / q for _, q, r in ref_rounds]
        emit(f"| {label} | {fmt_s(t_ref)} | {statistics.median(over_scipy):.0f}x"
             f" | {min(over_scipy):.0f}-{max(over_scipy):.0f}x | {statistics.median(qvm_over):.2f}x"
             f" | {min(qvm_over):.2f}-{max(qvm_over):.2f}x |")
    emit("")

    emit("## 2. Objective and one Hooke-Jeeves run (active, from 2500, 1400)\n")
    t_obj = median_time(lambda: qvm_rs.objective("active", BS, BU), a.repeats)
    res = qvm_rs.optimize("active", start=(2500, 1400))
    t_hj = median_time(lambda: qvm_rs.optimize("active", start=(2500, 1400)), a.repeats)
    nfev_obj = qvm_rs.simulate("active", dt_out=4.0).nfev
    scipy_hj = res.nfev * scipy_times["active"]
    emit("| task | qvm | scipy equivalent | ratio |")
    emit("|---|---|---|---|")
    emit(f"| one objective evaluation | {fmt_s(t_obj)} | {fmt_s(scipy_times['active'])} (one simulation) | {scipy_times['active'] / t_obj:.0f}x |")
    emit(f"| Hooke-Jeeves, {res.nfev} evaluations | {fmt_s(t_hj)} | {fmt_s(scipy_hj)} ({res.nfev} simulations) | {scipy_hj / t_hj:.0f}x |")
    emit("")
    emit(f"qvm per right-hand-side evaluation (solver included): {t_obj / nfev_obj * 1e9:.0f} ns;"
         f" per accepted step: {t_obj / qvm_rs.simulate('active', dt_out=4.0).naccept * 1e9:.0f} ns.\n")

    emit("## 3. `qvm-cli optimize --alpha 5` as a whole process (Table 2, three starts)\n")
    cli = cli_path(a.cli)
    t_cli = median_time(
        lambda: subprocess.run([cli, "optimize", "--alpha", "5"], check=True, capture_output=True), a.repeats
    )
    five = 5 * scipy_times["active"]
    emit("| qvm-cli optimize | 5 scipy simulations | ratio |")
    emit("|---|---|---|")
    emit(f"| {fmt_s(t_cli)} | {fmt_s(five)} | {five / t_cli:.1f}x |\n")

    emit("## 4. The 101 x 57 landscape (active)\n")
    bs = np.linspace(0, 5000, 101)
    bu = np.linspace(0, 2800, 57)
    # Rounds pair a 1-thread run with a 2-thread run, so that both see the same machine (the
    # second core of a shared machine is not always free); the speed-up is the median of the
    # rounds' ratios.
    pairs = [
        (
            median_time(lambda: qvm_rs.objective_grid("active", bs, bu, threads=1), 1),
            median_time(lambda: qvm_rs.objective_grid("active", bs, bu, threads=2), 1),
        )
        for _ in range(max(3, a.repeats // 4))
    ]
    t1 = statistics.median(p1 for p1, _ in pairs)
    t2 = statistics.median(p2 for _, p2 in pairs)
    speedups = [p1 / p2 for p1, p2 in pairs]
    twenty = 20 * scipy_times["active"]
    emit("| 1 thread | 2 threads | 2-thread speed-up | rounds' speed-ups | 20 scipy simulations | ratio to 2 threads |")
    emit("|---|---|---|---|---|---|")
    emit(
        f"| {fmt_s(t1)} | {fmt_s(t2)} | {statistics.median(speedups):.2f}x"
        f" | {min(speedups):.2f}-{max(speedups):.2f}x | {fmt_s(twenty)} | {twenty / t2:.1f}x |\n"
    )

    emit("## 5. Memory\n")
    peak_kb, rows = cli_peak_memory([cli, "simulate", "--t-end", "3600", "--dt-out", "0.001"])
    emit(f"- `qvm-cli simulate --t-end 3600 --dt-out 0.001`: {rows} rows streamed; peak resident"
         f" memory of the process {peak_kb / 1024:.1f} MB")
    sizes = []
    for t_end in (200.0, 800.0):
        base = current_rss()
        r = qvm_rs.simulate("passive", t_end=t_end)
        held = current_rss() - base
        _ = r.body_acceleration
        derived = current_rss() - base
        sizes.append((r.t.size, held, derived))
        del r, _
    (n1, h1, d1), (n2, h2, d2) = sizes
    emit(f"- `qvm_rs.simulate` holding its result: resident memory grows by {h1 / n1:.0f} and"
         f" {h2 / n2:.0f} bytes per output sample at {n1} and {n2} samples (`t` and `y` hold"
         f" 5 x 8 = 40 bytes per sample); with the derived signals accessed, {d1 / n1:.0f} and"
         f" {d2 / n2:.0f} (14 x 8 = 112 bytes per sample)\n")

    emit("## 6. Control laws and the clairvoyant optimum\n")
    emit("Right-hand-side evaluations on the double bump (counts: exact and repeatable), each")
    emit("semi-active law on its variable damper at the default range, against the passive")
    emit("non-linear run; the issue's bar is at most 2x for ADD and SH-ADD.\n")
    passive_nfev = qvm_rs.simulate("passive").nfev
    emit("| run | RHS evaluations | / passive | switches | slides |")
    emit("|---|---|---|---|---|")
    emit(f"| passive (non-linear) | {passive_nfev} | 1.00 | 0 | 0 |")
    for law in [l["name"] for l in qvm_rs.laws() if "semi-active" in l["systems"]]:
        r = qvm_rs.simulate("semi-active", law=law)
        emit(f"| semi-active {law} | {r.nfev} | {r.nfev / passive_nfev:.2f} | {r.switches} | {r.slides} |")
    t_qp = median_time(lambda: qvm_rs.clairvoyant(), max(3, a.repeats // 10))
    t_lqp = median_time(lambda: qvm_rs.clairvoyant(travel_limit=None, contact=False), max(3, a.repeats // 10))
    emit("")
    emit(f"The clairvoyant QP on the 4 s double bump at 1 ms (4000 intervals, 20004 variables), with")
    emit(f"its passive run for the travel limit and both replays: {fmt_s(t_qp)} with the limits,")
    emit(f"{fmt_s(t_lqp)} without them (one core; the issue's bar is 2 s).\n")

    half_car_section(emit, a)
    return finish(lines, a)


def finish(lines, a):
    text = "\n".join(lines) + "\n"
    Path(a.out).write_text(text)
    print(text)
    return 0


def half_car_section(emit, a):
    """Section 7: the half car's RHS evaluations against the quarter car's, and its run against
    scipy's RK45 on the same eight equations, side by side."""
    from half_car_scipy import scipy_run as half_scipy_run

    h = qvm_rs.HalfCar()
    emit("## 7. The half car\n")
    emit(f"- machine: {platform.platform()}, {os.cpu_count()} logical CPUs; Python {platform.python_version()},"
         f" scipy {scipy.__version__}, qvm_rs {qvm_rs.__version__}\n")
    emit("Right-hand-side evaluations on the paper's double bump (the default terrain half car,"
         " docs/half-car.md), against the quarter car of the same system; the issue's bar is 2.5x.\n")
    emit("| system | quarter car | half car | half / quarter |")
    emit("|---|---|---|---|")
    runs = [("passive", None), ("active", None), ("semi-active", None)]
    runs += [("semi-active", law) for law in ("add", "sh-add", "skyhook-on-off")]
    for system, law in runs:
        q = qvm_rs.simulate(system, law=law)
        r = qvm_rs.simulate(system, law=law, vehicle=h)
        name = system if law is None else f"{system} {law}"
        emit(f"| {name} | {q.nfev} | {r.nfev} | {r.nfev / q.nfev:.2f} |")
    emit("")
    ref, nfev = half_scipy_run(h)
    r = qvm_rs.simulate("passive", vehicle=h)
    diff = max(np.abs(r.front_body_displacement - ref[0]).max(), np.abs(r.rear_body_displacement - ref[1]).max())
    rounds = []
    for _ in range(a.scipy_repeats):
        t_s = median_time(lambda: half_scipy_run(h), 1)
        t_q = median_time(lambda: qvm_rs.simulate("passive", vehicle=h), a.repeats)
        rounds.append((t_s, t_q))
    ratios = [s / q for s, q in rounds]
    emit("The passive non-linear half car, 4 s, rtol 1e-6, atol 1e-9, 1 ms output, against scipy's"
         " RK45 on the same eight equations restarted at both wheels' breakpoints"
         " (`benchmarks/half_car_scipy.py`); rounds as in section 1.\n")
    emit("| qvm_rs.simulate (half car) | scipy RK45 | speed-up | rounds' speed-ups | qvm RHS evals | scipy RHS evals | largest difference of the body at the axles |")
    emit("|---|---|---|---|---|---|---|")
    emit(f"| {fmt_s(statistics.median(q for _, q in rounds))} | {fmt_s(statistics.median(s for s, _ in rounds))}"
         f" | {statistics.median(ratios):.0f}x | {min(ratios):.0f}-{max(ratios):.0f}x | {r.nfev} | {nfev}"
         f" | {diff:.1e} m |\n")


if __name__ == "__main__":
    sys.exit(main())
