"""The half car: bounce and pitch on two axles, the rear wheel meeting the road a wheelbase
after the front (docs/half-car.md). :func:`qvm_rs.simulate` runs it when ``vehicle`` is a
:class:`HalfCar`; this module holds that run, its result and its linearisation."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from . import _core
from ._core import HalfCar
from ._inputs import LAW_PARAMETERS, _config, _instance, _number, _numbers, _reals, _tables

#: The half car's signals, in CSV column order (``t``, the body's, then ``front_*``, ``rear_*``).
HALF_CAR_SIGNALS: tuple[str, ...] = tuple(_core.HALF_CAR_SIGNALS)

#: The keywords only a half car takes.
HALF_CAR_OPTIONS = frozenset(("rear_system", "rear_law", "speed", "seat", "seat_y", "track", "track_offset",
                              "road_right", "coherence", "corner_system", "corner_law", "corner_params"))

#: The law and device keywords, which each axle takes where they apply (the rest configure the run).
_AXLE_OPTIONS = frozenset(("law", "bs", "bu", "c_min", "c_max", "force_limit", "sample_rate", "low_damping", "lag",
                           "rear_law")) | frozenset(LAW_PARAMETERS)

#: The quarter car's keywords a half car refuses, with why.
_QUARTER_ONLY = {
    "y0": "a half car starts at rest in static equilibrium",
    "breakpoints": "a half car always lands its steps on both wheels' breakpoints",
}


class HalfCarResult:
    """One half-car run: a numpy array per signal, the solver's status, and the reports.

    :func:`simulate` returns it for a :class:`HalfCar` vehicle. Each signal of
    :data:`HALF_CAR_SIGNALS` is an attribute and an item (``r.pitch``, ``r.front_tire_force``,
    ``r["rear_contact_force"]``). The run keeps its states; the other signals and what the
    axles and the seat report are derived from them when first asked for, as a quarter car's
    are. The result is read-only.

    Attributes
    ----------
    t : numpy.ndarray
        The output times, s; each other signal of :data:`HALF_CAR_SIGNALS` is an array of the
        same shape.
    success : bool
        Whether the run reached ``t_end``.
    status : int
        0 on success, negative after a numerical failure.
    message : str
        How the run ended.
    t_final : float
        The last time reached, s.
    nfev : int
        Right-hand-side evaluations.
    naccept : int
        Accepted steps.
    nreject : int
        Rejected steps.
    objective : float
        The mean of the two axles' objectives (Eq. 24 at each axle) over the time reached.
    front : dict
        What the run reports for the front axle: ``switches``, ``slides``, ``sliding_time``,
        ``contact_loss``, ``airborne``, ``stops``, ``peak_travel``, ``peak_tire_force`` and
        ``actuator``.
    rear : dict
        What the run reports for the rear axle, likewise.
    seat : dict or str
        ``a_w_vertical``, ``a_w_pitch``, ``a_v`` and ``band``, or, when the output grid cannot
        carry ISO 2631-1's weightings (a ``dt_out`` above 4 ms), the message saying so.
    columns : tuple of str
        The CSV column names with units, as the CLI prints them.
    wheelbase : float
        The wheelbase, m.
    seat_position : float
        The seat's position ahead of the centre of mass, m.

    Examples
    --------
    >>> r = simulate("passive", vehicle=HalfCar())
    >>> r.success, r.t.shape == r.pitch.shape, r.wheelbase
    (True, True, 2.4)
    >>> round(float(abs(r.pitch).max()), 4)
    0.0534
    """

    __slots__ = ("_d", "_derived")

    #: What the axles and the seat report, derived with the signals.
    _SAMPLED = ("front", "rear", "seat")

    def __init__(self, d: dict[str, Any]):
        # The times and states are what the samples are derived from: read-only.
        for key in ("t", "states"):
            if key in d:
                d[key].setflags(write=False)
        object.__setattr__(self, "_d", d)
        object.__setattr__(self, "_derived", None)

    def _full(self) -> dict[str, Any]:
        """The signals by name and the summary with the axles' and the seat's reports."""
        derived = object.__getattribute__(self, "_derived")
        if derived is None:
            d = object.__getattribute__(self, "_d")
            if "values" in d:
                values, sampled = d["values"], {}
            else:
                out = d["record"].derive(d["t"], d["states"])
                values, sampled = out["values"], out["summary"]
            values.setflags(write=False)
            derived = {"values": values, "summary": {**d["summary"], **sampled},
                       "signals": {n: values[:, i] for i, n in enumerate(HALF_CAR_SIGNALS)}}
            object.__setattr__(self, "_derived", derived)
        return derived

    def __getattr__(self, name: str) -> Any:
        d = object.__getattribute__(self, "_d")
        if name == "t":
            return d["t"] if "t" in d else self._full()["signals"]["t"]
        if name in d["summary"]:
            return d["summary"][name]
        full = self._full()
        if name in full["signals"]:
            return full["signals"][name]
        if name in full["summary"]:
            return full["summary"][name]
        raise AttributeError(f"HalfCarResult has no attribute {name!r}; the signals are {list(HALF_CAR_SIGNALS)}")

    def __getitem__(self, key: str) -> Any:
        if not isinstance(key, str) or key.startswith("_"):
            raise KeyError(key)
        try:
            return getattr(self, key)
        except AttributeError:
            raise KeyError(key) from None

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"HalfCarResult is read-only (cannot set {name!r})")

    def __reduce__(self):
        # Pickled with its samples: the record that derives them stays in this process.
        full = self._full()
        d = {k: v for k, v in self._d.items() if k not in ("record", "states", "t")}
        return (HalfCarResult, ({**d, "values": full["values"], "summary": full["summary"]},))

    def __dir__(self):
        return sorted(set(HALF_CAR_SIGNALS) | set(self._d["summary"]) | set(self._SAMPLED)
                      | {"to_pandas", "columns", "wheelbase"})

    @property
    def columns(self) -> tuple[str, ...]:
        """The CSV column names with units, as the CLI prints them."""
        return tuple(self._d["columns"])

    @property
    def wheelbase(self) -> float:
        """The wheelbase, m."""
        return self._d["wheelbase"]

    @property
    def seat_position(self) -> float:
        """The seat's position ahead of the centre of mass, m."""
        return self._d["seat_position"]

    def __repr__(self) -> str:
        s = self._full()["summary"]
        seat = s["seat"]
        a_v = f"{seat['a_v']:.4g}" if isinstance(seat, dict) else "n/a"
        return (f"HalfCarResult(n={self._d['n']}, success={s['success']}, objective={s['objective']:.6g}, "
                f"a_v={a_v}, nfev={s['nfev']})")

    def to_pandas(self):
        """Give the signals as a ``pandas.DataFrame`` with the CLI's column names.

        Requires pandas.

        Returns
        -------
        pandas.DataFrame
            One column per signal, one row per output time.
        """
        import pandas as pd

        return pd.DataFrame(self._full()["values"], columns=list(self.columns))


