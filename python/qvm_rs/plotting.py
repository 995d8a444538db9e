"""Matplotlib helpers, in the style of pandas' and seaborn's plotting functions: each takes
``ax=None`` (then draws on a new figure's axes), returns the axes it drew on and never calls
``plt.show()``; save with ``ax.figure.savefig("fig.png", dpi=200)``. Requires matplotlib
(``pip install qvm-rs[plot]``)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np

from . import PAPER_TABLE2, OptimizeResult, SimulationResult, iso8608_class_limits

if TYPE_CHECKING:
    from matplotlib.axes import Axes

_LABELS = {
    "road": ("road height", "m"),
    "body_displacement": ("body displacement", "m"),
    "body_velocity": ("body velocity", "m/s"),
    "body_acceleration": ("body acceleration", "m/s²"),
    "wheel_displacement": ("wheel displacement", "m"),
    "wheel_velocity": ("wheel velocity", "m/s"),
    "wheel_acceleration": ("wheel acceleration", "m/s²"),
    "suspension_travel": ("suspension travel", "m"),
    "tire_deflection": ("tire deflection", "m"),
    "device_force": ("device force on the body", "N"),
    "device_on": ("device state (1 ON, 0 OFF)", "-"),
    "tire_force": ("dynamic tire force", "N"),
    "contact_force": ("vertical tire force F_z", "N"),
}


#: The half car's body signals; its axles' are the quarter car's with the axle's name.
_HALF_CAR_LABELS = {
    "bounce": ("bounce", "m"),
    "bounce_velocity": ("bounce velocity", "m/s"),
    "bounce_acceleration": ("bounce acceleration", "m/s²"),
    "pitch": ("pitch, nose up", "rad"),
    "pitch_velocity": ("pitch velocity", "rad/s"),
    "pitch_acceleration": ("pitch acceleration", "rad/s²"),
    "seat_acceleration": ("seat acceleration", "m/s²"),
}
_LABELS.update(_HALF_CAR_LABELS)
for _axle in ("front", "rear"):
    _LABELS.update({f"{_axle}_{k}": (f"{_axle} {name}", unit) for k, (name, unit) in list(_LABELS.items())
                    if k not in _HALF_CAR_LABELS and not k.startswith(("front_", "rear_"))})


def _axes(ax):
    if ax is None:
        import matplotlib.pyplot as plt

        _, ax = plt.subplots(figsize=(7, 4))
    return ax


def time_responses(
    results: Mapping[str, SimulationResult],
    signal: str = "body_acceleration",
    *,
    ax=None,
    limits: Sequence[float] = (),
    legend: bool = True,
) -> Axes:
    """Plot ``signal`` against time for several runs on one axis.

    Parameters
    ----------
    results : mapping of label to SimulationResult or HalfCarResult
    signal : str
        A signal name such as ``"body_acceleration"`` or ``"contact_force"``; for half cars
        also ``"pitch"``, ``"seat_acceleration"``, ``"rear_tire_force"`` and the rest of
        ``HALF_CAR_SIGNALS``.
    limits : sequence of float, (float, str) or (float, str, dict)
        Horizontal reference lines (for example the comfort limit ±4 m/s²); a line given with
        a label is named in the legend, once per label; a dict sets its style (``axhline``
        keywords; grey dotted by default).
    legend : bool
        Draw the legend, in a corner of the axes clear of the curves (:func:`legend_clear_of_data`).

    Returns
    -------
    matplotlib.axes.Axes
    """
    if signal not in _LABELS:
        raise ValueError(f"unknown signal {signal!r}: expected one of {', '.join(_LABELS)}")
    for label, r in results.items():
        if not hasattr(r, signal):
            raise ValueError(f"the run {label!r} has no signal {signal!r} (a quarter car has no pitch or axles)")
    ax = _axes(ax)
    for label, r in results.items():
        ax.plot(r.t, getattr(r, signal), label=label, lw=1.2)
    named = set()
    for limit in limits:
        y, label, style = (tuple(limit) + (None, None))[:3] if isinstance(limit, tuple) else (limit, None, None)
        shown = label if label is not None and label not in named else "_nolegend_"
        named.add(label)
        ax.axhline(y, **{"color": "grey", "ls": ":", "lw": 1, **(style or {})}, label=shown)
    name, unit = _LABELS[signal]
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"{name} [{unit}]")
    ax.grid(True, alpha=0.3)
    if results and legend:
        legend_clear_of_data(ax)
    return ax


#: Where :func:`legend_clear_of_data` tries the legend, in order.
LEGEND_LOCATIONS = ("upper right", "upper left", "lower right", "lower left", "upper center",
                    "lower center", "center right", "center left")


def _is_reference(line) -> bool:
    """A line spanning the axes (``axhline``/``axvline``) rather than data."""
    return line.get_transform() != line.axes.transData


def data_paths(ax, *, references: bool = False):
    """The display-space paths of the lines on ``ax`` (data curves, or with ``references``
    the axhline/axvline ones), each with the half-size of its markers in pixels."""
    out = []
    for line in ax.get_lines():
        if not line.get_visible() or _is_reference(line) != references or len(line.get_xdata()) == 0:
            continue
        path = line.get_transform().transform_path(line.get_path())
        marker = 0.0 if line.get_marker() in (None, "", "None", " ") else line.get_markersize()
        joined = line.get_linestyle() not in ("None", "", " ")
        out.append((path, 0.5 * marker * ax.figure.dpi / 72.0, joined))
    return out


def overlaps(box, paths, pad: float = 2.0) -> int:
    """How many of ``paths`` (from :func:`data_paths`) enter the display box ``box``: a
    curve by any segment, markers alone by any marker."""
    hits = 0
    for path, half, joined in paths:
        b = box.padded(pad + half)
        if joined:
            hits += bool(path.intersects_bbox(b, filled=False))
        else:
            v = path.vertices
            hits += bool(np.any((v[:, 0] >= b.x0) & (v[:, 0] <= b.x1) & (v[:, 1] >= b.y0) & (v[:, 1] <= b.y1)))
    return hits


def renderer_of(fig):
    """The figure's renderer (an Agg canvas is attached where the figure has none that renders)."""
    if not hasattr(fig.canvas, "get_renderer"):
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        FigureCanvasAgg(fig)
    return fig.canvas.get_renderer()


