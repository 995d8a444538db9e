"""The full car against its equations written out again from docs/model.md and docs/full-car.md.

The non-linear 14-state model runs on scipy's RK45, restarted at every wheel's breakpoint, and
is compared with qvm_rs's run. The linear model M q'' + C q' + K q = B z_r is assembled from the
masses, springs, dampers, tires and anti-roll bars, and is compared with qvm-cli's frequency
response and modes through python-control. Nothing here reads the model from qvm itself.
"""

import math
import re
import subprocess

import control
import numpy as np
import pytest
import qvm_rs
import scipy.linalg
from scipy.integrate import solve_ivp
from test_api import _cli as cli

CORNERS = ("front_left", "front_right", "rear_left", "rear_right")

# Table 1 (docs/model.md): the non-linear elements and the linear ones of Eq. 7-9.
TABLE1 = {
    "mu": 39.0,
    "csh": 5230.0,
    "csh1": 3482.0,
    "csh2": 580.0,
    "ks": 55227.0,
    "ks1": 15302.0,
    "ks2": 2728.0,
    "kt": 201441.0,
    "kt1": 60063.0,
    "kt2": 42509.0,
    "kt3": 22875.0,
}
PAPER_GAINS = (841.0, 2512.0)

# The paper's double bump (Eq. 23): height, start and duration at the front wheel, and the
# speed it is crossed at (20 and 10 km/h), which sets when the wheels behind meet it.
DOUBLE_BUMP = ((0.05, 0.5, 0.25, 20 / 3.6), (0.1, 2.0, 0.5, 10 / 3.6))

# An asymmetric car for the linear checks: unequal axle positions and tracks, bars, one corner's
# springs and the rear wheels' masses changed, so that every output, roll included, is non-zero.
ASYMMETRIC = {
    "mass": 1300.0,
    "a": 1.1,
    "b": 1.4,
    "pitch_inertia": 1500.0,
    "roll_inertia": 500.0,
    "track_front": 1.5,
    "track_rear": 1.6,
    "arb_front": 30000.0,
    "arb_rear": 20000.0,
    "front_left": {"ks": 60000.0, "ks1": 20000.0},
    "rear": {"mu": 45.0},
}


# ---------------------------------------------------------------------------------------------
# The vehicle (docs/full-car.md, "Default vehicle and its assumptions")


def body(vehicle):
    """Mass, inertias and corner positions: the default full car where a key is not given."""
    m = vehicle.get("mass", 1180.0)
    a = vehicle.get("a", 1.2)
    b = vehicle.get("b", 1.2)
    tf = vehicle.get("track_front", 1.5)
    tr = vehicle.get("track_rear", 1.5)
    iy = vehicle.get("pitch_inertia", 0.8 * m * a * b)  # dynamic index 0.8
    ix = vehicle.get("roll_inertia", m * (0.4 * tf) ** 2)  # roll radius 0.4 of the track
    x = np.array([a, a, -b, -b])
    y = np.array([tf / 2, -tf / 2, tr / 2, -tr / 2])
    return {"m": m, "iy": iy, "ix": ix, "x": x, "y": y, "L": a + b, "tf": tf, "tr": tr}


def corner_values(vehicle, key):
    """A quarter-car key at each corner: its own table, then its axle's, then the car's."""
    out = []
    for c in CORNERS:
        axle = c.split("_")[0]
        v = vehicle.get(c, {}).get(key, vehicle.get(axle, {}).get(key, vehicle.get(key)))
        out.append(TABLE1[key] if v is None else v)
    return np.array(out, dtype=float)


def bar_rates(vehicle, g):
    """A bar's force per unit difference of its axle's travels, K / t^2."""
    return vehicle.get("arb_front", 0.0) / g["tf"] ** 2, vehicle.get("arb_rear", 0.0) / g["tr"] ** 2


