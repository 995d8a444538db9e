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
* ``full_car.png``, ``anti_roll_bars.png`` and ``anti_roll_bars.csv``: the full car's twist
  test, and its anti-roll bars swept on a class C road of two tracks
  (:mod:`qvm_rs.full_car_figures`);
* ``table2.csv`` (qvm's optimum per start next to the paper's), ``compare.csv`` (section 6),
  ``landscape.csv`` (bs, bu, f).
"""

from __future__ import annotations

import argparse
import csv
import os
import sys
from collections.abc import Sequence

import numpy as np

import qvm_rs
from qvm_rs import PAPER_TABLE2, _core, full_car_figures, half_car_figures, plotting

SYSTEM_LABELS = (("passive", "passive"), ("active", "active"), ("semi-active", "semi-active"))


def _gains(name: str, bs: float, bu: float) -> dict:
    """The gains as keywords for a controlled system; the passive system has none."""
    return {} if name == "passive" else {"bs": bs, "bu": bu}


def _savefig(fig, path: str) -> str:
    fig.tight_layout()
    # bbox "tight" keeps figure legends placed below the axes (tight_layout ignores them).
    fig.savefig(path, dpi=110, bbox_inches="tight", pad_inches=0.1)
    import matplotlib.pyplot as plt

    plt.close(fig)
    return path


#: Reference lines: the paper's limits, the static load and contact loss, each its own style.
LIMIT_STYLE = {"color": "firebrick", "ls": "--", "lw": 1.1}
STATIC_STYLE = {"color": "0.45", "ls": "-.", "lw": 1.1}
CONTACT_STYLE = {"color": "k", "ls": ":", "lw": 1.6}
#: Section 6's limits, the core's: comfort |body acceleration| < 4 m/s², road holding
#: |F_z - static| < 1.4 g (m_s + m_u).
COMFORT_LIMIT = float(_core.COMFORT_LIMIT)
SAFETY_LIMIT_G = float(_core.SAFETY_LIMIT_G)


def comparison_panels(static: float):
    """Figs. 12-15: (file, signal, title, reference lines) with the section 6 limits. The
    tire panel plots the total force F_z, so contact is lost at 0 N; the lower road-holding
    bound, static - 1.4 static < 0, cannot be reached and is not drawn."""
    comfort = f"comfort limit |body acceleration| = {COMFORT_LIMIT:g} m/s²"
    upper = SAFETY_LIMIT_G
    return [
        ("fig12_body_acceleration.png", "body_acceleration", "Fig. 12: body acceleration",
         ((-COMFORT_LIMIT, comfort, LIMIT_STYLE), (COMFORT_LIMIT, comfort, LIMIT_STYLE))),
        ("fig13_body_velocity.png", "body_velocity", "Fig. 13: body velocity", ()),
        ("fig14_body_displacement.png", "body_displacement", "Fig. 14: body displacement", ()),
        ("fig15_vertical_tire_force.png", "contact_force", "Fig. 15: vertical tire force",
         ((static * (1 + upper), f"road-holding limit: static + {upper:g} g (m_s + m_u) = {static * (1 + upper):.0f} N",
           LIMIT_STYLE),
          (static, f"static tire load g (m_s + m_u) = {static:.0f} N", STATIC_STYLE),
          (0.0, (f"F_z = 0 N: the wheel loses contact (the lower road-holding bound, "
                f"{static * (1 - upper):.0f} N, cannot be reached)"), CONTACT_STYLE))),
    ]


def _pad_ylim(ax, pad: float = 0.06):
    """Room around every line, the reference lines too, so that none lies on the frame."""
    ys = [np.asarray(line.get_ydata(), dtype=float) for line in ax.get_lines()]
    lo, hi = min(np.nanmin(y) for y in ys), max(np.nanmax(y) for y in ys)
    ax.set_ylim(lo - pad * (hi - lo), hi + pad * (hi - lo))


def comparison_figure(runs, panels):
    """comparison.png: Figs. 12-15 in a 2 x 2 grid, one legend below the panels (off the data)."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(12, 7))
    for ax, (_, signal, title, limits) in zip(axes.flat, panels):
        plotting.time_responses(runs, signal, ax=ax, limits=limits, legend=False)
        ax.set_title(title)
        _pad_ylim(ax)
    fig.tight_layout()
    handles: dict[str, object] = {}
    for ax in axes.flat:
        for h, label in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(label, h)
    systems = [label for label in handles if label in runs]
    others = [label for label in handles if label not in runs]
    # Two rows below the panels: the systems, then the reference lines.
    first = fig.legend([handles[k] for k in systems], systems, loc="upper center", bbox_to_anchor=(0.5, 0.0),
                       ncol=max(1, len(systems)), fontsize=9, frameon=False)
    if others:
        height = first.get_window_extent(plotting.renderer_of(fig)).height / fig.bbox.height
        fig.legend([handles[k] for k in others], others, loc="upper center", bbox_to_anchor=(0.5, -height),
                   ncol=2, fontsize=9, frameon=False)
    return fig


