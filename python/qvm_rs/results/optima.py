"""The clairvoyant optima's results: the ideal actuator's, the semi-active damper's and a
vehicle model's of several corners."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np


def _travel_text(limit: Any) -> str:
    """An optimum's travel limit in a repr: ``none``, one limit, or each side's
    (``(compression, extension)``, a side None where it is free)."""
    if limit is None:
        return "none"
    if isinstance(limit, tuple):
        sides = zip(("compression", "extension"), limit)
        return ", ".join(f"{side} {'free' if v is None else f'{v:.4g} m'}" for side, v in sides)
    return f"{limit:.4g} m"


@dataclass(frozen=True, repr=False)
class SemiActiveOptimumResult:
    """The clairvoyant semi-active optimum (``clairvoyant(device="semi-active")`` returns it).

    Every field is also an item (``result["f"]``).

    Attributes
    ----------
    t : numpy.ndarray
        The nodes' times, s.
    road : numpy.ndarray
        The road at each node, m.
    suspension_travel : numpy.ndarray
        The state's suspension travel at each node, m.
    body_velocity : numpy.ndarray
        The state's body velocity at each node, m/s.
    tire_deflection : numpy.ndarray
        The state's tire deflection at each node, m.
    wheel_velocity : numpy.ndarray
        The state's wheel velocity at each node, m/s.
    damping : numpy.ndarray
        Per interval the held damping ``c(t)`` (N s/m) in ``[c_min, c_max]``; on a measured
        band, the share of the band (0 its softest curve, 1 its hardest).
    force : numpy.ndarray
        The damper force at each node, N.
    f : float
        The objective of the best damping found on the linear plant with the road known,
        under the same limits as the active optimum.
    c_min : float or None
        The damper's lower end, N s/m (None on a band, whose ends are its curves).
    c_max : float or None
        The damper's upper end, N s/m (None on a band).
    travel_limit : float, tuple or None
        The travel limit, m (None for none; ``(compression, extension)`` where the two sides
        differ, each None where that side is free).
    violation : float
        The largest relative violation of the limits at the nodes.
    best_start : str
        The start the optimum came from.
    starts : list of dict
        Every start: ``label``, ``f_start``, ``violation_start``, ``f``, ``violation``.
    skipped_starts : list of str
        The library's laws that gave no start, and why.
    iterations : int
        The iterations over all starts.
    linear_replay : dict
        ``c(t)`` replayed through the adaptive solver on the linear plant.
    nonlinear_replay : dict
        ``c(t)`` replayed through the adaptive solver on the non-linear plant.
    halved_f : float or None
        The optimum re-solved at ``dt / 2``.
    body_acceleration : numpy.ndarray
        The body acceleration at each node, m/s^2.

    Examples
    --------
    >>> r = clairvoyant(device="semi-active", dt=0.01, t_end=1.0, travel_limit=None, contact=False)
    >>> r.damping.size, r.t.size, bool(((r.damping >= r.c_min) & (r.damping <= r.c_max)).all())
    (100, 101, True)
    """

    t: np.ndarray
    road: np.ndarray
    suspension_travel: np.ndarray
    body_velocity: np.ndarray
    tire_deflection: np.ndarray
    wheel_velocity: np.ndarray
    damping: np.ndarray
    force: np.ndarray
    f: float
    c_min: float | None
    c_max: float | None
    travel_limit: float | None
    violation: float
    best_start: str
    starts: list[dict[str, Any]]
    skipped_starts: list[str]
    iterations: int
    linear_replay: dict[str, Any]
    nonlinear_replay: dict[str, Any]
    halved_f: float | None
    body_acceleration: np.ndarray = field(default=None)

    def __repr__(self) -> str:
        limit = _travel_text(self.travel_limit)
        damper = ("the band's share in [0, 1]" if self.c_min is None
                  else f"c in [{self.c_min:.5g}, {self.c_max:.5g}] N s/m")
        return (f"SemiActiveOptimumResult(f={self.f:.6g}, {damper}, "
                f"intervals={self.damping.size}, travel_limit={limit}, best_start={self.best_start!r}, "
                f"linear_replay_f={self.linear_replay['f']:.6g}, halved_f={self.halved_f})")

    def __getitem__(self, key: str) -> Any:
        return getattr(self, key)

    def to_pandas(self):
        """Give one row per node, with the CLI's column names (the last node holds the last command).

        Returns
        -------
        pandas.DataFrame
            The nodes' times, road, states, damping, force and body acceleration.
        """
        import pandas as pd

        damping = np.append(self.damping, self.damping[-1]) if self.damping.size else self.damping
        command = "damping_N_s_m" if self.c_min is not None else "band_share"
        return pd.DataFrame({
            "t_s": self.t, "road_m": self.road, "suspension_travel_m": self.suspension_travel,
            "body_velocity_m_s": self.body_velocity, "tire_deflection_m": self.tire_deflection,
            "wheel_velocity_m_s": self.wheel_velocity, command: damping, "force_N": self.force,
            "body_acceleration_m_s2": self.body_acceleration,
        })


@dataclass(frozen=True, repr=False)
class ClairvoyantResult:
    """The clairvoyant optimum of an ideal actuator (:func:`clairvoyant` returns it).

    Every field is also an item (``result["f_star"]``).

    Attributes
    ----------
    t : numpy.ndarray
        The nodes' times, s.
    road : numpy.ndarray
        The road at each node, m.
    suspension_travel : numpy.ndarray
        The state's suspension travel at each node, m.
    body_velocity : numpy.ndarray
        The state's body velocity at each node, m/s.
    tire_deflection : numpy.ndarray
        The state's tire deflection at each node, m.
    wheel_velocity : numpy.ndarray
        The state's wheel velocity at each node, m/s.
    force : numpy.ndarray
        Per interval the held force, N.
    f_star : float
        The paper's objective, which no causal law beats on the linear plant.
    travel_limit : float, tuple or None
        The travel limit it respected, m (None for none; ``(compression, extension)`` where
        the two sides differ, each None where that side is free).
    iterations : int
        The QP solver's (Clarabel's) iterations.
    linear_replay : dict
        The forces replayed open-loop on the linear plant: ``f``, ``success``,
        ``peak_travel``, ``min_contact_force``.
    nonlinear_replay : dict
        The forces replayed open-loop on the non-linear plant, likewise.
    body_acceleration : numpy.ndarray
        The body acceleration at each node, m/s^2.

    Examples
    --------
    >>> r = clairvoyant(dt=0.01)
    >>> r.force.size == r.t.size - 1, r.f_star < r.nonlinear_replay["f"]
    (True, True)
    """

    t: np.ndarray
    road: np.ndarray
    suspension_travel: np.ndarray
    body_velocity: np.ndarray
    tire_deflection: np.ndarray
    wheel_velocity: np.ndarray
    force: np.ndarray
    f_star: float
    travel_limit: float | None
    iterations: int
    linear_replay: dict[str, Any]
    nonlinear_replay: dict[str, Any]
    body_acceleration: np.ndarray = field(default=None)

    def __repr__(self) -> str:
        limit = _travel_text(self.travel_limit)
        return (f"ClairvoyantResult(f_star={self.f_star:.6g}, intervals={self.force.size}, travel_limit={limit}, "
                f"linear_replay_f={self.linear_replay['f']:.6g}, nonlinear_replay_f={self.nonlinear_replay['f']:.6g})")

    def __getitem__(self, key: str) -> Any:
        return getattr(self, key)

    def to_pandas(self):
        """Give one row per node, with the CLI's column names (the last node holds the last force).

        Returns
        -------
        pandas.DataFrame
            The nodes' times, road, states, force and body acceleration.
        """
        import pandas as pd

        force = np.append(self.force, self.force[-1]) if self.force.size else self.force
        return pd.DataFrame({
            "t_s": self.t, "road_m": self.road, "suspension_travel_m": self.suspension_travel,
            "body_velocity_m_s": self.body_velocity, "tire_deflection_m": self.tire_deflection,
            "wheel_velocity_m_s": self.wheel_velocity, "force_N": force,
            "body_acceleration_m_s2": self.body_acceleration,
        })


class ModelOptimumResult:
    """The clairvoyant optimum of a vehicle model of several corners: per node ``t``, each
    corner's ``front_road``, ``front_suspension_travel``, ..., per interval its held
    ``front_force``, ...; ``f_star`` (the model's objective, the mean of its corners'), the
    ``travel_limit`` it respected (m, None for none), ``iterations``, and the forces replayed on
    the linear plant with the roads eight times finer (``replay_f``, ``replay_peak_travel``)."""

    def __init__(self, d: dict[str, Any]) -> None:
        self._d = d

    def __getattr__(self, name: str) -> Any:
        d = self.__dict__.get("_d", {})
        if name in d:
            return d[name]
        raise AttributeError(f"ModelOptimumResult has no attribute {name!r}; it has {', '.join(d)}")

    def __getitem__(self, key: str) -> Any:
        return self._d[key]

    def keys(self) -> list[str]:
        """The names of the arrays and values."""
        return list(self._d)

    def __repr__(self) -> str:
        limit = _travel_text(self.travel_limit)
        return (f"ModelOptimumResult(f_star={self.f_star:.6g}, intervals={self.t.size - 1}, travel_limit={limit}, "
                f"replay_f={self.replay_f:.6g})")

    def __getstate__(self) -> dict[str, Any]:
        return self._d

    def __setstate__(self, d: dict[str, Any]) -> None:
        self._d = d