def toml_text(vehicle):
    lines = [f"{k} = {v!r}" for k, v in vehicle.items() if not isinstance(v, dict)]
    for table, keys in vehicle.items():
        if isinstance(keys, dict):
            lines.append(f"[{table}]")
            lines += [f"{k} = {v!r}" for k, v in keys.items()]
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------------------------
# The non-linear model and its road


def double_bump_roads(track, offset, wheelbase):
    """Each wheel's bumps (height, start, duration): the rear a wheelbase behind, the right
    track the offset behind the left, each at the speed its bump is crossed at."""
    under = {"both": (1, 1, 1, 1), "left": (1, 0, 1, 0), "right": (0, 1, 0, 1)}[track]
    roads = []
    for i in range(4):
        behind = (wheelbase if i >= 2 else 0.0) + (offset if i % 2 else 0.0)
        roads.append([(h, s + behind / v, d) for h, s, d, v in DOUBLE_BUMP] if under[i] else [])
    return roads


def road_height(bumps, t):
    return sum(
        0.5 * h * (1.0 - math.cos(2.0 * math.pi * (t - s) / d))
        for h, s, d in bumps
        if s < t < s + d
    )


def dead_band(d, play):
    """The part of d beyond ±play."""
    return d - play if d > play else d + play if d < -play else 0.0


def full_car(vehicle, roads, system="passive", gains=PAPER_GAINS):
    """The 14 equations of docs/full-car.md, state [z, th, ph, zu1..4, dz, dth, dph, dzu1..4],
    with the paper's non-linear spring, tire and (passive) damper or (active) the skyhook of
    Eq. 16 at every corner. Returns the right-hand side and a function of (t, y) giving the
    accelerations, travels and tire forces. Plain floats: the 14-state RHS is called 3e4 times."""
    g = body(vehicle)
    m, iy, ix = g["m"], g["iy"], g["ix"]
    x, y = g["x"].tolist(), g["y"].tolist()
    ks1, ks2, c1, c2, kt1, kt2, kt3, mu = (
        corner_values(vehicle, k).tolist()
        for k in ("ks1", "ks2", "csh1", "csh2", "kt1", "kt2", "kt3", "mu")
    )
    kf, kr = bar_rates(vehicle, g)
    play = (vehicle.get("arb_front_play", 0.0), vehicle.get("arb_rear_play", 0.0))
    bs, bu = gains
    passive = system == "passive"

    def evaluate(t, state):
        s = state.tolist() if isinstance(state, np.ndarray) else state
        z, th, ph, dz, dth, dph = s[0], s[1], s[2], s[7], s[8], s[9]
        zs = [z + x[i] * th + y[i] * ph for i in range(4)]
        vs = [dz + x[i] * dth + y[i] * dph for i in range(4)]
        travel = [zs[i] - s[3 + i] for i in range(4)]
        # The bar: K (d_l - d_r) / t^2 in parallel with the left spring, its negation right,
        # the difference taken beyond the drop links' free play.
        bf = kf * dead_band(travel[0] - travel[1], play[0])
        br = kr * dead_band(travel[2] - travel[3], play[1])
        bar = (bf, -bf, br, -br)
        force, tire, wheel_acc = [0.0] * 4, [0.0] * 4, [0.0] * 4
        for i in range(4):
            d, vu = travel[i], s[10 + i]
            v = vs[i] - vu
            spring = ks1[i] * d + ks2[i] * d**3 + bar[i]
            device = -(c1[i] * v + c2[i] * v * abs(v)) if passive else -bs * vs[i] + bu * vu
            delta = s[3 + i] - road_height(roads[i], t)
            tire[i] = kt1[i] * delta + kt2[i] * delta**2 - kt3[i] * delta**3
            force[i] = device - spring  # corner i's force on the body
            wheel_acc[i] = (spring - device - tire[i]) / mu[i]
        body_acc = [
            sum(force) / m,
            sum(x[i] * force[i] for i in range(4)) / iy,
            sum(y[i] * force[i] for i in range(4)) / ix,
        ]
        return body_acc + wheel_acc, travel, tire

    def rhs(t, state):
        s = state.tolist()
        return s[7:] + evaluate(t, s)[0]

    return rhs, evaluate


