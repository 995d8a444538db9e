"""The functions of qvm_rs: simulation, the objective and its optimisation, the paper's
comparison and verification, comfort and the frequency response. Every default is the core's."""

from __future__ import annotations

import inspect
import numbers
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple

import numpy as np

from . import _core
from ._core import Road, Vehicle
from .results import ClairvoyantResult, OptimizeResult, SimulationResult, SweepResult

#: The per-sample signals of a simulation, in CSV column order.
SIGNALS: Tuple[str, ...] = tuple(_core.SIGNALS)

#: System names accepted by ``simulate`` (``active-printed-sign`` is the paper's unstable sign).
SYSTEMS: Tuple[str, ...] = tuple(_core.SYSTEMS)

#: The three starts of the paper's Table 2.
TABLE2_STARTS: Tuple[Tuple[float, float], ...] = tuple(tuple(s) for s in _core.TABLE2_STARTS)

#: The paper's Table 2: start, optimum (bs, bu), f and iterations.
PAPER_TABLE2: Tuple[Dict[str, Any], ...] = (
    {"start": (0.0, 0.0), "x": (1895.0, 2181.0), "fun": 0.516, "nit": 232},
    {"start": (2500.0, 1400.0), "x": (841.0, 2512.0), "fun": 0.457, "nit": 221},
    {"start": (5000.0, 2800.0), "x": (1198.0, 2607.0), "fun": 0.505, "nit": 201},
)

# The core's defaults, read once: the box of Eq. 25, the paper's gains, alpha, Hooke-Jeeves.
_GAIN_BOX = tuple(tuple(b) for b in _core.GAIN_BOX)
_BS, _BU = _core.DEFAULT_GAINS
_ALPHA = _core.DEFAULT_ALPHA
_HJ = dict(_core.HOOKE_JEEVES_DEFAULTS)

#: The paper's best gains ``(b_s, b_u)`` (Table 2), the default of every function.
DEFAULT_GAINS: Tuple[float, float] = (_BS, _BU)
#: The output interval of the section 6 comparison, s.
COMPARISON_DT_OUT: float = _core.COMPARISON_DT_OUT


#: The simulation options :func:`simulate` takes besides ``system``: the core's own keywords.
#: The law parameters taken as keywords (``blend=0.5``), each passed to the core by name.
LAW_PARAMETERS: Tuple[str, ...] = tuple(n for n in _core.LAW_PARAMETERS if n not in ("bs", "bu"))
_OPTIONS = frozenset(p for p in inspect.signature(_core.config).parameters
                     if p not in ("system", "params")) | frozenset(LAW_PARAMETERS)
_FLOATS = frozenset(("dt_out", "rtol", "atol", "alpha", "lag"))
_OPTIONAL_FLOATS = frozenset(("bs", "bu", "t_end", "max_step", "first_step", "force_limit", "sample_rate",
                              "c_min", "c_max"))


def _number(name: str, value: Any) -> float:
    """``value`` as a float; a value that is not a real number is a ``TypeError`` naming it."""
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__} {value!r}")
    return float(value)


def _instance(name: str, value: Any, kind: type, what: str) -> Any:
    if not isinstance(value, kind) or (kind is not bool and isinstance(value, bool)):
        raise TypeError(f"{name} must be {what}, got {type(value).__name__} {value!r}")
    return value


def _integer(name: str, value: Any, lowest: int) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer, got {type(value).__name__} {value!r}")
    if not lowest <= value < 2**63:
        raise ValueError(f"invalid {name} = {value}: must be an integer from {lowest} to 2**63 - 1")
    return int(value)


def _numbers(name: str, value: Any, length: int, what: str) -> List[float]:
    if isinstance(value, (str, bytes)) or not isinstance(value, (Sequence, np.ndarray)):
        raise TypeError(f"{name} must be a sequence of {length} numbers {what}, got {type(value).__name__}")
    values = [_number(f"{name}[{i}]", v) for i, v in enumerate(np.asarray(value, dtype=object).ravel())]
    if len(values) != length or np.ndim(value) != 1:
        raise ValueError(f"{name} must have shape ({length},) {what}, got shape {np.shape(value)}")
    return values


def _reals(name: str, value: Any) -> List[float]:
    """A number or a one-dimensional array of real numbers as a list (``TypeError`` naming
    ``name`` for anything else)."""
    arr = np.asarray(value)
    if arr.dtype.kind not in "biuf" or arr.dtype.kind == "b" or arr.ndim > 1:
        raise TypeError(f"{name} must be a number or a 1-D array of numbers, got {type(value).__name__}")
    return np.atleast_1d(arr).astype(float).tolist()


