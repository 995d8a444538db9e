"""The results of qvm_rs: a simulation (scipy's ``solve_ivp`` style) and an optimisation
(scipy's ``OptimizeResult`` style)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import _core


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



def _travel_text(limit: Any) -> str:
    """An optimum's travel limit in a repr: ``none``, one limit, or each side's
    (``(compression, extension)``, a side None where it is free)."""
    if limit is None:
        return "none"
    if isinstance(limit, tuple):
        sides = zip(("compression", "extension"), limit)
        return ", ".join(f"{side} {'free' if v is None else f'{v:.4g} m'}" for side, v in sides)
    return f"{limit:.4g} m"


@dataclass(frozen=True)
class OptimizeResult:
    """A Hooke-Jeeves search, scipy-style (:func:`optimize` returns it).

    Every field is also an item (``result["x"]``, as scipy's results allow).

    Attributes
    ----------
    x : numpy.ndarray
        The best point found: bs, bu, or the law's parameters.
    fun : float
        Its objective.
    nit : int
        Iterations (base moves plus step shrinks).
    nfev : int
        Objective evaluations.
    success : bool
        Whether the search converged (a cap did not stop it).
    message : str
        Why it stopped, in a sentence.
    stop_reason : str
        Why it stopped: ``"f_tol"``, ``"step_tol"``, ``"max_iterations"`` or
        ``"max_evaluations"``.
    history : numpy.ndarray
        An array of shape ``(nit + 1, len(x) + 1)`` with rows ``[*x, f]`` of the base points.
    start : tuple of float
        The start of the search.
    non_finite_evaluations : int
        Evaluations that returned a non-finite value.
    names : tuple of str
        The parameters' names, in the order of ``x`` (a half car's ``front_bs``, ...,
        ``rear_bu``).
    status : int
        scipy's convention: 0 when the search converged, 1 when a cap stopped it.

    Examples
    --------
    >>> r = optimize("active", max_iterations=3)
    >>> r.success, r.stop_reason, r.names, r["nit"]
    (False, 'max_iterations', ('bs', 'bu'), 3)
    """

    x: np.ndarray
    fun: float
    nit: int
    nfev: int
    success: bool
    message: str
    stop_reason: str
    history: np.ndarray = field(repr=False)
    start: tuple[float, ...]
    non_finite_evaluations: int = 0
    #: The parameters' names, in the order of ``x`` (a half car's ``front_bs``, ..., ``rear_bu``).
    names: tuple[str, ...] = ()

    @property
    def status(self) -> int:
        """scipy's convention: 0 when the search converged, 1 when a cap stopped it."""
        return 0 if self.success else 1

    def __getitem__(self, key: str) -> Any:
        """``result["x"]``, as scipy's results allow."""
        return getattr(self, key)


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
        Per interval the held damping ``c(t)`` (N s/m) in ``[c_min, c_max]``.
    force : numpy.ndarray
        The damper force at each node, N.
    f : float
        The objective of the best damping found on the linear plant with the road known,
        under the same limits as the active optimum.
    c_min : float
        The damper's lower end, N s/m.
    c_max : float
        The damper's upper end, N s/m.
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
    c_min: float
    c_max: float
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
        return (f"SemiActiveOptimumResult(f={self.f:.6g}, c in [{self.c_min:.5g}, {self.c_max:.5g}] N s/m, "
                f"intervals={self.damping.size}, travel_limit={limit}, best_start={self.best_start!r}, "
                f"linear_replay_f={self.linear_replay['f']:.6g}, halved_f={self.halved_f})")

    def __getitem__(self, key: str) -> Any:
        return getattr(self, key)

    def to_pandas(self):
        """Give one row per node, with the CLI's column names (the last node holds the last ``c``).

        Returns
        -------
        pandas.DataFrame
            The nodes' times, road, states, damping, force and body acceleration.
        """
        import pandas as pd

        damping = np.append(self.damping, self.damping[-1]) if self.damping.size else self.damping
        return pd.DataFrame({
            "t_s": self.t, "road_m": self.road, "suspension_travel_m": self.suspension_travel,
            "body_velocity_m_s": self.body_velocity, "tire_deflection_m": self.tire_deflection,
            "wheel_velocity_m_s": self.wheel_velocity, "damping_N_s_m": damping, "force_N": self.force,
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


@dataclass(frozen=True, repr=False)
class SweepResult:
    """A sweep's table: one array per parameter and per metric, in the order of the points.

    :func:`sweep` returns it; ``result[name]`` is a parameter's or a metric's column, and
    ``len(result)`` the number of points.

    Attributes
    ----------
    params : dict of numpy.ndarray
        One array per parameter (``params[name]``).
    metrics : dict of numpy.ndarray
        One array per metric (``metrics[name]``), NaN where the point failed.
    status : numpy.ndarray
        Per point ``"success"`` or why the run failed.
    index : optional
        The index of a DataFrame of points, which :meth:`to_pandas` keeps (None: 0, 1, ...).
    success : numpy.ndarray
        Whether each point's run succeeded.

    Examples
    --------
    >>> r = sweep({"bs": [500.0, 1000.0]}, ["f"])
    >>> len(r), [round(float(v), 4) for v in r["f"]], bool(r.success.all())
    (2, [0.4644, 0.4219], True)
    """

    params: dict[str, np.ndarray]
    metrics: dict[str, np.ndarray]
    status: np.ndarray
    #: The index of a DataFrame of points, which :meth:`to_pandas` keeps (None: 0, 1, ...).
    index: Any = None

    def __len__(self) -> int:
        return int(self.status.size)

    def __getitem__(self, key: str) -> np.ndarray:
        """A parameter's or a metric's column by name."""
        if key in self.params:
            return self.params[key]
        if key in self.metrics:
            return self.metrics[key]
        raise KeyError(f"{key!r}: the columns are {', '.join([*self.params, *self.metrics])}")

    @property
    def success(self) -> np.ndarray:
        """Whether each point's run succeeded."""
        return self.status == "success"

    def __repr__(self) -> str:
        failed = int((~self.success).sum())
        return (f"SweepResult(points={len(self)}, params={list(self.params)}, metrics={list(self.metrics)}, "
                f"failed={failed})")

    def to_pandas(self):
        """Give one row per point: the parameters, the metrics and the status (the CLI's columns).

        Returns
        -------
        pandas.DataFrame
            The table, with the index of the points' DataFrame where they came from one.
        """
        import pandas as pd

        return pd.DataFrame({**self.params, **self.metrics, "status": self.status}, index=self.index)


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


class ModelRunResult:
    """One run of any model through the door (:func:`qvm_rs.simulate_model` returns it).

    Its rows are under the CLI's column names (``r["front_left_tire_force_N"]``,
    ``r.values``, ``r.to_pandas()``).

    Attributes
    ----------
    columns : tuple of str
        The column names with units, as the CLI prints them.
    values : numpy.ndarray
        The rows, shape (n, columns), read-only.
    t : numpy.ndarray
        The output times, s.
    report : dict of dict
        What the run reports: a dict per labelled line (``"run"``, a corner, ``"seat"``),
        such as ``r.report["seat"]["a_v_m_s2"]``.
    success : bool
        Whether the run reached its end.
    message : str
        Why the run failed, or ``"ok"``.

    Examples
    --------
    >>> r = simulate_model("full-car", "passive", t_end=1.0)
    >>> r.success, r.message, r.values.shape[1] == len(r.columns)
    (True, 'ok', True)
    """

    __slots__ = ("_d", "_index")

    def __init__(self, d: dict[str, Any]):
        d["values"].setflags(write=False)
        self._d = d
        self._index = {c: i for i, c in enumerate(d["columns"])}

    @property
    def columns(self) -> tuple[str, ...]:
        """The column names with units, as the CLI prints them."""
        return tuple(self._d["columns"])

    @property
    def values(self) -> np.ndarray:
        """The rows, shape (n, columns), read-only."""
        return self._d["values"]

    @property
    def t(self) -> np.ndarray:
        """The output times, s."""
        return self._d["values"][:, 0]

    @property
    def report(self) -> dict[str, dict[str, Any]]:
        """What the run reports: a dict per labelled line (``"run"``, a corner, ``"seat"``)."""
        return self._d["report"]

    @property
    def success(self) -> bool:
        """Whether the run reached its end."""
        return self._d["failure"] is None

    @property
    def message(self) -> str:
        """Why the run failed, or ``"ok"``."""
        return self._d["failure"] or "ok"

    def __getitem__(self, column: str) -> np.ndarray:
        if column not in self._index:
            raise KeyError(f"{column!r}: the columns are {list(self._d['columns'])}")
        return self._d["values"][:, self._index[column]]

    def __len__(self) -> int:
        return self._d["values"].shape[0]

    def __repr__(self) -> str:
        run = self._d["report"].get("run", {})
        return (f"ModelRunResult(n={len(self)}, columns={len(self._index)}, success={self.success}, "
                f"objective={run.get('objective', float('nan')):.6g})")

    def to_pandas(self):
        """The rows as a ``pandas.DataFrame`` with the CLI's column names.

        Requires pandas.
        """
        import pandas as pd

        return pd.DataFrame(self._d["values"], columns=list(self.columns))