def integrate_piecewise(rhs, roads, t_out, rtol=1e-11, atol=1e-14):
    """RK45 from rest, restarted at every bump's start and end under every wheel, so that no
    step straddles a kink of the road; sampled at t_out."""
    breaks = sorted({t for bumps in roads for _, s, d in bumps for t in (s, s + d)})
    edges = [0.0] + [t for t in breaks if 0.0 < t < t_out[-1]] + [float(t_out[-1])]
    state = np.zeros(14)
    out = np.full((len(t_out), 14), np.nan)
    for t0, t1 in zip(edges[:-1], edges[1:]):
        inside = (t_out >= t0) & (t_out <= t1)
        t_eval = np.union1d(t_out[inside], [t1])
        sol = solve_ivp(rhs, (t0, t1), state, method="RK45", rtol=rtol, atol=atol, t_eval=t_eval)
        assert sol.success, sol.message
        out[inside] = sol.y.T[np.isin(t_eval, t_out[inside])]
        state = sol.y[:, -1]
    return out


RUN_CASES = {
    "passive-left": {"system": "passive", "track": "left"},
    "passive-left-bars-seat": {
        "system": "passive",
        "track": "left",
        "vehicle": {"arb_front": 30000.0, "arb_rear": 20000.0},
        "seat": 0.4,
        "seat_y": 0.3,
    },
    "passive-left-bars-play": {
        "system": "passive",
        "track": "left",
        "vehicle": {"arb_front": 30000.0, "arb_rear": 20000.0, "arb_front_play": 0.005, "arb_rear_play": 0.01},
    },
    "passive-both-offset": {"system": "passive", "track": "both", "track_offset": 0.6},
    "active-left": {"system": "active", "track": "left"},
}


@pytest.mark.parametrize("case", list(RUN_CASES))
def test_run_matches_independent_equations(case):
    kw = dict(RUN_CASES[case])
    system = kw.pop("system")
    vehicle = kw.get("vehicle", {})
    offset = kw.get("track_offset", 0.0)
    seat = (kw.get("seat", 0.0), kw.get("seat_y", 0.0))
    r = qvm_rs.simulate(system, model="full-car", rtol=1e-12, atol=1e-14, **kw)
    assert r.success, r.message

    g = body(vehicle)
    roads = double_bump_roads(kw["track"], offset, g["L"])
    # The window ends 1.5 s after the last bump under any wheel (docs/half-car.md, Roads).
    last = max(s + d for bumps in roads for _, s, d in bumps)
    assert r.t[-1] == pytest.approx(max(4.0, last + 1.5), abs=1e-9)

    rhs, evaluate = full_car(vehicle, roads, system)
    y = integrate_piecewise(rhs, roads, r.t)
    evaluated = [evaluate(t, s) for t, s in zip(r.t, y)]
    acc = np.array([e[0] for e in evaluated])
    travel = np.array([e[1] for e in evaluated])
    tire = np.array([e[2] for e in evaluated])

    mine = {
        "heave_m": y[:, 0],
        "pitch_rad": y[:, 1],
        "roll_rad": y[:, 2],
        "heave_acceleration_m_s2": acc[:, 0],
        "roll_acceleration_rad_s2": acc[:, 2],
        "seat_acceleration_m_s2": acc[:, 0] + seat[0] * acc[:, 1] + seat[1] * acc[:, 2],
    }
    for i, c in enumerate(CORNERS):
        mine[f"{c}_road_m"] = np.array([road_height(roads[i], t) for t in r.t])
        mine[f"{c}_tire_force_N"] = tire[:, i]
        mine[f"{c}_suspension_travel_m"] = travel[:, i]
        mine[f"{c}_wheel_displacement_m"] = y[:, 3 + i]

    errors = {}
    for name, ours in mine.items():
        peak = np.abs(ours).max()
        errors[name] = np.abs(r[name] - ours).max() / peak if peak > 0 else np.abs(r[name]).max()
    bad = {k: v for k, v in errors.items() if not v <= 1e-8}
    assert not bad, f"errors relative to each signal's peak: {bad}"
    if kw["track"] != "both" or offset:
        assert np.abs(y[:, 2]).max() > 1e-3  # the case does roll the body


