"""The explorer's settings: what its controls offer (read from the registries of qvm_rs), one
page's settings checked into the keywords of :func:`qvm_rs.simulate`, and those settings written
out as the exact ``qvm-cli`` command and ``qvm_rs`` call."""

from __future__ import annotations

import functools
import itertools
import shlex
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import _core
from ..api import MODELS, SYSTEMS
from ..control import laws
from ..roads import roads

#: The models the explorer offers: every model of the registry (``qvm_rs.MODELS``).
EXPLORER_MODELS: tuple[str, ...] = tuple(MODELS)

#: The systems it offers: all but the printed sign of Eq. 18, which is unstable.
EXPLORER_SYSTEMS: tuple[str, ...] = tuple(s for s in SYSTEMS if s != "active-printed-sign")

#: The output interval of every run, s: ISO 2631-1's Wk needs at most 4 ms.
DT_OUT = 0.004

#: An ISO 8608 road's length, m: shorter than the registry's 500 m so that its clairvoyant bound
#: and Pareto sweep take seconds rather than minutes.
ISO_LENGTH = 100.0

#: The ISO 8608 classes offered (F to H lift the paper's wheel off most roads).
ISO_CLASSES = ("A", "B", "C", "D", "E")

#: The span of a vehicle slider, as factors of the parameter's Table 1 value.
VEHICLE_SPAN = (0.5, 2.0)

#: The span of the damper range's sliders, as factors of the default range's ends.
RANGE_SPAN = (0.1, 2.5)


def _round4(x: float) -> float:
    """``x`` to four significant digits, as the page's sliders give values."""
    return float(f"{x:.4g}")


def _law_table() -> dict[str, dict[str, Any]]:
    return {law["name"]: law for law in laws()}


def _variable_damper(law: dict[str, Any]) -> bool:
    """Whether a law's semi-active device is the variable damper (whose range applies)."""
    return law["semi_active_device"].startswith("variable damper")


def options() -> dict[str, Any]:
    """Everything the page's controls offer, with bounds and defaults read from qvm_rs."""
    vehicle = _core.Vehicle()
    iso = next(r for r in roads() if r["name"] == "iso8608")
    iso_params = {p["name"]: p for p in iso["parameters"]}
    c_min, c_max = vehicle.damper_range
    return {
        "models": list(EXPLORER_MODELS),
        "systems": list(EXPLORER_SYSTEMS),
        "default_system": _core.DEFAULT_SYSTEM,
        "laws": [{**law, "variable_damper": _variable_damper(law)} for law in laws()],
        "default_law": _core.DEFAULT_LAW,
        "damper_range": {"c_min": c_min, "c_max": c_max, "lower": _round4(c_min * RANGE_SPAN[0]),
                         "upper": _round4(c_max * RANGE_SPAN[1]), "unit": "N s/m"},
        # Which corner keys each run reads, by model, system and law ("" without one): a slider
        # that neither the design's run nor its passive reference reads is not offered.
        "reads": {model: {system: {name: list(reads(model, system, name or None)) for name in
                                   ([law["name"] for law in laws() if system in law["systems"]]
                                    if system in ("active", "semi-active") else [""])}
                          for system in EXPLORER_SYSTEMS} for model in EXPLORER_MODELS},
        "body": {model: [{"name": n, "default": d, "unit": u, "lower": _round4(d * VEHICLE_SPAN[0]),
                          "upper": _round4(d * VEHICLE_SPAN[1])} for n, d, u in body_keys(model)]
                 for model in EXPLORER_MODELS},
        "vehicle": {model: [{"name": n, "default": getattr(vehicle, n), "unit": dict(_core.Vehicle.units())[n],
                             **dict(zip(("lower", "upper"), _vehicle_span(n)))}
                            for n in corner_keys(model)]
                    for model in EXPLORER_MODELS},
        "roads": {
            "kinds": ["double-bump", "iso8608"],
            "classes": list(ISO_CLASSES),
            "default_class": "C",
            "speed": {"default": iso_params["speed"]["default"], "lower": SPEED[0], "upper": SPEED[1], "unit": "m/s"},
            "length": {"default": ISO_LENGTH, "lower": LENGTH[0], "upper": LENGTH[1], "unit": "m"},
            "seed": {"default": int(iso_params["seed"]["default"])},
        },
    }


def _iso_span(name: str) -> tuple[float, float]:
    p = next(p for r in roads() if r["name"] == "iso8608" for p in r["parameters"] if p["name"] == name)
    return p["span"]


