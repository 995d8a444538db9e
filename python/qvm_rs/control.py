"""The control laws, the clairvoyant optimum that bounds them, and their comparison."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from . import _core
from ._core import Road, Vehicle
from ._inputs import _ALPHA, _config, _device_hardware, _instance, _number
from ._progress import reporter
from .results import ClairvoyantResult, SemiActiveOptimumResult


def laws() -> list[dict[str, Any]]:
    """List the control laws, with their parameters.

    Returns
    -------
    list of dict
        One dict per law: ``name``, ``summary`` (with its source), ``systems``,
        ``semi_active_device`` and ``parameters`` (``name``, ``unit``, ``lower``, ``upper``,
        ``default``, and ``log_reference``: where not None, tuning searches on
        ``log10(1 + x / log_reference)``).

    Examples
    --------
    >>> [l["name"] for l in laws()][:4]
    ['skyhook', 'paper-clipped', 'groundhook', 'hybrid']
    """
    return _core.laws()


def _travel_limit(travel_limit: Any) -> dict[str, Any]:
    """The core's travel-limit keywords from ``"passive"``, a number of metres or None."""
    if isinstance(travel_limit, str):
        if travel_limit != "passive":
            raise ValueError(f"travel_limit must be 'passive', a number of metres or None, got {travel_limit!r}")
        return {}
    if travel_limit is None:
        return {"unlimited_travel": True}
    return {"travel_limit": _number("travel_limit", travel_limit)}


def _half_car_optimum(vehicle: Any, *, alpha: float, road: Road | None, t_end: float | None, dt: float,
                      travel_limit: Any, contact: bool, force_limit: float | None, device: str,
                      c_min: float | None, c_max: float | None, speed: float | None, progress: Any) -> Any:
    """A half or full car's clairvoyant optimum through the door for vehicle models."""
    from .half_car import _keywords
    from .results import ModelOptimumResult

    if _instance("device", device, str, "'actuator' or 'semi-active'") != "actuator":
        raise ValueError("device: the semi-active optimum is the quarter car's; a half car's optimum is the actuator's")
    for k, val in (("c_min", c_min), ("c_max", c_max)):
        if val is not None:
            raise ValueError(f"{k} sets the variable damper of device='semi-active'; the actuator's optimum has no damper")
    model = "full-car" if isinstance(vehicle, _core.FullCar) else "half-car"
    keywords, rest = _keywords("active", {"speed": speed, "t_end": t_end}, vehicle, model)
    cfg = _config("passive", alpha=alpha, road=road, **rest)
    kw: dict[str, Any] = {"dt": _number("dt", dt), "contact": _instance("contact", contact, bool, "True or False")}
    if force_limit is not None:
        kw["force_limit"] = _number("force_limit", force_limit)
    kw.update(_travel_limit(travel_limit))
    report = reporter(progress, "clairvoyant")
    if report:
        report(0, 1, "solving the half car's QP (Clarabel)")
    d = _core.model_optimum(cfg, keywords=keywords, **kw)
    if report:
        report(1, 1, f"f* = {d['f_star']:.6g}")
    return ModelOptimumResult(d)