# ---------------------------------------------------------------------------------------------
# The linear model (Eq. 7-9 for passive-linear; k_s1, k_t1 and the skyhook for active)


def linear_model(vehicle, system="passive-linear", gains=PAPER_GAINS):
    """M q'' + C q' + K q = B z_r in q = [z, th, ph, zu1..4], z_r the four wheels' roads."""
    g = body(vehicle)
    jac = np.column_stack([np.ones(4), g["x"], g["y"]])  # corner body heights per (z, th, ph)
    travel = np.hstack([jac, -np.eye(4)])  # d = z_s - z_u per q
    mu = corner_values(vehicle, "mu")
    if system == "passive-linear":
        ks, kt = corner_values(vehicle, "ks"), corner_values(vehicle, "kt")
    else:
        ks, kt = corner_values(vehicle, "ks1"), corner_values(vehicle, "kt1")
    mass = np.diag([g["m"], g["iy"], g["ix"], *mu])
    stiff = travel.T @ np.diag(ks) @ travel
    for (left, right), rate in zip(((0, 1), (2, 3)), bar_rates(vehicle, g)):
        e = travel[left] - travel[right]
        stiff += rate * np.outer(e, e)  # the bar's energy K (d_l - d_r)^2 / (2 t^2)
    stiff[3:, 3:] += np.diag(kt)
    road = np.vstack([np.zeros((3, 4)), np.diag(kt)])
    if system == "passive-linear":
        damp = travel.T @ np.diag(corner_values(vehicle, "csh")) @ travel
    else:
        # D = -b_s dz_s + b_u dz_u on the body, -D on the wheel: generalised force travel.T D.
        bs, bu = gains
        damp = travel.T @ np.hstack([bs * jac, -bu * np.eye(4)])
    return mass, damp, stiff, road, jac, kt


def state_space(vehicle, system, gains=PAPER_GAINS, seat=(0.0, 0.0)):
    """control.ss of x = [q, q'], four road inputs, and the outputs named as qvm-cli's CSV."""
    mass, damp, stiff, road, jac, kt = linear_model(vehicle, system, gains)
    mi = np.linalg.inv(mass)
    a = np.block([[np.zeros((7, 7)), np.eye(7)], [-mi @ stiff, -mi @ damp]])
    b = np.vstack([np.zeros((7, 4)), mi @ road])
    acc_c = np.hstack([-mi @ stiff, -mi @ damp])[:3]  # body accelerations from the state
    acc_d = (mi @ road)[:3]
    rows, feed, names = [], [], []

    def add(name, c, d=None):
        names.append(name)
        rows.append(c)
        feed.append(np.zeros(4) if d is None else d)

    for k, name in enumerate(("heave", "pitch", "roll")):
        add(name, np.eye(14)[k])
    at_seat = np.array([1.0, *seat])
    add("seat_acceleration", at_seat @ acc_c, at_seat @ acc_d)
    for i, c in enumerate(CORNERS):
        zb = np.concatenate([jac[i], np.zeros(11)])
        add(f"{c}_body_displacement", zb)
        add(f"{c}_body_acceleration", jac[i] @ acc_c, jac[i] @ acc_d)
        add(f"{c}_suspension_travel", zb - np.eye(14)[3 + i])
        own = np.zeros(4)
        own[i] = -kt[i]
        add(f"{c}_tire_force", kt[i] * np.eye(14)[3 + i], own)
    return control.ss(a, b, np.array(rows), np.array(feed)), names