def write_all(
    outdir: str,
    *,
    bs: float = qvm_rs.DEFAULT_GAINS[0],
    bu: float = qvm_rs.DEFAULT_GAINS[1],
    grid: Sequence[int] = tuple(qvm_rs._core.LANDSCAPE_GRID),
    system: str = "active",
    threads: int | None = None,
    laws: Sequence[str] | None = None,
) -> list[str]:
    """Write every figure and table into ``outdir``; returns the paths written. ``laws``
    limits the law comparison to those laws (every law by default)."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    if len(grid) != 2 or min(grid) < 2:
        raise ValueError(f"grid must be two sizes >= 2, got {grid!r}")
    os.makedirs(outdir, exist_ok=True)
    written: list[str] = []
    runs: dict[str, qvm_rs.SimulationResult] = {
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

    panels = comparison_panels(qvm_rs.Vehicle().static_tire_load)
    for fname, signal, title, limits in panels:
        fig, ax = plt.subplots(figsize=(7, 4))
        plotting.time_responses(runs, signal, ax=ax, limits=limits, legend=False)
        ax.set_title(f"{title} (b_s = {bs:g}, b_u = {bu:g})")
        _pad_ylim(ax)
        fig.tight_layout()
        plotting.legend_clear_of_data(ax, fontsize=8)
        written.append(_savefig(fig, os.path.join(outdir, fname)))

    fig = comparison_figure(runs, panels)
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

    written += _controllers(outdir, laws=laws)
    written += _pareto(outdir)
    written += half_car_figures.write(outdir, _savefig)
    written += full_car_figures.write(outdir, _savefig)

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


#: Bar and line colours of the two controlled systems.
SYSTEM_COLOURS = {"active": "tab:orange", "semi-active": "tab:green"}


def share_label(v: float) -> str:
    """A law's share of the gap in per cent as its bar is labelled (more digits near 0)."""
    return f"{v:+.1f} %" if v == 0 or abs(v) >= 0.05 else f"{v:+.2g} %"