def _vehicle_keys(vehicle: Any) -> list[tuple[str, float]]:
    """A vehicle's parameters as the core's keys: a table's after its name (``front.ks1``)."""
    if vehicle is None:
        return []
    given = vehicle if isinstance(vehicle, dict) else vehicle.to_dict()
    keys: list[tuple[str, float]] = []
    for key, value in given.items():
        _instance("vehicle key", key, str, "a key's name such as 'ks1'")
        if isinstance(value, dict):
            for k, v in value.items():
                _instance(f"vehicle[{key!r}] key", k, str, "a key's name such as 'ks1'")
                keys.append((f"{key}.{k}", _number(f"vehicle[{key!r}][{k!r}]", v)))
        else:
            keys.append((key, _number(f"vehicle[{key!r}]", value)))
    return keys


def _keywords(system: str, kwargs: dict[str, Any], vehicle: Any = None,
              model: str = "half-car") -> tuple[dict[str, Any], dict[str, Any]]:
    """The model's own keywords (its name, its vehicle's keys) with the corners' law and device
    settings (each corner takes those that apply to it), and the rest, which configure the run
    as a quarter car's do."""
    _instance("system", system, str, "a name such as 'passive'")
    for key, why in _QUARTER_ONLY.items():
        if key in kwargs:
            raise ValueError(f"invalid {key}: applies to the quarter car; {why}")
    # The half car runs on its non-linear elements: the linear plant is the quarter car's.
    plant = kwargs.pop("plant", None)
    if plant is not None and plant != "non-linear":
        raise ValueError(f"invalid plant = {plant!r}: plant='linear' applies to the quarter car; the half car "
                         "runs on its non-linear elements")
    given = {k: kwargs.pop(k) for k in list(kwargs) if k in HALF_CAR_OPTIONS | _AXLE_OPTIONS}
    given = {k: v for k, v in given.items() if v is not None}
    for k in ("law", "rear_system", "rear_law", "track", "coherence"):
        if k in given:
            _instance(k, given[k], str, "a name")
    params = [(n, _number(n, given.pop(n))) for n in ("bs", "bu", *LAW_PARAMETERS) if n in given]
    params += _corner_params(given.pop("corner_params", None))
    keywords = {
        "model": model, "vehicle": _vehicle_keys(vehicle), "keyed": isinstance(vehicle, dict), "system": system,
        "params": params,
        "low_damping": tuple(_numbers("low_damping", given.pop("low_damping"), 2, "(c1, c2)"))
        if "low_damping" in given else None,
    }
    for k in ("law", "rear_system", "rear_law", "track", "coherence"):
        keywords[k] = given.pop(k, None)
    keywords["corners"] = _corners(given.pop("corner_system", None), given.pop("corner_law", None))
    road_right = given.pop("road_right", None)
    keywords["road_right"] = None if road_right is None else _instance("road_right", road_right, _core.Road,
                                                                       "a qvm_rs road (qvm_rs.road(...))")
    for k in ("c_min", "c_max", "force_limit", "sample_rate", "lag", "speed", "seat", "seat_y", "track_offset"):
        keywords[k] = _number(k, given[k]) if k in given else None
    # A variable damper's band is the corners' (the quarter car that carries the run has none).
    tables, levels = kwargs.pop("damper_tables", None), kwargs.pop("damper_levels", None)
    keywords["damper_tables"] = None if tables is None else _tables("damper_tables", tables)
    keywords["damper_levels"] = None if levels is None else _reals("damper_levels", levels)
    # The run's t_end stays in the rest too; the half car reads it for its own end time.
    t_end = kwargs.get("t_end")
    keywords["t_end"] = None if t_end is None else _number("t_end", t_end)
    return keywords, kwargs