def _config(system: str = "passive", **kwargs: Any) -> "_core.Config":
    """The core configuration: only the options given are passed on (the core holds the
    defaults), each checked for its type here (``TypeError`` naming it) and for its value in the
    core (``ValueError`` naming it)."""
    _instance("system", system, str, "a name such as 'passive'")
    if not kwargs:
        return _core.config(system)
    unknown = kwargs.keys() - _OPTIONS
    if unknown:
        raise ValueError(f"unknown option(s) {sorted(unknown)}; the options are {sorted(_OPTIONS)}")
    kw: Dict[str, Any] = {}
    params: List[Tuple[str, float]] = []
    for name, value in kwargs.items():
        if name in LAW_PARAMETERS:
            if value is not None:
                params.append((name, _number(name, value)))
        elif name in _FLOATS:
            kw[name] = _number(name, value)
        elif value is None:
            continue
        elif name in _OPTIONAL_FLOATS:
            kw[name] = _number(name, value)
        elif name == "road":
            kw[name] = _instance(name, value, Road, "a qvm_rs road (DoubleBump, Sine, ...)")
        elif name == "vehicle":
            kw[name] = _instance(name, value, Vehicle, "a qvm_rs.Vehicle")
        elif name in ("tire_contact", "controller", "law"):
            kw[name] = _instance(name, value, str, "a name")
        elif name == "breakpoints":
            kw[name] = _instance(name, value, bool, "True or False")
        elif name == "max_steps":
            kw[name] = _integer(name, value, 1)
        elif name == "y0":
            kw[name] = _numbers(name, value, 4, "[z_s, z_u, dz_s/dt, dz_u/dt]")
        elif name == "low_damping":
            kw[name] = tuple(_numbers(name, value, 2, "(c1, c2)"))
        else:
            kw[name] = value
    if params:
        kw["params"] = params
    return _core.config(system, **kw)


def simulate(system: str = "passive", **kwargs: Any) -> SimulationResult:
    """Simulate one system.

    Parameters
    ----------
    system : str
        ``"passive-linear"``, ``"passive"`` (non-linear), ``"active"`` or ``"semi-active"``.
    bs, bu : float
        Skyhook gains (N s/m) of Eq. 16; default the paper's best 841, 2512.
    law : str, optional
        The control law of an active or semi-active system (:func:`laws` lists them); default
        the paper's skyhook. Its parameters are keywords named after them (``blend=0.5``).
    c_min, c_max : float, optional
        The variable damper's range (N s/m) for the semi-active laws but the paper's.
    road : Road, optional
        Default :class:`DoubleBump` (the paper's road).
    vehicle : Vehicle, optional
        Default Table 1.
    t_end, dt_out : float
        Horizon and output interval, s (default: 4 s, or the time to drive a profile road such
        as :class:`Iso8608Road`; 1 ms output).
    rtol, atol, max_step, first_step, max_steps
        Solver settings (scipy's meaning).
    breakpoints : bool
        Land steps on the road's breakpoints (default). ``False`` only reproduces solvers that
        ignore them; such a run can step over a bump.
    y0 : array_like, shape (4,), optional
        Initial ``[z_s, z_u, dz_s/dt, dz_u/dt]`` relative to static equilibrium on the road at
        ``t = 0`` (for a road that starts at height ``h0`` both displacements start at ``h0``);
        default rest.
    alpha : float
        Weight of the wheel acceleration in ``objective``.
    controller : {"integral", "pi"}
        scipy's step-size controller (default) or the Lund-stabilised PI controller.
    tire_contact : {"bilateral", "unilateral"}
        The paper's tire, which can pull (``F_z < 0`` is reported in ``contact_loss``), or a
        tire that cannot: the wheel leaves the road and flies until it touches down
        (reported in ``airborne``).
    force_limit : float, optional
        Saturation of the actuator (active) or ON-state (semi-active) force, N.
    sample_rate : float, optional
        The controller samples at this rate (Hz) and holds its command (zero-order hold).
    low_damping : (c1, c2), optional
        Semi-active low (OFF) state ``c1 v + c2 v|v|`` instead of the passive damper.
    lag : float
        Time constant (s) of a first-order lag between the command and the device force; 0
        for none.

    The result's ``actuator`` dict reports ``peak_force``, ``rms_force``, ``energy`` (net work
    on the masses), ``mean_power``, ``dissipated`` and ``injected`` (from the samples, by the
    trapezoidal rule).

    Returns
    -------
    SimulationResult
        ``success`` is False after a numerical failure; the arrays then hold the trajectory up
        to ``t_final`` and ``message`` says why.

    Raises
    ------
    ValueError
        For invalid input; the message names the argument.

    Examples
    --------
    >>> r = simulate("passive-linear")
    >>> round(float(r.body_displacement.max()), 4)
    0.1306
    """
    cfg = _config(system, **kwargs)
    return SimulationResult._from_core(_core.run(cfg), system)