def law_share_bars(rows, loss_ax, gain_ax) -> dict[str, float]:
    """Each law's share of the passive-to-optimum gap on the linear plant as a labelled bar:
    gains (>= 0) on ``gain_ax`` (linear, 0 to 100 %+), losses on ``loss_ax`` (symmetric log,
    so that a law far worse than passive does not dwarf the rest); the same law tuned on the
    non-linear plant as a tick. The two axes share y. Returns {bar label: share in %}."""
    optima = {r["law"]: r for r in rows if r["law"].startswith("clairvoyant")}
    linear = [r for r in rows if r["plant"] == "linear" and r["law"] not in ("passive", *optima)]
    nonlinear = {(r["law"], r["system"]): r["gap_closed"] for r in rows if r["plant"] == "non-linear"}
    labels = [f"{r['law']} ({r['system']}){' *' if 'violates' in r['note'] else ''}" for r in linear]
    share = np.array([100 * r["gap_closed"] for r in linear], dtype=float)
    other = np.array([100 * nonlinear.get((r["law"], r["system"]), np.nan) for r in linear], dtype=float)
    colours = np.array([SYSTEM_COLOURS.get(r["system"], "tab:grey") for r in linear], dtype=object)
    y = np.arange(len(linear))
    for ax, keep, mark in ((gain_ax, share >= 0, other >= 0), (loss_ax, share < 0, other < 0)):
        sign = 1.0 if ax is gain_ax else -1.0
        if keep.any():
            ax.barh(y[keep], share[keep], height=0.7, color=list(colours[keep]))
        ax.plot(other[mark], y[mark], "k|", ms=12, mew=2)
        # Each value beyond the end of its bar or its tick, whichever lies further out.
        for k in np.flatnonzero(keep):
            end = share[k] if not mark[k] else sign * max(sign * share[k], sign * other[k])
            ax.annotate(share_label(share[k]), (end, y[k]), xytext=(5 * sign, 0), textcoords="offset points",
                        ha="left" if sign > 0 else "right", va="center", fontsize=8)
        ax.grid(True, axis="x", alpha=0.3)
    # Losses: symmetric log below -10 %, with room to the left of the worst for its label.
    worst = max([10.0] + [-v for v in np.concatenate([share, other]) if np.isfinite(v) and v < 0])
    loss_ax.set_xscale("symlog", linthresh=10.0, linscale=1.0)
    loss_ax.set_xlim(-10 ** (np.log10(worst) + 1.2), 0.0)
    loss_ax.set_yticks(y, labels, fontsize=8)
    loss_ax.set_ylim(len(linear) - 0.5, -0.5)
    loss_ax.set_xlabel("loss: worse than passive [%]\n(linear to -10 %, logarithmic beyond)")
    loss_ax.set_title("losses")
    if not (share < 0).any():
        loss_ax.text(0.5, 0.5, "no law is worse than passive", transform=loss_ax.transAxes, ha="center")
    semi = optima.get("clairvoyant-semi-active")
    if semi is not None:
        gain_ax.axvline(100 * semi["gap_closed"], color="tab:green", lw=1.2, ls="--")
    gain_ax.axvline(100, color="k", lw=0.8, ls="--")
    gain_ax.set_xlim(0.0, max(112.0, 1.12 * np.nanmax(np.concatenate([share, other, [0.0]]))))
    gain_ax.tick_params(axis="y", left=False, labelleft=False)
    gain_ax.set_xlabel("gain: share of the passive-to-active-optimum gap closed [%]")
    gain_ax.set_title("gains")
    return dict(zip(labels, share))


