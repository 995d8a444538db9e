"""The report figures read honestly: every law's bar carries its value and losses have their own
scale (controllers.png), legends leave the data alone and the tire-force lines mean what they
say (comparison.png), the half car is drawn to its run's end, and the Pareto figure's optima
and fronts can be told apart. Small inputs, so that this runs in seconds."""

import csv
import os

import numpy as np
import pytest

os.environ.setdefault("MPLBACKEND", "Agg")
matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import qvm_rs
from matplotlib.colors import to_rgba
from qvm_rs import figures, full_car_figures, half_car_figures, plotting


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def _row(law, system, share, plant="linear", note="", parameters=None, f=0.5):
    return {"law": law, "system": system, "plant": plant, "gap_closed": share, "note": note,
            "parameters": parameters or {}, "f": f}


def _law_rows():
    """Rows shaped like compare_laws(): gains, shares at and near 0, small losses, and a loss
    of -250 % and one of -1383 % (the reported case and the current groundhook)."""
    t = np.linspace(0.0, 4.0, 401)
    semi = _row("clairvoyant-semi-active", "semi-active", 0.518, parameters={"c_min": 348.0, "c_max": 17410.0}, f=0.28)
    semi["trajectory"] = {"t": t, "body_acceleration": np.sin(3 * t)}
    linear = [
        _row("passive", "passive", 0.0, f=0.52),
        _row("skyhook", "active", -0.089, parameters={"bs": 841.0, "bu": 2512.0}, f=0.56),
        _row("groundhook", "active", -13.83, note="violates the limits", f=6.9),
        _row("hybrid", "active", -2.5, f=1.8),
        _row("lqr", "active", 0.476, f=0.30),
        _row("lqr", "semi-active", 0.0, f=0.52),
        _row("skyhook-clipped", "semi-active", 0.000004, parameters={"bs": 1187.0}, f=0.52),
        _row("add", "semi-active", -0.0004, f=0.52),
        _row("sh-add", "semi-active", 0.202, f=0.43),
    ]
    nonlinear = [dict(r, plant="non-linear", gap_closed=r["gap_closed"] * 0.9) for r in linear]
    return linear + nonlinear + [semi, _row("clairvoyant", "active", 1.0, f=0.06)]


def _labels_by_row(ax):
    return {round(t.xy[1]): t for t in ax.texts if hasattr(t, "xy")}


def _legends(fig):
    return list(fig.legends) + [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]


def _assert_legends_clear(fig):
    """No legend box (figure or axes) is crossed by a data curve of any axes."""
    renderer = plotting.renderer_of(fig)
    fig.canvas.draw()
    for legend in _legends(fig):
        box = legend.get_window_extent(renderer)
        for ax in fig.axes:
            assert plotting.overlaps(box, plotting.data_paths(ax), pad=0.0) == 0, (
                [t.get_text() for t in legend.get_texts()], ax.get_title())


def test_share_labels_read_as_their_values():
    for v in (-1383.46, -250.0, -8.88, -0.04, 0.0, 0.0004, 20.25, 100.0):
        text = figures.share_label(v)
        assert text.endswith(" %")
        assert float(text[:-2]) == pytest.approx(v, abs=0.051)
    assert figures.share_label(0.0004) != figures.share_label(0.0)


def test_every_bar_is_labelled_with_its_value_and_losses_have_their_own_axis():
    fig, (loss_ax, gain_ax) = plt.subplots(1, 2, figsize=(10, 5))
    gain_ax.sharey(loss_ax)
    shares = figures.law_share_bars(_law_rows(), loss_ax, gain_ax)
    fig.tight_layout()
    renderer = plotting.renderer_of(fig)
    fig.canvas.draw()
    assert len(shares) == 8 and shares["groundhook (active) *"] == pytest.approx(-1383.0)
    drawn = {}
    for ax in (loss_ax, gain_ax):
        labels = _labels_by_row(ax)
        lo, hi = ax.get_xlim()
        for bar in [p for c in ax.containers for p in c]:
            width, row = bar.get_width(), round(bar.get_y() + bar.get_height() / 2)
            # The value is written at the bar, and reads as the bar's length.
            assert labels[row].get_text() == figures.share_label(width)
            assert float(labels[row].get_text()[:-2]) == pytest.approx(width, abs=0.051)
            # The bar and its label lie within the axes: nothing is clipped.
            assert lo <= min(0.0, width) and max(0.0, width) <= hi
            text_box, ax_box = labels[row].get_window_extent(renderer), ax.get_window_extent(renderer)
            assert ax_box.x0 <= text_box.x0 and text_box.x1 <= ax_box.x1
            drawn[row] = (ax, width)
    assert sorted(drawn) == list(range(8))
    # Gains on a linear axis from 0, losses on the other: no negative share on the gains' axis.
    assert gain_ax.get_xlim()[0] == 0.0 and gain_ax.get_xscale() == "linear"
    assert all(w >= 0 for ax, w in drawn.values() if ax is gain_ax)
    assert all(w < 0 for ax, w in drawn.values() if ax is loss_ax)
    for line in gain_ax.get_lines():
        x = np.asarray(line.get_xdata(), dtype=float)
        assert np.all(x[np.isfinite(x)] >= 0)
    assert loss_ax.get_xscale() == "symlog" and loss_ax.get_xlim()[1] == 0.0
    # The gains stay readable: the largest gain spans at least a third of its axis.
    assert max(w for ax, w in drawn.values() if ax is gain_ax) > gain_ax.get_xlim()[1] / 3
    # Shares at and near 0 have a label too (their bars are too thin to see).
    assert {labels.get_text() for labels in _labels_by_row(gain_ax).values()} >= {"+0.0 %", "+0.0004 %"}


