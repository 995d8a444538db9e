"""The paper's functions of qvm_rs: simulation, the objective and its optimisation, Table 2,
the section 6 comparison and the section 3 verification. Every default is the core's."""

from __future__ import annotations

import warnings
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

from . import _core
from ._core import Vehicle
from ._inputs import (
    _ALPHA,
    _BS,
    _BU,
    _HJ,
    _bounds,
    _config,
    _device_hardware,
    _instance,
    _lanes,
    _threads,
)
from .control import _comparison_system, laws
from .half_car import (
    HalfCar,
    _keywords,
    _no_corner_params,
    _no_seat,
    check_quarter_car,
    half_car_objective,
    optimize_half_car,
    simulate_half_car,
)
from .results import ModelRunResult, OptimizeResult, SimulationResult

#: The per-sample signals of a simulation, in CSV column order.
SIGNALS: tuple[str, ...] = tuple(_core.SIGNALS)


#: System names accepted by ``simulate`` (``active-printed-sign`` is the paper's unstable sign).
SYSTEMS: tuple[str, ...] = tuple(_core.SYSTEMS)


#: The three starts of the paper's Table 2.
TABLE2_STARTS: tuple[tuple[float, float], ...] = tuple(tuple(s) for s in _core.TABLE2_STARTS)


#: The paper's Table 2: start, optimum (bs, bu), f and iterations.
PAPER_TABLE2: tuple[dict[str, Any], ...] = (
    {"start": (0.0, 0.0), "x": (1895.0, 2181.0), "fun": 0.516, "nit": 232},
    {"start": (2500.0, 1400.0), "x": (841.0, 2512.0), "fun": 0.457, "nit": 221},
    {"start": (5000.0, 2800.0), "x": (1198.0, 2607.0), "fun": 0.505, "nit": 201},
)


#: The paper's best gains ``(b_s, b_u)`` (Table 2), the default of every function.
DEFAULT_GAINS: tuple[float, float] = (_BS, _BU)


#: The output interval of the section 6 comparison, s.
COMPARISON_DT_OUT: float = _core.COMPARISON_DT_OUT