def cli_frequency(tmp_path, vehicle, *args, check=True):
    cmd = [cli(), "frequency", "--model", "full-car", *map(str, args)]
    if vehicle:
        path = tmp_path / "vehicle.toml"
        path.write_text(toml_text(vehicle))
        cmd += ["--vehicle", str(path)]
    return subprocess.run(cmd, capture_output=True, text=True, check=check)


def gain_flags(system, gains):
    """The skyhook's gains, for the one system that takes them."""
    return ["--bs", gains[0], "--bu", gains[1]] if system == "active" else []


def parse_response(stdout):
    """The CSV's columns as complex responses by name (gain times e^{i phase})."""
    lines = stdout.strip().splitlines()
    header = lines[0].split(",")
    data = np.array([[float(v) for v in line.split(",")] for line in lines[1:]])
    out = {}
    for k in range(1, len(header), 2):
        name = header[k].split("_gain")[0]
        assert header[k + 1] == f"{name}_phase_deg"
        out[name] = data[:, k] * np.exp(1j * np.deg2rad(data[:, k + 1]))
    return data[:, 0], out


def parse_modes(stderr):
    found = re.findall(
        r"mode \d+: natural frequency ([0-9.]+) Hz, damping ratio ([0-9.-]+)", stderr
    )
    return np.array([[float(f), float(z)] for f, z in found])


RESPONSE_CASES = {
    "default-passive-linear": ({}, "passive-linear", PAPER_GAINS, (0.0, 0.0)),
    "default-active": ({}, "active", PAPER_GAINS, (0.0, 0.0)),
    "bars-passive-linear": (
        {"arb_front": 30000.0, "arb_rear": 20000.0},
        "passive-linear",
        PAPER_GAINS,
        (0.3, 0.5),
    ),
    "asymmetric-passive-linear": (ASYMMETRIC, "passive-linear", PAPER_GAINS, (0.4, 0.3)),
    # The asymmetric car is unstable at the paper's gains (test below); these are stable.
    "asymmetric-active": (ASYMMETRIC, "active", (2000.0, 500.0), (0.4, 0.3)),
}


@pytest.mark.parametrize("case", list(RESPONSE_CASES))
def test_frequency_response_matches_python_control(tmp_path, case):
    vehicle, system, gains, seat = RESPONSE_CASES[case]
    speed = 10.0
    args = ["--speed", speed, "--system", system, "--seat", seat[0], "--seat-y", seat[1]]
    p = cli_frequency(tmp_path, vehicle, *args, *gain_flags(system, gains))
    f, theirs = parse_response(p.stdout)
    sys, names = state_space(vehicle, system, gains, seat)
    w = 2 * np.pi * f
    per_input = sys.frequency_response(w).complex  # (outputs, inputs, frequencies)
    # One road under both tracks, the rear wheels meeting it a wheelbase over the speed later.
    delay = np.exp(-1j * w * body(vehicle)["L"] / speed)
    mine = per_input[:, 0] + per_input[:, 1] + delay * (per_input[:, 2] + per_input[:, 3])
    assert set(theirs) == set(names)
    symmetric = not vehicle.get("front_left") and body(vehicle)["tf"] == body(vehicle)["tr"]
    for k, name in enumerate(names):
        ours, qvm = mine[k], theirs[name]
        peak = np.abs(ours).max()
        if name == "roll" and symmetric:
            # A left-right symmetric car on one road under both tracks does not roll.
            assert np.abs(qvm).max() < 1e-12 * np.abs(mine[names.index("pitch")]).max()
            continue
        # 1e-9 of the value; the floor only covers the exact nulls of the wheelbase filter.
        err = np.abs(qvm - ours)
        assert np.all(err <= 1e-9 * np.abs(ours) + 1e-12 * peak), (
            f"{name}: worst relative error {np.max(err / np.abs(ours)):.2e}"
        )


