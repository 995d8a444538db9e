"""Design studies: sweeps in process or on a Dask cluster, Pareto fronts, Sobol indices."""

from __future__ import annotations

import numbers
from collections.abc import Sequence
from typing import Any

import numpy as np

from . import _core
from ._inputs import _config, _instance, _integer, _lanes, _number, _reals, _tables, _threads
from ._progress import reporter
from .api import _model
from .half_car import _vehicle_keys
from .results import SweepResult

#: The metrics a sweep reports, and the parameters it varies.
SWEEP_METRICS: tuple[str, ...] = tuple(_core.SWEEP_METRICS)


SWEEP_PARAMETERS: tuple[str, ...] = tuple(_core.SWEEP_PARAMETERS)

#: The most points one sweep takes (the core's limit, as the CLI's).
SWEEP_MAX_POINTS: int = int(_core.SWEEP_MAX_POINTS)


def _too_many(n: int, what: str) -> ValueError:
    return ValueError(f"{what} has {n} points; a sweep takes at most {SWEEP_MAX_POINTS} (2^24): use fewer values")


def _sweep_points(params: Any) -> tuple[list[str], list[list[tuple[str, Any]]]]:
    """The points of ``params``: a dict of axes (their grid, the first axis slowest), or a
    sequence of dicts or a pandas DataFrame (explicit points, such as a Sobol design)."""
    import itertools

    if isinstance(params, dict):
        if not params:
            raise ValueError("params has no axes: give at least one parameter and its values")
        names = [_instance("params", k, str, "parameter names") for k in params]
        axes = []
        for k, values in params.items():
            values = list(np.atleast_1d(np.asarray(values, dtype=object)))
            if not values:
                raise ValueError(f"params[{k!r}] has no values")
            axes.append([_sweep_value(k, v) for v in values])
        # The grid's size is checked on its axes, before a point of the grid is built.
        size = int(np.prod([float(len(a)) for a in axes]))
        if size > SWEEP_MAX_POINTS:
            raise _too_many(size, "the grid of params")
        return names, [list(zip(names, combo)) for combo in itertools.product(*axes)]
    if hasattr(params, "to_dict") and hasattr(params, "columns"):
        params = params.to_dict("records")
    if isinstance(params, (str, bytes)) or not isinstance(params, Sequence):
        raise TypeError(f"params must be a dict of axes, a sequence of dicts or a DataFrame, got {type(params).__name__}")
    if not params:
        raise ValueError("params has no points")
    if len(params) > SWEEP_MAX_POINTS:
        raise _too_many(len(params), "params")
    names = list(_instance("params[0]", params[0], dict, "a dict of parameter values"))
    if not names:
        raise ValueError("params[0] names no parameter: every point sets at least one (the settings shared by "
                         "all points go in the sweep's keywords)")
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


def _columns(names: list[str], points: list[list[tuple[str, Any]]]) -> list[Any]:
    """The points as one column per parameter: a float array where every value is a number,
    else a list of names (compact to send, quick to convert)."""
    columns = []
    for i, _ in enumerate(names):
        col = [p[i][1] for p in points]
        columns.append(np.array(col, dtype=float) if all(isinstance(v, float) for v in col) else [str(v) for v in col])
    return columns


_LAW_KEYS = frozenset(("law", "c_min", "c_max", *_core.LAW_PARAMETERS))


