"""ISO 8608 roads and ISO 2631-1 comfort from Python, cross-checked with scipy."""

import numpy as np
import pytest
import qvm_rs
from scipy import signal


def test_welch_psd_of_a_long_class_c_road_lies_in_the_class_and_has_slope_w():
    road = qvm_rs.Iso8608Road("C", speed=15.0, length=2000.0, seed=4)
    x, z = road.profile()
    dx = x[1] - x[0]
    n, g = signal.welch(z, fs=1.0 / dx, nperseg=2**14)
    band = (n >= 0.05) & (n <= 2.0)
    lo, mean, hi = qvm_rs.iso8608_class_limits("C")
    assert (lo, mean, hi) == pytest.approx((128e-6, 256e-6, 512e-6))
    # Referred to n0 = 0.1 with the slope w = 2, every estimate lies inside class C.
    g0 = g[band] * (n[band] / 0.1) ** 2
    assert np.all(g0 > lo) and np.all(g0 < hi)
    slope, intercept = np.polyfit(np.log10(n[band]), np.log10(g[band]), 1)
    assert abs(slope + 2.0) < 0.1
    assert lo < 10 ** (intercept + slope * np.log10(0.1)) < hi


def test_rms_height_and_determinism():
    road = qvm_rs.Iso8608Road("C", 15.0, 500.0, seed=9)
    _, z = road.profile()
    sigma = np.sqrt(256e-6 * 0.1**2 * (1 / 0.011 - 1 / 2.83))
    assert road.rms_height == pytest.approx(sigma, rel=1e-12)
    assert np.sqrt(np.mean(z**2)) == pytest.approx(sigma, rel=0.03)
    again = qvm_rs.Iso8608Road("C", 15.0, 500.0, seed=9)
    np.testing.assert_array_equal(again.profile()[1], z)
    other = qvm_rs.Iso8608Road("C", 15.0, 500.0, seed=10)
    assert not np.array_equal(other.profile()[1], z)
    assert road.duration == pytest.approx(500.0 / 15.0)
    r = qvm_rs.simulate("passive", road=road, dt_out=0.01)
    assert r.t[-1] == pytest.approx(road.duration)
    np.testing.assert_allclose(r.road, road.height(r.t.tolist()))


@pytest.mark.parametrize(
    "call, field",
    [
        (lambda: qvm_rs.Iso8608Road("Z"), "class"),
        (lambda: qvm_rs.Iso8608Road("C", speed=-15.0), "speed"),
        (lambda: qvm_rs.Iso8608Road("C", n_min=3.0, n_max=2.0), "n_min"),
        (lambda: qvm_rs.Iso8608Road("C", length=0.0), "length"),
        (lambda: qvm_rs.ProfileRoad([0.0, 1.0, 0.5], [0, 0, 0], 10.0), "distance"),
        (lambda: qvm_rs.ProfileRoad([0.0, 1.0], [0, 0, 0], 10.0), "profile"),
        (lambda: qvm_rs.weighting_gain("Wx", [1.0]), "weighting"),
        (lambda: qvm_rs.weight(np.zeros(100), 100.0, "Wk"), "fs"),
        (lambda: qvm_rs.Flat().profile(), "profile"),
    ],
)
def test_bad_input(call, field):
    with pytest.raises(ValueError, match=field):
        call()


def analog_weighting(f, f1, f2, f3, f4, q4, step):
    """ISO 2631-1 Annex A written out with numpy, independently of the package."""
    s = 2j * np.pi * np.asarray(f)
    w = lambda x: 2 * np.pi * x
    q1 = 1 / np.sqrt(2)
    h = s**2 / (s**2 + w(f1) * s / q1 + w(f1) ** 2)
    h *= w(f2) ** 2 / (s**2 + w(f2) * s / q1 + w(f2) ** 2)
    num = 1 + (s / w(f3) if f3 else 0)
    h *= num / (1 + s / (q4 * w(f4)) + (s / w(f4)) ** 2)
    if step:
        f5, q5, f6, q6 = step
        h *= (s**2 + w(f5) * s / q5 + w(f5) ** 2) / (s**2 + w(f6) * s / q6 + w(f6) ** 2)
    return np.abs(h)