def test_the_controllers_figure_keeps_its_legends_off_the_data():
    rows = _law_rows()
    passive = qvm_rs.simulate("passive", dt_out=1e-3, plant="linear")
    optimum = qvm_rs.clairvoyant()
    fig = figures.controllers_figure(rows, passive, optimum)
    fig.tight_layout()
    _assert_legends_clear(fig)
    texts = [t.get_text() for legend in fig.legends for t in legend.get_texts()]
    assert any("non-linear plant" in t for t in texts) and any("violates a limit" in t for t in texts)


@pytest.fixture
def comparison():
    runs = {name: qvm_rs.simulate(name, dt_out=qvm_rs.COMPARISON_DT_OUT, **figures._gains(name, *qvm_rs.DEFAULT_GAINS))
            for name, _ in figures.SYSTEM_LABELS}
    static = qvm_rs.Vehicle().static_tire_load
    return runs, static, figures.comparison_figure(runs, figures.comparison_panels(static))


def test_the_tire_force_panel_draws_contact_loss_not_the_old_lower_limit(comparison):
    runs, static, fig = comparison
    tire = next(ax for ax in fig.axes if ax.get_title().startswith("Fig. 15"))
    assert "vertical tire force F_z" in tire.get_ylabel()
    # The plotted signal is the total force: it rests at the static load.
    assert runs["passive"].contact_force[0] == pytest.approx(static, rel=1e-3)
    refs = {line.get_label(): line for line in tire.get_lines() if plotting._is_reference(line)}
    levels = [line.get_ydata()[0] for line in refs.values()]
    assert not any(abs(y - static * (1 - 1.4)) < 1.0 for y in levels), levels
    assert min(levels) == 0.0 and "contact" in next(k for k, v in refs.items() if v.get_ydata()[0] == 0.0)
    assert any(abs(y - static) < 1e-9 for y in levels) and any(abs(y - 2.4 * static) < 1e-6 for y in levels)
    # Static load, the limit and contact loss each have their own style, named in the legend.
    styles = {(to_rgba(line.get_color()), line.get_linestyle()) for line in refs.values()}
    assert len(styles) == len(refs) == 3
    named = {t.get_text() for legend in fig.legends for t in legend.get_texts()}
    assert set(refs) <= named
    # Every reference line lies inside its panel, off the frame.
    for ax in fig.axes:
        lo, hi = ax.get_ylim()
        for line in ax.get_lines():
            if plotting._is_reference(line):
                assert lo < line.get_ydata()[0] < hi


def test_the_comparison_legends_do_not_hide_the_extrema(comparison):
    runs, _, fig = comparison
    fig.tight_layout()
    _assert_legends_clear(fig)
    renderer = plotting.renderer_of(fig)
    boxes = [legend.get_window_extent(renderer) for legend in _legends(fig)]
    body = next(ax for ax in fig.axes if ax.get_title().startswith("Fig. 12"))
    tire = next(ax for ax in fig.axes if ax.get_title().startswith("Fig. 15"))
    p = runs["passive"]
    first = p.t < 1.5  # passive's peak on bump 1 (about -7 m/s^2)
    points = [(body, p.t[first][np.argmin(p.body_acceleration[first])], p.body_acceleration[first].min())]
    for r in runs.values():  # the tire force minima near 2.4 s
        k = np.argmin(r.contact_force)
        points.append((tire, r.t[k], r.contact_force[k]))
    for ax, x, y in points:
        px, py = ax.transData.transform((x, y))
        assert ax.bbox.contains(px, py)
        assert not any(b.padded(4).contains(px, py) for b in boxes), (ax.get_title(), x, y)