def d2_blocks():
    """Heave, pitch, roll and warp subspaces of q for a car symmetric left-right and fore-aft:
    each holds one body mode and one wheel mode (warp only the wheels'), so that an overdamped
    wheel mode's two real roots are paired within its block."""
    e = np.eye(7)

    def wheels(*s):
        return np.concatenate([np.zeros(3), s])

    return [
        np.column_stack([e[0], wheels(1, 1, 1, 1)]),
        np.column_stack([e[1], wheels(1, 1, -1, -1)]),
        np.column_stack([e[2], wheels(1, -1, 1, -1)]),
        wheels(1, -1, -1, 1)[:, None],
    ]


def modes(mass, damp, stiff, blocks):
    """(natural frequency Hz, damping ratio) of each mode, lowest first: |lambda| and
    -Re(lambda)/|lambda| for a complex pair, sqrt(l1 l2) and -(l1 + l2)/(2 sqrt(l1 l2)) for two
    real roots of one block."""
    out = []
    for t in blocks:
        m, c, k = t.T @ mass @ t, t.T @ damp @ t, t.T @ stiff @ t
        # The blocks are invariant: no coupling to the rest of q.
        rest = np.eye(7) - t @ np.linalg.pinv(t)
        for mat in (mass, damp, stiff):
            assert np.abs(rest.T @ mat @ t).max() <= 1e-9 * np.abs(mat).max()
        n = t.shape[1]
        mi = np.linalg.inv(m)
        a = np.block([[np.zeros((n, n)), np.eye(n)], [-mi @ k, -mi @ c]])
        lam = np.linalg.eigvals(a)
        real = np.abs(lam.imag) <= 1e-9 * np.abs(lam)
        out += [(abs(v) / (2 * np.pi), -v.real / abs(v)) for v in lam[~real & (lam.imag > 0)]]
        r = np.sort(lam[real].real)
        assert len(r) in (0, 2), f"cannot pair the real roots {r}"
        if len(r) == 2:
            wn = math.sqrt(r[0] * r[1])
            out.append((wn / (2 * np.pi), -(r[0] + r[1]) / (2 * wn)))
    return np.array(sorted(out))


MODE_CASES = {
    "default-passive-linear": ({}, "passive-linear", PAPER_GAINS, d2_blocks()),
    "default-active": ({}, "active", PAPER_GAINS, d2_blocks()),
    "equal-bars-passive-linear": (
        {"arb_front": 25000.0, "arb_rear": 25000.0},
        "passive-linear",
        PAPER_GAINS,
        d2_blocks(),
    ),
    # Every root complex: no pairing needed, the whole of q is one block.
    "asymmetric-active": (ASYMMETRIC, "active", (2000.0, 500.0), [np.eye(7)]),
}

# qvm-cli prints the modes to four decimals.
PRINTED = 0.5e-4 + 1e-9


@pytest.mark.parametrize("case", list(MODE_CASES))
def test_modes_match_eigenvalues(tmp_path, case):
    vehicle, system, gains, blocks = MODE_CASES[case]
    args = ["--speed", 10, "--frequencies", 2, "--system", system]
    p = cli_frequency(tmp_path, vehicle, *args, *gain_flags(system, gains))
    theirs = parse_modes(p.stderr)
    mass, damp, stiff, *_ = linear_model(vehicle, system, gains)
    mine = modes(mass, damp, stiff, blocks)
    assert theirs.shape == (7, 2)
    np.testing.assert_allclose(theirs, mine, rtol=0, atol=PRINTED)