def simulate(system: str = _core.DEFAULT_SYSTEM, **kwargs: Any) -> Any:
    """Simulate one system.

    Parameters
    ----------
    system : str
        ``"passive-linear"``, ``"passive"`` (non-linear), ``"active"`` (the default, as in
        every command), ``"semi-active"`` or ``"active-printed-sign"``.
    **kwargs
        The run's options, each a keyword; the core holds their defaults:

        bs, bu : float
            Skyhook gains (N s/m) of Eq. 16; default the paper's best 841, 2512.
        law : str, optional
            The control law of an active or semi-active system (:func:`laws` lists them);
            default the paper's skyhook. Its parameters are keywords named after them
            (``blend=0.5``).
        c_min, c_max : float, optional
            The variable damper's range (N s/m) for the semi-active laws but the paper's; an
            end not given is the vehicle's default (``Vehicle(...).damper_range``: half to
            twice csh1).
        plant : {"non-linear", "linear"}
            The quarter car's elements: the paper's non-linear ones (Eq. 12-14), or their
            tangent at equilibrium (``k_s1``, ``c_sh1``, ``k_t1``), the plant of the
            clairvoyant bound.
        road : Road, optional
            Default :class:`DoubleBump` (the paper's road).
        model : {"quarter-car", "half-car", "full-car"}
            The vehicle model, as the CLI's ``--model`` (``MODELS``; a :class:`HalfCar`
            vehicle implies ``"half-car"``; the default half car is ``HalfCar()``).
            ``"full-car"`` returns a :class:`ModelRunResult` (:func:`simulate_model`,
            docs/full-car.md); its ``vehicle`` is a dict of its keys, and ``track``,
            ``track_offset``, ``road_right`` and ``seat_y`` place its roads and seat.
        vehicle : Vehicle or HalfCar, optional
            Default Table 1. A :class:`HalfCar` runs the half car (both axles take
            ``system``, ``law`` and the actuator settings) and returns a
            :class:`HalfCarResult`; then ``rear_system`` gives the rear axle another system,
            ``speed`` (m/s) drives a road given in time (a sine; bumps without their own
            speed), and ``seat`` (m ahead of the centre of mass) places the seat.
        t_end, dt_out : float
            Horizon and output interval, s (default: 4 s, or 1.5 s after the last bump
            under any wheel when that is later, or the time to drive a profile road such as
            :class:`Iso8608Road`; 1 ms output).
        rtol, atol, max_step, first_step, max_steps
            Solver settings (scipy's meaning).
        breakpoints : bool
            Land steps on the road's breakpoints (default). ``False`` only reproduces
            solvers that ignore them; such a run can step over a bump.
        y0 : array_like, shape (4,), optional
            Initial ``[z_s, z_u, dz_s/dt, dz_u/dt]`` relative to static equilibrium on the
            road at ``t = 0`` (for a road that starts at height ``h0`` both displacements
            start at ``h0``); default rest.
        alpha : float
            Weight of the wheel acceleration in ``objective``.
        controller : {"integral", "pi"}
            scipy's step-size controller (default) or the Lund-stabilised PI controller.
        tire_contact : {"bilateral", "unilateral"}
            The paper's tire, which can pull (``F_z < 0`` is reported in
            ``contact_loss``), or a tire that cannot: the wheel leaves the road and flies
            until it touches down (reported in ``airborne``).
        force_limit : float, optional
            Saturation of the actuator (active) or ON-state (semi-active) force, N.
        sample_rate : float, optional
            The controller samples at this rate (Hz) and holds its command (zero-order
            hold); an on-off law on an MR damper decides its voltage at each sample.
        low_damping : (c1, c2), optional
            Semi-active low (OFF) state ``c1 v + c2 v|v|`` instead of the passive damper.
        lag : float
            Time constant (s) of a first-order lag between the command and the device
            force; 0 for none.

        The core's other options (the measured ``damper_table`` and ``spring_table``, a
        variable damper's band ``damper_tables`` at ``damper_levels``, ``mr_damper`` and
        ``mr_voltage``, the end stops ``bump_stop`` and ``rebound_stop``; docs/hardware.md)
        are keywords too.

    Returns
    -------
    SimulationResult or HalfCarResult or ModelRunResult
        ``success`` is False after a numerical failure; the arrays then hold the trajectory up
        to ``t_final`` and ``message`` says why. The result's ``actuator`` dict reports
        ``peak_force``, ``rms_force``, ``energy`` (net work on the masses), ``mean_power``,
        ``dissipated`` and ``injected`` (from the samples, by the trapezoidal rule).

    Raises
    ------
    TypeError
        For an argument of the wrong type; the message names it.
    ValueError
        For invalid input; the message names the argument.

    Warns
    -----
    RuntimeWarning
        Where the run succeeded but its tire left the range its non-linear law holds on
        (the result's ``range_exit``).

    Examples
    --------
    >>> r = simulate("passive-linear")
    >>> round(float(r.body_displacement.max()), 4)
    0.1306
    """
    model = _model(kwargs.pop("model", None), kwargs.get("vehicle"))
    if model == "half-car":
        kwargs["vehicle"] = kwargs.get("vehicle") or HalfCar()
        return simulate_half_car(system, **kwargs)
    if model != "quarter-car":
        return simulate_model(model, system, **kwargs)
    check_quarter_car(kwargs)
    cfg = _config(system, **kwargs)
    return _warned(SimulationResult._from_core(_core.run(cfg), system))


def _warned(result: SimulationResult) -> SimulationResult:
    """``result``, with a ``RuntimeWarning`` where it ran but its tire left the range of its law
    (a failed run says so in its ``message``)."""
    if result.success and result.range_exit is not None:
        warnings.warn(result.range_exit, RuntimeWarning, stacklevel=3)
    return result


#: The vehicle models, as the CLI's ``--model`` names them.
MODELS: tuple[str, ...] = tuple(_core.MODELS)


def _default_vehicle(model: str) -> Any:
    """The default vehicle of a model of several corners: ``HalfCar()``, or none (the core's)."""
    return HalfCar() if model == "half-car" else None