def test_the_half_car_figure_covers_the_whole_run(tmp_path):
    figs = []
    half_car_figures.half_car_figure(str(tmp_path), lambda fig, path: figs.append(fig) or path)
    (fig,) = figs
    t_end = qvm_rs.simulate("passive", vehicle=qvm_rs.HalfCar()).t[-1]
    assert t_end > 4.5  # the default window now ends after the rear wheel's second bump
    for ax in fig.axes:
        lo, hi = ax.get_xlim()
        assert lo <= 0.0 and hi >= t_end
        for line in ax.get_lines():
            if not plotting._is_reference(line):
                assert line.get_xdata()[-1] == pytest.approx(t_end)
    _assert_legends_clear(fig)


def test_the_full_car_figures_cover_the_twist_test_and_the_bar_study(tmp_path):
    figs = []
    full_car_figures.full_car_figure(str(tmp_path), lambda fig, path: figs.append(fig) or path)
    (fig,) = figs
    t_end = qvm_rs.simulate_model("full-car", "passive", track="left")["t_s"][-1]
    for ax in fig.axes:
        assert ax.get_xlim()[1] >= t_end
    _assert_legends_clear(fig)
    # The study's rows are the runs' own numbers, each system at each stiffness.
    road = qvm_rs.Iso8608Road("C", length=80.0, seed=2)
    rows = full_car_figures.anti_roll_bar_study((0.0, 40e3), road=road, systems=("passive",))
    assert [(r["system"], r["arb_N_m_rad"]) for r in rows] == [("passive", 0.0), ("passive", 40e3)]
    r = qvm_rs.simulate_model("full-car", "passive", road=road, seat=0.3, seat_y=0.35,
                              vehicle={"arb_front": 40e3, "arb_rear": 40e3})
    assert rows[1]["a_v_m_s2"] == r.report["seat"]["a_v_m_s2"]
    assert rows[1]["rms_roll_rad"] == pytest.approx(np.sqrt(np.mean(r["roll_rad"] ** 2)), rel=1e-15)
    # On a road of two tracks the bars change the roll.
    assert rows[0]["rms_roll_rad"] != rows[1]["rms_roll_rad"] > 0
    written = full_car_figures.anti_roll_bars_figure(str(tmp_path), figures._savefig, rows)
    assert [os.path.basename(p) for p in written] == ["anti_roll_bars.csv", "anti_roll_bars.png"]
    with open(written[0]) as fh:
        assert len(list(csv.DictReader(fh))) == 2


def test_the_pareto_figure_tells_optima_and_fronts_apart():
    keep = ("passive (c_sh1 x k_s1)", "active skyhook", "semi-active skyhook, clipped")
    fig = figures.pareto_figure(qvm_rs.Iso8608Road(length=50.0), sweeps=[s for s in figures.PARETO_SWEEPS if s[0] in keep])
    ax = fig.axes[0]
    lines = {line.get_label(): line for line in ax.get_lines()}
    optima = [lines[text] for _, text, _ in figures.PARETO_OPTIMA]
    assert optima[0].get_marker() != optima[1].get_marker()
    assert to_rgba(optima[0].get_color()) != to_rgba(optima[1].get_color())
    # Every legend entry has its own colour and marker.
    entries = [t.get_text() for t in ax.get_legend().get_texts()]
    assert len(entries) == len(keep) + 2 and len(set(entries)) == len(entries)
    pairs = {(to_rgba(lines[e].get_color()), lines[e].get_marker()) for e in entries}
    assert len(pairs) == len(entries)
    # The full figure's styles: a distinct colour per front, none shared with an optimum.
    assert set(figures.PARETO_STYLES) == {label for label, _, _ in figures.PARETO_SWEEPS}
    colours = [to_rgba(c) for c, _ in figures.PARETO_STYLES.values()]
    colours += [to_rgba(style["color"]) for _, _, style in figures.PARETO_OPTIMA]
    assert len(set(colours)) == len(colours)


def test_a_legend_goes_where_there_is_no_data():
    fig, ax = plt.subplots()
    t = np.linspace(0, 1, 200)
    ax.plot(t, np.where(t > 0.5, 1.0, 0.0), label="step")  # fills the upper right, lower left
    ax.axhline(0.5, label="reference")
    fig.tight_layout()
    legend = plotting.legend_clear_of_data(ax)
    _assert_legends_clear(fig)
    assert legend is ax.get_legend()
    # Data in every corner: the top is raised until the legend fits above the curves.
    fig, ax = plt.subplots()
    ax.plot(t, np.sin(12 * np.pi * t), label="sine")
    fig.tight_layout()
    plotting.legend_clear_of_data(ax)
    _assert_legends_clear(fig)
    assert ax.get_ylim()[1] > 1.2