def test_unstable_car_is_refused_with_its_pole(tmp_path):
    """The asymmetric car with the paper's skyhook has a pole in the right half-plane."""
    p = cli_frequency(tmp_path, ASYMMETRIC, "--speed", 10, "--system", "active", check=False)
    assert p.returncode != 0
    found = re.search(r"a pole at ([0-9.-]+) \+([0-9.]+)i", p.stderr)
    assert found, p.stderr
    mass, damp, stiff, *_ = linear_model(ASYMMETRIC, "active")
    mi = np.linalg.inv(mass)
    lam = np.linalg.eigvals(np.block([[np.zeros((7, 7)), np.eye(7)], [-mi @ stiff, -mi @ damp]]))
    unstable = lam[(lam.real > 0) & (lam.imag >= 0)]
    assert len(unstable) == 1
    assert abs(unstable[0].real - float(found[1])) <= PRINTED
    assert abs(unstable[0].imag - float(found[2])) <= PRINTED


@pytest.mark.parametrize("bars", [(0.0, 0.0), (30000.0, 20000.0)])
def test_roll_frequency_hand_formula(tmp_path, bars):
    """The body's roll mode against the corner springs in series with the tires, plus the bars.

    qvm refuses an undamped loop (its poles are on the axis), so a damper of 1 N s/m stands in:
    its |lambda| differs from the undamped frequency by O(zeta^2), about 1e-8.

    Per axle, the roll stiffness at the wheels is K_s = k_s t^2 / 2 + K_bar, the tires' is
    K_t = k_t t^2 / 2, and with massless wheels they act in series:
        omega_0^2 = sum_axles K_s K_t / (K_s + K_t) / I_x.
    The wheels' roll inertia m_w = m_u t^2 / 2 per axle, moving r = K_s / (K_s + K_t) times the
    body, lowers it: to first order omega^2 = omega_0^2 (1 - eps), eps = sum m_w r^2 / I_x,
    and the Rayleigh quotient omega_R^2 = sum K_s K_t / (K_s + K_t) / (I_x + sum m_w r^2) is an
    upper bound whose error is second order, eps^2 (1 - r) / r for one axle.
    """
    vehicle = {"arb_front": bars[0], "arb_rear": bars[1], "csh": 1.0}
    p = cli_frequency(tmp_path, vehicle, "--speed", 10, "--frequencies", 2)
    printed = parse_modes(p.stderr)[:, 0]

    # The exact undamped roll mode of the model: the lowest of the antisymmetric block.
    mass, _, stiff, *_ = linear_model(vehicle)
    t = np.zeros((7, 3))
    t[2, 0] = 1.0
    t[3:5, 1] = (1.0, -1.0)
    t[5:7, 2] = (1.0, -1.0)
    exact = math.sqrt(scipy.linalg.eigh(t.T @ stiff @ t, t.T @ mass @ t, eigvals_only=True)[0])
    exact_hz = exact / (2 * math.pi)
    nearest = printed[np.argmin(np.abs(printed - exact_hz))]
    assert abs(nearest - exact_hz) <= PRINTED
    omega2 = (2 * math.pi * nearest) ** 2

    g = body(vehicle)
    ix = g["ix"]
    k_series, m_moved, ratios = 0.0, 0.0, []
    for track, k_bar in zip((g["tf"], g["tr"]), bars):
        k_s = TABLE1["ks"] * track**2 / 2 + k_bar
        k_t = TABLE1["kt"] * track**2 / 2
        r = k_s / (k_s + k_t)
        k_series += k_s * k_t / (k_s + k_t)
        m_moved += TABLE1["mu"] * track**2 / 2 * r**2
        ratios.append(r)
    eps = m_moved / ix
    second = eps**2 * (1 - min(ratios)) / min(ratios)
    massless = k_series / ix
    rayleigh = k_series / (ix + m_moved)
    # The printed frequency's rounding (2e-5 relative) is 4e-5 in omega^2: well inside these.
    assert abs((massless - omega2) / omega2 - eps) <= 2 * second
    assert 0 <= (rayleigh - omega2) / omega2 <= 2 * second
    if bars[0] or bars[1]:
        # The bars stiffen roll alone: heave and pitch are the barless car's.
        barless = cli_frequency(tmp_path, {"csh": 1.0}, "--speed", 10, "--frequencies", 2)
        plain = parse_modes(barless.stderr)[:, 0]
        assert nearest > plain.min() and np.isclose(plain[:2], printed[:2], atol=PRINTED).all()