def simulate_model(model: str, system: str = _core.DEFAULT_SYSTEM, **kwargs: Any) -> ModelRunResult:
    """Run any model of the registry (``MODELS``) through the door.

    Parameters
    ----------
    model : str
        The model's name, one of ``MODELS``.
    system : str, optional
        The system each corner takes, as :func:`simulate` names it (default: the core's).
    **kwargs
        Any keyword of :func:`simulate`: each corner takes ``law`` and the device keywords it
        fits, ``vehicle`` is a dict of the model's keys (``{"mass": 1200, "front": {"ks1":
        3e4}, "rear_left": {"csh1": 1500}}``), and ``track`` (``"both"``, ``"left"``,
        ``"right"``), ``seat`` and ``seat_y`` apply where the model has them.

    Returns
    -------
    ModelRunResult
        The run, with the model's columns.

    Examples
    --------
    >>> r = simulate_model("full-car", "passive", t_end=1.0)
    >>> r.success, r.columns[0]
    (True, 't_s')
    """
    vehicle = kwargs.pop("vehicle", None)
    keywords, rest = _keywords(system, dict(kwargs), vehicle, model)
    return ModelRunResult(_core.model_run(_config("passive", **rest), keywords))


def _model(model: Any, vehicle: Any) -> str:
    """The model of a run: ``model`` (the quarter car when not given), which a
    :class:`HalfCar` vehicle implies."""
    if model is None:
        if isinstance(vehicle, _core.FullCar):
            return "full-car"
        return "half-car" if isinstance(vehicle, HalfCar) else "quarter-car"
    expected = " or ".join(repr(m) for m in MODELS)
    _instance("model", model, str, expected)
    if model not in MODELS:
        raise ValueError(f"unknown model {model!r}: expected {expected}")
    if model == "half-car" and vehicle is not None and not isinstance(vehicle, HalfCar):
        raise TypeError(f"vehicle: a half car's vehicle is a qvm_rs.HalfCar, got {type(vehicle).__name__}")
    if model != "full-car" and isinstance(vehicle, _core.FullCar):
        raise TypeError(f"vehicle: a {model}'s vehicle is not a qvm_rs.FullCar (or give model='full-car')")
    if model not in ("quarter-car", "half-car") and vehicle is not None and not isinstance(vehicle, (dict, _core.FullCar)):
        raise TypeError(f"vehicle: a {model}'s vehicle is a dict of its keys ({{'mass': 1200, 'front': {{'ks1': 3e4}}}}), "
                        f"got {type(vehicle).__name__}")
    if model == "quarter-car" and isinstance(vehicle, HalfCar):
        raise TypeError("vehicle: a quarter car's vehicle is a qvm_rs.Vehicle, got HalfCar (or give model='half-car')")
    return model


def simulate_many(params: Iterable[dict[str, Any]], *, threads: int | None = None) -> list[SimulationResult]:
    """Run many simulations in parallel.

    Parameters
    ----------
    params : iterable of dict
        One dict per run, each holding the arguments of :func:`simulate`.
    threads : int, optional
        The number of threads (``None``: all cores).

    Returns
    -------
    list of SimulationResult
        The results, in input order; they do not depend on ``threads``.

    Raises
    ------
    ValueError
        For invalid input; the message names the argument.

    Examples
    --------
    >>> rs = simulate_many([{"system": "active"}, {"system": "semi-active", "bs": 2500, "bu": 1400}])
    >>> [r.success for r in rs]
    [True, True]
    """
    params = list(params)
    cfgs = [_config(**p) for p in params]
    out = _core.run_many(cfgs, _threads(threads))
    return [_warned(SimulationResult._from_core(d, p.get("system", _core.DEFAULT_SYSTEM))) for d, p in zip(out, params)]


