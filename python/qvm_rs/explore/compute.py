"""What the explorer shows for one page's settings: the design's time responses against passive,
its objective, ISO 2631-1 ``a_w`` and share of the gap to the clairvoyant optimum, and the law's
Pareto front. Runs that do not change with a law's slider (passive, the bound, the front) are
computed once per key and kept."""

from __future__ import annotations

import itertools
import threading
import time
from collections import OrderedDict
from typing import Any, Callable

import numpy as np

from ..analysis import comfort
from ..api import simulate
from ..control import clairvoyant
from ..sweeps import sweep
from .settings import DT_OUT, Settings, options

#: Plotted points per trace at most: longer traces keep each bucket's min and max.
MAX_POINTS = 800

#: Results kept at most (passive runs, bounds, fronts), the least recently used dropped first.
KEPT = 256

#: Sweep points of a law's Pareto front at most, per model (the half car costs about 4x a
#: quarter car's run, the full car about 15x).
FRONT_POINTS = {"quarter-car": 400, "half-car": 150, "full-car": 60}

#: The full car's corners, as its columns name them.
CORNERS = ("front_left", "front_right", "rear_left", "rear_right")

#: The sweep metrics of the front's two objectives, each minimised: ISO 2631-1 ``a_w`` and the
#: tire-load ratio (on the half car, per axle: the worse one counts).
FRONT_METRICS = ("a_w", "tire_load_ratio")


