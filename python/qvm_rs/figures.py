"""Write the paper's figures and tables: ``python -m qvm_rs.figures OUTDIR``.

Files written to OUTDIR:

* ``fig11_road.png``: the double cosine bump;
* ``fig12_body_acceleration.png``, ``fig13_body_velocity.png``, ``fig14_body_displacement.png``,
  ``fig15_vertical_tire_force.png``: passive (non-linear), active and semi-active, with the
  comfort and safety limits of section 6 where they apply;
* ``comparison.png``: the four panels side by side;
* ``landscape.png``: the objective over (b_s, b_u) with the three Table 2 paths and optima;
* ``bode.png``: frequency response of the passive linear and active models;
* ``random_road.png``: an ISO 8608 class C road's PSD against the class bands, and the
  Wk-weighted body acceleration of the three systems on it (``comfort.csv``: ISO 2631-1 metrics);
* ``clairvoyant.png``: the clairvoyant optimum's force, travel and tire force;
* ``pareto.png``: comfort against road holding on the ISO 8608 road, each law's Pareto front
  over its parameters and the passive envelope (``qvm_rs.sweep`` and ``qvm_rs.pareto``);
* ``controllers.png`` and ``controllers.csv``: every control law tuned on the double bump,
  its share of the gap between passive and the clairvoyant optimum, and the body acceleration
  of the best semi-active law, the best active law and the optimum (``qvm-cli controllers``);
* ``half_car.png`` and ``pitch_phase.png``: the half car on the double bump (bounce, pitch, the
  seat's acceleration, both tire forces) and a sketch of the pitch phase between its axles
  (:mod:`qvm_rs.half_car_figures`);
* ``table2.csv`` (qvm's optimum per start next to the paper's), ``compare.csv`` (section 6),
  ``landscape.csv`` (bs, bu, f).
"""

from __future__ import annotations

import argparse
import csv
import os
import sys
from typing import Dict, List, Optional, Sequence

import numpy as np

import qvm_rs
from qvm_rs import PAPER_TABLE2, half_car_figures, plotting

SYSTEM_LABELS = (("passive", "passive"), ("active", "active"), ("semi-active", "semi-active"))


def _gains(name: str, bs: float, bu: float) -> dict:
    """The gains as keywords for a controlled system; the passive system has none."""
    return {} if name == "passive" else {"bs": bs, "bu": bu}


def _savefig(fig, path: str) -> str:
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    import matplotlib.pyplot as plt

    plt.close(fig)
    return path