def test_weighting_gains_and_a_weighted_sine():
    f = np.logspace(-1.5, 2, 40)
    wk = analog_weighting(f, 0.4, 100, 12.5, 12.5, 0.63, (2.37, 0.91, 3.35, 0.91))
    np.testing.assert_allclose(qvm_rs.weighting_gain("Wk", f), wk, rtol=1e-12)
    wd = analog_weighting(f, 0.4, 100, 2.0, 2.0, 0.63, None)
    np.testing.assert_allclose(qvm_rs.weighting_gain("Wd", f), wd, rtol=1e-12)
    assert qvm_rs.weighting_gain("Wk", [1.0, 6.3, 16.0]) == pytest.approx([0.482, 1.054, 0.769], rel=0.01)
    fs, amp = 1000.0, 2.0
    t = np.arange(0, 40, 1 / fs)
    for freq in (1.0, 6.3, 16.0):
        y = qvm_rs.weight(amp * np.sin(2 * np.pi * freq * t), fs, "Wk")
        tail = y[t > 20]
        expect = qvm_rs.weighting_gain("Wk", freq)[0] * amp / np.sqrt(2)
        assert np.sqrt(np.mean(tail**2)) == pytest.approx(expect, rel=0.01)
    # scipy's lfilter of the same bilinear sections gives the same signal (causal, one pass).
    x = np.random.default_rng(0).normal(size=5000)
    y = qvm_rs.weight(x, fs, "Wd")
    b, a = signal.bilinear(*_wd_ba(), fs=fs)
    y_lowres = signal.lfilter(b, a, x)
    assert np.max(np.abs(y - y_lowres)) < 0.05 * np.max(np.abs(y))


def _wd_ba():
    w = lambda x: 2 * np.pi * x
    q1 = 1 / np.sqrt(2)
    num = np.polymul(np.polymul([1, 0, 0], [w(100) ** 2]), [1 / w(2.0), 1])
    den = np.polymul(np.polymul([1, w(0.4) / q1, w(0.4) ** 2], [1, w(100) / q1, w(100) ** 2]),
                     [1 / w(2.0) ** 2, 1 / (0.63 * w(2.0)), 1])
    return num, den


def test_comfort_of_a_simulation():
    road = qvm_rs.Iso8608Road("C", 15.0, 150.0, seed=1)
    runs = {s: qvm_rs.simulate(s, road=road) for s in ("passive", "active", "semi-active")}
    for r in runs.values():
        m = qvm_rs.comfort(r)
        fs = 1.0 / (r.t[1] - r.t[0])
        # 150 m at 15 m/s ends on the 1 ms grid: every sample counts.
        assert r.t[-1] == pytest.approx(10.0)
        n = r.t.size
        aw = qvm_rs.weight(r.body_acceleration[:n], fs, "Wk")
        assert m["a_w"] == pytest.approx(np.sqrt(np.mean(aw**2)), rel=1e-9)
        assert m["vdv"] == pytest.approx((np.sum(aw**4) / fs) ** 0.25, rel=1e-9)
        assert m["mtvv"] >= m["a_w"]
        assert m["crest_factor"] == pytest.approx(np.max(np.abs(aw)) / m["a_w"], rel=1e-9)
        assert m["rms_dynamic_tire_load"] == pytest.approx(np.sqrt(np.mean(r.tire_force[:n] ** 2)), rel=1e-9)
        assert m["max_suspension_travel"] == pytest.approx(np.max(np.abs(r.suspension_travel[:n])))
        assert "uncomfortable" in m["comfort_band"]
    with pytest.raises(ValueError, match="fs"):
        qvm_rs.comfort(qvm_rs.simulate("passive", road=road, dt_out=0.01))


def test_weighted_optimisation_differs_from_the_bump_optimum():
    road = qvm_rs.Iso8608Road("C", 15.0, 80.0, seed=1)
    w = qvm_rs.optimize("active", objective="weighted", road=road, start=(2500, 1400))
    assert w.success
    assert 0 <= w.x[0] <= 5000 and 0 <= w.x[1] <= 2800
    at_bump_optimum = qvm_rs.optimize("active", objective="weighted", road=road, start=(1256.2, 2800),
                                      max_iterations=0)
    assert w.fun < 0.8 * at_bump_optimum.fun
    # Comfort on a random road wants a strong body skyhook and little wheel term.
    assert w.x[0] > 3000 and w.x[1] < 1000
    with pytest.raises(ValueError, match="objective"):
        qvm_rs.optimize("active", objective="comfort")


def test_road_psd_plot():
    plt = pytest.importorskip("matplotlib.pyplot")
    from qvm_rs import plotting

    fig, ax = plt.subplots()
    assert plotting.road_psd(qvm_rs.Iso8608Road("B", 10.0, 300.0, seed=2), ax=ax) is ax
    assert len(ax.get_lines()) == 1 + 8 and len(ax.texts) == 8
    plt.close(fig)