def _half_car_laws(vehicle: Any, *, alpha: float, plants: Sequence[str] | None, travel_limit: Any, contact: bool,
                   force_limit: float | None, c_min: float | None, c_max: float | None, c_box_min: float | None,
                   c_box_max: float | None, dt: float, rtol: float | None, atol: float | None,
                   laws: list[str] | None, progress: Any, bump_stop: Any = None,
                   rebound_stop: Any = None) -> list[dict[str, Any]]:
    """The half car's law comparison through the door for vehicle models: each law on both
    axles, on its non-linear plant."""
    from .half_car import _keywords

    if plants is not None and (isinstance(plants, str) or not isinstance(plants, Sequence)):
        raise TypeError(f"plants must be a list of 'linear' and 'non-linear', got {plants!r}")
    if plants is not None and list(plants) != ["non-linear"]:
        raise ValueError(f"invalid plants = {plants!r}: the half car runs on its non-linear elements; "
                         "plants='linear' applies to the quarter car")
    for k, val in (("c_box_min", c_box_min), ("c_box_max", c_box_max)):
        if val is not None:
            raise ValueError(f"invalid {k}: applies to the quarter car, which tunes its semi-active range; the half "
                             "car's semi-active laws run on a fixed range (c_min, c_max)")
    given = {k: v for k, v in (("rtol", rtol), ("atol", atol), ("bump_stop", bump_stop),
                                ("rebound_stop", rebound_stop)) if v is not None}
    keywords, rest = _keywords("passive", given, vehicle)
    cfg = _config("passive", alpha=alpha, **rest)
    kw: dict[str, Any] = {"dt": _number("dt", dt), "contact": _instance("contact", contact, bool, "True or False")}
    for k, val in (("force_limit", force_limit), ("c_min", c_min), ("c_max", c_max)):
        if val is not None:
            kw[k] = _number(k, val)
    kw.update(_travel_limit(travel_limit))
    return _core.model_compare_laws(cfg, keywords=keywords, laws=laws,
                                    progress=reporter(progress, "compare_laws"), **kw)