def share_legend_handles(rows):
    """The legend of :func:`law_share_bars`: the systems' bars, the tick and the optima."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    handles = [Patch(color=c, label=f"{system}, tuned on the linear plant") for system, c in SYSTEM_COLOURS.items()]
    handles.append(Line2D([], [], color="k", marker="|", ls="none", ms=12, mew=2,
                          label="the same law tuned on the non-linear plant"))
    semi = next((r for r in rows if r["law"] == "clairvoyant-semi-active"), None)
    if semi is not None:
        p = semi["parameters"]
        where = (f"c in [{p['c_min']:.0f}, {p['c_max']:.0f}] N s/m" if "c_min" in p else "on the measured band")
        handles.append(Line2D([], [], color="tab:green", lw=1.2, ls="--", label=(
            f"semi-active optimum, {100 * semi['gap_closed']:.1f} % ({where})")))
    handles.append(Line2D([], [], color="k", lw=0.8, ls="--", label="active optimum, 100 %"))
    handles.append(Line2D([], [], ls="none", label="* after a law's name: it violates a limit"))
    return handles


def controllers_figure(rows, passive, optimum):
    """controllers.png: the labelled shares (losses and gains on their own scales) and the body
    acceleration of passive, the best semi-active and active laws and both optima."""
    import matplotlib.pyplot as plt

    semi = next((r for r in rows if r["law"] == "clairvoyant-semi-active"), None)
    if semi is not None and "c_min" not in semi["parameters"]:
        raise ValueError("controllers_figure reruns the rows on their range; a comparison on a measured band has none")
    fig, (loss_ax, gain_ax, times) = plt.subplots(1, 3, figsize=(17, 6.5),
                                                  gridspec_kw={"width_ratios": [0.7, 0.9, 1.15]})
    gain_ax.sharey(loss_ax)
    law_share_bars(rows, loss_ax, gain_ax)
    linear = [r for r in rows if r["plant"] == "linear"]

    def best(system):
        ok = [r for r in linear if r["system"] == system and not r["law"].startswith("clairvoyant")
              and "violates" not in r["note"]]
        return min(ok, key=lambda r: r["f"]) if ok else None

    times.plot(passive.t, passive.body_acceleration, color="tab:blue", lw=1.0,
               label=f"passive: f = {next(r for r in linear if r['law'] == 'passive')['f']:.3f}")
    for system in ("semi-active", "active"):
        r = best(system)
        if r is None:
            continue
        run = qvm_rs.simulate(system, law=r["law"], dt_out=1e-3, plant="linear", **r["parameters"])
        times.plot(run.t, run.body_acceleration, color=SYSTEM_COLOURS[system], lw=1.0,
                   label=f"best {system}: {r['law']}, f = {r['f']:.3f}")
    semi = next((r for r in rows if r["law"] == "clairvoyant-semi-active"), None)
    if semi is not None:
        times.plot(semi["trajectory"]["t"], semi["trajectory"]["body_acceleration"], color="tab:green",
                   lw=1.2, ls="--", label=f"semi-active optimum: f = {semi['f']:.3f}")
    times.plot(optimum.t, optimum.body_acceleration, color="k", lw=1.2, ls="--",
               label=f"active optimum: f* = {optimum.f_star:.3f}")
    times.set_xlabel("time [s]")
    times.set_ylabel("body acceleration [m/s²]")
    times.set_title("body acceleration on the paper's double bump, linear plant")
    times.grid(True, alpha=0.3)
    fig.suptitle("each law tuned on the double bump within passive's travel, F_z >= 0: "
                 "its share of the gap between passive (0 %) and the clairvoyant active optimum (100 %)",
                 fontsize=11)
    fig.tight_layout()
    plotting.legend_clear_of_data(times, fontsize=8)
    # The bars' legend below both bar panels, off the bars.
    left, right = loss_ax.get_position().x0, gain_ax.get_position().x1
    fig.legend(handles=share_legend_handles(rows), loc="upper center", bbox_to_anchor=(0.5 * (left + right), 0.0),
               ncol=2, fontsize=8, frameon=False)
    return fig


def _controllers(outdir: str, rows=None, laws: Sequence[str] | None = None) -> list[str]:
    """controllers.csv (qvm-cli controllers) and controllers.png: each law's share of the gap
    between passive and the active optimum on the linear plant (and on the non-linear plant),
    beside the semi-active optimum's, and the body acceleration of the best laws and of both
    optima; clairvoyant.png: the optimum's force, travel and tire force."""
    import matplotlib.pyplot as plt

    rows = qvm_rs.compare_laws(laws=laws) if rows is None else rows
    columns = list(qvm_rs._core.LAW_COMPARISON_COLUMNS)
    path = os.path.join(outdir, "controllers.csv")
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(columns)
        for r in rows:
            w.writerow([_comparison_cell(r[c]) for c in columns])
    passive = qvm_rs.simulate("passive", dt_out=1e-3, plant="linear")
    optimum = qvm_rs.clairvoyant()
    fig = controllers_figure(rows, passive, optimum)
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
#: range for the on-off laws, or the passive damper and spring for the envelope); passive,
#: then the active laws, then the semi-active ones (the legend's order).
PARETO_SWEEPS = (
    ("passive (c_sh1 x k_s1)", "passive", {"csh1": np.linspace(500, 9000, 10), "ks1": [8000.0, 15302.0, 30000.0]}),
    ("active skyhook", "active", {"bs": np.linspace(0, 5000, 6), "bu": np.linspace(0, 2800, 6)}),
    ("active hybrid", "active", {"law": ["hybrid"], "gain": np.linspace(500, 8000, 6), "blend": np.linspace(0, 1, 6)}),
    ("active LQR", "active", {"law": ["lqr"], "q_travel": [1.0, 1e2, 1e3, 1e4], "q_tire": [0.0, 1e4, 1e5, 1e6]}),
    ("active groundhook", "active", {"law": ["groundhook"], "bg": np.linspace(0, 5000, 8)}),
    ("semi-active skyhook (Eq. 19)", "semi-active", {"bs": np.linspace(0, 5000, 6), "bu": np.linspace(0, 2800, 6)}),
    ("semi-active skyhook, clipped", "semi-active", {"law": ["skyhook-clipped"], "bs": np.linspace(0, 10000, 8)}),
    ("semi-active skyhook, on-off", "semi-active", {"law": ["skyhook-on-off"], "c_max": np.linspace(2000, 10000, 5), "c_min": [500.0, 1741.0]}),
    ("semi-active hybrid, clipped", "semi-active", {"law": ["hybrid"], "gain": np.linspace(500, 8000, 6), "blend": np.linspace(0, 1, 6)}),
    ("semi-active LQR, clipped", "semi-active", {"law": ["lqr"], "q_travel": [1.0, 1e2, 1e3, 1e4], "q_tire": [0.0, 1e4, 1e5, 1e6]}),
    ("semi-active groundhook, on-off", "semi-active", {"law": ["groundhook-on-off"], "c_max": np.linspace(2000, 10000, 5), "c_min": [500.0, 1741.0]}),
    ("semi-active ADD", "semi-active", {"law": ["add"], "c_max": np.linspace(2000, 10000, 5), "c_min": [500.0, 1741.0]}),
    ("semi-active SH-ADD", "semi-active", {"law": ["sh-add"], "alpha_x": [0.02, 0.05, 0.1, 0.2], "c_max": [4000.0, 7000.0, 10000.0]}),
)

