"""ISO 8608 on two tracks: the isotropic coherence against scipy's Bessel function, each track's
spectrum, the pair's coherence as scipy.signal.coherence estimates it, and the full car on it."""

import numpy as np
import pytest
import qvm_rs
from scipy import interpolate, signal, special


def _isotropic(n, separation, waviness):
    """Robson's isotropic coherence 2^(1-ν) x^ν K_ν(x) / Γ(ν), ν = w/2, x = 2π n B."""
    nu, x = waviness / 2, 2 * np.pi * np.asarray(n) * separation
    return 2 ** (1 - nu) * x**nu * special.kv(nu, x) / special.gamma(nu)


@pytest.mark.parametrize("waviness", [0.6, 1.5, 2.0, 3.5, 10.0])
def test_the_isotropic_coherence_is_the_bessel_form(waviness):
    road = qvm_rs.Iso8608Road("C", length=100.0, waviness=waviness)
    n = np.geomspace(1e-5, 20.0, 400)
    g = road.coherence(n, 1.5)
    np.testing.assert_allclose(g, _isotropic(n, 1.5, waviness), rtol=1e-12, atol=1e-300)
    # 1 at no separation, and falling from 1 to 0 with the wavenumber.
    np.testing.assert_array_equal(road.coherence(n, 0.0), 1.0)
    assert np.all(np.diff(g) <= 0) and g[0] > 0.99 and g[-1] < 1e-30
    np.testing.assert_array_equal(road.coherence(n, 1.5, coherence="identical"), 1.0)
    for bad in ((n, -1.0), (n, float("nan")), ([-0.1], 1.5)):
        with pytest.raises(ValueError, match="separation|n = "):
            road.coherence(*bad)
    # For w = 2, x K_1(x).
    if waviness == 2.0:
        x = 2 * np.pi * n * 1.5
        np.testing.assert_allclose(g, x * special.k1(x), rtol=1e-12)


def test_at_coherence_one_the_tracks_are_identical():
    road = qvm_rs.Iso8608Road("C", length=200.0, seed=3)
    _, left, right = road.tracks(0.0)
    np.testing.assert_array_equal(left, right)
    np.testing.assert_array_equal(left, road.profile()[1])
    _, l2, r2 = road.tracks(1.5, coherence="identical")
    np.testing.assert_array_equal(l2, r2)
    # Seeded: the same road draws the same right track, another seed another.
    _, _, a = road.tracks(1.5)
    _, _, b = qvm_rs.Iso8608Road("C", length=200.0, seed=3).tracks(1.5)
    _, _, c = qvm_rs.Iso8608Road("C", length=200.0, seed=4).tracks(1.5)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, left) and not np.array_equal(a, c)


def test_each_track_has_the_class_spectrum():
    road = qvm_rs.Iso8608Road("C", speed=15.0, length=2000.0, seed=4)
    x, left, right = road.tracks(1.5)
    dx = x[1] - x[0]
    lo, _, hi = qvm_rs.iso8608_class_limits("C")
    for z in (left, right):
        n, g = signal.welch(z, fs=1.0 / dx, nperseg=2**14)
        band = (n >= 0.05) & (n <= 2.0)
        g0 = g[band] * (n[band] / 0.1) ** 2
        assert np.all(g0 > lo) and np.all(g0 < hi)
        slope, _ = np.polyfit(np.log10(n[band]), np.log10(g[band]), 1)
        assert abs(slope + 2.0) < 0.1
        assert np.sqrt(np.mean(z**2)) == pytest.approx(road.rms_height, rel=0.05)


def test_the_pairs_coherence_is_the_models_within_the_estimators_spread():
    # Many harmonics per Welch bin: the estimate's spread is then the segments' count's.
    road = qvm_rs.Iso8608Road("C", length=3000.0, seed=5, n_max=1.0, harmonics=4096)
    x, left, right = road.tracks(1.5)
    fs, nperseg = 1.0 / (x[1] - x[0]), 512
    n, c = signal.coherence(left, right, fs=fs, nperseg=nperseg)
    band = (n > 0.02) & (n < 0.95)
    g2 = road.coherence(n[band], 1.5) ** 2
    # Magnitude-squared coherence from n_d averages: bias (1-γ²)²/n_d, standard deviation
    # sqrt(2 γ² (1-γ²)² / n_d) (Bendat & Piersol); n_d counted without Welch's overlap.
    n_d = len(left) / nperseg
    spread = np.sqrt(2 * g2 * (1 - g2) ** 2 / n_d)
    err = c[band] - g2
    assert np.all(np.abs(err) <= 5 * spread + 4 / n_d)
    assert abs(np.mean(err)) < 2 / n_d
    # The model's fall is seen: near 1 at long waves, near 0 at short ones.
    assert c[band][0] > 0.8 and np.mean(c[band & (n > 0.6)]) < 0.05


def test_the_full_car_on_an_iso_road_rolls_with_the_isotropic_tracks():
    road = qvm_rs.Iso8608Road("C", length=120.0, seed=2)
    iso = qvm_rs.simulate_model("full-car", "passive", road=road)
    same = qvm_rs.simulate_model("full-car", "passive", road=road, coherence="identical")
    assert iso.success and same.success
    np.testing.assert_array_equal(same["roll_rad"], 0.0)
    assert np.max(np.abs(iso["roll_rad"])) > 1e-3
    # The right wheels ride the road's right track, the left ones its profile.
    x, left, right = road.tracks(1.5)
    t = iso["t_s"]

    def under(z):  # the profile's natural cubic spline, driven at 15 m/s
        return interpolate.CubicSpline(x, z, bc_type="natural")(np.minimum(t * 15.0, x[-1]))

    np.testing.assert_allclose(iso["front_left_road_m"], under(left), rtol=0, atol=1e-12)
    np.testing.assert_allclose(iso["front_right_road_m"], under(right), rtol=0, atol=1e-12)
    # The road's right track follows the car's front track width.
    wide = qvm_rs.simulate_model("full-car", "passive", road=road, vehicle={"track_front": 1.8})
    np.testing.assert_allclose(wide["front_right_road_m"], under(road.tracks(1.8)[2]), rtol=0, atol=1e-12)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"coherence": "isotropic"}, "coherence: relates the two tracks of a random road"),
        ({"coherence": "cobbles", "road": "iso"}, "coherence"),
        ({"coherence": "isotropic", "road": "iso", "track": "left"}, "coherence"),
        ({"track_offset": 0.5, "road": "iso"}, "give coherence identical"),
    ],
)
def test_coherence_is_applied_or_refused(kwargs, message):
    if kwargs.get("road") == "iso":
        kwargs["road"] = qvm_rs.Iso8608Road("C", length=60.0)
    with pytest.raises(ValueError, match=message):
        qvm_rs.simulate_model("full-car", "passive", **kwargs)
    with pytest.raises(ValueError, match="coherence"):
        qvm_rs.simulate("passive", coherence="isotropic")
    with pytest.raises(ValueError, match="coherence"):
        qvm_rs.simulate_model("half-car", "passive", coherence="isotropic")