def decimated(t: np.ndarray, y: np.ndarray, most: int = MAX_POINTS) -> tuple[list[float], list[float]]:
    """``(t, y)`` with at most ``most`` points: each of ``most // 2`` equal buckets keeps its
    minimum and maximum, in time order, so that no peak is lost."""
    n = len(t)
    if n <= most:
        return t.tolist(), y.tolist()
    buckets = most // 2
    k = -(-n // buckets)
    padded = np.concatenate([y, np.full(buckets * k - n, y[-1])]).reshape(buckets, k)
    base = np.arange(buckets)[:, None] * k
    pair = np.sort(np.column_stack([padded.argmin(axis=1), padded.argmax(axis=1)]), axis=1) + base
    sel = np.unique(np.minimum(pair.ravel(), n - 1))
    return t[sel].tolist(), y[sel].tolist()


def non_dominated(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Indices of the points that no other point beats in both ``x`` and ``y`` (both minimised),
    ordered by ``x``; NaN points are left out."""
    ok = np.flatnonzero(np.isfinite(x) & np.isfinite(y))
    order = ok[np.lexsort((y[ok], x[ok]))]
    keep, best = [], np.inf
    for i in order:
        if y[i] < best:
            keep.append(i)
            best = y[i]
    return np.asarray(keep, dtype=int)


def _series(r: Any, name: str) -> np.ndarray:
    """Signal ``name`` of a run: an attribute, or a column of a model's run (``ModelRunResult``)."""
    if hasattr(r, "columns") and not hasattr(r, name):
        return np.asarray(r.values[:, list(r.columns).index(name)])
    return np.asarray(getattr(r, name))


def objective_of(r: Any) -> float:
    """A run's objective: its attribute, or a model's run's report."""
    return float(r.objective) if hasattr(r, "objective") else float(r.report["run"]["objective"])


def _panels(s: Settings, design: Any, passive: Any) -> list[dict[str, Any]]:
    """The time responses: body (or seat) acceleration, travel and tire force, design and passive."""
    if s.model == "full-car":
        rows = [("Seat acceleration", "m/s²", ["seat_acceleration_m_s2"]),
                ("Suspension travel", "m", [f"{c}_suspension_travel_m" for c in CORNERS]),
                ("Tire force", "N", [f"{c}_tire_force_N" for c in CORNERS])]
    elif s.model == "half-car":
        rows = [("Seat acceleration", "m/s²", ["seat_acceleration"]),
                ("Suspension travel", "m", ["front_suspension_travel", "rear_suspension_travel"]),
                ("Tire force", "N", ["front_tire_force", "rear_tire_force"])]
    else:
        rows = [("Body acceleration", "m/s²", ["body_acceleration"]),
                ("Suspension travel", "m", ["suspension_travel"]),
                ("Tire force", "N", ["tire_force"])]
    panels = []
    for title, unit, names in rows:
        traces = []
        for label, r in (("design", design), ("passive", passive)):
            for name in names:
                x, y = decimated(np.asarray(r.t), _series(r, name))
                side = ""
                if len(names) > 1:
                    side = next((c.replace("_", " ") for c in CORNERS if name.startswith(c)), name.split("_")[0])
                traces.append({"name": f"{label} {side}".strip(), "role": label, "x": x, "y": y})
        panels.append({"title": title, "unit": unit, "traces": traces})
    return panels


def _a_w(s: Settings, r: Any) -> float:
    """ISO 2631-1 ``a_w`` (Wk) of the body (quarter car) or the seat (half and full car), m/s²."""
    if s.model == "full-car":
        return float(r.report["seat"]["a_w_vertical_m_s2"])
    return float(r.seat["a_w_vertical"]) if s.model == "half-car" else float(comfort(r)["a_w"])


def _road_holding(metrics: dict[str, np.ndarray], model: str) -> np.ndarray:
    """The front's second objective: the tire-load ratio (the worst corner's on the half and
    full car)."""
    corners = [k for k in metrics if k.endswith("_tire_load_ratio")]
    if model != "quarter-car":
        return np.max(np.column_stack([metrics[k] for k in corners]), axis=1)
    return np.asarray(metrics["tire_load_ratio"])


def _axis(p: dict[str, Any], n: int) -> list[float]:
    """``n`` values of a law parameter over its bounds: log spaced where it has a log reference
    (with the lower bound first where that is below the reference)."""
    lo, hi, ref = p["lower"], p["upper"], p["log_reference"]
    if ref is None:
        return np.linspace(lo, hi, n).tolist()
    start = max(lo, ref)
    values = np.geomspace(start, hi, n - 1 if lo < start else n).tolist()
    return ([lo] if lo < start else []) + values


def _sweep_run(s: Settings) -> dict[str, Any]:
    kw = s.keywords()
    if s.model != "full-car":  # a HalfCar vehicle implies its model; the full car's is named
        kw.pop("model", None)
    for name, _ in s.params:
        kw.pop(name)
    kw["system"] = s.system
    return kw


class Explorer:
    """The explorer's computations, with the runs that a law's slider does not change kept.

    Each method takes a page's settings as the page sends them (a dict, checked by
    :meth:`Settings.parse <qvm_rs.explore.Settings.parse>`) and returns a JSON-ready dict.

    Methods
    -------
    run(settings)
        A slider's move: the design's time responses against passive, ``f`` (and ``f_text``, as
        shown), ``a_w``, its point on the front, and the settings as ``command`` and ``python``.
    bound(settings)
        ``f_star``, the clairvoyant optimum, once per road and vehicle (seconds).
    front(settings)
        The law's Pareto front and the sweep's points, once per law, road and vehicle.

    Examples
    --------
    >>> import qvm_rs
    >>> out = Explorer().run({"system": "active", "params": {"bs": 900.0}})
    >>> out["f_text"] == f"{qvm_rs.objective('active', bs=900.0):.6g}"
    True
    """

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._cache: OrderedDict[tuple[Any, ...], Any] = OrderedDict()
        self._busy: dict[tuple[Any, ...], threading.Event] = {}

    def _once(self, key: tuple[Any, ...], make: Callable[[], Any]) -> Any:
        """``make()`` computed once per ``key``; concurrent callers wait for the first."""
        with self._lock:
            if key in self._cache:
                self._cache.move_to_end(key)
                return self._cache[key]
            event = self._busy.get(key)
            owner = event is None
            if owner:
                event = self._busy[key] = threading.Event()
        assert event is not None
        if not owner:
            event.wait()
            return self._once(key, make)
        value: Any = None
        try:
            value = make()
        except (ValueError, TypeError, RuntimeError) as e:  # kept too: the same key fails the same way
            value = e
        finally:
            # Whatever happened, the waiters are released; an unexpected error keeps nothing.
            with self._lock:
                if value is not None:
                    self._cache[key] = value
                    while len(self._cache) > KEPT:
                        self._cache.popitem(last=False)
                del self._busy[key]
            event.set()
        return value

    def _passive(self, s: Settings) -> Any:
        p = s.passive()
        return self._once(("passive",) + s.bound_key(), lambda: simulate(p.system, **p.keywords()))

    def _point(self, s: Settings) -> dict[str, float] | None:
        """The design's front metrics, from the same sweep as the front's points."""
        params = s.law_parameters()
        run = _sweep_run(s)
        if params:
            given = dict(s.params)
            point = {p["name"]: given.get(p["name"], p["default"]) for p in params}
        elif s.c_range is not None:
            run.pop("c_min", None), run.pop("c_max", None)
            point = dict(zip(("c_min", "c_max"), s.c_range))
        else:
            return None
        m = sweep([point], FRONT_METRICS, **run).metrics
        return {"a_w": float(m["a_w"][0]), "road_holding": float(_road_holding(m, s.model)[0])}

    def run(self, settings: dict[str, Any]) -> dict[str, Any]:
        """The design's time responses and metrics; a ``ValueError`` names a bad setting."""
        start = time.perf_counter()
        s = Settings.parse(settings)
        design = simulate(s.system, **s.keywords())
        passive = self._passive(s)
        if isinstance(passive, Exception):
            raise passive
        f, f_passive = objective_of(design), objective_of(passive)
        out: dict[str, Any] = {
            "success": bool(design.success), "message": str(design.message),
            # A failed run's objective is of its partial trajectory: shown as n/a.
            "f": f, "f_text": f"{f:.6g}" if design.success else "n/a", "f_passive": f_passive,
            "f_passive_text": f"{f_passive:.6g}",
            "a_w": _a_w(s, design) if design.success else None,
            "a_w_passive": _a_w(s, passive),
            "panels": _panels(s, design, passive),
            "command": s.command(), "python": s.python(),
            "bound_key": repr(s.bound_key()), "front_key": repr(s.front_key()),
        }
        out["a_w_text"] = f"{out['a_w']:.4g}" if out["a_w"] is not None else "n/a"
        out["point"] = self._point(s) if design.success else None
        out["compute_ms"] = 1e3 * (time.perf_counter() - start)
        return out

    def bound(self, settings: dict[str, Any]) -> dict[str, Any]:
        """The clairvoyant optimum ``f*`` (ideal actuator, linear plant, the passive travel) on
        the page's road and vehicle, once per road and vehicle."""
        s = Settings.parse(settings)

        def make() -> float:
            kw = s.keywords()
            return float(clairvoyant(vehicle=s.vehicle_object(), road=kw.get("road")).f_star)

        f_star = self._once(("bound",) + s.bound_key(), make)
        if isinstance(f_star, Exception):
            return {"f_star": None, "note": f"no bound: {f_star}"}
        return {"f_star": f_star}

    def front(self, settings: dict[str, Any]) -> dict[str, Any]:
        """The law's Pareto front in (``a_w``, tire-load ratio) over its parameters (or over the
        damper range for a law without any), from a sweep kept per road, vehicle and law."""
        s = Settings.parse(settings)
        if s.law is None:
            return {"points": [], "front": [], "note": f"a {s.system} system has no law to tune"}

        def make() -> dict[str, Any]:
            run = _sweep_run(s)
            most = FRONT_POINTS[s.model]
            params = s.law_parameters()
            if params:
                n = max(3, int(most ** (1 / len(params))))
                axes = {p["name"]: _axis(p, n) for p in params}
                grid = [dict(zip(axes, v)) for v in itertools.product(*axes.values())]
                names = list(axes)
            elif s.c_range is not None:
                run.pop("c_min", None), run.pop("c_max", None)
                n = int(most ** 0.5)
                box = options()["damper_range"]
                values = np.geomspace(box["lower"], box["upper"], n).tolist()
                grid = [{"c_min": a, "c_max": b} for a in values for b in values if a <= b]
                names = ["c_min", "c_max"]
            else:
                return {"points": [], "front": [], "note": "the law has nothing to tune"}
            m = sweep(grid, FRONT_METRICS, **run).metrics
            x, y = np.asarray(m["a_w"]), _road_holding(m, s.model)
            keep = non_dominated(x, y)
            finite = np.isfinite(x) & np.isfinite(y)
            return {"axes": names,
                    "points": {"a_w": x[finite].tolist(), "road_holding": y[finite].tolist()},
                    "front": {"a_w": x[keep].tolist(), "road_holding": y[keep].tolist(),
                              "params": [grid[i] for i in keep]},
                    "failed": int((~finite).sum()), "size": len(grid), "ran": int(finite.sum())}

        front = self._once(("front",) + s.front_key(), make)
        if isinstance(front, Exception):
            return {"points": [], "front": [], "note": f"no front: {front}"}
        return front


__all__ = ["DT_OUT", "Explorer", "decimated", "non_dominated"]
