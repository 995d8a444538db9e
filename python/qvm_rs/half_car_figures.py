"""The half car's figures, written by ``python -m qvm_rs.figures``:

* ``half_car.png``: the passive, active and semi-active half cars on the paper's double bump:
  bounce, pitch, the seat's vertical acceleration, and both tire forces, with the instants each
  wheel meets each bump;
* ``pitch_phase.png``: a still sketch of the pitch phase between the axles on bump 1: the body
  drawn over the road at instants as the front and then the rear wheel cross it, and the body's
  height at each axle over time, the rear following the front by the wheelbase delay.
"""

from __future__ import annotations

import os

import numpy as np

import qvm_rs

#: The systems drawn, with their line styles.
SYSTEMS = (("passive", "k-"), ("active", "C0-"), ("semi-active", "C3-"))


def _arrivals(h: qvm_rs.HalfCar):
    """When each wheel meets each of the paper's bumps: (label, time) pairs."""
    out = []
    for k, (start, speed) in enumerate(((0.5, 20 / 3.6), (2.0, 10 / 3.6)), start=1):
        out.append((f"front, bump {k}", start))
        out.append((f"rear, bump {k}", start + h.wheelbase / speed))
    return out


def half_car_figure(outdir: str, save) -> str:
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MultipleLocator

    h = qvm_rs.HalfCar()
    runs = {name: qvm_rs.simulate(name, vehicle=h) for name, _ in SYSTEMS}
    for name, r in runs.items():
        if not r.success:
            raise RuntimeError(f"the {name} half car failed: {r.message}")
    panels = (
        ("bounce", 1e3, "bounce z [mm]"),
        ("pitch", 1e3, "pitch θ, nose up [mrad]"),
        ("seat_acceleration", 1.0, "seat acceleration [m/s²]"),
        ("front_tire_force", 1.0, "front dynamic tire force [N]"),
        ("rear_tire_force", 1.0, "rear dynamic tire force [N]"),
    )
    fig, axes = plt.subplots(len(panels), 1, figsize=(10, 12), sharex=True)
    for ax, (signal, scale, label) in zip(axes, panels):
        for name, style in SYSTEMS:
            r = runs[name]
            a_v = r.seat["a_v"]
            ax.plot(r.t, r[signal] * scale, style, lw=1.1, label=f"{name} (seat a_v = {a_v:.2f} m/s²)")
        for text, t in _arrivals(h):
            ax.axvline(t, color="0.6", lw=0.8, ls=":" if text.startswith("rear") else "--")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    for text, t in _arrivals(h):
        axes[0].annotate(text, (t, 1.0), xycoords=("data", "axes fraction"), rotation=90, fontsize=7,
                         va="top", ha="right", color="0.35")
    # The whole run, however long the default window is.
    axes[-1].set_xlim(min(r.t[0] for r in runs.values()), max(r.t[-1] for r in runs.values()))
    axes[-1].xaxis.set_major_locator(MultipleLocator(0.5))
    axes[-1].set_xlabel("time t [s]")
    axes[0].set_title(f"Half car on the double bump: wheelbase {h.wheelbase:g} m, dynamic index "
                      f"{h.dynamic_index:.2g}, seat above the centre of mass\n"
                      "(dashed: the front wheel meets a bump, dotted: the rear)")
    fig.tight_layout()
    # One legend for all panels, below them (off the data).
    fig.legend(*axes[0].get_legend_handles_labels(), loc="upper center", bbox_to_anchor=(0.5, 0.0),
               ncol=len(SYSTEMS), fontsize=9, frameon=False)
    return save(fig, os.path.join(outdir, "half_car.png"))


def pitch_phase_figure(outdir: str, save) -> str:
    import matplotlib.pyplot as plt

    h = qvm_rs.HalfCar()
    r = qvm_rs.simulate("passive", vehicle=h, t_end=1.6)
    speed = 20 / 3.6
    delay = h.wheelbase / speed
    fig, (sketch, series) = plt.subplots(2, 1, figsize=(10, 8))
    # The road over distance under bump 1, and the body as a line between the axles at instants,
    # its heights exaggerated so that the pitch shows.
    x_road = np.linspace(0.0, 8.5, 800)
    road = qvm_rs.DoubleBump().height(x_road / speed)
    gain = 4.0
    sketch.fill_between(x_road, -0.02, road * gain, color="0.85", label=f"road (bump 1, heights x{gain:g})")
    instants = (0.45, 0.62, 0.8, 1.0, 1.06, 1.25)
    colors = plt.cm.viridis(np.linspace(0, 0.9, len(instants)))
    lift = 0.45
    for t, c in zip(instants, colors):
        k = round(t / 1e-3)
        x_cm = speed * t - h.a  # the front axle at the distance driven
        xf, xr = x_cm + h.a, x_cm - h.b
        zf, zr = r.front_body_displacement[k], r.rear_body_displacement[k]
        sketch.plot([xr, xf], [lift + gain * zr, lift + gain * zf], "-o", color=c, lw=2.5,
                    label=f"t = {t:g} s, pitch {1e3 * r.pitch[k]:+.1f} mrad")
        for x, zu in ((xf, r.front_wheel_displacement[k]), (xr, r.rear_wheel_displacement[k])):
            sketch.plot([x, x], [gain * zu + 0.02, lift + gain * (zf if x == xf else zr)], color=c, lw=0.8)
            sketch.plot(x, gain * zu + 0.02, "o", color=c, ms=9, mfc="white")
    sketch.set_xlabel("distance along the road [m] (20 km/h)")
    sketch.set_ylabel("height, exaggerated [-]")
    sketch.set_yticks([])
    sketch.set_title("The body between its axles as the front, then the rear wheel crosses bump 1 (passive half car)")
    sketch.legend(fontsize=7, loc="upper left", ncol=2)
    sketch.set_ylim(-0.05, 1.05)
    series.plot(r.t, 1e3 * r.front_body_displacement, "C0-", label="body at the front axle")
    series.plot(r.t, 1e3 * r.rear_body_displacement, "C3-", label="body at the rear axle")
    series.plot(r.t + delay, 1e3 * r.front_body_displacement, "C0:", lw=1,
                label=f"front, shifted by the wheelbase delay L/V = {delay:.3f} s")
    series.plot(r.t, 1e3 * h.wheelbase * r.pitch, "k--", lw=1, label="L θ (front minus rear)")
    for t, c in zip(instants, colors):
        series.axvline(t, color=c, lw=0.8)
    series.set_xlabel("time t [s]")
    series.set_ylabel("height [mm]")
    series.set_xlim(0.3, 1.6)
    series.grid(True, alpha=0.3)
    series.legend(fontsize=8)
    return save(fig, os.path.join(outdir, "pitch_phase.png"))


def write(outdir: str, save) -> list[str]:
    """Both figures into ``outdir`` through ``save(fig, path)``; returns the paths."""
    return [half_car_figure(outdir, save), pitch_phase_figure(outdir, save)]