def _clearest(ax, locations, kwargs):
    """The best of ``locations`` for the legend: (overlaps with data, with references), loc."""
    renderer = renderer_of(ax.figure)
    data, refs = data_paths(ax), data_paths(ax, references=True)
    best = None
    for loc in locations:
        box = ax.legend(loc=loc, **kwargs).get_window_extent(renderer)
        score = (overlaps(box, data), overlaps(box, refs))
        if best is None or score < best[0]:
            best = (score, loc)
        if score == (0, 0):
            break
    return best


def legend_clear_of_data(ax, *, headroom: bool = True, **kwargs):
    """Draw the legend of ``ax`` in the first of :data:`LEGEND_LOCATIONS` where it covers no
    data curve (and, if possible, no reference line). Where every spot covers data, raise the
    top of a linear y axis to make room above the curves (``headroom``), else put the legend
    outside the axes on the right. Lay the figure out first: the check is in display space."""
    (hits, _), loc = _clearest(ax, LEGEND_LOCATIONS, kwargs)
    if hits == 0:
        return ax.legend(loc=loc, **kwargs)
    if headroom and ax.get_yscale() == "linear" and not ax.yaxis_inverted():
        lo, hi = ax.get_ylim()
        height = ax.get_legend().get_window_extent(renderer_of(ax.figure)).height
        share = min(0.6, (height + 12.0) / ax.bbox.height)
        ax.set_ylim(lo, lo + (hi - lo) / (1.0 - share))
        (hits, _), loc = _clearest(ax, ("upper right", "upper left", "upper center"), kwargs)
        if hits == 0:
            return ax.legend(loc=loc, **kwargs)
        ax.set_ylim(lo, hi)
    return ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), **kwargs)


