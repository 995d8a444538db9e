"""Roads by the kind the core registers them under: ``road("ramp", ramp_height=0.02)``, and
the list of kinds with their parameters (``roads()``). The classes ``Sine``, ``DoubleBump``,
``Iso8608Road`` and the others are the same roads with their own signatures."""

from __future__ import annotations

from typing import Any

from . import _core
from ._core import Road
from ._inputs import _instance, _number, _reals


def roads() -> list[dict[str, Any]]:
    """List the road kinds the core registers, with their parameters.

    Returns
    -------
    list of dict
        One dict per kind: ``name``, ``summary``, ``by_distance`` (a wheel behind meets it
        where it is, rather than a delay later) and ``parameters`` (``name``, ``unit``,
        ``summary``, ``default``, and ``span``: the ``(low, high)`` a study or a slider covers
        by default, not a limit).

    Examples
    --------
    >>> [k["name"] for k in roads()]
    ['double-bump', 'sine', 'flat', 'iso8608', 'measured', 'ramp']
    """
    return _core.roads()


def road(kind: str, profile: Any = None, **params: float) -> Road:
    """Build the road of a registered kind from its parameters by keyword.

    Parameters
    ----------
    kind : str
        The kind's name, as :func:`roads` lists them (``"ramp"``, ``"sine"``, ...).
    profile : (distance, height) or callable, optional
        A measured road's profile: ``(distance, height)`` in metres, interpolated by a natural
        cubic spline at native speed, or ``f``, a callable of the distance (m) giving the
        height (m), called by the solver at every evaluation (a Python call each, far slower;
        ``f(0)`` before the start). An exception in ``f`` during a run is reported by
        Python's hook for unraisable exceptions and fails the run. A callable road does not
        pickle, and has no ``speed_end``.
    **params : float
        The kind's parameters by name (:func:`roads`); the others at their defaults.

    Returns
    -------
    Road
        The road.

    Raises
    ------
    TypeError
        For a ``kind`` that is not a name, a parameter that is not a number, or a ``profile``
        that is neither two sequences nor a callable.
    ValueError
        For an unknown kind or parameter, a value out of range, or a ``profile`` given to a
        kind other than the measured road.

    Examples
    --------
    >>> r = road("ramp", ramp_height=0.02, ramp_start=1.0)
    >>> r
    road('ramp', ramp_height=0.02, ramp_start=1.0, ramp_duration=0.25)
    >>> float(r.height([0.5, 1.125, 3.0])[1])
    0.01
    """
    _instance("kind", kind, str, "a road kind's name, such as 'sine'")
    values = [(name, _number(name, v)) for name, v in params.items()]
    data = None
    if callable(profile):
        return _core.road(kind, values, function=profile)
    if profile is not None:
        if not (isinstance(profile, (tuple, list)) and len(profile) == 2):
            raise TypeError("profile must be (distance, height), two sequences of metres, or a callable of distance")
        data = (_reals("profile distance", profile[0]), _reals("profile height", profile[1]))
    return _core.road(kind, values, data)
