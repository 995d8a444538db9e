"""The full car's figures, written by ``python -m qvm_rs.figures``:

* ``full_car.png``: the twist test, the paper's double bump under the left track alone, on the
  passive, active and semi-active full cars: heave, pitch, roll, the seat's vertical
  acceleration, and the front tire forces on the bumped and the flat side;
* ``anti_roll_bars.png`` (and ``anti_roll_bars.csv``): the anti-roll bars' stiffness swept on a
  class C road of two isotropic tracks: comfort at an off-centre seat against the body's roll
  and against road holding.
"""

from __future__ import annotations

import csv
import os

import numpy as np

import qvm_rs

#: The systems drawn, with their line styles.
SYSTEMS = (("passive", "k-"), ("active", "C0-"), ("semi-active", "C3-"))

#: The bars' roll stiffness at the wheels swept, front and rear alike, N m/rad.
ARB_STIFFNESS = (0.0, 10e3, 20e3, 30e3, 45e3, 60e3, 80e3)

#: The study's seat: the driver's, ahead of the centre of mass and left of the centreline, m.
STUDY_SEAT = (0.3, 0.35)


def full_car_figure(outdir: str, save) -> str:
    """The twist test's time response."""
    import matplotlib.pyplot as plt

    runs = {name: qvm_rs.simulate_model("full-car", name, track="left") for name, _ in SYSTEMS}
    for name, r in runs.items():
        if not r.success:
            raise RuntimeError(f"the {name} full car failed on the twist test: {r.message}")
    panels = (
        ("heave_m", 1e3, "heave z [mm]"),
        ("pitch_rad", 1e3, "pitch θ, nose up [mrad]"),
        ("roll_rad", 1e3, "roll φ, left up [mrad]"),
        ("seat_acceleration_m_s2", 1.0, "seat acceleration [m/s²]"),
        ("front_left_tire_force_N", 1.0, "front left tire\nforce, bumped [N]"),
        ("front_right_tire_force_N", 1.0, "front right tire\nforce, flat [N]"),
    )
    fig, axes = plt.subplots(len(panels), 1, figsize=(10, 13), sharex=True)
    for ax, (column, scale, label) in zip(axes, panels):
        for name, style in SYSTEMS:
            r = runs[name]
            seat = r.report["seat"]
            ax.plot(r["t_s"], r[column] * scale, style, lw=1.1,
                    label=f"{name} (seat a_v = {seat['a_v_m_s2']:.2f} m/s², roll a_w = "
                          f"{seat['a_w_roll_rad_s2']:.2f} rad/s²)")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    t = runs["passive"]["t_s"]
    axes[-1].set_xlim(t[0], t[-1])
    axes[-1].set_xlabel("time t [s]")
    axes[0].set_title("Full car, twist test: the paper's double bump under the left wheels alone\n"
                      "(the default car: Table 1 at every corner, 2.4 m wheelbase, 1.5 m track, no anti-roll bar)")
    fig.tight_layout()
    fig.legend(*axes[0].get_legend_handles_labels(), loc="upper center", bbox_to_anchor=(0.5, 0.0),
               ncol=1, fontsize=9, frameon=False)
    return save(fig, os.path.join(outdir, "full_car.png"))


def anti_roll_bar_study(stiffness=ARB_STIFFNESS, *, road=None, systems=("passive", "semi-active"),
                        seat=STUDY_SEAT) -> list[dict]:
    """Each system at each bar stiffness (front and rear alike) on ``road`` (500 m of class C
    at 15 m/s, two isotropic tracks): the seat's ISO 2631-1 values, the body's RMS roll, and
    the RMS dynamic tire force over the four wheels."""
    road = road if road is not None else qvm_rs.Iso8608Road("C", speed=15.0, length=500.0, seed=1)
    rows = []
    for system in systems:
        for k in stiffness:
            r = qvm_rs.simulate_model("full-car", system, road=road, seat=seat[0], seat_y=seat[1],
                                      vehicle={"arb_front": k, "arb_rear": k})
            if not r.success:
                raise RuntimeError(f"the {system} full car failed with bars of {k:g} N m/rad: {r.message}")
            tire = np.concatenate([r[f"{c}_tire_force_N"] for c in ("front_left", "front_right", "rear_left",
                                                                     "rear_right")])
            seat_iso = r.report["seat"]
            rows.append({
                "system": system, "arb_N_m_rad": k, "a_v_m_s2": seat_iso["a_v_m_s2"],
                "a_w_roll_rad_s2": seat_iso["a_w_roll_rad_s2"], "a_w_vertical_m_s2": seat_iso["a_w_vertical_m_s2"],
                "rms_roll_rad": float(np.sqrt(np.mean(r["roll_rad"] ** 2))),
                "rms_tire_force_N": float(np.sqrt(np.mean(tire**2))),
            })
    return rows


def anti_roll_bars_figure(outdir: str, save, rows=None) -> list[str]:
    """The study's table and its two trade-offs."""
    import matplotlib.pyplot as plt

    rows = rows if rows is not None else anti_roll_bar_study()
    path = os.path.join(outdir, "anti_roll_bars.csv")
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows({k: (repr(float(v)) if isinstance(v, float) else v) for k, v in r.items()} for r in rows)
    fig, (roll_ax, hold_ax) = plt.subplots(1, 2, figsize=(12, 5), sharey=True)
    for (system, style) in (("passive", "ko-"), ("semi-active", "C3s-")):
        mine = [r for r in rows if r["system"] == system]
        if not mine:
            continue
        a_v = [r["a_v_m_s2"] for r in mine]
        roll_ax.plot([1e3 * r["rms_roll_rad"] for r in mine], a_v, style, label=system)
        hold_ax.plot([r["rms_tire_force_N"] for r in mine], a_v, style, label=system)
        for r in mine:
            for ax, x in ((roll_ax, 1e3 * r["rms_roll_rad"]), (hold_ax, r["rms_tire_force_N"])):
                ax.annotate(f"{r['arb_N_m_rad'] / 1e3:g}", (x, r["a_v_m_s2"]), textcoords="offset points",
                            xytext=(4, 4), fontsize=7, color=style[:2] if style[0] == "C" else "k")
    roll_ax.set_xlabel("RMS body roll [mrad]")
    hold_ax.set_xlabel("RMS dynamic tire force, four wheels [N] (road holding: lower is better)")
    roll_ax.set_ylabel(f"seat a_v, ISO 2631-1 [m/s²] (seat {STUDY_SEAT[0]:g} m ahead, {STUDY_SEAT[1]:g} m left)")
    for ax in (roll_ax, hold_ax):
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=9)
    fig.suptitle("Anti-roll bars on a class C road of two isotropic tracks (500 m at 15 m/s): each point one "
                 "stiffness, front and rear alike, in kN m/rad")
    fig.tight_layout()
    return [path, save(fig, os.path.join(outdir, "anti_roll_bars.png"))]


def write(outdir: str, save) -> list[str]:
    """Every full-car figure into ``outdir`` through ``save(fig, path)``; returns the paths."""
    return [full_car_figure(outdir, save), *anti_roll_bars_figure(outdir, save)]