def clairvoyant(*, vehicle: Vehicle | None = None, alpha: float = _ALPHA, road: Road | None = None,
                t_end: float | None = None, dt: float = _core.CLAIRVOYANT_DT, travel_limit: Any = "passive",
                contact: bool = True, force_limit: float | None = None, device: str = "actuator",
                c_min: float | None = None, c_max: float | None = None, damper_tables: Any = None,
                damper_levels: Any = None, speed: float | None = None, progress: Any = None) -> Any:
    """Solve for the clairvoyant optimum: the best device trajectory with the road known.

    The optimum is on the linear plant (``k_s1``, ``k_t1``) with the road known in advance,
    held over intervals of ``dt``. ``device="actuator"`` (the default) gives the force
    trajectory ``F(t)`` of an ideal actuator, a convex QP whose ``f_star`` no causal law beats
    on that plant (:class:`ClairvoyantResult`). ``device="semi-active"`` gives the damping
    trajectory ``c(t)`` in ``[c_min, c_max]`` of a variable damper, ``D = -c v``, or on a
    measured band (``damper_tables``) the share ``s(t)`` of the band, ``D = -(soft(v) + s
    (hard(v) - soft(v)))``: a non-convex problem solved from constants and from every
    variable-damper law's own command, the achievable semi-active optimum
    (:class:`SemiActiveOptimumResult`).

    Parameters
    ----------
    vehicle : Vehicle, HalfCar or FullCar, optional
        Default Table 1. A :class:`HalfCar` gives the half car's optimum
        (:class:`ModelOptimumResult`): a force at each axle minimising the mean of the axles'
        objectives, each wheel's travel within the limit (``"passive"``: the largest of the
        passive half car's) and its tire pressing on the road. Its replay is on the linear
        plant with the roads eight times finer. A :class:`FullCar` gives the full car's, a
        force at each corner, through the same door (its road on both tracks).
    alpha : float, optional
        Weight of the wheel acceleration in the objective.
    road : Road, optional
        Default :class:`DoubleBump` (the paper's road).
    t_end : float, optional
        The horizon, s (default: as :func:`simulate`'s).
    dt : float, optional
        The interval over which the force or damping is held, s.
    travel_limit : "passive", float or None, optional
        ``"passive"`` (the passive non-linear system's peak travel on the same road, the
        default), a limit in metres, or None.
    contact : bool, optional
        Keep ``F_z >= 0`` at every node.
    force_limit : float, optional
        A bound on the device force, N.
    device : {"actuator", "semi-active"}, optional
        The device optimised; ``"actuator"`` by default.
    c_min, c_max : float, optional
        The semi-active device's range, N s/m (the vehicle's default range where not given).
    damper_tables : sequence, optional
        The semi-active device as a measured band, two or more damper tables soft to hard
        (each as :func:`simulate`'s ``damper_table`` takes one), in place of the range: any
        force between its softest and hardest curves.
    damper_levels : sequence of float, optional
        Refused beside the band (the optimum's command is the band's share; nothing reads the
        levels); a keyword for symmetry with :func:`simulate`.
    speed : float, optional
        A half or full car's speed (m/s), which drives a road given in time.
    progress : bool or callable, optional
        ``True`` puts a line on stderr as the solve starts and ends (a callable
        ``progress(done, total, what)`` receives both instead): on a long road it takes
        minutes.

    Returns
    -------
    ClairvoyantResult or SemiActiveOptimumResult or ModelOptimumResult
        The actuator's optimum, the semi-active optimum, or a half or full car's optimum.

    Raises
    ------
    ValueError
        For a set of limits that no force meets (the message names them), or other invalid
        input.

    Examples
    --------
    >>> r = clairvoyant()
    >>> round(r.f_star, 4), abs(r.linear_replay["f"] / r.f_star - 1) < 1e-3
    (0.0611, True)
    """
    band = {k: v for k, v in (("damper_tables", damper_tables), ("damper_levels", damper_levels)) if v is not None}
    if band and (device != "semi-active" or isinstance(vehicle, (_core.HalfCar, _core.FullCar))):
        name = next(iter(band))
        raise ValueError(f"invalid {name}: a measured band is the variable damper of device='semi-active' on the "
                         "quarter car; the actuator's optimum and a half or full car's have none")
    if isinstance(vehicle, (_core.HalfCar, _core.FullCar)):
        return _half_car_optimum(vehicle, alpha=alpha, road=road, t_end=t_end, dt=dt, travel_limit=travel_limit,
                                 contact=contact, force_limit=force_limit, device=device, c_min=c_min, c_max=c_max,
                                 speed=speed, progress=progress)
    if speed is not None:
        raise ValueError("invalid speed: applies to a half car, whose rear wheel follows; give vehicle=qvm_rs.HalfCar(...)")
    kw: dict[str, Any] = {"alpha": _number("alpha", alpha), "dt": _number("dt", dt),
                          "contact": _instance("contact", contact, bool, "True or False")}
    if vehicle is not None:
        kw["vehicle"] = _instance("vehicle", vehicle, Vehicle, "a qvm_rs.Vehicle")
    if road is not None:
        kw["road"] = _instance("road", road, Road, "a qvm_rs road (DoubleBump, Sine, ...)")
    if t_end is not None:
        kw["t_end"] = _number("t_end", t_end)
    if force_limit is not None:
        kw["force_limit"] = _number("force_limit", force_limit)
    kw.update(_travel_limit(travel_limit))
    v = vehicle if vehicle is not None else Vehicle()
    device = _instance("device", device, str, "'actuator' or 'semi-active'")
    report = reporter(progress, "clairvoyant")
    if device == "semi-active":
        for k, val in (("c_min", c_min), ("c_max", c_max)):
            if val is not None:
                kw[k] = _number(k, val)
        kw.update(_device_hardware(band))
        if report:
            report(0, 1, "searching the damping (augmented Lagrangian from every start)")
        d = _core.clairvoyant_semi_active(**kw)
        if report:
            report(1, 1, f"f = {d['f']:.6g}")
        d["body_acceleration"] = (-v.ks1 * d["suspension_travel"] + d["force"]) / v.ms
        return SemiActiveOptimumResult(**d)
    if device != "actuator":
        raise ValueError(f"device must be 'actuator' or 'semi-active', got {device!r}")
    for k, val in (("c_min", c_min), ("c_max", c_max)):
        if val is not None:
            raise ValueError(f"{k} sets the variable damper of device='semi-active'; the actuator's optimum has no damper")
    if report:
        report(0, 1, "solving the QP (Clarabel)")
    d = _core.clairvoyant(**kw)
    if report:
        report(1, 1, f"f* = {d['f_star']:.6g}")
    force = np.append(d["force"], d["force"][-1])
    d["body_acceleration"] = (-v.ks1 * d["suspension_travel"] + force) / v.ms
    return ClairvoyantResult(**d)