def _base(run: dict[str, Any]) -> tuple[Any, dict[str, Any], Any]:
    """The sweep's base run, the law settings given for every point (applied to the points
    they fit, and refused by the core if they fit none) and the road whose parameters it may
    vary.
    ``run`` is shared by the chunks of a threaded cluster, so it is not changed."""
    run = dict(run)
    law = {k: run.pop(k) for k in list(run) if k in _LAW_KEYS and run[k] is not None}
    given = {"law": _instance("law", law.pop("law"), str, "a law name") if "law" in law else None,
             "c_min": _number("c_min", law.pop("c_min")) if "c_min" in law else None,
             "c_max": _number("c_max", law.pop("c_max")) if "c_max" in law else None,
             "params": [(k, _number(k, v)) for k, v in law.items()],
             "t_end": None if run.get("t_end") is None else _number("t_end", run["t_end"]),
             "half_car": None, "model": None}
    # A variable damper's band fits a point by the point's law: the core checks it there.
    tables, levels = run.pop("damper_tables", None), run.pop("damper_levels", None)
    given["damper_tables"] = None if tables is None else _tables("damper_tables", tables)
    given["damper_levels"] = None if levels is None else _reals("damper_levels", levels)
    # The model and its vehicle as a run takes them (a HalfCar or FullCar vehicle implies its model).
    model = _model(run.pop("model", None), run.get("vehicle"))
    if model not in ("quarter-car", "half-car"):
        # The points run on that model through the one door, each corner on the point's law.
        frame = {"name": model, "vehicle": _vehicle_keys(run.pop("vehicle", None))}
        for k in ("speed", "seat", "seat_y", "track_offset"):
            frame[k] = None if run.get(k) is None else _number(k, run.pop(k))
        for k in ("track", "coherence"):
            frame[k] = None if run.get(k) is None else _instance(k, run.pop(k), str, "a name")
        for k in ("speed", "seat", "seat_y", "track_offset", "track", "coherence"):
            run.pop(k, None)
        given["model"] = frame
    elif model == "half-car" and run.get("vehicle") is None:
        run["vehicle"] = _core.HalfCar()
    if given["model"] is None:
        for k in ("seat_y", "track", "track_offset", "coherence"):
            if run.get(k) is not None:
                raise ValueError(f"invalid {k}: applies to a model with two tracks; give model='full-car'")
    if isinstance(run.get("vehicle"), _core.HalfCar):
        # The points run on this half car: both axles take each point's system and law.
        given["half_car"] = {"vehicle": run.pop("vehicle"),
                             **{k: None if run.get(k) is None else _number(k, run.pop(k)) for k in ("speed", "seat")}}
        run.pop("speed", None)
        run.pop("seat", None)
    elif given["model"] is None:
        for k in ("speed", "seat"):
            if run.get(k) is not None:
                raise ValueError(f"invalid {k}: applies to a model with a body; give vehicle=qvm_rs.HalfCar(...) "
                                 "or model='full-car'")
    system = run.pop("system", _core.DEFAULT_SYSTEM)
    road = run.get("road")
    return _config(system, **run), given, road if isinstance(road, _core.Road) else None


def _sweep_chunk(run: dict[str, Any], names: list[str], columns: list[Any], metrics: list[str],
                 threads: int | None, part: bool = False,
                 lanes: str | None = None) -> tuple[np.ndarray, list[str | None], list[str]]:
    """One chunk of a sweep (``part``: of a sweep checked whole): the task a Dask worker runs
    (module level, so that it pickles)."""
    cfg, given, road = _base(run)
    return _core.sweep(cfg, names, columns, metrics, given=given, road=road, threads=threads, lanes=lanes,
                       part=part)


