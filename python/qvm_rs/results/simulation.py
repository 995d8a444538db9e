"""One simulation's result, scipy's ``solve_ivp`` style: numpy arrays per signal, the
states, the status and the solver's statistics."""

from __future__ import annotations

from typing import Any

import numpy as np

from .. import _core


def _derived_signal(name: str, doc: str) -> property:
    def get(self: SimulationResult) -> np.ndarray:
        return self._signals()[name]

    get.__doc__ = doc
    return property(get)


def _state_row(row: int, doc: str) -> property:
    def get(self: SimulationResult) -> np.ndarray:
        return self.y[row]

    get.__doc__ = doc
    return property(get)


def _field(name: str, doc: str) -> property:
    def get(self: SimulationResult) -> Any:
        return self._d[name]

    get.__doc__ = doc
    return property(get)


def _rebuild_simulation(d: dict[str, Any], signals: dict[str, Any]) -> SimulationResult:
    r = SimulationResult(d)
    r._cache.update(signals)
    return r


class SimulationResult:
    """One run: numpy arrays per signal, the states, the status and solver statistics.

    :func:`simulate` returns it. The signals are numpy arrays of shape ``(n,)``, and ``y`` is
    scipy-style, of shape ``(4, n)`` with rows ``[z_s, z_u, dz_s/dt, dz_u/dt]``; every field
    is also an item (``result["y"]``, as scipy's results allow).

    The solver hands over the output times ``t`` and the states ``y`` (the four state signals
    are views of its rows); every other signal, and ``actuator``, is derived from them by the
    model on first access, exactly as the solver's own samples (the CLI's columns). The result
    is read-only, arrays included, since the derived signals follow from the states.

    Attributes
    ----------
    t : numpy.ndarray
        Output times, s.
    y : numpy.ndarray
        States ``[z_s, z_u, dz_s/dt, dz_u/dt]``, shape ``(4, n)``.
    body_displacement : numpy.ndarray
        Body displacement ``z_s``, m.
    wheel_displacement : numpy.ndarray
        Wheel displacement ``z_u``, m.
    body_velocity : numpy.ndarray
        Body velocity, m/s.
    wheel_velocity : numpy.ndarray
        Wheel velocity, m/s.
    road : numpy.ndarray
        Road height ``z_r``, m.
    body_acceleration : numpy.ndarray
        Body acceleration, m/s^2.
    wheel_acceleration : numpy.ndarray
        Wheel acceleration, m/s^2.
    suspension_travel : numpy.ndarray
        ``z_s - z_u``, m.
    tire_deflection : numpy.ndarray
        ``z_u - z_r``, m.
    device_force : numpy.ndarray
        The force of the damper or actuator on the body (the wheel receives its opposite), N.
    device_on : numpy.ndarray
        1 (active, semi-active ON), 0 (passive, OFF) or the ON weight of the Filippov
        combination while the semi-active device slides.
    tire_force : numpy.ndarray
        Dynamic tire force ``F_t``, N.
    contact_force : numpy.ndarray
        Vertical contact force ``F_z = g (m_s + m_u) - tire_force``, N; negative values (the
        tire would pull) are reported in ``contact_loss``.
    actuator : dict
        Effort and energy of the device: ``peak_force``, ``rms_force``, ``energy`` (net work
        on the masses), ``mean_power``, ``dissipated`` and ``injected`` (trapezoidal rule over
        the samples).
    status : int
        0 on success, negative after a numerical failure.
    success : bool
        Whether the run reached ``t_end``.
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
    switches : int
        Semi-active mode changes.
    slides : int
        Semi-active sliding phases.
    sliding_time : float
        Time spent sliding, s.
    contact_loss : dict
        ``episodes``, ``total_time`` and ``first_time`` of ``F_z < 0``.
    airborne : dict
        ``episodes``, ``total_time``, ``longest`` and ``first_time`` of flights.
    stops : dict
        Each end stop's contacts (``bump``, ``rebound``): ``episodes``, ``total_time``,
        ``first_time``, and its deepest ``peak_penetration`` (m) over the samples with the
        ``peak_energy`` (J) it holds there, and the energy it ``dissipated`` (J).
    range_exit : str or None
        Where the tire first left the range its non-linear law holds on (None if it did
        not): a run past it is not physical.
    objective : float
        The objective of Eq. 24 over the time reached.
    system : str
        The system simulated.

    Examples
    --------
    >>> r = simulate("passive")
    >>> r.success, r.y.shape, r["y"] is r.y
    (True, (4, 4001), True)
    >>> round(float(r.contact_force.min()), 1)
    285.1
    """

    __slots__ = ("_cache", "_d")

    #: The scalar and dict fields, in ``repr`` order.
    _FIELDS = (
        "status",
        "success",
        "message",
        "t_final",
        "nfev",
        "naccept",
        "nreject",
        "switches",
        "slides",
        "sliding_time",
        "contact_loss",
        "airborne",
        "objective",
        "system",
    )

    def __init__(self, d: dict[str, Any]):
        object.__setattr__(self, "_d", d)
        object.__setattr__(self, "_cache", {})

    def __reduce__(self):
        """Pickling: the derived signals are computed now, so the core's mode record (which
        does not pickle) need not travel."""
        signals = dict(self._signals())
        d = {k: v for k, v in self._d.items() if k != "record"}
        return (_rebuild_simulation, (d, signals))

    def __getitem__(self, key: str) -> Any:
        """``result["y"]``, as scipy's results allow."""
        if not isinstance(key, str) or key.startswith("_") or not hasattr(type(self), key):
            raise KeyError(key)
        return getattr(self, key)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"SimulationResult is read-only (cannot set {name!r})")

    def __repr__(self) -> str:
        parts = ", ".join(f"{k}={self._d[k]!r}" for k in self._FIELDS)
        return f"SimulationResult(n={self.t.size}, {parts})"

    t = _field("t", "Output times, s.")
    y = _field("y", "States ``[z_s, z_u, dz_s/dt, dz_u/dt]``, shape ``(4, n)``.")
    status = _field("status", "0 on success, negative after a numerical failure.")
    success = _field("success", "Whether the run reached ``t_end``.")
    message = _field("message", "How the run ended.")
    t_final = _field("t_final", "The last time reached, s.")
    nfev = _field("nfev", "Right-hand-side evaluations.")
    naccept = _field("naccept", "Accepted steps.")
    nreject = _field("nreject", "Rejected steps.")
    switches = _field("switches", "Semi-active mode changes.")
    slides = _field("slides", "Semi-active sliding phases.")
    sliding_time = _field("sliding_time", "Time spent sliding, s.")
    contact_loss = _field("contact_loss", "``episodes``, ``total_time`` and ``first_time`` of ``F_z < 0``.")
    airborne = _field("airborne", "``episodes``, ``total_time``, ``longest`` and ``first_time`` of flights.")
    stops = _field("stops", "Each end stop's contacts (``bump``, ``rebound``): ``episodes``, ``total_time``, "
                   "``first_time``, and its deepest ``peak_penetration`` (m) over the samples with the "
                   "``peak_energy`` (J) it holds there, and the energy it ``dissipated`` (J).")
    range_exit = _field("range_exit", "Where the tire first left the range its non-linear law holds on (None if it "
                        "did not): a run past it is not physical.")
    objective = _field("objective", "The objective of Eq. 24 over the time reached.")
    system = _field("system", "The system simulated.")

    body_displacement = _state_row(0, "Body displacement ``z_s``, m.")
    wheel_displacement = _state_row(1, "Wheel displacement ``z_u``, m.")
    body_velocity = _state_row(2, "Body velocity, m/s.")
    wheel_velocity = _state_row(3, "Wheel velocity, m/s.")
    road = _derived_signal("road", "Road height ``z_r``, m.")
    body_acceleration = _derived_signal("body_acceleration", "Body acceleration, m/s^2.")
    wheel_acceleration = _derived_signal("wheel_acceleration", "Wheel acceleration, m/s^2.")
    suspension_travel = _derived_signal("suspension_travel", "``z_s - z_u``, m.")
    tire_deflection = _derived_signal("tire_deflection", "``z_u - z_r``, m.")
    device_force = _derived_signal("device_force", "Damper or actuator force on the body, N.")
    device_on = _derived_signal("device_on", "1 active/ON, 0 passive/OFF, the ON weight while sliding.")
    tire_force = _derived_signal("tire_force", "Dynamic tire force ``F_t``, N.")
    contact_force = _derived_signal("contact_force", "Vertical contact force ``F_z``, N.")

    @property
    def actuator(self) -> dict[str, float]:
        """Effort and energy of the device: ``peak_force``, ``rms_force``, ``energy`` (net work
        on the masses), ``mean_power``, ``dissipated`` and ``injected`` (trapezoidal rule over
        the samples)."""
        return self._signals()["actuator"]

    def _signals(self) -> dict[str, Any]:
        cache = self._cache
        if not cache:
            # (The core hands the derived arrays over read-only, as it does t and y.)
            cache.update(self._d["record"].derive(self.t, self.y))
        return cache

    @classmethod
    def _from_core(cls, d: dict[str, Any], system: str) -> SimulationResult:
        d["system"] = system
        return cls(d)

    def to_pandas(self):
        """Give the signals as a ``pandas.DataFrame`` with the CLI's column names and units.

        Requires pandas.

        Returns
        -------
        pandas.DataFrame
            One column per signal (``t_s``, ``body_acceleration_m_s2``, ...), one row per
            output time.
        """
        import pandas as pd

        return pd.DataFrame(
            {col: getattr(self, name) for name, col in zip(_core.SIGNALS, _core.COLUMNS)}
        )