#: Colour and marker of each front: every pair distinct, active filled on solid lines,
#: semi-active hollow on dashed ones, the passive envelope a thick grey line.
PARETO_STYLES = {
    "passive (c_sh1 x k_s1)": ("0.35", ""),
    "active skyhook": ("tab:blue", "o"),
    "active hybrid": ("tab:orange", "^"),
    "active LQR": ("tab:green", "D"),
    "active groundhook": ("tab:red", "v"),
    "semi-active skyhook (Eq. 19)": ("tab:purple", "o"),
    "semi-active skyhook, clipped": ("tab:brown", "s"),
    "semi-active skyhook, on-off": ("tab:pink", "^"),
    "semi-active hybrid, clipped": ("tab:olive", "D"),
    "semi-active LQR, clipped": ("tab:cyan", "v"),
    "semi-active groundhook, on-off": ("tab:gray", "P"),
    "semi-active ADD": ("navy", "<"),
    "semi-active SH-ADD": ("teal", "h"),
}

#: The active gains marked on the Pareto figure: (b_s, b_u), label, marker style.
PARETO_OPTIMA = (
    ((841.0, 2512.0), "active, the paper's optimum (841, 2512)",
     {"marker": "X", "color": "crimson", "mec": "k", "ms": 13}),
    ((1256.2, 2800.0), "active, qvm's Table 2 optimum (1256, 2800)",
     {"marker": "*", "color": "gold", "mec": "k", "ms": 19}),
)