def _comparison_system(law: str | None) -> str:
    """The controlled system a multi-system comparison checks its settings on: semi-active
    where the law runs there (so that the damper range applies), else active."""
    if law is None:
        return "semi-active"
    info = next((l for l in laws() if l["name"] == str(law).replace("_", "-")), None)
    return "semi-active" if info is None or "semi-active" in info["systems"] else "active"


def compare_laws(*, alpha: float = _ALPHA, vehicle: Vehicle | _core.HalfCar | None = None, plants: Sequence[str] | None = None,
                 travel_limit: Any = "passive", contact: bool = True, force_limit: float | None = None,
                 c_min: float | None = None, c_max: float | None = None, c_box_min: float | None = None,
                 c_box_max: float | None = None, dt: float = _core.CLAIRVOYANT_DT,
                 rtol: float | None = None, atol: float | None = None, laws: Sequence[str] | None = None,
                 progress: Any = None, bump_stop: Any = None, rebound_stop: Any = None,
                 damper_tables: Any = None, damper_levels: Any = None) -> list[dict[str, Any]]:
    """Tune every control law on the paper's double bump like for like (``qvm-cli controllers``).

    One row per law, system and plant, against passive on the same plant and the clairvoyant
    optimum. Every law is tuned (Hooke-Jeeves from its box's corners, centre and defaults)
    under the bound's limits: ``travel_limit``, ``contact`` and ``force_limit``.

    Parameters
    ----------
    alpha : float, optional
        Weight of the wheel acceleration in the objective.
    vehicle : Vehicle or HalfCar, optional
        Default Table 1. A :class:`HalfCar` runs each law on both axles through the door for
        vehicle models (``qvm-cli controllers --model half-car``): on its non-linear plant,
        the parameters per axle (``front_bs``), the semi-active laws on a fixed range
        (``c_min``, ``c_max``), against its own clairvoyant optimum.
    plants : list of str, optional
        ``"linear"`` (``k_s1``, ``c_sh1``, ``k_t1``, where the optimum is a proven bound) and
        ``"non-linear"``, both by default.
    travel_limit : "passive", float or None, optional
        ``"passive"`` (the passive non-linear peak travel on the bump, by default), metres, or
        None.
    contact : bool, optional
        Keep ``F_z >= 0``.
    force_limit : float, optional
        A bound on the device force, N.
    c_min, c_max : float, optional
        Fix the variable damper's range (N s/m) instead of tuning it.
    c_box_min, c_box_max : float, optional
        Every semi-active law but the paper's own skyhook runs on the same variable damper and
        tunes its range within ``[c_box_min, c_box_max]`` (by default ``c_sh1 / 10`` to
        ``5 c_sh1``).
    dt : float, optional
        The interval over which both optima (the active one and the semi-active one, started
        from every semi-active row's ``c(t)``) hold their force or damping, s.
    rtol, atol : float, optional
        Solver settings (scipy's meaning).
    laws : list of str, optional
        The laws compared (names, as :func:`laws` lists them), every law by default.
    progress : bool or callable, optional
        ``True`` keeps a line on stderr up to date as the rows are done (a callable
        ``progress(done, total, what)`` receives each instead).
    bump_stop, rebound_stop : optional
        End stops, as :func:`simulate` takes them, fitted to every run; the stops are then the
        rattle space: the optima keep inside their free travel, each side its own stop's gap
        (``-bump gap <= z_s - z_u <= rebound gap``), the laws' runs meet the stops themselves,
        and a ``travel_limit`` in metres is refused.
    damper_tables, damper_levels : optional
        A measured band (as :func:`simulate` takes it) as every semi-active law's damper, in
        place of a range: the laws tune their own parameters alone, and the semi-active
        optimum is the band's (its trajectory's ``damping`` the band's share); a range, its
        box or levels beside it are refused (nothing reads the command).

    Returns
    -------
    list of dict
        Each row has ``parameters`` (a dict, with the range as ``c_min`` and ``c_max``, none
        on a band),
        ``at_edge`` (the tuned parameters on an edge of their box), ``f``, ``gap_closed`` (the
        share of the passive-to-optimum gap, ``(f_passive - f) / (f_passive - f*)``), the
        peaks, ``min_contact_force_N``, the device's energies, ``active_constraints`` (the
        limits within 1 % of binding) and ``a_w_m_s2`` on the default ISO 8608 road (None,
        with a ``note``, where it does not apply). The semi-active optimum's row also holds
        its ``trajectory`` (per node ``t``, ``damping``, ``force``, ``body_acceleration``,
        ``suspension_travel``). A half car's rows have ``max_suspension_travel_m``,
        ``min_contact_force_N`` and ``peak_device_force_N`` over both axles and ``feasible``.

    Raises
    ------
    TypeError
        For ``laws`` or ``plants`` that are not lists of names, or another argument of the
        wrong type.
    ValueError
        For invalid input; the message names the argument.

    Examples
    --------
    Passive and both optima alone, with no limits, on intervals of 10 ms:

    >>> rows = compare_laws(laws=[], plants=["linear"], dt=0.01, travel_limit=None, contact=False)
    >>> [r["law"] for r in rows]
    ['passive', 'clairvoyant-semi-active', 'clairvoyant']
    >>> round(rows[0]["f"], 4), round(rows[-1]["gap_closed"], 4)
    (0.5203, 1.0)
    """
    if laws is not None:
        if isinstance(laws, str) or not isinstance(laws, Sequence) or not all(isinstance(n, str) for n in laws):
            raise TypeError(f"laws must be a list of law names, got {laws!r}")
        laws = list(laws)
    band = {k: v for k, v in (("damper_tables", damper_tables), ("damper_levels", damper_levels)) if v is not None}
    if band and isinstance(vehicle, _core.HalfCar):
        raise ValueError(f"invalid {next(iter(band))}: the half car's comparison runs its semi-active laws on a range "
                         "(c_min, c_max); a measured band is compared on the quarter car")
    if isinstance(vehicle, _core.HalfCar):
        return _half_car_laws(vehicle, alpha=alpha, plants=plants, travel_limit=travel_limit, contact=contact,
                              force_limit=force_limit, c_min=c_min, c_max=c_max, c_box_min=c_box_min,
                              c_box_max=c_box_max, dt=dt, rtol=rtol, atol=atol, laws=laws, progress=progress,
                              bump_stop=bump_stop, rebound_stop=rebound_stop)
    kw: dict[str, Any] = {"alpha": alpha, "vehicle": vehicle, "rtol": rtol, "atol": atol,
                          "bump_stop": bump_stop, "rebound_stop": rebound_stop}
    cfg = _config("semi-active", **{k: v for k, v in kw.items() if v is not None})
    setup: dict[str, Any] = {"contact": _instance("contact", contact, bool, "True or False"),
                             "dt": _number("dt", dt), **_travel_limit(travel_limit)}
    if plants is not None:
        if isinstance(plants, str) or not all(isinstance(p, str) for p in plants):
            raise TypeError(f"plants must be a list of 'linear' and 'non-linear', got {plants!r}")
        setup["plants"] = list(plants)
    for k, v in (("force_limit", force_limit), ("c_min", c_min), ("c_max", c_max),
                 ("c_box_min", c_box_min), ("c_box_max", c_box_max)):
        if v is not None:
            setup[k] = _number(k, v)
    return _core.compare_laws(cfg, laws=laws, progress=reporter(progress, "compare_laws"), **setup,
                              **_device_hardware(band))