# ---------------------------------------------------------------------------------------------
# Energy on a flat road


def energy(r, vehicle):
    """The full car's mechanical energy from qvm's signals, with the potentials of the elements
    written out again: the body's and wheels' kinetic energy, the springs' ∫F_s, the tires'
    ∫F_t and the bars' K Δ² / (2 t²) beyond their play."""
    g = body(vehicle)
    ks1, ks2, kt1, kt2, kt3, mu = (corner_values(vehicle, k) for k in ("ks1", "ks2", "kt1", "kt2", "kt3", "mu"))
    e = 0.5 * (g["m"] * r["heave_velocity_m_s"] ** 2 + g["iy"] * r["pitch_velocity_rad_s"] ** 2
               + g["ix"] * r["roll_velocity_rad_s"] ** 2)
    travel = {}
    for i, c in enumerate(CORNERS):
        d = r[f"{c}_suspension_travel_m"]
        delta = r[f"{c}_wheel_displacement_m"] - r[f"{c}_road_m"]
        travel[c] = d
        e = e + 0.5 * mu[i] * r[f"{c}_wheel_velocity_m_s"] ** 2
        e = e + 0.5 * ks1[i] * d**2 + 0.25 * ks2[i] * d**4
        e = e + 0.5 * kt1[i] * delta**2 + kt2[i] * delta**3 / 3 - 0.25 * kt3[i] * delta**4
    plays = (vehicle.get("arb_front_play", 0.0), vehicle.get("arb_rear_play", 0.0))
    for (left, right), rate, play in zip(((0, 1), (2, 3)), bar_rates(vehicle, g), plays):
        beyond = np.maximum(np.abs(travel[CORNERS[left]] - travel[CORNERS[right]]) - play, 0.0)
        e = e + 0.5 * rate * beyond**2
    return e


BARS_WITH_PLAY = {"arb_front": 30000.0, "arb_rear": 20000.0, "arb_front_play": 0.005, "arb_rear_play": 0.01}


@pytest.mark.parametrize(
    ("system", "law"),
    [("passive", None), ("semi-active", "skyhook-on-off"), ("semi-active", "skyhook-clipped"),
     ("semi-active", "add"), ("semi-active", "sh-add"), ("semi-active", "groundhook-on-off")],
)
def test_energy_never_grows_on_a_flat_road(system, law):
    """Once the last wheel has left the twist test's bumps the road is flat: a dissipative car
    (passive dampers, a variable damper's dissipative laws, conservative bars with play) loses
    energy at every sample, at the default tolerance."""
    kw = {} if law is None else {"law": law}
    r = qvm_rs.simulate(system, model="full-car", track="left", vehicle=BARS_WITH_PLAY, **kw)
    assert r.success, r.message
    g = body(BARS_WITH_PLAY)
    last = max(s + d for bumps in double_bump_roads("left", 0.0, g["L"]) for _, s, d in bumps)
    flat = r["t_s"] > last
    assert all(np.all(r[f"{c}_road_m"][flat] == 0.0) for c in CORNERS)
    e = energy(r, BARS_WITH_PLAY)[flat]
    # The device's power D v_rel is never positive (the flow that changes E).
    for c in CORNERS:
        v_rel = r[f"{c}_body_velocity_m_s"][flat] - r[f"{c}_wheel_velocity_m_s"][flat]
        assert np.all(r[f"{c}_device_force_N"][flat] * v_rel <= 1e-9 * e[0])
    rises = np.diff(e)
    assert e[-1] < 0.5 * e[0]
    # Not a rise beyond the rounding of the samples' own arithmetic (the active skyhook's
    # actuator, which may inject energy, rises by 6e-4 of E here).
    assert rises.max() <= 1e-12 * e[0], (rises.max(), e[0])