def write_all(
    outdir: str,
    *,
    bs: float = qvm_rs.DEFAULT_GAINS[0],
    bu: float = qvm_rs.DEFAULT_GAINS[1],
    grid: Sequence[int] = tuple(qvm_rs._core.LANDSCAPE_GRID),
    system: str = "active",
    threads: Optional[int] = None,
) -> List[str]:
    """Write every figure and table into ``outdir``; returns the paths written."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    if len(grid) != 2 or min(grid) < 2:
        raise ValueError(f"grid must be two sizes >= 2, got {grid!r}")
    os.makedirs(outdir, exist_ok=True)
    written: List[str] = []
    runs: Dict[str, qvm_rs.SimulationResult] = {
        label: qvm_rs.simulate(name, dt_out=qvm_rs.COMPARISON_DT_OUT, **_gains(name, bs, bu))
        for name, label in SYSTEM_LABELS
    }
    for label, r in runs.items():
        if not r.success:
            raise RuntimeError(f"the {label} run failed: {r.message}")

    fig, ax = plt.subplots(figsize=(7, 3.5))
    plotting.road_profile(runs, ax=ax)
    ax.set_title("Fig. 11: ground excitation (double cosine bump)")
    written.append(_savefig(fig, os.path.join(outdir, "fig11_road.png")))

    static = qvm_rs.Vehicle().static_tire_load
    panels = [
        (
            "fig12_body_acceleration.png",
            "body_acceleration",
            "Fig. 12: body acceleration",
            ((-4.0, "comfort limit ±4 m/s²"), (4.0, "comfort limit ±4 m/s²")),
        ),
        ("fig13_body_velocity.png", "body_velocity", "Fig. 13: body velocity", ()),
        ("fig14_body_displacement.png", "body_displacement", "Fig. 14: body displacement", ()),
        (
            "fig15_vertical_tire_force.png",
            "contact_force",
            "Fig. 15: vertical tire force",
            (
                (static * (1 - 1.4), "road-holding limits: static ± 1.4 g (m_s + m_u)"),
                (static, "static tire load"),
                (static * (1 + 1.4), "road-holding limits: static ± 1.4 g (m_s + m_u)"),
            ),
        ),
    ]
    for fname, signal, title, limits in panels:
        fig, ax = plt.subplots(figsize=(7, 4))
        plotting.time_responses(runs, signal, ax=ax, limits=limits)
        ax.set_title(f"{title} (b_s = {bs:g}, b_u = {bu:g})")
        written.append(_savefig(fig, os.path.join(outdir, fname)))

    fig, axes = plt.subplots(2, 2, figsize=(12, 7))
    for ax, (_, signal, title, limits) in zip(axes.flat, panels):
        plotting.time_responses(runs, signal, ax=ax, limits=limits)
        ax.set_title(title)
    written.append(_savefig(fig, os.path.join(outdir, "comparison.png")))

    table = qvm_rs.paper_table2(system)
    (bs_lo, bs_hi), (bu_lo, bu_hi) = qvm_rs._core.GAIN_BOX
    bs_values = np.linspace(bs_lo, bs_hi, grid[0])
    bu_values = np.linspace(bu_lo, bu_hi, grid[1])
    f = qvm_rs.objective_grid(system, bs_values, bu_values, threads=threads)
    fig, ax = plt.subplots(figsize=(8, 5.5))
    plotting.landscape(bs_values, bu_values, f, ax=ax)
    plotting.optimisation_paths(table, ax=ax)
    ax.set_xlim(bs_lo, bs_hi)
    ax.set_ylim(bu_lo, bu_hi * 1.02)
    ax.set_title(f"objective landscape ({system}, alpha = 5) and Table 2 searches")
    written.append(_savefig(fig, os.path.join(outdir, "landscape.png")))

    path = os.path.join(outdir, "table2.csv")
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(
            ["start_bs", "start_bu", "bs", "bu", "f", "iterations", "evaluations", "stop_reason",
             "paper_bs", "paper_bu", "paper_f", "paper_iterations", "f_at_paper_optimum"]
        )
        for r, p in zip(table, PAPER_TABLE2):
            f_paper = qvm_rs.objective(system, *p["x"])
            w.writerow(
                [r.start[0], r.start[1], repr(float(r.x[0])), repr(float(r.x[1])), repr(r.fun), r.nit,
                 r.nfev, r.stop_reason, p["x"][0], p["x"][1], p["fun"], p["nit"], repr(f_paper)]
            )
    written.append(path)

    path = os.path.join(outdir, "compare.csv")
    rows = qvm_rs.compare(bs=bs, bu=bu)
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        columns = list(qvm_rs._core.COMPARISON_COLUMNS)
        w.writerow(columns)
        for row in rows:
            w.writerow([row["signal"], row["bump"]] + [_cell(row.get(k)) for k in columns[2:]])
    written.append(path)

    # The road of the README's comfort table and of qvm-cli comfort: the core's default.
    road = qvm_rs.Iso8608Road()
    iso_runs = {label: qvm_rs.simulate(name, road=road, **_gains(name, bs, bu)) for name, label in SYSTEM_LABELS}
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.5))
    plotting.road_psd(road, ax=axes[0])
    axes[0].set_title(f"ISO 8608 class C road, {road.length:g} m at {road.speed:g} m/s, seed {road.seed}")
    lines = []
    for label, r in iso_runs.items():
        m = qvm_rs.comfort(r)
        aw = qvm_rs.weight(r.body_acceleration, 1.0 / (r.t[1] - r.t[0]), "Wk")
        lines.append(axes[1].plot(r.t, aw, lw=0.8, label=f"{label}: a_w = {m['a_w']:.2f} m/s²")[0])
    axes[1].set_xlabel("time [s]")
    axes[1].set_ylabel("Wk-weighted body acceleration [m/s²]")
    axes[1].set_title("class C at 15 m/s")
    axes[1].legend(fontsize=8)
    axes[1].grid(True, alpha=0.3)
    written.append(_savefig(fig, os.path.join(outdir, "random_road.png")))

    responses = {
        "passive linear": qvm_rs.frequency_response("passive-linear"),
        f"active (b_s {bs:g}, b_u {bu:g})": qvm_rs.frequency_response("active", bs=bs, bu=bu),
    }
    signals = ("body_displacement", "body_acceleration", "suspension_travel", "tire_force")
    fig, axes = plt.subplots(2, len(signals), figsize=(20, 7), sharex=True)
    for k, signal in enumerate(signals):
        plotting.bode(responses, signal, axes=axes[:, k])
        axes[0, k].set_title(f"{signal.replace('_', ' ')} per unit road height")
    written.append(_savefig(fig, os.path.join(outdir, "bode.png")))

    path = os.path.join(outdir, "comfort.csv")
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        keys = ["a_w", "vdv", "mtvv", "crest_factor", "comfort_band", "rms_dynamic_tire_load",
                "dynamic_load_ratio", "max_suspension_travel"]
        # The CLI's column names, with units (qvm-cli comfort).
        w.writerow(["system", "law", "a_w_m_s2", "vdv_m_s1_75", "mtvv_m_s2", "crest_factor", "comfort_band",
                    "rms_dynamic_tire_load_N", "dynamic_load_ratio", "max_suspension_travel_m"])
        for name, label in SYSTEM_LABELS:
            m = qvm_rs.comfort(iso_runs[label])
            law = qvm_rs._core.DEFAULT_LAW if name in ("active", "semi-active") else ""
            w.writerow([label, law] + [m[k] if isinstance(m[k], str) else repr(float(m[k])) for k in keys])
    written.append(path)

    written += _controllers(outdir)
    written += _pareto(outdir)
    written += half_car_figures.write(outdir, _savefig)

    path = os.path.join(outdir, "landscape.csv")
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["bs", "bu", "f"])
        for i, b_s in enumerate(bs_values):
            for j, b_u in enumerate(bu_values):
                w.writerow([repr(float(b_s)), repr(float(b_u)), repr(float(f[i, j]))])
    written.append(path)
    return written


def _rust_float(x: float) -> str:
    """``x`` as the CLI writes it (Rust's shortest form: ``4.2e-7``, not Python's ``4.2e-07``)."""
    return repr(float(x)).replace("e+", "e").replace("e-0", "e-")


def _comparison_cell(v) -> str:
    """A comparison cell as the CLI writes it: dicts as ``k=v;...``, lists joined by ``;``."""
    if isinstance(v, dict):
        return ";".join(f"{k}={_rust_float(x)}" if not isinstance(x, str) else f"{k}={x}" for k, x in v.items())
    if isinstance(v, list):
        return ";".join(v)
    if isinstance(v, str):
        return v
    return _cell(v)


def _controllers(outdir: str) -> List[str]:
    """controllers.csv (qvm-cli controllers) and controllers.png: each law's share of the gap
    between passive and the active optimum on the linear plant (and on the non-linear plant),
    beside the semi-active optimum's, and the body acceleration of the best laws and of both
    optima."""
    import matplotlib.pyplot as plt

    rows = qvm_rs.compare_laws()
    columns = list(qvm_rs._core.LAW_COMPARISON_COLUMNS)
    path = os.path.join(outdir, "controllers.csv")
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(columns)
        for r in rows:
            w.writerow([_comparison_cell(r[c]) for c in columns])
    optima = {r["law"]: r for r in rows if r["law"].startswith("clairvoyant")}
    linear = [r for r in rows if r["plant"] == "linear" and r["law"] not in ("passive", *optima)]
    nonlinear = {(r["law"], r["system"]): r for r in rows if r["plant"] == "non-linear"}
    fig, (bars, times) = plt.subplots(1, 2, figsize=(15, 6), gridspec_kw={"width_ratios": [1.1, 1]})
    colours = {"active": "tab:orange", "semi-active": "tab:green"}
    labels = [f"{r['law']} ({r['system']}){'' if 'violates' not in r['note'] else ' *'}" for r in linear]
    share = [100 * r["gap_closed"] for r in linear]
    y = np.arange(len(linear))
    bars.barh(y, np.clip(share, -60, None), color=[colours[r["system"]] for r in linear], label="linear plant")
    other = [100 * nonlinear[(r["law"], r["system"])]["gap_closed"] if (r["law"], r["system"]) in nonlinear
             else np.nan for r in linear]
    bars.plot(np.clip(other, -60, None), y, "k|", ms=12, mew=2, label="the same law tuned on the non-linear plant")
    bars.set_yticks(y, labels, fontsize=8)
    bars.axvline(0, color="k", lw=0.8, label="passive")
    semi = optima["clairvoyant-semi-active"]
    bars.axvline(100 * semi["gap_closed"], color="tab:green", lw=1.2, ls="--",
                 label=f"semi-active optimum (c in [{semi['parameters']['c_min']:.0f}, {semi['parameters']['c_max']:.0f}] N s/m)")
    bars.axvline(100, color="k", lw=0.8, ls="--", label="active optimum (100 %)")
    bars.invert_yaxis()
    bars.set_xlim(-60, 105)
    bars.set_xlabel("share of the passive-to-active-optimum gap closed [%] (clipped at -60; * violates a limit)")
    bars.set_title("each law tuned on the double bump within passive's travel, F_z >= 0")
    bars.legend(fontsize=7, loc="lower right")
    bars.grid(True, axis="x", alpha=0.3)

    def best(system):
        ok = [r for r in linear if r["system"] == system and "violates" not in r["note"]]
        return min(ok, key=lambda r: r["f"])

    passive = qvm_rs.simulate("passive", dt_out=1e-3, plant="linear")
    times.plot(passive.t, passive.body_acceleration, color="tab:blue", lw=1.0,
               label=f"passive: f = {rows[0]['f']:.3f}")
    for system in ("semi-active", "active"):
        r = best(system)
        run = qvm_rs.simulate(system, law=r["law"], dt_out=1e-3, plant="linear", **r["parameters"])
        times.plot(run.t, run.body_acceleration, color=colours[system], lw=1.0,
                   label=f"best {system}: {r['law']}, f = {r['f']:.3f}")
    path_semi = semi["trajectory"]
    times.plot(path_semi["t"], path_semi["body_acceleration"], color="tab:green", lw=1.2, ls="--",
               label=f"semi-active optimum: f = {semi['f']:.3f}")
    optimum = qvm_rs.clairvoyant()
    times.plot(optimum.t, optimum.body_acceleration, color="k", lw=1.2, ls="--",
               label=f"active optimum: f* = {optimum.f_star:.3f}")
    times.set_xlabel("time [s]")
    times.set_ylabel("body acceleration [m/s²]")
    times.set_title("the paper's double bump, on the linear plant")
    times.legend(fontsize=8)
    times.grid(True, alpha=0.3)
    written = [path, _savefig(fig, os.path.join(outdir, "controllers.png"))]

    # The optimum itself: its force, travel within the limit, and contact force.
    v = qvm_rs.Vehicle()
    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    axes[0].step(optimum.t[:-1], optimum.force, where="post", color="k", lw=1.0, label="optimal force (held per 1 ms)")
    axes[0].set_ylabel("actuator force on the body [N]")
    axes[1].plot(optimum.t, optimum.suspension_travel, color="k", lw=1.0, label="optimum")
    axes[1].plot(passive.t, passive.suspension_travel, color="tab:blue", lw=1.0, label="passive")
    for sign in (1, -1):
        axes[1].axhline(sign * optimum.travel_limit, color="grey", ls=":", lw=1,
                        label="travel limit: passive's peak" if sign > 0 else "_nolegend_")
    axes[1].set_ylabel("suspension travel [m]")
    contact = v.static_tire_load - v.kt1 * optimum.tire_deflection
    axes[2].plot(optimum.t, contact, color="k", lw=1.0, label="optimum")
    axes[2].plot(passive.t, passive.contact_force, color="tab:blue", lw=1.0, label="passive")
    axes[2].axhline(0.0, color="grey", ls=":", lw=1, label="F_z = 0: the wheel would lift")
    axes[2].set_ylabel("vertical tire force F_z [N]")
    axes[2].set_xlabel("time [s]")
    axes[0].set_title(f"the clairvoyant optimum on the double bump: f* = {optimum.f_star:.4f} "
                      f"(open-loop on the non-linear plant: {optimum.nonlinear_replay['f']:.3f})")
    for ax in axes:
        ax.legend(fontsize=8)
        ax.grid(True, alpha=0.3)
    written.append(_savefig(fig, os.path.join(outdir, "clairvoyant.png")))
    return written


#: The sweeps of the Pareto figure: label, system, axes (each law's parameters, or the damper
#: range for the on-off laws, or the passive damper and spring for the envelope).
PARETO_SWEEPS = (
    ("passive (c_sh1 x k_s1)", "passive", {"csh1": np.linspace(500, 9000, 10), "ks1": [8000.0, 15302.0, 30000.0]}),
    ("active skyhook", "active", {"bs": np.linspace(0, 5000, 6), "bu": np.linspace(0, 2800, 6)}),
    ("active hybrid", "active", {"law": ["hybrid"], "gain": np.linspace(500, 8000, 6), "blend": np.linspace(0, 1, 6)}),
    ("active LQR", "active", {"law": ["lqr"], "q_travel": [1.0, 1e2, 1e3, 1e4], "q_tire": [0.0, 1e4, 1e5, 1e6]}),
    ("semi-active skyhook (Eq. 19)", "semi-active", {"bs": np.linspace(0, 5000, 6), "bu": np.linspace(0, 2800, 6)}),
    ("semi-active hybrid, clipped", "semi-active", {"law": ["hybrid"], "gain": np.linspace(500, 8000, 6), "blend": np.linspace(0, 1, 6)}),
    ("active groundhook", "active", {"law": ["groundhook"], "bg": np.linspace(0, 5000, 8)}),
    ("semi-active LQR, clipped", "semi-active", {"law": ["lqr"], "q_travel": [1.0, 1e2, 1e3, 1e4], "q_tire": [0.0, 1e4, 1e5, 1e6]}),
    ("semi-active skyhook, clipped", "semi-active", {"law": ["skyhook-clipped"], "bs": np.linspace(0, 10000, 8)}),
    ("semi-active skyhook, on-off", "semi-active", {"law": ["skyhook-on-off"], "c_max": np.linspace(2000, 10000, 5), "c_min": [500.0, 1741.0]}),
    ("semi-active groundhook, on-off", "semi-active", {"law": ["groundhook-on-off"], "c_max": np.linspace(2000, 10000, 5), "c_min": [500.0, 1741.0]}),
    ("semi-active ADD", "semi-active", {"law": ["add"], "c_max": np.linspace(2000, 10000, 5), "c_min": [500.0, 1741.0]}),
    ("semi-active SH-ADD", "semi-active", {"law": ["sh-add"], "alpha_x": [0.02, 0.05, 0.1, 0.2], "c_max": [4000.0, 7000.0, 10000.0]}),
)


def _pareto(outdir: str, road=None) -> List[str]:
    """pareto.png: comfort (a_w) against road holding (RMS dynamic tire load over static) on
    the ISO 8608 road, each law's front over its parameters and the passive envelope, with
    the paper's gains marked."""
    import matplotlib.pyplot as plt

    road = qvm_rs.Iso8608Road() if road is None else road
    fig, ax = plt.subplots(figsize=(10, 6.5))
    ax.set_prop_cycle(color=plt.cm.tab20(np.linspace(0, 1, 20)))
    # The window around the passive envelope; a front entirely outside it says so.
    xmax, ymax = 1.0, 0.16
    for label, system, axes in PARETO_SWEEPS:
        r = qvm_rs.sweep(axes, ["a_w", "tire_load_ratio"], system=system, road=road)
        front = qvm_rs.pareto(r, ["a_w", "tire_load_ratio"])
        style = "k--" if system == "passive" else ("-o" if system == "active" else "-s")
        inside = (front["a_w"] <= xmax) & (front["tire_load_ratio"] <= ymax)
        if not inside.any() and len(front):
            label += f" (off the plot: a_w >= {front['a_w'].min():.2g})"
        ax.plot(front["a_w"], front["tire_load_ratio"], style, ms=3, lw=1.2, label=label)
    for (bs, bu), text in (((841.0, 2512.0), "paper's optimum (841, 2512)"),
                           ((1256.2, 2800.0), "qvm's Table 2 optimum (1256, 2800)")):
        m = qvm_rs.comfort(qvm_rs.simulate("active", bs=bs, bu=bu, road=road))
        ax.plot(m["a_w"], m["dynamic_load_ratio"], "*", ms=13, mec="k", label=f"active, {text}")
    ax.set_xlim(0.3, xmax)
    ax.set_ylim(0.07, ymax)
    ax.set_xlabel("ride comfort: ISO 2631-1 a_w (Wk) [m/s²]")
    ax.set_ylabel("road holding: RMS dynamic tire load / static load [-]")
    ax.set_title(f"Pareto fronts on ISO 8608 class C, {road.length:g} m at {road.speed:g} m/s (lower-left is better)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    return [_savefig(fig, os.path.join(outdir, "pareto.png"))]


def _cell(v) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "1" if v else "0"
    return repr(float(v))


def main(argv: Optional[Sequence[str]] = None) -> int:
    p = argparse.ArgumentParser(prog="python -m qvm_rs.figures", description=__doc__.splitlines()[0])
    p.add_argument("outdir", help="folder to write the PNG and CSV files into")
    p.add_argument("--bs", type=float, default=qvm_rs.DEFAULT_GAINS[0], help="b_s of the comparison (default: the paper's best)")
    p.add_argument("--bu", type=float, default=qvm_rs.DEFAULT_GAINS[1], help="b_u of the comparison (default: the paper's best)")
    p.add_argument("--grid", type=int, nargs=2, default=tuple(qvm_rs._core.LANDSCAPE_GRID),
                   metavar=("NBS", "NBU"), help="landscape grid size (default: the CLI's landscape)")
    p.add_argument("--system", default="active", choices=["active", "semi-active"],
                   help="system of the optimisation and landscape (default active)")
    p.add_argument("--threads", type=int, default=None, help="threads for the landscape")
    a = p.parse_args(argv)
    try:
        paths = write_all(a.outdir, bs=a.bs, bu=a.bu, grid=a.grid, system=a.system, threads=a.threads)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    for path in paths:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
