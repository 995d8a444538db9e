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
    """Linearise a system: ``(A, b)`` of ``x' = A x + b z_r``.

    For ``passive-linear`` this is Eq. 21. For ``passive`` and ``active`` this is the
    linearisation about equilibrium (linear terms of the spring and tire; the damper's linear
    part).

    Parameters
    ----------
    system : str
        The system, as :func:`simulate` names it.
    bs, bu : float, optional
        Skyhook gains (N s/m) of the active system; default the paper's best.
    vehicle : Vehicle or HalfCar, optional
        Default Table 1. A :class:`HalfCar` gives the half car's ``(A, B)``, 8 x 8 and 8 x 2
        (the front road's column first), both axles on ``system``, as
        :func:`half_car_linearisation`.
    **law
        ``law=`` and its parameters choose a linear law of the active system (``"lqr"``,
        ``"hybrid"``, ``"groundhook"``); ``alpha`` as :func:`simulate` takes it.

    Returns
    -------
    A : numpy.ndarray
        The state matrix, 4 x 4 in the states ``[z_s, z_u, dz_s/dt, dz_u/dt]`` (a half
        car's, 8 x 8).
    b : numpy.ndarray
        The road's input vector, shape ``(4,)`` (a half car's ``B``, 8 x 2).

    Raises
    ------
    TypeError
        For a system whose device or law switches (it has no linearisation).
    ValueError
        For an unknown option or other invalid input.

    Examples
    --------
    >>> A, b = linearisation("passive-linear")
    >>> A.shape, b.shape
    ((4, 4), (4,))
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
    """Rate the ISO 2631-1 ride comfort and the road holding of a simulation.

    Parameters
    ----------
    result : SimulationResult
        A quarter car's run (a half car's comfort at the seat is its result's ``.seat``). It
        needs a uniform output grid of at most 4 ms for Wk and Wd (their 100 Hz band limit).
    weighting : {"Wk", "Wd", "Wf"}, optional
        The weighting the body acceleration is weighted with, causally: ``"Wk"`` vertical,
        ``"Wd"`` horizontal, ``"Wf"`` motion sickness (default: the core's).

    Returns
    -------
    dict
        ``a_w`` (m/s²), ``vdv`` (m/s^1.75), ``mtvv`` (m/s², 1 s running RMS), ``crest_factor``,
        ``comfort_band`` (ISO 2631-1 Annex C), ``rms_dynamic_tire_load`` (N),
        ``dynamic_load_ratio`` (over the static load) and ``max_suspension_travel`` (m).

    Raises
    ------
    TypeError
        If ``result`` is not a :class:`SimulationResult`.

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
    """Compute the gain ``|W(j 2 pi f)|`` of an ISO 2631-1 weighting.

    Parameters
    ----------
    weighting : {"Wk", "Wd", "Wf"}
        The weighting.
    f : float or array_like
        The frequencies, Hz.

    Returns
    -------
    numpy.ndarray
        The gain at each frequency.

    Examples
    --------
    >>> round(float(weighting_gain("Wk", [5.0])[0]), 4)
    1.0388
    """
    return _core.weighting_gain(_instance("weighting", weighting, str, "a name"), _reals("f", f))


def weight(signal, fs: float, weighting: str = _core.DEFAULT_WEIGHTING) -> np.ndarray:
    """Apply an ISO 2631-1 weighting causally to a signal.

    Parameters
    ----------
    signal : array_like
        The samples, one-dimensional.
    fs : float
        The sample rate, Hz.
    weighting : {"Wk", "Wd", "Wf"}, optional
        The weighting (default: the core's, as :func:`comfort`'s).

    Returns
    -------
    numpy.ndarray
        The weighted signal, one value per sample.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 10.0, 1e-3)
    >>> w = weight(np.sin(2 * np.pi * 5.0 * t), 1000.0)
    >>> round(float(np.sqrt(2 * np.mean(w[5000:] ** 2))), 2)
    1.04
    """
    return _core.weight(_reals("signal", signal), _number("fs", fs), _instance("weighting", weighting, str, "a name"))


def iso8608_class_limits(road_class: str) -> tuple[float, float, float]:
    """Give the limits of ``Gd(n0)`` of an ISO 8608 class.

    Parameters
    ----------
    road_class : str
        The class, ``"A"`` to ``"H"``.

    Returns
    -------
    tuple of float
        ``(lower, mean, upper)`` of ``Gd(n0)``, m³.

    Raises
    ------
    ValueError
        For a class that is not ``"A"`` to ``"H"``.

    Examples
    --------
    >>> iso8608_class_limits("C")
    (0.000128, 0.000256, 0.000512)
    """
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
    """Compute the frequency response from the road of a linear model.

    Parameters
    ----------
    system : {"passive-linear", "passive", "active"}, optional
        ``"passive-linear"``, ``"passive"`` (its elements' tangent at equilibrium) or
        ``"active"`` (the skyhook on the linear parts of the spring and tire).
    f : array_like, optional
        The frequencies, Hz (default: the core's band, 200 frequencies from 0.1 to 50 Hz).
    bs, bu : float, optional
        Skyhook gains (N s/m) of the active system; default the paper's best.
    vehicle : Vehicle or HalfCar, optional
        Default Table 1. A :class:`HalfCar` gives the half car's response to the front road,
        the rear wheel meeting it a wheelbase over ``speed`` later; both axles take
        ``system``, ``bs`` and ``bu``.
    speed : float, optional
        The half car's speed, m/s.
    seat : float, optional
        The half car's seat, m ahead of the centre of mass (a quarter car refuses it).

    Returns
    -------
    dict
        ``f`` (Hz), the complex responses ``body_displacement``, ``body_acceleration``
        (1/s²), ``suspension_travel`` and ``tire_force`` (N/m) per unit road height, and
        ``modes``: ``[(natural frequency Hz, damping ratio)]``, lowest first (body bounce and
        wheel hop). A half car's holds ``bounce``, ``pitch`` (rad/m), ``seat_acceleration``
        (at the seat), and each axle's outputs after its name (``front_tire_force``,
        ``rear_suspension_travel``, ...).

    Raises
    ------
    ValueError
        For a system that is not linear, a ``seat`` without a half car, or other invalid
        input.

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
