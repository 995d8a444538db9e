"""The half car: bounce and pitch on two axles, the rear wheel meeting the road a wheelbase
after the front (docs/half-car.md). :func:`qvm_rs.simulate` runs it when ``vehicle`` is a
:class:`HalfCar`; this module holds that run, its result and its linearisation."""

from __future__ import annotations

from typing import Any, Dict, Optional, Sequence, Tuple

import numpy as np

from . import _core
from ._core import HalfCar
from ._inputs import _config, _instance, _number, _reals

#: The half car's signals, in CSV column order (``t``, the body's, then ``front_*``, ``rear_*``).
HALF_CAR_SIGNALS: Tuple[str, ...] = tuple(_core.HALF_CAR_SIGNALS)

#: The keywords only a half car takes.
HALF_CAR_OPTIONS = frozenset(("rear_system", "speed", "seat"))

#: The quarter car's keywords a half car refuses, with why.
_QUARTER_ONLY = {
    "y0": "a half car starts at rest in static equilibrium",
    "breakpoints": "a half car always lands its steps on both wheels' breakpoints",
}


class HalfCarResult:
    """One half-car run: a numpy array per signal (``r.pitch``, ``r.front_tire_force``,
    ``r["rear_contact_force"]``), the solver's status, and per axle and at the seat what the
    run reports (``r.front``, ``r.rear``, ``r.seat``)."""

    __slots__ = ("_d", "_signals")

    def __init__(self, d: Dict[str, Any]):
        values = d["values"]
        values.setflags(write=False)
        object.__setattr__(self, "_d", d)
        object.__setattr__(self, "_signals", {n: values[:, i] for i, n in enumerate(HALF_CAR_SIGNALS)})

    def __getattr__(self, name: str) -> Any:
        signals = object.__getattribute__(self, "_signals")
        if name in signals:
            return signals[name]
        summary = object.__getattribute__(self, "_d")["summary"]
        if name in summary:
            return summary[name]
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
        return (HalfCarResult, (self._d,))

    def __dir__(self):
        return sorted(set(HALF_CAR_SIGNALS) | set(self._d["summary"]) | {"to_pandas", "columns", "wheelbase"})

    @property
    def columns(self) -> Tuple[str, ...]:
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
        s = self._d["summary"]
        seat = s["seat"]
        a_v = f"{seat['a_v']:.4g}" if isinstance(seat, dict) else "n/a"
        return (f"HalfCarResult(n={self._d['n']}, success={s['success']}, objective={s['objective']:.6g}, "
                f"a_v={a_v}, nfev={s['nfev']})")

    def to_pandas(self):
        """The signals as a ``pandas.DataFrame`` with the CLI's column names.

        Requires pandas.
        """
        import pandas as pd

        return pd.DataFrame(self._d["values"], columns=list(self.columns))


def _split(kwargs: Dict[str, Any]) -> Tuple[Dict[str, Any], Dict[str, Any]]:
    """The half car's own keywords, and the rest (the axles' quarter-car run)."""
    for key, why in _QUARTER_ONLY.items():
        if key in kwargs:
            raise ValueError(f"invalid {key}: applies to the quarter car; {why}")
    own = {k: kwargs.pop(k) for k in list(kwargs) if k in HALF_CAR_OPTIONS}
    if own.get("rear_system") is not None:
        _instance("rear_system", own["rear_system"], str, "a system name such as 'passive'")
    for k in ("speed", "seat"):
        if own.get(k) is not None:
            own[k] = _number(k, own[k])
    return own, kwargs


def simulate_half_car(system: str, vehicle: HalfCar, **kwargs: Any) -> HalfCarResult:
    """Run ``vehicle`` (a :class:`HalfCar`); :func:`qvm_rs.simulate` calls it for a half car.

    Both axles take ``system``, ``law`` and its parameters and the actuator settings; the rear
    takes ``rear_system`` instead when given (with the law where it runs there). ``speed``
    (m/s) drives a road given in time (a sine; bumps without their own speed) and ``seat`` (m
    ahead of the centre of mass, within the wheelbase) places the seat.
    """
    own, rest = _split(dict(kwargs))
    t_end = rest.get("t_end")
    cfg = _config(system, **rest)
    d = _core.run_half_car(cfg, vehicle, rear_system=own.get("rear_system"), speed=own.get("speed"),
                           seat=own.get("seat"), t_end=None if t_end is None else _number("t_end", t_end))
    return HalfCarResult(d)


def half_car_linearisation(system: str = "passive-linear", vehicle: Optional[HalfCar] = None, f: Any = None,
                           **kwargs: Any) -> Dict[str, np.ndarray]:
    """The half car's linearisation about equilibrium: ``A`` (8 x 8) and ``B`` (8 x 2, the front
    road's column first) in the states ``[z, theta, z_uf, z_ur, dz, dtheta, dz_uf, dz_ur]``, and
    at the frequencies ``f`` (Hz) the complex response of ``bounce``, ``pitch`` and
    ``seat_acceleration`` to the front road, the rear road lagging by ``L / speed``.

    Each axle must be linear: a passive system (at its elements' linear rates) or an actuator
    with a linear law.
    """
    vehicle = HalfCar() if vehicle is None else _instance("vehicle", vehicle, HalfCar, "a qvm_rs.HalfCar")
    own, rest = _split(dict(kwargs))
    cfg = _config(system, **rest)
    freqs = [] if f is None else _reals("f", f)
    return _core.half_car_linear(cfg, vehicle, freqs, rear_system=own.get("rear_system"),
                                 speed=own.get("speed"), seat=own.get("seat"))


def check_quarter_car(kwargs: Dict[str, Any]) -> None:
    """Refuses the half car's keywords on a quarter car."""
    for key in HALF_CAR_OPTIONS & kwargs.keys():
        raise ValueError(f"invalid {key}: applies to a half car; give vehicle=qvm_rs.HalfCar(...)")


__all__: Sequence[str] = ("HalfCar", "HalfCarResult", "HALF_CAR_SIGNALS", "half_car_linearisation")