#: The ISO road's speed and length that the sliders span, m/s and m (the registry's speeds; the
#: lengths up to 300 m, so that the road's bound and front take seconds).
SPEED = _iso_span("speed")
LENGTH = (20.0, 300.0)


def _vehicle_span(name: str) -> tuple[float, float]:
    value = getattr(_core.Vehicle(), name)
    return _round4(value * VEHICLE_SPAN[0]), _round4(value * VEHICLE_SPAN[1])


def _within(where: str, value: float, span: tuple[float, float]) -> float:
    if not span[0] <= value <= span[1]:
        raise ValueError(f"{where}: {value} is outside the explorer's range [{span[0]}, {span[1]}]")
    return value


def corner_keys(model: str) -> list[str]:
    """The vehicle keys a model's sliders set at every corner: Table 1's, but a half or full
    car's sprung mass, which is its body's (``mass``, ``a``, ``b``: a vehicle file's keys)."""
    names = list(_core.Vehicle().field_names())
    return names if model == "quarter-car" else [n for n in names if n != "ms"]


@functools.cache
def reads(model: str, system: str, law: str | None) -> tuple[str, ...]:
    """The corner keys that a run of ``system`` and ``law`` on ``model`` reads (the core's own
    list, as a sweep checks its axes): a linear system reads the linear elements, an actuator no
    damper, and so on."""
    from ..sweeps import _base

    run: dict[str, Any] = {"system": system, **({"law": law} if law else {})}
    if model == "half-car":
        run["vehicle"] = _core.HalfCar()
    elif model != "quarter-car":
        run["model"] = model
    cfg, given, road = _base(run)
    read = _core.sweep_check(cfg, ["alpha"], [np.array([_core.DEFAULT_ALPHA])], given=given, road=road)
    return tuple(k for k in corner_keys(model) if k in read)


@functools.cache
def body_keys(model: str) -> tuple[tuple[str, float, str], ...]:
    """A model's body keys with their defaults and units, as the core lists its vehicle's
    parameters (none for the quarter car). Keys whose default is 0 (the full car's anti-roll
    bars and their play) have no span of factors, so they are not offered."""
    if model == "quarter-car":
        return ()
    from ..api import _config
    from ..half_car import _keywords

    vehicle = _core.HalfCar() if model == "half-car" else _core.FullCar()
    keywords, rest = _keywords("passive", {}, vehicle, model)
    listed = _core.model_parameters(_config("passive", **rest), keywords)
    body = list(itertools.takewhile(lambda p: p[0] != "seat", listed))
    return tuple(p for p in body if p[1] != 0.0)