def _corner_params(given: Any) -> list[tuple[str, float]]:
    """An axle's or corner's own law parameters, from ``corner_params`` (a dict of axle or
    corner name to a dict of parameter to value), as the core names them (``front.bs``)."""
    if given is None:
        return []
    _instance("corner_params", given, dict, "a dict of axle or corner to parameters, such as {'front': {'bs': 500}}")
    out = []
    for unit, values in given.items():
        _instance(f"corner_params[{unit!r}]", unit, str, "an axle or corner name")
        _instance(f"corner_params[{unit!r}]", values, dict, "a dict of parameter to value, such as {'bs': 500}")
        for name, value in values.items():
            _instance(f"corner_params[{unit!r}]", name, str, "a law parameter's name")
            out.append((f"{unit}.{name}", _number(f"corner_params[{unit!r}][{name!r}]", value)))
    return out


def _corners(systems: Any, laws: Any) -> list[tuple[str, str | None, str | None]]:
    """The corners with their own system or law, from ``corner_system`` and ``corner_law``
    (dicts of corner name to name)."""
    own: dict[str, list[str | None]] = {}
    for key, given, at in (("corner_system", systems, 0), ("corner_law", laws, 1)):
        if given is None:
            continue
        _instance(key, given, dict, "a dict of corner name to name, such as {'front_left': 'passive'}")
        for corner, name in given.items():
            _instance(f"{key}[{corner!r}]", corner, str, "a corner name")
            _instance(f"{key}[{corner!r}]", name, str, "a name")
            own.setdefault(corner, [None, None])[at] = name
    return [(c, s, law) for c, (s, law) in own.items()]


def simulate_half_car(system: str, vehicle: HalfCar, **kwargs: Any) -> HalfCarResult:
    """Run ``vehicle`` (a :class:`HalfCar`); :func:`qvm_rs.simulate` calls it for a half car.

    Both axles take ``system``, ``law`` and its parameters and the device settings; the rear
    takes ``rear_system`` and ``rear_law`` instead when given (without ``rear_law``, the front's
    law where it runs on the rear's system). Each setting applies to every axle it can apply
    to, and one that applies to neither is refused. ``speed`` (m/s) drives a road given in time
    (a sine; bumps without their own speed) and ``seat`` (m ahead of the centre of mass, within
    the wheelbase) places the seat.
    """
    keywords, rest = _keywords(system, dict(kwargs), vehicle)
    cfg = _config("passive", **rest)
    return HalfCarResult(_core.run_half_car(cfg, keywords))