def objective(system: str = _core.DEFAULT_SYSTEM, bs: float | None = None, bu: float | None = None, *, alpha: float = _ALPHA,
              **kwargs: Any) -> float:
    """Compute the paper's objective of one run (Eq. 24 made precise).

    The objective is ``f = (1/T) int_0^T (z_s''/g)^2 + alpha (z_u''/g)^2 dt``.

    Parameters
    ----------
    system : str, optional
        The system, as :func:`simulate` names it (default: the core's).
    bs, bu : float, optional
        Skyhook gains (N s/m) of Eq. 16; default the paper's best.
    alpha : float, optional
        Weight of the wheel acceleration (default: the core's).
    **kwargs
        Any keyword of :func:`simulate`; a :class:`HalfCar` ``vehicle`` (or another
        ``model``) gives that model's objective, the mean of its axles' (or corners').

    Returns
    -------
    float
        The objective ``f``.

    Raises
    ------
    RuntimeError
        If the simulation fails numerically.

    Examples
    --------
    >>> round(objective("active", 841.0, 2512.0), 4)
    0.4284
    """
    model = _model(kwargs.pop("model", None), kwargs.get("vehicle"))
    if model != "quarter-car":
        vehicle = kwargs.pop("vehicle", None) or _default_vehicle(model)
        return half_car_objective(system, vehicle, bs=bs, bu=bu, alpha=alpha, model=model, **kwargs)
    check_quarter_car(kwargs)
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
    threads: int | None = None,
    lanes: int | str | None = None,
    **kwargs: Any,
) -> np.ndarray:
    """Compute the objective over a grid of skyhook gains.

    A :class:`HalfCar` ``vehicle`` (or ``model="half-car"``) gives the half car's objective,
    both axles taking the gains of each cell.

    Parameters
    ----------
    system : str
        The system, as :func:`simulate` names it.
    bs_values : sequence of float
        The gains ``bs`` (N s/m) of the grid's rows, one-dimensional.
    bu_values : sequence of float
        The gains ``bu`` (N s/m) of the grid's columns, one-dimensional.
    alpha : float, optional
        Weight of the wheel acceleration in the objective.
    threads : int, optional
        The number of threads (``None``: all cores).
    lanes : {"auto", 1, 4, 8}, optional
        ``"auto"`` (the default) or a width: runs the quarter car's runs of the actuator (with
        the skyhook, groundhook, hybrid or LQR law) or of the paper's on-off damper, with no
        lag, several at once in SIMD lanes; every width gives the same bits
        (docs/performance.md).
    **kwargs
        Any keyword of :func:`simulate`.

    Returns
    -------
    numpy.ndarray
        The objective, of shape ``(len(bs_values), len(bu_values))``.

    Raises
    ------
    ValueError
        If ``bs_values`` or ``bu_values`` is not one-dimensional, or for other invalid input.

    Warns
    -----
    RuntimeWarning
        Where cells' simulations failed: those cells are NaN.

    Examples
    --------
    >>> objective_grid("active", [500, 1000], [2000, 2800]).shape
    (2, 2)
    """
    bs = np.asarray(bs_values, dtype=float)
    bu = np.asarray(bu_values, dtype=float)
    if bs.ndim != 1 or bu.ndim != 1:
        raise ValueError("bs_values and bu_values must be one-dimensional")
    model = _model(kwargs.pop("model", None), kwargs.get("vehicle"))
    if model != "quarter-car":
        # Every corner takes the gains of each cell; the objective is the mean of the corners'.
        vehicle = kwargs.pop("vehicle", None) or _default_vehicle(model)
        _no_seat(kwargs, "the grid")
        _no_corner_params(kwargs, "the grid")
        keywords, rest = _keywords(system, dict(kwargs), vehicle, model)
        cfg = _config("passive", alpha=alpha, **rest)
        f, failures = _core.grid(cfg, bs.tolist(), bu.tolist(), _threads(threads), lanes=_lanes(lanes),
                                 keywords=keywords)
    else:
        check_quarter_car(kwargs)
        cfg = _config(system, alpha=alpha, **kwargs)
        f, failures = _core.grid(cfg, bs.tolist(), bu.tolist(), _threads(threads), lanes=_lanes(lanes))
    if failures:
        import warnings

        warnings.warn(f"{failures} grid point(s) failed to simulate and are NaN", RuntimeWarning, stacklevel=2)
    return f