def optimisation_paths(
    results: Sequence[OptimizeResult], *, ax=None, paper: bool = True
) -> Axes:
    """Plot the base points of Hooke-Jeeves runs in the (bs, bu) plane, start to optimum,
    with the paper's Table 2 optima as crosses when ``paper`` is set. Returns the axes."""
    ax = _axes(ax)
    for k, r in enumerate(results):
        h = np.asarray(r.history)
        (line,) = ax.plot(h[:, 0], h[:, 1], "o-", ms=3, lw=1, label=f"start {r.start[0]:.0f}, {r.start[1]:.0f}")
        star = "qvm's optimum from each start" if k == 0 else "_nolegend_"
        ax.plot(r.x[0], r.x[1], "*", ms=14, color=line.get_color(), mec="k", label=star)
    if paper:
        px = [p["x"][0] for p in PAPER_TABLE2]
        py = [p["x"][1] for p in PAPER_TABLE2]
        ax.plot(px, py, "kx", ms=9, mew=2, label="paper's Table 2 optima")
    ax.set_xlabel("b_s [N s/m]")
    ax.set_ylabel("b_u [N s/m]")
    ax.legend(fontsize=8)
    return ax


def landscape(
    bs_values: Sequence[float],
    bu_values: Sequence[float],
    f: np.ndarray,
    *,
    ax=None,
    levels: int = 30,
    optima: Sequence[Sequence[float]] | None = None,
) -> Axes:
    """Contour plot of the objective ``f`` of shape ``(len(bs_values), len(bu_values))`` with
    optional optima marked (named "optimum" in the legend). Returns the axes."""
    ax = _axes(ax)
    f = np.asarray(f, dtype=float)
    bs = np.asarray(bs_values, dtype=float)
    bu = np.asarray(bu_values, dtype=float)
    if f.shape != (bs.size, bu.size):
        raise ValueError(f"f must have shape ({bs.size}, {bu.size}), got {f.shape}")
    finite = f[np.isfinite(f)]
    lo, hi = np.quantile(finite, [0.0, 0.9]) if finite.size else (0.0, 1.0)
    cs = ax.contourf(bs, bu, f.T, levels=np.linspace(lo, hi, levels), extend="max", cmap="viridis")
    ax.figure.colorbar(cs, ax=ax, label="objective f")
    if optima is not None:
        for k, x in enumerate(optima):
            ax.plot(x[0], x[1], "w*", ms=12, mec="k", label="optimum" if k == 0 else "_nolegend_")
        ax.legend(fontsize=8)
    ax.set_xlabel("b_s [N s/m]")
    ax.set_ylabel("b_u [N s/m]")
    return ax


def road_profile(results: Mapping[str, SimulationResult], *, ax=None) -> Axes:
    """The road input z_r(t) of the first run (Fig. 11). Returns the axes."""
    first: dict[str, SimulationResult] = dict(list(results.items())[:1])
    ax = _axes(ax)
    for r in first.values():
        ax.plot(r.t, r.road, color="k", lw=1.5)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("road height z_r [m]")
    ax.grid(True, alpha=0.3)
    return ax