def sweep(params: Any, metrics: Sequence[str] = tuple(_core.SWEEP_DEFAULT_METRICS), *, client: Any = None, chunk_size: int | None = None,
          threads: int | None = None, lanes: int | str | None = None, progress: Any = None,
          **run: Any) -> SweepResult:
    """Run a design study: the ``metrics`` of every point of ``params``, in input order.

    With ``vehicle=qvm_rs.HalfCar(...)`` (and ``speed``, ``seat`` as in :func:`simulate`) the
    points run on that half car: both axles take each point's system and law, a vehicle key
    such as ``ks1`` sets both axles and ``mass``, ``pitch_inertia``, ``a``, ``b`` the body. Its
    objective ``f`` is the mean of the axles', ``a_w``, ``vdv`` and ``mtvv`` are the seat's,
    and a corner's metric comes once per axle (``front_max_travel``, ``rear_max_travel``).
    With ``model="full-car"`` (and ``vehicle`` a dict of its keys, ``speed``, ``seat``,
    ``seat_y``, ``track``, ``track_offset``, ``coherence`` as in :func:`simulate`) they run on
    the full car through the one door: every corner takes the point's system and law, its body
    keys (``roll_inertia``, ``arb_front``, ...) are parameters, and a corner's metric comes once
    per corner (``front_left_max_travel``, ...).

    Without ``client`` it runs in this process on ``threads`` threads (all cores), with the
    GIL released. With a ``dask.distributed.Client`` it is cut into chunks of ``chunk_size``
    points (by default about 100 tasks of at least 2000 points), each a task that runs the same
    batch on a worker; the result is the same, bit for bit. A point that fails numerically has NaN metrics and
    its status.

    Parameters
    ----------
    params : dict, sequence of dict or DataFrame
        A dict of axes (``{"bs": np.linspace(0, 5000, 51), "ms": [250, 295, 350]}``, their
        grid) or explicit points (a sequence of dicts, or a DataFrame such as a Sobol design).
        Parameters are named as everywhere (:data:`SWEEP_PARAMETERS`: ``system``, ``law`` and
        its parameters, ``c_min``, ``c_max``, ``alpha``, the vehicle's, and the ISO 8608
        road's ``class``, ``seed``, ``speed``, ``length``, ``gd_n0`` when ``road`` is an
        :class:`Iso8608Road`).
    metrics : str or sequence of str, optional
        The metrics, of :data:`SWEEP_METRICS` (default: the core's).
    client : dask.distributed.Client, optional
        Runs the sweep on a Dask cluster, in chunks.
    chunk_size : int, optional
        The points per task on a ``client`` (by default about 100 tasks of at least 2000
        points).
    threads : int, optional
        The threads in this process (``None``: all cores); not with a ``client``.
    lanes : {"auto", 1, 4, 8}, optional
        The SIMD lanes, as :func:`objective_grid` takes them.
    progress : bool or callable, optional
        ``True`` keeps a line on stderr up to date (points done in process, chunks done on a
        client); a callable ``progress(done, total, what)`` receives each step instead.
    **run
        The settings of every point (``system="semi-active"``, ``road=...``, any quarter-car
        keyword of :func:`simulate`, or the half car's and full car's above).

    Returns
    -------
    SweepResult
        The parameters, the metrics and the status of every point, in input order.

    Raises
    ------
    TypeError
        For ``params``, ``metrics`` or ``client`` of the wrong type.
    ValueError
        For a point that cannot be applied (the message names it, before any runs), an
        unknown metric, or options that do not go together.

    Examples
    --------
    >>> r = sweep({"bs": [0.0, 2500.0, 5000.0], "bu": [0.0, 2800.0]}, ["a_w"], system="active")
    >>> len(r), [round(float(v), 4) for v in r["a_w"][:2]]
    (6, [1.3321, 2.6405])
    """
    index = params.index if hasattr(params, "to_dict") and hasattr(params, "index") else None
    names, points = _sweep_points(params)
    if not isinstance(metrics, (str, Sequence, np.ndarray)):
        raise TypeError(f"metrics must be a metric name or a sequence of them, got {type(metrics).__name__} {metrics!r}")
    metrics = [_instance("metrics", m, str, "metric names") for m in
               ([metrics] if isinstance(metrics, str) else list(metrics))]
    unknown = [m for m in metrics if m not in SWEEP_METRICS]
    if unknown or not metrics:
        raise ValueError(f"unknown metric(s) {unknown}; the metrics are {', '.join(SWEEP_METRICS)}")
    if client is None and chunk_size is not None:
        raise ValueError("chunk_size cuts a sweep into tasks for a Dask client; without client= the sweep runs "
                         "in this process: leave chunk_size out, or give client=")
    if client is not None:
        if not (callable(getattr(client, "map", None)) and callable(getattr(client, "gather", None))):
            raise TypeError(f"client must be a dask.distributed.Client (with map and gather), got "
                            f"{type(client).__name__} {client!r}")
        if threads is not None:
            raise ValueError("threads applies to a sweep in this process; on a client each task runs on one "
                             "thread of its worker: leave threads out, or client out")
    threads = _threads(threads)
    lanes = _lanes(lanes)
    report = reporter(progress, "sweep")
    columns = _columns(names, points)
    if client is None:
        cfg, given, road = _base(run)
        values, failures, out_columns = _core.sweep(cfg, names, columns, metrics, given=given, road=road,
                                                    threads=threads, lanes=lanes, progress=report)
    else:
        n = len(points)
        # About 100 tasks of at least 2000 points, so that each outweighs Dask's overhead per
        # task (about 10 ms here, benchmarks/sweeps.md).
        size = chunk_size if chunk_size is not None else max(-(-n // 100), min(n, 2000), 1)
        size = _integer("chunk_size", size, 1)
        # Every point is checked here first, as in-process (one cheap pass, no runs).
        cfg, given, road = _base(run)
        _core.sweep_check(cfg, names, columns, given=given, road=road)
        parts_in = [[c[i:i + size] for c in columns] for i in range(0, n, size)]
        futures = client.map(_sweep_chunk, [run] * len(parts_in), [names] * len(parts_in), parts_in,
                             [metrics] * len(parts_in), [1] * len(parts_in), [True] * len(parts_in),
                             [lanes] * len(parts_in), pure=False)
        if report:
            from distributed import as_completed

            for done, _ in enumerate(as_completed(futures), 1):
                report(done, len(futures), "chunks")
        parts = client.gather(futures)
        out_columns = parts[0][2] if parts else list(metrics)
        values = np.concatenate([p[0] for p in parts]) if parts else np.zeros((0, len(out_columns)))
        failures = [f for p in parts for f in p[1]]
    params_out = {k: (c if isinstance(c, np.ndarray) else np.array(c, dtype=object)) for k, c in zip(names, columns)}
    status = np.array(["success" if f is None else f for f in failures], dtype=object)
    return SweepResult(params=params_out, metrics={m: values[:, j].copy() for j, m in enumerate(out_columns)},
                       status=status, index=index)


def pareto(result: SweepResult, objectives: Sequence[str] = ("a_w", "tire_load_ratio")) -> SweepResult:
    """Find the non-dominated points of a sweep (its Pareto front).

    A point is kept when no other point is at least as good in every objective and better in
    one. Points that failed (NaN) are left out.

    Parameters
    ----------
    result : SweepResult
        The sweep.
    objectives : str or sequence of str, optional
        The metrics of the sweep minimised, each one of its metrics.

    Returns
    -------
    SweepResult
        The non-dominated points, ordered by the first objective.

    Raises
    ------
    TypeError
        If ``result`` is not a :class:`SweepResult`, or ``objectives`` not metric names.
    ValueError
        For no objectives, or objectives that are not metrics of the sweep.

    Examples
    --------
    >>> r = sweep({"bs": [0.0, 2500.0, 5000.0], "bu": [0.0, 2800.0]}, ["a_w", "tire_load_ratio"])
    >>> front = pareto(r)
    >>> len(front), float(front["bs"][0]), float(front["bu"][0])
    (1, 5000.0, 0.0)
    """
    _instance("result", result, SweepResult, "a SweepResult (from sweep)")
    if not isinstance(objectives, (str, Sequence, np.ndarray)):
        raise TypeError(f"objectives must be a metric name or a sequence of them, got {type(objectives).__name__} "
                        f"{objectives!r}")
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
    kept: list[int] = []
    for i in order:
        dominated = any(np.all(f[j] <= f[i]) and np.any(f[j] < f[i]) for j in kept)
        if not dominated and not any(np.array_equal(f[j], f[i]) for j in kept):
            kept.append(int(i))
    idx = np.array(kept, dtype=int)
    return SweepResult(params={k: v[idx] for k, v in result.params.items()},
                       metrics={k: v[idx] for k, v in result.metrics.items()}, status=result.status[idx],
                       index=None if result.index is None else result.index[idx])


def sensitivity(problem: dict[str, Any], metric: str, n: int = 256, *, client: Any = None,
                seed: int | None = 0, progress: Any = None, **run: Any) -> dict[str, Any]:
    """Compute the Sobol sensitivity indices of a metric to the parameters of a SALib problem.

    SALib's Sobol sampler, then :func:`sweep`, then SALib's analyser. Needs ``pip install
    qvm-rs[sensitivity]``.

    Parameters
    ----------
    problem : dict
        A SALib ``problem``: ``{"names": [...], "bounds": [[lo, hi], ...]}``, names as
        :func:`sweep` takes them.
    metric : str
        The metric, of :data:`SWEEP_METRICS`.
    n : int, optional
        The base samples of the Sobol sampler, a power of 2.
    client : dask.distributed.Client, optional
        Runs the sweep on a Dask cluster.
    seed : int, optional
        The seed of SALib's sampler and analyser.
    progress : bool or callable, optional
        The sweep's, as :func:`sweep` takes it.
    **run
        The settings of every point, as :func:`sweep` takes them.

    Returns
    -------
    dict
        ``names`` and SALib's ``S1``, ``S1_conf``, ``ST`` and ``ST_conf`` arrays, plus the
        ``sweep`` result.

    Raises
    ------
    ImportError
        Without SALib.
    ValueError
        For a bad ``problem`` or ``n``, a design larger than a sweep takes, or a metric with
        no variance over the design.
    RuntimeError
        If a run of the design fails (the indices need every run).

    Examples
    --------
    >>> problem = {"names": ["bs", "bu"], "bounds": [[0.0, 5000.0], [0.0, 2800.0]]}
    >>> s = sensitivity(problem, "f", n=8, system="active", t_end=1.0)
    >>> s["names"], len(s["sweep"]), bool(s["ST"][1] > s["ST"][0])
    (['bs', 'bu'], 32, True)
    """
    try:
        from SALib.analyze import sobol as sobol_analyze
        from SALib.sample import sobol as sobol_sample
    except ImportError as err:  # pragma: no cover - the extra is missing
        raise ImportError("sensitivity needs SALib: pip install 'qvm-rs[sensitivity]'") from err
    _instance("problem", problem, dict, "a SALib problem dict with names and bounds")
    names = problem.get("names", [])
    if isinstance(names, str) or not isinstance(names, (Sequence, np.ndarray)):
        raise TypeError(f"problem['names'] must be a list of parameter names, got {type(names).__name__} {names!r}")
    names = list(names)
    try:
        bounds = np.asarray(problem.get("bounds", []), dtype=float)
    except (TypeError, ValueError) as err:
        raise TypeError(f"problem['bounds'] must be [lower, upper] pairs of numbers: {err}") from None
    if not names or bounds.shape != (len(names), 2):
        raise ValueError("problem needs 'names' and one [lower, upper] 'bounds' pair per name")
    for name in names:
        _instance("problem['names']", name, str, "parameter names")
        _sweep_value(name, 0.0)
    twice = sorted({x for x in names if names.count(x) > 1})
    if twice:
        raise ValueError(f"problem['names'] names {twice} more than once; each parameter is one axis")
    for name, (lo, hi) in zip(names, bounds):
        if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
            raise ValueError(f"problem['bounds'] for {name!r} must be finite with lower < upper, got [{lo}, {hi}]")
    n = _integer("n", n, 2)
    if n & (n - 1):
        raise ValueError(f"n must be a power of 2 (Sobol sequences), got {n}")
    # SALib's design has n (D + 2) points without second-order indices; refused before sampling.
    if n * (len(names) + 2) > SWEEP_MAX_POINTS:
        raise _too_many(n * (len(names) + 2), f"the Sobol design (n = {n}, {len(names)} parameters)")
    full = {"num_vars": len(names), "names": names, "bounds": bounds.tolist()}
    x = sobol_sample.sample(full, n, calc_second_order=False, seed=seed)
    points = [dict(zip(names, row)) for row in x]
    result = sweep(points, [metric], client=client, progress=progress, **run)
    y = result.metrics[metric]
    if not np.all(np.isfinite(y)):
        raise RuntimeError(f"{int((~np.isfinite(y)).sum())} of {y.size} runs failed; the indices need every run")
    if np.ptp(y) == 0.0:
        raise ValueError(f"metric {metric} is {y[0]:g} at every point of the design: it has no variance to "
                         f"apportion, and the indices are undefined (a longer run, or wider bounds)")
    s = sobol_analyze.analyze(full, y, calc_second_order=False, seed=seed)
    return {"names": names, "S1": np.asarray(s["S1"]), "S1_conf": np.asarray(s["S1_conf"]),
            "ST": np.asarray(s["ST"]), "ST_conf": np.asarray(s["ST_conf"]), "sweep": result}