def optimize(
    system: str = _core.DEFAULT_SYSTEM,
    *,
    law: str | None = None,
    alpha: float | None = None,
    start: Sequence[float] | None = None,
    bounds: Sequence[Sequence[float]] | None = None,
    f_tol: float = _HJ["f_tol"],
    step_tol: float = _HJ["step_tol"],
    shrink: float = _HJ["shrink"],
    initial_step: Sequence[float] | None = None,
    max_iterations: int = _HJ["max_iterations"],
    max_evaluations: int = _HJ["max_evaluations"],
    objective: str = "bump",
    **kwargs: Any,
) -> OptimizeResult:
    """Tune a control law's parameters by a Hooke-Jeeves search.

    The search is of the skyhook gains ``(bs, bu)`` within ``bounds``, or of the parameters of
    another ``law`` (in the order :func:`laws` lists them). It stops when the improvement
    between successive base points is below ``f_tol``, when every step is below ``step_tol``
    of its range, or at a cap (then ``success=False``).

    Parameters
    ----------
    system : str, optional
        The system, as :func:`simulate` names it (default: the core's).
    law : str, optional
        The law to tune (:func:`laws`); default the paper's skyhook.
    alpha : float, optional
        Weight of the wheel acceleration in the paper's objective (default: the core's); the
        weighted objective has none, and refuses it.
    start : sequence of float, optional
        The first base point; default the box's centre (Table 2's (2500, 1400)).
    bounds : sequence of (lower, upper), optional
        One ``(lower, upper)`` pair per parameter, by default the law's box (Eq. 25's for the
        skyhook).
    f_tol : float, optional
        The improvement between successive base points below which the search stops (the
        paper's 1e-9).
    step_tol : float, optional
        The step, relative to each parameter's range, below which the search stops.
    shrink : float, optional
        The factor, in (0, 1), by which the steps shrink after a failed exploration.
    initial_step : sequence of float, optional
        The first step of each parameter (default: the core's).
    max_iterations : int, optional
        The cap on the iterations (base moves plus step shrinks).
    max_evaluations : int, optional
        The cap on the objective's evaluations.
    objective : {"bump", "weighted"}, optional
        ``"bump"`` minimises the paper's objective (Eq. 24); ``"weighted"`` minimises the ISO
        2631-1 Wk-weighted RMS body acceleration plus the penalty ``100 max(0, r - 1/3)^2`` on
        the RMS dynamic tire load over the static load ``r``, by default on
        ``Iso8608Road("C", 15.0, 200.0, seed=1)``.
    **kwargs
        Any keyword of :func:`simulate` (road, vehicle, rtol, ...): the simulation's.

    Returns
    -------
    OptimizeResult
        The search's optimum ``x``, its objective ``fun`` and how the search went.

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
    # The weighted objective has no α: one given to it would be ignored.
    if alpha is not None and objective == "weighted":
        raise ValueError("alpha weighs the wheel acceleration in the paper's objective ('bump'); the weighted "
                         "objective (ISO 2631-1 a_w with a road-holding penalty) has none: leave alpha out")
    alpha = _ALPHA if alpha is None else alpha
    model = _model(kwargs.pop("model", None), kwargs.get("vehicle"))
    if model != "quarter-car":
        if objective != "bump":
            raise ValueError(f"objective: a {model} is tuned on the paper's objective ('bump'); "
                             "'weighted' applies to the quarter car")
        vehicle = kwargs.pop("vehicle", None) or _default_vehicle(model)
        options = {"f_tol": float(f_tol), "step_tol": float(step_tol), "shrink": float(shrink),
                       "initial_step": None if initial_step is None else [float(v) for v in initial_step],
                       "max_iterations": int(max_iterations), "max_evaluations": int(max_evaluations)}
        d = optimize_half_car(system, vehicle, start=start, bounds=bounds, options=options, model=model,
                              **({} if law is None else {"law": law}), alpha=alpha, **kwargs)
        d["names"] = tuple(d["names"])
        return OptimizeResult(**{k: v for k, v in d.items() if k not in ("lower", "upper")})
    check_quarter_car(kwargs)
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
    return OptimizeResult(start=tuple(float(v) for v in s), names=tuple(names), **d)


def paper_table2(system: str = _core.DEFAULT_SYSTEM, *, alpha: float = _ALPHA, **kwargs: Any) -> list[OptimizeResult]:
    """Run the paper's Table 2 protocol: :func:`optimize` from its three starts.

    The starts are (0, 0), (2500, 1400) and (5000, 2800) (:data:`TABLE2_STARTS`).

    Parameters
    ----------
    system : str, optional
        The system, as :func:`simulate` names it (default: the core's).
    alpha : float, optional
        Weight of the wheel acceleration in the objective (default: the core's).
    **kwargs
        Any keyword of :func:`optimize` (and so of :func:`simulate`).

    Returns
    -------
    list of OptimizeResult
        One search per start, in the order of the starts.

    Examples
    --------
    >>> rows = paper_table2(max_iterations=2)
    >>> [r.start for r in rows]
    [(0.0, 0.0), (2500.0, 1400.0), (5000.0, 2800.0)]
    """
    return [optimize(system, alpha=alpha, start=s, **kwargs) for s in TABLE2_STARTS]


def compare(*, bs: float | None = None, bu: float | None = None, dt_out: float = _core.COMPARISON_DT_OUT,
            **kwargs: Any) -> list[dict[str, Any]]:
    """Run the paper's section 6 comparison of passive, active and semi-active, per bump.

    ``law=`` runs a law on each controlled system it runs on (the paper's skyhook on the
    other). ``model="half-car"`` (or a :class:`HalfCar` vehicle) compares half cars: the
    seat's, the body's and each wheel's signals, with ``comfort_ok`` at the seat and
    ``front_safety_ok``, ``rear_safety_ok`` (``seat=`` places the seat).

    Parameters
    ----------
    bs, bu : float, optional
        Skyhook gains (N s/m) of the controlled systems; default the paper's best.
    dt_out : float, optional
        The output interval, s (:data:`COMPARISON_DT_OUT`).
    **kwargs
        Any keyword of :func:`simulate`; the device's hardware (a damper's table, a variable
        damper's band, the MR damper) goes to each system's run that has the device.

    Returns
    -------
    list of dict
        Rows with ``signal`` (``body_acceleration``, ``body_velocity``,
        ``body_displacement``, ``tire_force``, each also ``*_rms``; then ``comfort_ok`` and
        ``safety_ok``), ``bump``, the three systems' values and the reductions in percent
        against passive.

    Examples
    --------
    >>> rows = compare()
    >>> rows[0]["signal"], rows[0]["bump"]
    ('body_acceleration', 1)
    """
    system = _comparison_system(kwargs.get("law"))
    model = _model(kwargs.pop("model", None), kwargs.get("vehicle"))
    # One hardware for the three runs: each piece at the runs that have its device.
    hardware = _device_hardware(kwargs)
    if model != "quarter-car":
        vehicle = kwargs.pop("vehicle", None) or _default_vehicle(model)
        keywords, rest = _keywords(system, dict(kwargs, bs=bs, bu=bu, dt_out=dt_out), vehicle, model)
        rows, _windows = _core.compare_systems(_config("passive", **rest), keywords=keywords, **hardware)
        return rows
    check_quarter_car(kwargs)
    rows, _windows = _core.compare_systems(_config(system, bs=bs, bu=bu, dt_out=dt_out, **kwargs), **hardware)
    return rows


def verify(rtols: Sequence[float] = tuple(_core.VERIFICATION_RTOLS), *, vehicle: Vehicle | None = None) -> list[dict[str, float]]:
    """Run the section 3 verification: passive linear under ``0.1 sin(2t)``.

    The runs are checked against the closed form.

    Parameters
    ----------
    rtols : sequence of float, optional
        The solver's relative tolerances, one run each (default: the core's).
    vehicle : Vehicle, optional
        Default Table 1.

    Returns
    -------
    list of dict
        One row per ``rtol``: ``rtol``, the largest errors of the body and the wheel
        (``max_abs_error_body``, ``max_abs_error_wheel``), ``nfev``, and ``success`` with the
        solver's ``message`` (after a numerical failure the errors cover the time reached).

    Examples
    --------
    >>> rows = verify([1e-5, 1e-8])
    >>> rows[1]["max_abs_error_body"] < rows[0]["max_abs_error_body"]
    True
    """
    out = _core.verify([float(r) for r in rtols], vehicle)
    keys = ("rtol", "max_abs_error_body", "max_abs_error_wheel", "nfev", "success", "message")
    return [dict(zip(keys, row)) for row in out]