def laws() -> List[Dict[str, Any]]:
    """The control laws: ``name``, ``summary`` (with its source), ``systems``,
    ``semi_active_device`` and ``parameters`` (``name``, ``unit``, ``lower``, ``upper``,
    ``default``).

    Examples
    --------
    >>> [l["name"] for l in laws()][:4]
    ['skyhook', 'groundhook', 'hybrid', 'lqr']
    """
    return _core.laws()


def clairvoyant(*, vehicle: Optional[Vehicle] = None, alpha: float = _ALPHA, road: Optional[Road] = None,
                t_end: Optional[float] = None, dt: float = _core.CLAIRVOYANT_DT, travel_limit: Any = "passive",
                contact: bool = True, force_limit: Optional[float] = None) -> ClairvoyantResult:
    """The clairvoyant optimum: the force trajectory ``F(t)``, held over intervals of ``dt``,
    that minimises the paper's objective on the linear active plant (``k_s1``, ``k_t1``, no
    damper) with the road known in advance. No causal law does better on that plant.

    ``travel_limit`` is ``"passive"`` (the passive non-linear system's peak travel on the same
    road, the default), a limit in metres, or None; ``contact`` keeps ``F_z >= 0`` at every
    node; ``force_limit`` bounds ``|F|`` (N). A set of limits that no force meets is a
    ``ValueError`` naming them.

    Examples
    --------
    >>> r = clairvoyant()
    >>> round(r.f_star, 4), abs(r.linear_replay["f"] / r.f_star - 1) < 1e-3
    (0.0611, True)
    """
    kw: Dict[str, Any] = {"alpha": _number("alpha", alpha), "dt": _number("dt", dt),
                          "contact": _instance("contact", contact, bool, "True or False")}
    if vehicle is not None:
        kw["vehicle"] = _instance("vehicle", vehicle, Vehicle, "a qvm_rs.Vehicle")
    if road is not None:
        kw["road"] = _instance("road", road, Road, "a qvm_rs road (DoubleBump, Sine, ...)")
    if t_end is not None:
        kw["t_end"] = _number("t_end", t_end)
    if force_limit is not None:
        kw["force_limit"] = _number("force_limit", force_limit)
    if isinstance(travel_limit, str):
        if travel_limit != "passive":
            raise ValueError(f"travel_limit must be 'passive', a number of metres or None, got {travel_limit!r}")
    elif travel_limit is None:
        kw["unlimited_travel"] = True
    else:
        kw["travel_limit"] = _number("travel_limit", travel_limit)
    d = _core.clairvoyant(**kw)
    v = vehicle if vehicle is not None else Vehicle()
    force = np.append(d["force"], d["force"][-1])
    d["body_acceleration"] = (-v.ks1 * d["suspension_travel"] + force) / v.ms
    return ClairvoyantResult(**d)


#: The metrics a sweep reports, and the parameters it varies.
SWEEP_METRICS: Tuple[str, ...] = tuple(_core.SWEEP_METRICS)
SWEEP_PARAMETERS: Tuple[str, ...] = tuple(_core.SWEEP_PARAMETERS)


def _sweep_points(params: Any) -> Tuple[List[str], List[List[Tuple[str, Any]]]]:
    """The points of ``params``: a dict of axes (their grid, the first axis slowest), or a
    sequence of dicts or a pandas DataFrame (explicit points, such as a Sobol design)."""
    import itertools

    if isinstance(params, dict):
        names = [_instance("params", k, str, "parameter names") for k in params]
        axes = []
        for k, values in params.items():
            values = list(np.atleast_1d(np.asarray(values, dtype=object)))
            if not values:
                raise ValueError(f"params[{k!r}] has no values")
            axes.append([_sweep_value(k, v) for v in values])
        return names, [list(zip(names, combo)) for combo in itertools.product(*axes)]
    if hasattr(params, "to_dict") and hasattr(params, "columns"):
        params = params.to_dict("records")
    if isinstance(params, (str, bytes)) or not isinstance(params, Sequence):
        raise TypeError(f"params must be a dict of axes, a sequence of dicts or a DataFrame, got {type(params).__name__}")
    if not params:
        raise ValueError("params has no points")
    names = list(_instance("params[0]", params[0], dict, "a dict of parameter values"))
    points = []
    for i, p in enumerate(params):
        p = _instance(f"params[{i}]", p, dict, "a dict of parameter values")
        if list(p) != names:
            raise ValueError(f"params[{i}] names {sorted(p)}; every point must name {names}")
        points.append([(k, _sweep_value(k, v)) for k, v in p.items()])
    return names, points


