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
    """One run: numpy arrays per signal (shape ``(n,)``), a scipy-style ``y`` of shape
    ``(4, n)`` with rows ``[z_s, z_u, dz_s/dt, dz_u/dt]``, the status and solver statistics.

    The solver hands over the output times ``t`` and the states ``y`` (the four state signals
    are views of its rows); every other signal, and ``actuator``, is derived from them by the
    model on first access, exactly as the solver's own samples (the CLI's columns). The result
    is read-only, arrays included, since the derived signals follow from the states.

    ``device_force`` is the force of the damper or actuator on the body (the wheel receives its
    opposite); ``device_on`` is 1 (active, semi-active ON), 0 (passive, OFF) or the ON weight of
    the Filippov combination while the semi-active device slides. ``contact_force`` is
    ``g (m_s + m_u) - tire_force``; negative values (the tire would pull) are reported in
    ``contact_loss``.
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
        """The signals as a ``pandas.DataFrame`` with the CLI's column names and units
        (``t_s``, ``body_acceleration_m_s2``, ...).

        Requires pandas.
        """
        import pandas as pd

        return pd.DataFrame(
            {col: getattr(self, name) for name, col in zip(_core.SIGNALS, _core.COLUMNS)}
        )


@dataclass(frozen=True)
class OptimizeResult:
    """A Hooke-Jeeves search, scipy-style: ``x`` (bs, bu, or the law's parameters), ``fun``,
    ``nit``, ``nfev``, ``success``, ``message``, plus ``start``, ``stop_reason`` and ``history``
    (an array of shape ``(nit + 1, len(x) + 1)`` with rows ``[*x, f]`` of the base points)."""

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
    """The clairvoyant semi-active optimum: per node ``t``, ``road``, the state
    ``suspension_travel``, ``body_velocity``, ``tire_deflection``, ``wheel_velocity``, the
    damper ``force`` and ``body_acceleration``; per interval the held ``damping`` ``c(t)``
    (N s/m) in ``[c_min, c_max]``; ``f`` (the best damping found on the linear plant with the
    road known, under the same limits as the active optimum), the ``travel_limit`` (m, None for
    none), the largest relative ``violation`` of the limits at the nodes, every start
    (``starts``: ``label``, ``f_start``, ``violation_start``, ``f``, ``violation``) and the one
    the optimum came from (``best_start``), the library's laws that gave no start and why
    (``skipped_starts``), ``c(t)`` replayed through the adaptive solver
    (``linear_replay``, ``nonlinear_replay``), and ``halved_f``, the optimum re-solved at
    ``dt / 2``."""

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
        limit = "none" if self.travel_limit is None else f"{self.travel_limit:.4g} m"
        return (f"SemiActiveOptimumResult(f={self.f:.6g}, c in [{self.c_min:.5g}, {self.c_max:.5g}] N s/m, "
                f"intervals={self.damping.size}, travel_limit={limit}, best_start={self.best_start!r}, "
                f"linear_replay_f={self.linear_replay['f']:.6g}, halved_f={self.halved_f})")

    def __getitem__(self, key: str) -> Any:
        return getattr(self, key)

    def to_pandas(self):
        """One row per node, with the CLI's column names (the last node holds the last ``c``)."""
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
    """The clairvoyant optimum: per node ``t``, ``road``, the state ``suspension_travel``,
    ``body_velocity``, ``tire_deflection``, ``wheel_velocity``, and per interval the held
    ``force``; ``f_star`` (the paper's objective, which no causal law beats on the linear
    plant), the ``travel_limit`` it respected (m, None for none), and the forces replayed
    open-loop on the linear plant and on the non-linear one (``linear_replay``,
    ``nonlinear_replay``: ``f``, ``success``, ``peak_travel``, ``min_contact_force``)."""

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
        limit = "none" if self.travel_limit is None else f"{self.travel_limit:.4g} m"
        return (f"ClairvoyantResult(f_star={self.f_star:.6g}, intervals={self.force.size}, travel_limit={limit}, "
                f"linear_replay_f={self.linear_replay['f']:.6g}, nonlinear_replay_f={self.nonlinear_replay['f']:.6g})")

    def __getitem__(self, key: str) -> Any:
        return getattr(self, key)

    def to_pandas(self):
        """One row per node, with the CLI's column names (the last node holds the last force)."""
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
    """A sweep's table: one array per parameter (``params[name]``) and per metric
    (``metrics[name]``, NaN where the point failed), and ``status`` per point (``"success"`` or
    why the run failed), in the order of the points."""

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
        """One row per point: the parameters, the metrics and the status (the CLI's columns)."""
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
        limit = "none" if self.travel_limit is None else f"{self.travel_limit:.4g} m"
        return (f"ModelOptimumResult(f_star={self.f_star:.6g}, intervals={self.t.size - 1}, travel_limit={limit}, "
                f"replay_f={self.replay_f:.6g})")

    def __getstate__(self) -> dict[str, Any]:
        return self._d

    def __setstate__(self, d: dict[str, Any]) -> None:
        self._d = d


class ModelRunResult:
    """One run of any model through the door (:func:`qvm_rs.simulate_model`): its rows under
    the CLI's column names (``r["front_left_tire_force_N"]``, ``r.values``, ``r.to_pandas()``),
    what it reports per labelled line (``r.report["seat"]["a_v_m_s2"]``) and whether it
    succeeded (``r.success``, ``r.message``)."""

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
