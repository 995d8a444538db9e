"""Analysis of runs and linear models: ISO 2631-1 comfort and its weightings, ISO 8608
classes, the linearisation and the frequency response."""

from __future__ import annotations

from typing import Any

import numpy as np

from . import _core
from ._core import HalfCar, Vehicle
from ._inputs import LAW_PARAMETERS, _config, _instance, _number, _reals
from .half_car import _keywords
from .results import SimulationResult


def linearisation(system: str, *, bs: float | None = None, bu: float | None = None,
                  vehicle: Vehicle | HalfCar | None = None, **law: Any):
    """``(A, b)`` of ``x' = A x + b z_r`` for a linear system (Eq. 21 for ``passive-linear``).

    For ``passive`` and ``active`` this is the linearisation about equilibrium (linear terms of
    the spring and tire; the damper's linear part); ``law=`` and its parameters choose a linear
    law of the active system (``"lqr"``, ``"hybrid"``, ``"groundhook"``). A :class:`HalfCar`
    ``vehicle`` gives the half car's ``(A, B)``, 8 x 8 and 8 x 2 (the front road's column
    first), both axles on ``system``, as :func:`half_car_linearisation`.
    """
    if isinstance(vehicle, HalfCar):
        from .half_car import half_car_linearisation

        lin = half_car_linearisation(system, vehicle, bs=bs, bu=bu, **law)
        return lin["A"], lin["B"]
    unknown = law.keys() - {"law", "alpha", *LAW_PARAMETERS}
    if unknown:
        raise ValueError(f"unknown option(s) {sorted(unknown)}; the options are bs, bu, vehicle, law, alpha "
                         f"and the law parameters {', '.join(LAW_PARAMETERS)}")
    return _core.linearisation(_config(system, bs=bs, bu=bu, vehicle=vehicle, **law))


def comfort(result: SimulationResult, weighting: str = _core.DEFAULT_WEIGHTING) -> dict[str, Any]:
    """ISO 2631-1 ride comfort and road holding of a simulation.

    The body acceleration is weighted causally with ``weighting`` (``"Wk"`` vertical,
    ``"Wd"`` horizontal, ``"Wf"`` motion sickness); the result needs a uniform output grid of
    at most 4 ms for Wk and Wd (their 100 Hz band limit).

    Returns
    -------
    dict
        ``a_w`` (m/s²), ``vdv`` (m/s^1.75), ``mtvv`` (m/s², 1 s running RMS), ``crest_factor``,
        ``comfort_band`` (ISO 2631-1 Annex C), ``rms_dynamic_tire_load`` (N),
        ``dynamic_load_ratio`` (over the static load) and ``max_suspension_travel`` (m).

    Examples
    --------
    >>> r = simulate("semi-active", road=Iso8608Road("C", 15.0, 100.0, seed=2))
    >>> m = comfort(r)
    >>> 0.1 < m["a_w"] < 3.0
    True
    """
    if not isinstance(result, SimulationResult):
        hint = "; a half car's comfort at the seat is its result's .seat" if type(result).__name__ == "HalfCarResult" else ""
        raise TypeError(f"result must be a SimulationResult, got {type(result).__name__}{hint}")
    return result._d["record"].ride_metrics(result.t, result.y, weighting)


def weighting_gain(weighting: str, f) -> np.ndarray:
    """``|W(j 2 pi f)|`` of an ISO 2631-1 weighting (``"Wk"``, ``"Wd"``, ``"Wf"``) at ``f`` Hz."""
    return _core.weighting_gain(_instance("weighting", weighting, str, "a name"), _reals("f", f))


def weight(signal, fs: float, weighting: str = _core.DEFAULT_WEIGHTING) -> np.ndarray:
    """Apply an ISO 2631-1 weighting causally to ``signal`` sampled at ``fs`` Hz."""
    return _core.weight(_reals("signal", signal), _number("fs", fs), _instance("weighting", weighting, str, "a name"))


def iso8608_class_limits(road_class: str) -> tuple[float, float, float]:
    """``(lower, mean, upper)`` of ``Gd(n0)`` (m³) for an ISO 8608 class ``"A"``-``"H"``."""
    return _core.iso8608_class_limits(road_class)


def frequency_response(
    system: str = "passive-linear",
    f=None,
    *,
    bs: float | None = None,
    bu: float | None = None,
    vehicle: Vehicle | HalfCar | None = None,
    speed: float | None = None,
    seat: float | None = None,
) -> dict[str, Any]:
    """Frequency response from the road of a linear model: ``"passive-linear"``, ``"passive"``
    (its elements' tangent at equilibrium) or ``"active"`` (the skyhook on the linear parts of
    the spring and tire).

    Returns a dict with ``f`` (Hz), the complex responses ``body_displacement``,
    ``body_acceleration`` (1/s²), ``suspension_travel`` and ``tire_force`` (N/m) per unit road
    height, and ``modes``: ``[(natural frequency Hz, damping ratio)]``, lowest first (body
    bounce and wheel hop).

    A :class:`HalfCar` ``vehicle`` gives the half car's response to the front road, the rear
    wheel meeting it a wheelbase over ``speed`` (m/s) later: ``bounce``, ``pitch`` (rad/m),
    ``seat_acceleration`` (the seat ``seat`` m ahead of the centre of mass), and each axle's
    outputs after its name (``front_tire_force``, ``rear_suspension_travel``, ...); both axles
    take ``system``, ``bs`` and ``bu``.

    Examples
    --------
    >>> r = frequency_response("passive-linear", [0.01])
    >>> round(float(abs(r["body_displacement"][0])), 3)
    1.0
    >>> h = frequency_response("passive-linear", [0.01], vehicle=HalfCar(), speed=10.0)
    >>> round(float(abs(h["rear_body_displacement"][0])), 3)
    1.0
    """
    # Without f, the core's default band (200 frequencies from 0.1 to 50 Hz).
    freqs = None if f is None else _reals("f", f)
    gains = {k: _number(k, v) for k, v in (("bs", bs), ("bu", bu)) if v is not None}
    at = None if speed is None else _number("speed", speed)
    if isinstance(vehicle, HalfCar):
        given = {**gains, "seat": seat}
        keywords, rest = _keywords(system, given, vehicle)
        return _core.linear_response(_config("passive", **rest), freqs, keywords=keywords, speed=at)
    if seat is not None:
        raise ValueError("invalid seat: applies to a half car; give vehicle=qvm_rs.HalfCar(...)")
    return _core.linear_response(_config(system, vehicle=vehicle, **gains), freqs, speed=at)