def pareto_figure(road=None, sweeps=PARETO_SWEEPS, window=(0.3, 1.0, 0.07, 0.16)):
    """The Pareto figure (see :func:`_pareto`) on ``road`` from ``sweeps``; returns the figure.
    ``window`` is (x_min, x_max, y_min, y_max); a front entirely outside it says so."""
    import matplotlib.pyplot as plt

    road = qvm_rs.Iso8608Road() if road is None else road
    fig, ax = plt.subplots(figsize=(10, 6.5))
    xmin, xmax, ymin, ymax = window
    for label, system, axes in sweeps:
        r = qvm_rs.sweep(axes, ["a_w", "tire_load_ratio"], system=system, road=road)
        front = qvm_rs.pareto(r, ["a_w", "tire_load_ratio"])
        colour, marker = PARETO_STYLES.get(label, ("k", "o"))
        inside = (front["a_w"] <= xmax) & (front["tire_load_ratio"] <= ymax)
        if not inside.any() and len(front):
            label += f" (off the plot: a_w >= {front['a_w'].min():.2g})"
        if system == "passive":
            style = {"color": colour, "ls": "-", "lw": 2.5, "alpha": 0.7}
        else:
            style = {"color": colour, "marker": marker, "ms": 6, "lw": 1.2, "ls": "-" if system == "active" else "--",
                     "mfc": colour if system == "active" else "white", "mew": 1.4}
        ax.plot(front["a_w"], front["tire_load_ratio"], label=label, **style)
    for (bs, bu), text, style in PARETO_OPTIMA:
        m = qvm_rs.comfort(qvm_rs.simulate("active", bs=bs, bu=bu, road=road))
        ax.plot(m["a_w"], m["dynamic_load_ratio"], ls="none", label=text, **style)
    ax.set_xlim(xmin, xmax)
    ax.set_ylim(ymin, ymax)
    ax.set_xlabel("ride comfort: ISO 2631-1 a_w (Wk) [m/s²]")
    ax.set_ylabel("road holding: RMS dynamic tire load / static load [-]")
    ax.set_title(f"Pareto fronts on ISO 8608 class C, {road.length:g} m at {road.speed:g} m/s (lower-left is better)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="center left", bbox_to_anchor=(1.01, 0.5), labelspacing=0.8)
    _zoom_on_cluster(ax)
    return fig


def _zoom_on_cluster(ax, radius: float = 0.03, fronts: int = 3):
    """An inset magnifying the densest spot where ``fronts`` or more fronts' points lie within
    ``radius`` (in axes fractions) of one another, placed in a corner clear of the data."""
    from matplotlib.transforms import Bbox

    to_axes = ax.transAxes.inverted()
    points = []
    for k, line in enumerate(ax.get_lines()):
        xy = to_axes.transform(ax.transData.transform(line.get_xydata()))
        points += [(k, p) for p in xy if np.all((p >= 0) & (p <= 1))]
    best = []
    for _, p in points:
        near = [(k, q) for k, q in points if np.hypot(*(q - p)) <= radius]
        if len({k for k, _ in near}) >= fronts and len(near) > len(best):
            best = near
    if not best:
        return None
    lo = np.min([q for _, q in best], axis=0) - radius / 3
    hi = np.max([q for _, q in best], axis=0) + radius / 3
    (x0, y0), (x1, y1) = ax.transData.inverted().transform(ax.transAxes.transform([lo, hi]))
    data = plotting.data_paths(ax)
    for bounds in ([0.6, 0.04, 0.37, 0.3], [0.6, 0.66, 0.37, 0.3], [0.03, 0.04, 0.37, 0.3], [0.03, 0.66, 0.37, 0.3]):
        box = ax.transAxes.transform_bbox(Bbox.from_bounds(*bounds))
        if plotting.overlaps(box, data, pad=4.0) == 0:
            break
    else:
        return None
    inset = ax.inset_axes(bounds)
    for line in ax.get_lines():
        inset.plot(line.get_xdata(), line.get_ydata(), color=line.get_color(), ls=line.get_linestyle(),
                   lw=line.get_linewidth(), marker=line.get_marker(), ms=1.3 * line.get_markersize(),
                   mfc=line.get_markerfacecolor(), mec=line.get_markeredgecolor(), mew=line.get_markeredgewidth(),
                   alpha=line.get_alpha())
    inset.set_xlim(x0, x1)
    inset.set_ylim(y0, y1)
    inset.tick_params(labelsize=7)
    inset.grid(True, alpha=0.3)
    inset.set_title("zoom", fontsize=8)
    ax.indicate_inset_zoom(inset, edgecolor="0.4")
    return inset


def _pareto(outdir: str, road=None) -> list[str]:
    """pareto.png: comfort (a_w) against road holding (RMS dynamic tire load over static) on
    the ISO 8608 road, each law's front over its parameters and the passive envelope, with
    the paper's gains and qvm's Table 2 optimum marked."""
    return [_savefig(pareto_figure(road), os.path.join(outdir, "pareto.png"))]


def _cell(v) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "1" if v else "0"
    return repr(float(v))


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m qvm_rs.figures", description=__doc__.splitlines()[0])
    p.add_argument("outdir", help="folder to write the PNG and CSV files into")
    p.add_argument("--bs", type=float, default=qvm_rs.DEFAULT_GAINS[0], help="b_s of the comparison (default: the paper's best)")
    p.add_argument("--bu", type=float, default=qvm_rs.DEFAULT_GAINS[1], help="b_u of the comparison (default: the paper's best)")
    p.add_argument("--grid", type=int, nargs=2, default=tuple(qvm_rs._core.LANDSCAPE_GRID),
                   metavar=("NBS", "NBU"), help="landscape grid size (default: the CLI's landscape)")
    p.add_argument("--system", default="active", choices=["active", "semi-active"],
                   help="system of the optimisation and landscape (default active)")
    p.add_argument("--threads", type=int, default=None, help="threads for the landscape")
    p.add_argument("--laws", type=lambda v: v.split(","), default=None,
                   help="the laws of the law comparison, comma-separated as qvm-cli controllers --laws "
                        "(default: every law)")
    a = p.parse_args(argv)
    try:
        paths = write_all(a.outdir, bs=a.bs, bu=a.bu, grid=a.grid, system=a.system, threads=a.threads,
                          laws=a.laws)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    for path in paths:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