def welch_psd(z: np.ndarray, fs: float, nperseg: int = 4096):
    """One-sided Welch PSD (Hann window, 50 % overlap) of ``z`` sampled at ``fs``; returns
    ``(frequency, psd)``. For a road profile sampled per metre this is ``Gd(n)`` in m³."""
    z = np.asarray(z, dtype=float)
    nperseg = int(min(nperseg, z.size))
    if nperseg < 16:
        raise ValueError("the signal is too short for a PSD estimate")
    win = np.hanning(nperseg)
    step = nperseg // 2
    starts = range(0, z.size - nperseg + 1, step)
    acc = np.zeros(nperseg // 2 + 1)
    count = 0
    for s0 in starts:
        seg = z[s0 : s0 + nperseg]
        seg = (seg - seg.mean()) * win
        acc += np.abs(np.fft.rfft(seg)) ** 2
        count += 1
    psd = acc / count * 2.0 / (fs * np.sum(win**2))
    psd[0] /= 2.0
    if nperseg % 2 == 0:
        psd[-1] /= 2.0
    return np.fft.rfftfreq(nperseg, 1.0 / fs), psd


def road_psd(road, *, ax=None, classes: Sequence[str] = ("A", "B", "C", "D", "E", "F", "G", "H"), nperseg: int = 4096) -> Axes:
    """Welch PSD of a profile road (for example :class:`qvm_rs.Iso8608Road`) against the ISO
    8608 class limits. Returns the axes."""
    ax = _axes(ax)
    x, z = road.profile()
    dx = float(x[1] - x[0])
    n, g = welch_psd(z, 1.0 / dx, nperseg=nperseg)
    keep = (n > 0) & (g > 1e-9 * g.max())
    ax.loglog(n[keep], g[keep], color="k", lw=1.0, label="realisation (Welch)")
    band = np.logspace(np.log10(0.01), np.log10(10.0), 50)
    for c in classes:
        _lo, mean, hi = iso8608_class_limits(c)
        ax.loglog(band, hi * (band / 0.1) ** -2, color="grey", lw=0.6, ls="--")
        ax.text(7.0, mean * (7.0 / 0.1) ** -2, c, fontsize=8, color="grey", va="center")
    ax.set_xlim(0.01, 10.0)
    ax.set_xlabel("spatial frequency n [cycles/m]")
    ax.set_ylabel("displacement PSD Gd(n) [m³]")
    ax.grid(True, which="both", alpha=0.2)
    ax.legend(fontsize=8)
    return ax


#: The unit of each transfer function's gain from the road height.
BODE_UNITS = {
    "body_displacement": "m/m",
    "body_acceleration": "(m/s²)/m",
    "suspension_travel": "m/m",
    "tire_force": "N/m",
}


def unwrapped_phase(h: np.ndarray, near: float = 0.0) -> np.ndarray:
    """The phase of ``h`` in degrees, unwrapped along the frequencies and shifted by whole turns
    so that it starts within half a turn of ``near``: several systems' phases then compare
    directly instead of lying a turn apart."""
    ph = np.degrees(np.unwrap(np.angle(h)))
    return ph - 360.0 * np.round((ph[0] - near) / 360.0) if ph.size else ph


def bode(responses: Mapping[str, dict], signal: str = "body_acceleration", *, axes=None) -> tuple[Axes, Axes]:
    """Bode plot (gain and phase against frequency) of ``signal`` for several
    :func:`qvm_rs.frequency_response` results. ``axes`` is a pair (gain, phase) or None;
    returns the pair."""
    if axes is None:
        import matplotlib.pyplot as plt

        _, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    gain_ax, phase_ax = axes
    start = None
    for label, r in responses.items():
        h = np.asarray(r[signal])
        gain_ax.loglog(r["f"], np.abs(h), label=label)
        # Every phase starts on the branch of the first one.
        ph = unwrapped_phase(h, 0.0 if start is None else start)
        start = ph[0] if start is None and ph.size else start
        phase_ax.semilogx(r["f"], ph, label=label)
    gain_ax.set_ylabel(f"|{signal.replace('_', ' ')} / z_r| [{BODE_UNITS.get(signal, '-')}]")
    phase_ax.set_ylabel("phase [deg]")
    phase_ax.set_xlabel("frequency [Hz]")
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
    gain_ax.legend()
    return gain_ax, phase_ax