def _sweep_value(name: str, value: Any) -> Any:
    if name not in SWEEP_PARAMETERS:
        raise ValueError(f"unknown sweep parameter {name!r}; the parameters are {', '.join(SWEEP_PARAMETERS)}")
    if isinstance(value, str):
        return value
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Real, np.number)):
        raise TypeError(f"{name} values must be numbers or names, got {type(value).__name__} {value!r}")
    return float(value)


def _columns(names: List[str], points: List[List[Tuple[str, Any]]]) -> List[Any]:
    """The points as one column per parameter: a float array where every value is a number,
    else a list of names (compact to send, quick to convert)."""
    columns = []
    for i, _ in enumerate(names):
        col = [p[i][1] for p in points]
        columns.append(np.array(col, dtype=float) if all(isinstance(v, float) for v in col) else [str(v) for v in col])
    return columns


def _sweep_chunk(run: Dict[str, Any], names: List[str], columns: List[Any], metrics: List[str],
                 threads: Optional[int]) -> Tuple[np.ndarray, List[Optional[str]]]:
    """One chunk of a sweep: the task a Dask worker runs (module level, so that it pickles).
    ``run`` is shared by the chunks of a threaded cluster, so it is not changed."""
    run = dict(run)
    system = run.pop("system", "active")
    road = run.get("road")
    cfg = _config(system, **run)
    iso = road if isinstance(road, _core.Iso8608Road) else None
    return _core.sweep(cfg, names, columns, metrics, iso=iso, threads=threads)