def _number(where: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise TypeError(f"{where}: expected a number, got {value!r}")
    return float(value)


def _choice(where: str, value: Any, allowed: Any) -> str:
    if value not in allowed:
        raise ValueError(f"{where}: expected one of {', '.join(map(str, allowed))}, got {value!r}")
    return str(value)


def _unknown(where: str, given: dict[str, Any], allowed: Any) -> None:
    extra = sorted(set(given) - set(allowed))
    if extra:
        raise ValueError(f"{where}: {', '.join(extra)} {'does' if len(extra) == 1 else 'do'} not apply here (expected any of "
                         f"{', '.join(sorted(allowed)) or 'none'})")


@dataclass(frozen=True)
class Road:
    """The road of a page: the paper's double bump, or an ISO 8608 road."""

    kind: str = "double-bump"
    road_class: str = "C"
    speed: float = 15.0
    length: float = ISO_LENGTH
    seed: int = 1

    @staticmethod
    def parse(d: dict[str, Any]) -> Road:
        kind = _choice("road.kind", d.get("kind", "double-bump"), ("double-bump", "iso8608"))
        if kind == "double-bump":
            _unknown("road", d, ("kind",))
            return Road()
        _unknown("road", d, ("kind", "class", "speed", "length", "seed"))
        seed = d.get("seed", 1)
        if isinstance(seed, float) and seed.is_integer():
            seed = int(seed)
        if isinstance(seed, bool) or not isinstance(seed, int):
            raise TypeError(f"road.seed: expected an integer, got {seed!r}")
        if seed < 0:
            raise ValueError(f"road.seed: expected a non-negative integer, got {seed}")
        return Road(kind, _choice("road.class", d.get("class", "C"), ISO_CLASSES),
                    _within("road.speed", _number("road.speed", d.get("speed", 15.0)), SPEED),
                    _within("road.length", _number("road.length", d.get("length", ISO_LENGTH)), LENGTH), seed)

    def build(self) -> Any:
        if self.kind == "double-bump":
            return None
        return _core.Iso8608Road(self.road_class, self.speed, self.length, seed=self.seed)

    def python(self) -> str | None:
        if self.kind == "double-bump":
            return None
        return f"qvm_rs.Iso8608Road({self.road_class!r}, {self.speed!r}, {self.length!r}, seed={self.seed})"

    def flags(self) -> list[str]:
        if self.kind == "double-bump":
            return []
        return ["--road", "iso8608", "--class", self.road_class, "--speed", repr(self.speed),
                "--length", repr(self.length), "--seed", str(self.seed)]

    def sweep_key(self) -> tuple[Any, ...]:
        return (self.kind, self.road_class, self.speed, self.length, self.seed)


@dataclass(frozen=True)
class Settings:
    """One page's settings, checked: each value applies to the run, or parsing refuses it."""

    model: str = "quarter-car"
    system: str = "active"
    law: str | None = None
    params: tuple[tuple[str, float], ...] = ()
    c_range: tuple[float, float] | None = None
    c_given: tuple[str, ...] = ()
    road: Road = field(default_factory=Road)
    vehicle: tuple[tuple[str, float], ...] = ()
    body: tuple[tuple[str, float], ...] = ()

    @staticmethod
    def parse(d: dict[str, Any]) -> Settings:
        """Settings from the page's JSON; a ``ValueError`` names the field that does not apply."""
        if not isinstance(d, dict):
            raise TypeError("settings: expected a JSON object")
        _unknown("settings", d, ("model", "system", "law", "params", "c_min", "c_max", "road", "vehicle", "body"))
        model = _choice("model", d.get("model", "quarter-car"), EXPLORER_MODELS)
        system = _choice("system", d.get("system", _core.DEFAULT_SYSTEM), EXPLORER_SYSTEMS)
        table = _law_table()
        law_name = d.get("law")
        params: dict[str, float] = {}
        c_range, c_given = None, ()
        if system in ("active", "semi-active"):
            runs_on = [n for n, law in table.items() if system in law["systems"]]
            law_name = _choice("law", law_name if law_name is not None else _core.DEFAULT_LAW, runs_on)
            law = table[law_name]
            allowed = {p["name"]: p for p in law["parameters"]}
            given = d.get("params") or {}
            _unknown(f"params of {law_name}", given, allowed)
            for name, value in given.items():
                v = _number(f"params.{name}", value)
                lo, hi = allowed[name]["lower"], allowed[name]["upper"]
                if not lo <= v <= hi:
                    raise ValueError(f"params.{name}: {v} is outside the law's bounds [{lo}, {hi}]")
                params[name] = v
            if system == "semi-active" and _variable_damper(law):
                c_min, c_max = _core.Vehicle().damper_range
                lo, hi = _number("c_min", d.get("c_min", c_min)), _number("c_max", d.get("c_max", c_max))
                if not 0 <= lo <= hi:
                    raise ValueError(f"c_min, c_max: need 0 <= c_min <= c_max, got {lo}, {hi}")
                c_range = (lo, hi)
                c_given = tuple(k for k in ("c_min", "c_max") if k in d)
            else:
                for k in ("c_min", "c_max"):
                    if k in d:
                        raise ValueError(f"{k}: the variable damper's range does not apply to {system} {law_name}")
        else:
            for k in ("law", "params", "c_min", "c_max"):
                if k in d and d[k] not in (None, {}):
                    raise ValueError(f"{k}: a {system} system has no control law")
            law_name = None
        vehicle = d.get("vehicle") or {}
        names = corner_keys(model)
        _unknown(f"vehicle of the {model}", vehicle, names)
        vehicle_items = tuple((k, _within(f"vehicle.{k}", _number(f"vehicle.{k}", vehicle[k]), _vehicle_span(k)))
                              for k in names if k in vehicle)
        read = set(reads(model, system, law_name)) | set(reads(model, "passive", None))
        for k, _ in vehicle_items:
            if k not in read:
                raise ValueError(f"vehicle.{k}: neither the {system} run nor its passive reference reads it "
                                 f"(they read {', '.join(k for k in names if k in read)})")
        _core.Vehicle(**dict(vehicle_items))  # refuses an invalid vehicle here, naming its field
        body = d.get("body") or {}
        spans = {n: (_round4(v * VEHICLE_SPAN[0]), _round4(v * VEHICLE_SPAN[1])) for n, v, _ in body_keys(model)}
        _unknown(f"body of the {model}", body, spans)
        body_items = tuple((k, _within(f"body.{k}", _number(f"body.{k}", body[k]), spans[k]))
                           for k in spans if k in body)
        return Settings(model, system, law_name, tuple(sorted(params.items())), c_range, c_given,
                        Road.parse(d.get("road") or {}), vehicle_items, body_items)

    # The run.

    def read_vehicle(self) -> tuple[tuple[str, float], ...]:
        """The vehicle keys given that this run reads (the others apply to its passive
        reference)."""
        read = reads(self.model, self.system, self.law)
        return tuple((k, v) for k, v in self.vehicle if k in read)

    def vehicle_object(self, items: tuple[tuple[str, float], ...] | None = None) -> Any:
        """The vehicle of ``items`` (every key given by default), at every corner."""
        corner = dict(self.vehicle if items is None else items)
        body = dict(self.body)
        if self.model == "half-car":
            return _core.HalfCar(**body, **({"front": corner, "rear": corner} if corner else {}))
        if self.model == "full-car":
            return _core.FullCar(**body, **corner)
        return _core.Vehicle(**corner) if corner else None

    def law_keywords(self) -> dict[str, Any]:
        """The keywords of the law, its parameters and the damper range's ends, as given (the
        core's defaults stand for the rest)."""
        kw: dict[str, Any] = {}
        if self.law is not None:
            kw["law"] = self.law
            kw.update(dict(self.params))
        if self.c_range is not None:
            kw.update({k: v for k, v in zip(("c_min", "c_max"), self.c_range) if k in self.c_given})
        return kw

    def keywords(self) -> dict[str, Any]:
        """The keywords of :func:`qvm_rs.simulate` (after ``system``) that give this page's run."""
        kw: dict[str, Any] = {}
        if self.model != "quarter-car":
            kw["model"] = self.model
        kw.update(self.law_keywords())
        road = self.road.build()
        if road is not None:
            kw["road"] = road
        vehicle = self.vehicle_object(self.read_vehicle())
        if vehicle is not None:
            kw["vehicle"] = vehicle
        kw["dt_out"] = DT_OUT
        return kw

    def passive(self) -> Settings:
        """The same vehicle on the same road with the passive non-linear suspension."""
        return Settings(self.model, "passive", None, (), None, (), self.road, self.vehicle, self.body)

    def bound_key(self) -> tuple[Any, ...]:
        return (self.model, self.road.sweep_key(), self.vehicle, self.body)

    def law_parameters(self) -> list[dict[str, Any]]:
        """The law's parameters as the registry lists them (none without a law)."""
        return _law_table()[self.law]["parameters"] if self.law is not None else []

    def front_key(self) -> tuple[Any, ...]:
        """What the law's Pareto front depends on: all but the design's own parameters (and the
        damper range, where the front is over it)."""
        over_range = not self.law_parameters()
        return (self.model, self.system, self.law, None if over_range else self.c_range, self.bound_key())

    # Written out.

    def python(self) -> str:
        """The exact ``qvm_rs.simulate`` call of these settings."""
        args = [repr(self.system)]
        if self.model != "quarter-car":
            args.append(f"model={self.model!r}")
        for k, v in self.law_keywords().items():
            args.append(f"{k}={v!r}")
        road = self.road.python()
        if road is not None:
            args.append(f"road={road}")
        items = self.read_vehicle()
        body = [f"{k}={v!r}" for k, v in self.body]
        if items or body:
            if self.model == "half-car":
                corner = repr(dict(items))
                axles = [f"front={corner}", f"rear={corner}"] if items else []
                args.append(f"vehicle=qvm_rs.HalfCar({', '.join(body + axles)})")
            elif self.model == "full-car":
                args.append(f"vehicle=qvm_rs.FullCar({', '.join(body + [f'{k}={v!r}' for k, v in items])})")
            else:
                args.append("vehicle=qvm_rs.Vehicle(" + ", ".join(f"{k}={v!r}" for k, v in items) + ")")
        args.append(f"dt_out={DT_OUT!r}")
        return "import qvm_rs\nr = qvm_rs.simulate(" + ", ".join(args) + ")"

    def command(self) -> str:
        """The exact ``qvm-cli simulate`` command of these settings."""
        words = ["qvm-cli", "simulate"]
        if self.model != "quarter-car":
            words += ["--model", self.model]
        words += ["--system", self.system]
        for k, v in self.law_keywords().items():
            words += [f"--{k.replace('_', '-')}", v if isinstance(v, str) else repr(v)]
        words += self.road.flags()
        for k, v in self.body:
            words += ["--vehicle-key", f"{k}={v!r}"]
        for k, v in self.read_vehicle():
            words += [f"--{k}", repr(v)]
        words += ["--dt-out", repr(DT_OUT)]
        return shlex.join(words)