def half_car_linearisation(system: str = "passive-linear", vehicle: HalfCar | None = None, f: Any = None,
                           **kwargs: Any) -> dict[str, np.ndarray]:
    """Linearise the half car about equilibrium, and give its frequency response.

    Each axle must be linear: a passive system (at its elements' linear rates) or an actuator
    with a linear law.

    Parameters
    ----------
    system : str, optional
        The system both axles take, as :func:`simulate` names it.
    vehicle : HalfCar, optional
        Default ``HalfCar()``.
    f : array_like, optional
        The frequencies (Hz) of the response; none by default.
    **kwargs
        Any keyword of :func:`simulate` a half car takes: the law and its parameters, and
        ``speed`` (m/s, needed with ``f``) and ``seat``.

    Returns
    -------
    dict
        ``A`` (8 x 8) and ``B`` (8 x 2, the front road's column first) in the states ``[z,
        theta, z_uf, z_ur, dz, dtheta, dz_uf, dz_ur]``, and at the frequencies ``f`` (Hz) the
        complex response of ``bounce``, ``pitch`` and ``seat_acceleration`` to the front road
        (and of each axle's outputs after its name), the rear road lagging by ``L / speed``,
        with the ``modes``.

    Raises
    ------
    ValueError
        For an axle that is not linear, ``f`` without ``speed``, or other invalid input.

    Examples
    --------
    >>> lin = half_car_linearisation("passive-linear")
    >>> lin["A"].shape, lin["B"].shape
    ((8, 8), (8, 2))
    """
    vehicle = HalfCar() if vehicle is None else _instance("vehicle", vehicle, HalfCar, "a qvm_rs.HalfCar")
    keywords, rest = _keywords(system, dict(kwargs), vehicle)
    cfg = _config("passive", **rest)
    freqs = [] if f is None else _reals("f", f)
    return _core.half_car_linear(cfg, freqs, keywords)


def _no_seat(kwargs: dict[str, Any], what: str) -> None:
    """Refuses ``seat`` and ``seat_y`` where they have no effect (the objective is the corners')."""
    for key in ("seat", "seat_y"):
        if kwargs.get(key) is not None:
            raise ValueError(f"invalid {key}: {what} uses the corners' objective, which no seat changes; "
                             f"give {key} to simulate or compare")


def _no_corner_params(kwargs: dict[str, Any], what: str) -> None:
    """Refuses ``corner_params`` where ``what`` sets every corner's law parameters itself."""
    if kwargs.get("corner_params") is not None:
        raise ValueError(f"invalid corner_params: {what} sets every corner's law parameters itself; give "
                         f"them to simulate, objective or compare")


def half_car_objective(system: str, vehicle: Any, *, model: str = "half-car", **kwargs: Any) -> float:
    """The half car's objective: the mean of its axles' Eq. 24 (both axles take ``system``,
    ``law`` and its parameters, the rear ``rear_system`` and ``rear_law`` when given). Raises
    ``RuntimeError`` if the simulation fails numerically."""
    _no_seat(kwargs, "the objective")
    keywords, rest = _keywords(system, dict(kwargs), vehicle, model)
    f, ok, message = _core.model_objective(_config("passive", **rest), keywords)
    if not ok:
        raise RuntimeError(f"the simulation failed: {message}")
    return f


def optimize_half_car(system: str, vehicle: Any, *, start: Any = None, bounds: Any = None,
                      options: dict[str, Any] | None = None, model: str = "half-car", **kwargs: Any) -> dict[str, Any]:
    """Hooke-Jeeves over both axles' law parameters at once (front first: ``front_bs``,
    ``front_bu``, ``rear_bs``, ``rear_bu`` for the skyhook) within ``bounds`` (each axle's law
    box by default), from ``start`` (the box's centre: Table 2's (2500, 1400) on both axles)."""
    _no_seat(kwargs, "the tuning")
    _no_corner_params(kwargs, "the tuning (give its start= instead)")
    keywords, rest = _keywords(system, dict(kwargs), vehicle, model)
    cfg = _config("passive", **rest)
    names, lower, upper = _core.model_tuning_box(cfg, keywords)
    if bounds is not None:
        from ._inputs import _bounds

        lower, upper = _bounds(bounds, names)
    s = np.asarray([0.5 * (a + b) for a, b in zip(lower, upper)] if start is None else start, dtype=float)
    if s.shape != (len(names),):
        raise ValueError(f"start must be ({', '.join(names)}), got shape {s.shape}")
    d = _core.model_optimize(cfg, keywords, s.tolist(), lower, upper, **(options or {}))
    d["start"] = tuple(float(v) for v in s)
    return d


#: The keywords of a model with two tracks alone.
_TWO_TRACK_OPTIONS = frozenset(("seat_y", "track", "track_offset", "road_right", "coherence", "corner_system",
                                "corner_law"))


def check_quarter_car(kwargs: dict[str, Any]) -> None:
    """Refuses the keywords of the models of several corners on a quarter car."""
    for key in sorted(HALF_CAR_OPTIONS & kwargs.keys()):
        if key in _TWO_TRACK_OPTIONS:
            raise ValueError(f"invalid {key}: applies to a model with two tracks; give model='full-car'")
        raise ValueError(f"invalid {key}: applies to a half car; give vehicle=qvm_rs.HalfCar(...)")


__all__: Sequence[str] = ("HALF_CAR_SIGNALS", "HalfCar", "HalfCarResult", "half_car_linearisation")