def sweep(params: Any, metrics: Sequence[str] = ("f",), *, client: Any = None, chunk_size: Optional[int] = None,
          threads: Optional[int] = None, **run: Any) -> SweepResult:
    """A design study: the ``metrics`` of every point of ``params``, in input order.

    ``params`` is a dict of axes (``{"bs": np.linspace(0, 5000, 51), "ms": [250, 295, 350]}``,
    their grid) or explicit points (a sequence of dicts, or a DataFrame such as a Sobol
    design). Parameters are named as everywhere (:data:`SWEEP_PARAMETERS`: ``system``,
    ``law`` and its parameters, ``c_min``, ``c_max``, ``alpha``, the vehicle's, and the ISO
    8608 road's ``class``, ``seed``, ``speed``, ``length``, ``gd_n0`` when ``road`` is an
    :class:`Iso8608Road`); metrics are :data:`SWEEP_METRICS`. ``run`` holds the settings of
    every point (``system="semi-active"``, ``road=...``, any :func:`simulate` keyword).

    Without ``client`` it runs in this process on ``threads`` threads (all cores), with the
    GIL released. With a ``dask.distributed.Client`` it is cut into chunks of ``chunk_size``
    points (by default about 100 tasks of at least 2000 points), each a task that runs the same
    batch on a worker;
    the result is the same, bit for bit. A point that fails numerically has NaN metrics and
    its status; a point that cannot be applied is a ``ValueError`` naming it, before any runs.
    """
    names, points = _sweep_points(params)
    metrics = [_instance("metrics", m, str, "metric names") for m in
               ([metrics] if isinstance(metrics, str) else list(metrics))]
    unknown = [m for m in metrics if m not in SWEEP_METRICS]
    if unknown or not metrics:
        raise ValueError(f"unknown metric(s) {unknown}; the metrics are {', '.join(SWEEP_METRICS)}")
    threads = _threads(threads)
    columns = _columns(names, points)
    if client is None:
        values, failures = _sweep_chunk(run, names, columns, metrics, threads)
    else:
        n = len(points)
        # About 100 tasks of at least 2000 points, so that each outweighs Dask's overhead per
        # task (about 10 ms here, benchmarks/sweeps.md).
        size = chunk_size if chunk_size is not None else max(-(-n // 100), min(n, 2000), 1)
        size = _integer("chunk_size", size, 1)
        # Every point is checked here first, as in-process (one cheap pass, no runs).
        local = dict(run)
        road = local.get("road")
        _core.sweep_check(_config(local.pop("system", "active"), **local), names, columns,
                          iso=road if isinstance(road, _core.Iso8608Road) else None)
        parts_in = [[c[i:i + size] for c in columns] for i in range(0, n, size)]
        futures = client.map(_sweep_chunk, [run] * len(parts_in), [names] * len(parts_in), parts_in,
                             [metrics] * len(parts_in), [1] * len(parts_in), pure=False)
        parts = client.gather(futures)
        values = np.concatenate([p[0] for p in parts]) if parts else np.zeros((0, len(metrics)))
        failures = [f for p in parts for f in p[1]]
    params_out = {k: (c if isinstance(c, np.ndarray) else np.array(c, dtype=object)) for k, c in zip(names, columns)}
    status = np.array(["success" if f is None else f for f in failures], dtype=object)
    return SweepResult(params=params_out, metrics={m: values[:, j].copy() for j, m in enumerate(metrics)},
                       status=status)


def pareto(result: SweepResult, objectives: Sequence[str] = ("a_w", "tire_load_ratio")) -> SweepResult:
    """The non-dominated points of a sweep for ``objectives`` (each minimised), ordered by the
    first objective: no other point is at least as good in every objective and better in one.
    Points that failed (NaN) are left out."""
    _instance("result", result, SweepResult, "a SweepResult (from sweep)")
    objectives = [objectives] if isinstance(objectives, str) else list(objectives)
    if len(objectives) < 1:
        raise ValueError("objectives must name at least one metric of the sweep")
    missing = [o for o in objectives if o not in result.metrics]
    if missing:
        raise ValueError(f"objectives {missing} are not metrics of the sweep; it has {', '.join(result.metrics)}")
    f = np.column_stack([result.metrics[o] for o in objectives])
    ok = np.flatnonzero(np.all(np.isfinite(f), axis=1))
    # Sorted by the objectives in turn, a point is kept unless an earlier kept one dominates it.
    order = ok[np.lexsort(f[ok].T[::-1])]
    kept: List[int] = []
    for i in order:
        if not any(np.all(f[j] <= f[i]) and np.any(f[j] < f[i]) for j in kept):
            if not any(np.array_equal(f[j], f[i]) for j in kept):
                kept.append(int(i))
    idx = np.array(kept, dtype=int)
    return SweepResult(params={k: v[idx] for k, v in result.params.items()},
                       metrics={k: v[idx] for k, v in result.metrics.items()}, status=result.status[idx])


def sensitivity(problem: Dict[str, Any], metric: str, n: int = 256, *, client: Any = None,
                seed: Optional[int] = 0, **run: Any) -> Dict[str, Any]:
    """Sobol sensitivity indices of ``metric`` to the parameters of a SALib ``problem``
    (``{"names": [...], "bounds": [[lo, hi], ...]}``, names as :func:`sweep` takes them):
    SALib's Sobol sampler (``n`` base samples, a power of 2), :func:`sweep` (with ``client=``
    on a Dask cluster), SALib's analyser. Returns ``names`` and SALib's ``S1``, ``S1_conf``,
    ``ST`` and ``ST_conf`` arrays, plus the ``sweep`` result. Needs ``pip install
    qvm-rs[sensitivity]``."""
    try:
        from SALib.analyze import sobol as sobol_analyze
        from SALib.sample import sobol as sobol_sample
    except ImportError as err:  # pragma: no cover - the extra is missing
        raise ImportError("sensitivity needs SALib: pip install 'qvm-rs[sensitivity]'") from err
    _instance("problem", problem, dict, "a SALib problem dict with names and bounds")
    names = list(problem.get("names", []))
    bounds = np.asarray(problem.get("bounds", []), dtype=float)
    if not names or bounds.shape != (len(names), 2):
        raise ValueError("problem needs 'names' and one [lower, upper] 'bounds' pair per name")
    n = _integer("n", n, 2)
    if n & (n - 1):
        raise ValueError(f"n must be a power of 2 (Sobol sequences), got {n}")
    full = {"num_vars": len(names), "names": names, "bounds": bounds.tolist()}
    x = sobol_sample.sample(full, n, calc_second_order=False, seed=seed)
    points = [dict(zip(names, row)) for row in x]
    result = sweep(points, [metric], client=client, **run)
    y = result.metrics[metric]
    if not np.all(np.isfinite(y)):
        raise RuntimeError(f"{int((~np.isfinite(y)).sum())} of {y.size} runs failed; the indices need every run")
    s = sobol_analyze.analyze(full, y, calc_second_order=False, seed=seed)
    return {"names": names, "S1": np.asarray(s["S1"]), "S1_conf": np.asarray(s["S1_conf"]),
            "ST": np.asarray(s["ST"]), "ST_conf": np.asarray(s["ST_conf"]), "sweep": result}


def simulate_many(params: Iterable[Dict[str, Any]], *, threads: Optional[int] = None) -> List[SimulationResult]:
    """Run many simulations in parallel; each dict holds the arguments of :func:`simulate`.

    The results are in input order and do not depend on ``threads`` (``None``: all cores).

    Examples
    --------
    >>> rs = simulate_many([{"system": "active"}, {"system": "semi-active", "bs": 2500, "bu": 1400}])
    >>> [r.success for r in rs]
    [True, True]
    """
    params = list(params)
    cfgs = [_config(**p) for p in params]
    out = _core.run_many(cfgs, _threads(threads))
    return [SimulationResult._from_core(d, p.get("system", "passive")) for d, p in zip(out, params)]


def _threads(threads: Optional[int]) -> Optional[int]:
    if threads is None:
        return None
    if isinstance(threads, bool) or int(threads) != threads or threads < 1:
        raise ValueError(f"threads must be a positive integer or None, got {threads!r}")
    return int(threads)


def objective(system: str, bs: Optional[float] = None, bu: Optional[float] = None, *, alpha: float = _ALPHA,
              **kwargs: Any) -> float:
    """The objective ``f = (1/T) int_0^T (z_s''/g)^2 + alpha (z_u''/g)^2 dt`` (Eq. 24 made precise).

    Raises ``RuntimeError`` if the simulation fails numerically.

    Examples
    --------
    >>> round(objective("active", 841.0, 2512.0), 4)
    0.4284
    """
    f, ok, message = _core.objective_of(_config(system, bs=bs, bu=bu, alpha=alpha, **kwargs))
    if not ok:
        raise RuntimeError(f"the simulation failed: {message}")
    return f


def objective_grid(
    system: str,
    bs_values: Sequence[float],
    bu_values: Sequence[float],
    *,
    alpha: float = 5.0,
    threads: Optional[int] = None,
    **kwargs: Any,
) -> np.ndarray:
    """The objective over a grid: array of shape ``(len(bs_values), len(bu_values))``.

    Cells whose simulation failed are NaN, with a ``RuntimeWarning``.

    Examples
    --------
    >>> objective_grid("active", [500, 1000], [2000, 2800]).shape
    (2, 2)
    """
    bs = np.asarray(bs_values, dtype=float)
    bu = np.asarray(bu_values, dtype=float)
    if bs.ndim != 1 or bu.ndim != 1:
        raise ValueError("bs_values and bu_values must be one-dimensional")
    cfg = _config(system, alpha=alpha, **kwargs)
    f, failures = _core.grid(cfg, bs.tolist(), bu.tolist(), _threads(threads))
    if failures:
        import warnings

        warnings.warn(f"{failures} grid point(s) failed to simulate and are NaN", RuntimeWarning, stacklevel=2)
    return f


def _bounds(bounds: Sequence[Sequence[float]], names: Sequence[str] = ("bs", "bu")) -> Tuple[List[float], List[float]]:
    b = np.asarray(bounds, dtype=float)
    if b.shape != (len(names), 2):
        pairs = ", ".join(f"({n}_min, {n}_max)" for n in names)
        raise ValueError(f"bounds must be ({pairs}), got shape {b.shape}")
    return b[:, 0].tolist(), b[:, 1].tolist()


def optimize(
    system: str = "active",
    *,
    law: Optional[str] = None,
    alpha: float = _ALPHA,
    start: Optional[Sequence[float]] = None,
    bounds: Optional[Sequence[Sequence[float]]] = None,
    f_tol: float = _HJ["f_tol"],
    step_tol: float = _HJ["step_tol"],
    shrink: float = _HJ["shrink"],
    initial_step: Optional[Sequence[float]] = None,
    max_iterations: int = _HJ["max_iterations"],
    max_evaluations: int = _HJ["max_evaluations"],
    objective: str = "bump",
    **kwargs: Any,
) -> OptimizeResult:
    """Hooke-Jeeves search of the skyhook gains ``(bs, bu)`` within ``bounds``, or of the
    parameters of another ``law`` (in the order :func:`laws` lists them).

    ``bounds`` is one ``(lower, upper)`` pair per parameter, by default the law's box (Eq. 25's
    for the skyhook); ``start`` defaults to the box's centre (Table 2's (2500, 1400)).

    Stops when the improvement between successive base points is below ``f_tol`` (the paper's
    1e-9), when every step is below ``step_tol`` of its range, or at a cap (then
    ``success=False``). Extra keyword arguments go to the simulation (road, vehicle, rtol, ...).

    ``objective="bump"`` minimises the paper's objective (Eq. 24); ``objective="weighted"``
    minimises the ISO 2631-1 Wk-weighted RMS body acceleration plus the penalty
    ``100 max(0, r - 1/3)^2`` on the RMS dynamic tire load over the static load ``r``, by default
    on ``Iso8608Road("C", 15.0, 200.0, seed=1)``.

    Raises
    ------
    ValueError
        Unknown or uncontrolled system, a start outside the bounds, bad bounds or options.

    Examples
    --------
    >>> r = optimize("active", start=(2500, 1400))
    >>> r.success, [round(v) for v in r.x]
    (True, [1256, 2800])
    """
    name = _core.DEFAULT_LAW if law is None else _instance("law", law, str, "a law name such as 'add'")
    info = next((l for l in laws() if l["name"] == name.replace("_", "-")), None)
    if info is None:
        # The core's message names the laws.
        _config(system, law=name)
    names = [p["name"] for p in info["parameters"]]
    if bounds is None:
        lower, upper = (list(v) for v in _core.law_box(name))
    else:
        lower, upper = _bounds(bounds, names)
    s = np.asarray([0.5 * (a + b) for a, b in zip(lower, upper)] if start is None else start, dtype=float)
    if s.shape != (len(names),):
        raise ValueError(f"start must be ({', '.join(names)}), got shape {s.shape}")
    if kwargs.get("road") is None:
        road = _core.objective_road(objective)
        if road is not None:
            kwargs["road"] = road
    cfg = _config(system, alpha=alpha, **({} if law is None else {"law": law}), **kwargs)
    d = _core.optimize(
        cfg,
        s.tolist(),
        lower,
        upper,
        f_tol=float(f_tol),
        step_tol=float(step_tol),
        shrink=float(shrink),
        initial_step=None if initial_step is None else [float(v) for v in initial_step],
        max_iterations=int(max_iterations),
        max_evaluations=int(max_evaluations),
        objective=objective,
    )
    return OptimizeResult(start=tuple(float(v) for v in s), **d)


def paper_table2(system: str = "active", *, alpha: float = _ALPHA, **kwargs: Any) -> List[OptimizeResult]:
    """The paper's Table 2 protocol: :func:`optimize` from (0, 0), (2500, 1400) and (5000, 2800)."""
    return [optimize(system, alpha=alpha, start=s, **kwargs) for s in TABLE2_STARTS]


def _comparison_system(law: Optional[str]) -> str:
    """The controlled system a multi-system comparison checks its settings on: semi-active
    where the law runs there (so that the damper range applies), else active."""
    if law is None:
        return "semi-active"
    info = next((l for l in laws() if l["name"] == str(law).replace("_", "-")), None)
    return "semi-active" if info is None or "semi-active" in info["systems"] else "active"


def compare(*, bs: Optional[float] = None, bu: Optional[float] = None, dt_out: float = _core.COMPARISON_DT_OUT,
            **kwargs: Any) -> List[Dict[str, Any]]:
    """The paper's section 6 comparison of passive, active and semi-active, per bump.

    Returns rows with ``signal`` (``body_acceleration``, ``body_velocity``,
    ``body_displacement``, ``tire_force``, each also ``*_rms``; then ``comfort_ok`` and
    ``safety_ok``), ``bump``, the three systems' values and the reductions in percent against
    passive. ``law=`` runs a law on each controlled system it runs on (the paper's skyhook on
    the other).
    """
    system = _comparison_system(kwargs.get("law"))
    rows, _windows = _core.compare_systems(_config(system, bs=bs, bu=bu, dt_out=dt_out, **kwargs))
    return rows


def compare_laws(*, alpha: float = _ALPHA, vehicle: Optional[Vehicle] = None, c_min: Optional[float] = None,
                 c_max: Optional[float] = None, rtol: Optional[float] = None,
                 atol: Optional[float] = None) -> List[Dict[str, Any]]:
    """Every control law tuned on the paper's double bump (Hooke-Jeeves from its box's corners
    and centre), against passive and the clairvoyant optimum: one row per law and system with
    the CLI's columns (``qvm-cli controllers``): ``parameters`` (a dict), ``f``, ``gap_closed``
    (the share of the passive-to-optimum gap, ``(f_passive - f) / (f_passive - f*)``), peak and
    RMS body acceleration, peak dynamic tire force, travel, device energy and ``a_w_m_s2`` on
    the default ISO 8608 road (None, with a ``note``, where it does not apply).

    ``c_min`` and ``c_max`` set the variable damper of the semi-active laws but the paper's.
    """
    kw: Dict[str, Any] = {"alpha": alpha, "vehicle": vehicle, "rtol": rtol, "atol": atol}
    if c_min is not None or c_max is not None:
        kw.update(law="add", c_min=c_min, c_max=c_max)
    cfg = _config("semi-active", **{k: v for k, v in kw.items() if v is not None})
    return _core.compare_laws(cfg)


def verify(rtols: Sequence[float] = tuple(_core.VERIFICATION_RTOLS), *, vehicle: Optional[Vehicle] = None) -> List[Dict[str, float]]:
    """The section 3 verification: passive linear under ``0.1 sin(2t)`` against the closed form.

    Each row has ``rtol``, the largest errors of the body and the wheel, ``nfev``, and
    ``success`` with the solver's ``message`` (after a numerical failure the errors cover the
    time reached).

    Examples
    --------
    >>> rows = verify([1e-5, 1e-8])
    >>> rows[1]["max_abs_error_body"] < rows[0]["max_abs_error_body"]
    True
    """
    out = _core.verify([float(r) for r in rtols], vehicle)
    keys = ("rtol", "max_abs_error_body", "max_abs_error_wheel", "nfev", "success", "message")
    return [dict(zip(keys, row)) for row in out]


def linearisation(system: str, *, bs: Optional[float] = None, bu: Optional[float] = None,
                  vehicle: Optional[Vehicle] = None, **law: Any):
    """``(A, b)`` of ``x' = A x + b z_r`` for a linear system (Eq. 21 for ``passive-linear``).

    For ``passive`` and ``active`` this is the linearisation about equilibrium (linear terms of
    the spring and tire; the damper's linear part); ``law=`` and its parameters choose a linear
    law of the active system (``"lqr"``, ``"hybrid"``, ``"groundhook"``).
    """
    unknown = law.keys() - {"law", "alpha", *LAW_PARAMETERS}
    if unknown:
        raise ValueError(f"unknown option(s) {sorted(unknown)}; the options are bs, bu, vehicle, law, alpha "
                         f"and the law parameters {', '.join(LAW_PARAMETERS)}")
    return _core.linearisation(_config(system, bs=bs, bu=bu, vehicle=vehicle, **law))


def comfort(result: SimulationResult, weighting: str = _core.DEFAULT_WEIGHTING) -> Dict[str, Any]:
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
        raise TypeError(f"result must be a SimulationResult, got {type(result).__name__}")
    return result._d["record"].ride_metrics(result.t, result.y, weighting)


def weighting_gain(weighting: str, f) -> np.ndarray:
    """``|W(j 2 pi f)|`` of an ISO 2631-1 weighting (``"Wk"``, ``"Wd"``, ``"Wf"``) at ``f`` Hz."""
    return _core.weighting_gain(_instance("weighting", weighting, str, "a name"), _reals("f", f))


def weight(signal, fs: float, weighting: str = _core.DEFAULT_WEIGHTING) -> np.ndarray:
    """Apply an ISO 2631-1 weighting causally to ``signal`` sampled at ``fs`` Hz."""
    return _core.weight(_reals("signal", signal), _number("fs", fs), _instance("weighting", weighting, str, "a name"))


def iso8608_class_limits(road_class: str) -> Tuple[float, float, float]:
    """``(lower, mean, upper)`` of ``Gd(n0)`` (m³) for an ISO 8608 class ``"A"``-``"H"``."""
    return _core.iso8608_class_limits(road_class)


def frequency_response(
    system: str = "passive-linear",
    f=None,
    *,
    bs: Optional[float] = None,
    bu: Optional[float] = None,
    vehicle: Optional[Vehicle] = None,
) -> Dict[str, Any]:
    """Frequency response from the road of ``"passive-linear"`` or ``"active"`` (the active law
    with the linear parts of the spring and tire).

    Returns a dict with ``f`` (Hz), the complex responses ``body_displacement``,
    ``body_acceleration`` (1/s²), ``suspension_travel`` and ``tire_force`` (N/m) per unit road
    height, and ``modes``: ``[(natural frequency Hz, damping ratio)]`` for body bounce and
    wheel hop.

    Examples
    --------
    >>> r = frequency_response("passive-linear", [0.01])
    >>> round(abs(r["body_displacement"][0]), 3)
    1.0
    """
    # Without f, the core's default band (200 frequencies from 0.1 to 50 Hz).
    freqs = None if f is None else _reals("f", f)
    gains = {k: _number(k, v) for k, v in (("bs", bs), ("bu", bu)) if v is not None}
    return _core.frequency_response(system, freqs, vehicle=vehicle, **gains)
