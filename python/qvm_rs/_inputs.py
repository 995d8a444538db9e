"""Argument checks and the core configuration: every public function's inputs are checked
here for their type (``TypeError`` naming them) and passed to the core, which checks their
values and holds every default."""

from __future__ import annotations

import csv
import inspect
import math
import numbers
import os
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from . import _core
from ._core import Road, Vehicle

# The core's defaults, read once: the box of Eq. 25, the paper's gains, alpha, Hooke-Jeeves.
_GAIN_BOX = tuple(tuple(b) for b in _core.GAIN_BOX)


_BS, _BU = _core.DEFAULT_GAINS


_ALPHA = _core.DEFAULT_ALPHA


_HJ = dict(_core.HOOKE_JEEVES_DEFAULTS)


#: The law parameters taken as keywords (``blend=0.5``), each passed to the core by name.
LAW_PARAMETERS: tuple[str, ...] = tuple(n for n in _core.LAW_PARAMETERS if n not in ("bs", "bu"))

#: The simulation options :func:`simulate` takes besides ``system``: the core's own keywords.
_OPTIONS = frozenset(p for p in inspect.signature(_core.config).parameters
                     if p not in ("system", "params", "bump_stop_table", "rebound_stop_table"))
_OPTIONS |= frozenset(LAW_PARAMETERS)


_FLOATS = frozenset(("dt_out", "rtol", "atol", "alpha", "lag"))


_OPTIONAL_FLOATS = frozenset(("bs", "bu", "t_end", "max_step", "first_step", "force_limit", "sample_rate",
                              "c_min", "c_max", "mr_voltage"))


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


def _numbers(name: str, value: Any, length: int, what: str) -> list[float]:
    if isinstance(value, (str, bytes)) or not isinstance(value, (Sequence, np.ndarray)):
        raise TypeError(f"{name} must be a sequence of {length} numbers {what}, got {type(value).__name__}")
    values = [_number(f"{name}[{i}]", v) for i, v in enumerate(np.asarray(value, dtype=object).ravel())]
    if len(values) != length or np.ndim(value) != 1:
        raise ValueError(f"{name} must have shape ({length},) {what}, got shape {np.shape(value)}")
    return values


def _reals(name: str, value: Any) -> list[float]:
    """A number or a one-dimensional array of real numbers as a list (``TypeError`` naming
    ``name`` for anything else)."""
    arr = np.asarray(value)
    if arr.dtype.kind not in "biuf" or arr.dtype.kind == "b" or arr.ndim > 1:
        raise TypeError(f"{name} must be a number or a 1-D array of numbers, got {type(value).__name__}")
    return np.atleast_1d(arr).astype(float).tolist()


#: A measured element's table: its keyword, and its abscissa's and force's columns (the core's).
_TABLES = {name: (x, force) for name, x, force in _core.TABLE_COLUMNS}


def _table(name: str, value: Any, kind: str | None = None) -> tuple[list[float], list[float]]:
    """A measured element's rows ``(x, force)`` from a pair of sequences, a mapping (a dict or a
    pandas DataFrame) with the columns ``velocity_m_s`` (``displacement_m`` for a spring) and
    ``force_N``, or the path of a CSV file with those columns, as ``qvm-cli`` reads it; ``kind``
    is the element's table keyword where ``name`` is not (a band's ``damper_tables[1]``)."""
    column, force_column = _TABLES[kind or name]
    if isinstance(value, (str, os.PathLike)):
        try:
            with open(value, newline="") as f:
                rows = [{(k or "").strip(): v for k, v in r.items()} for r in csv.DictReader(f)]
        except (OSError, UnicodeDecodeError, csv.Error) as e:
            raise ValueError(f"{name}: cannot read the file {os.fspath(value)!r}: {e}") from None
        if not rows or column not in rows[0] or force_column not in rows[0]:
            raise ValueError(f"{name}: the file {os.fspath(value)!r} must have a header naming the columns {column} "
                             f"and {force_column}, and rows")
        try:
            return [float(r[column]) for r in rows], [float(r[force_column]) for r in rows]
        except (TypeError, ValueError) as e:
            raise ValueError(f"{name}: the file {os.fspath(value)!r} has a value that is not a number: {e}") from None
    if isinstance(value, Mapping) or hasattr(value, "columns"):
        missing = [c for c in (column, force_column) if c not in value]
        if missing:
            raise ValueError(f"{name} must have the columns {column} and {force_column}; missing {missing}")
        x, force = value[column], value[force_column]
    elif isinstance(value, (Sequence, np.ndarray)) and not isinstance(value, bytes) and len(value) == 2:
        x, force = value
    else:
        raise TypeError(f"{name} must be a pair (x, force) of sequences, a mapping or DataFrame with the columns "
                        f"{column} and {force_column}, or a CSV file's path; got {type(value).__name__}")
    xs, fs = _reals(f"{name}.{column}", x), _reals(f"{name}.{force_column}", force)
    return xs, fs


def _tables(name: str, value: Any) -> list[tuple[list[float], list[float]]]:
    """A variable damper's band: a sequence of damper tables, soft to hard, each as
    :func:`_table` reads a ``damper_table``."""
    if isinstance(value, (str, bytes, os.PathLike, Mapping)) or not isinstance(value, (Sequence, np.ndarray)):
        raise TypeError(f"{name} must be a sequence of two or more damper tables, soft to hard (each as damper_table "
                        f"takes it), got {type(value).__name__}")
    return [_table(f"{name}[{k}]", t, "damper_table") for k, t in enumerate(value)]


def _device_hardware(kwargs: dict[str, Any]) -> dict[str, Any]:
    """The device's hardware taken out of ``kwargs`` and checked for its type: the damper's
    table, a variable damper's band and the MR damper, which a comparison fits to each
    system's run that has the device."""
    out: dict[str, Any] = {}
    for name in ("damper_table", "damper_tables", "damper_levels", "mr_damper", "mr_voltage"):
        value = kwargs.pop(name, None)
        if value is not None:
            out.update(_option(name, value))
    return out


#: An end stop's values, in the order a list gives them, and its push's table's columns (the core's).
_STOP_VALUES: tuple[str, ...] = tuple(_core.END_STOP_VALUES)
_STOP_TABLE: tuple[str, ...] = tuple(_core.END_STOP_TABLE_COLUMNS)


def _stop(name: str, value: Any) -> tuple[list[tuple[str, float]], tuple[list[float], list[float]] | None]:
    """An end stop's values by name, and its push's table where given: from a dict
    (``{"gap": 0.06, "k1": 2e5}``, or ``{"gap": 0.06, "penetration_m": [...], "force_N": [...]}``)
    or a sequence ``(gap[, k1[, k3[, damping]]])``; the core checks them and holds the defaults."""
    if isinstance(value, Mapping):
        unknown = [k for k in value if k not in _STOP_VALUES + _STOP_TABLE]
        if unknown:
            raise ValueError(f"{name}: unknown value(s) {unknown}; a stop takes {', '.join(_STOP_VALUES)}, "
                             f"or its push's table {' and '.join(_STOP_TABLE)}")
        given = [c for c in _STOP_TABLE if c in value]
        if len(given) == 1:
            raise ValueError(f"{name}: a table of the push needs both {' and '.join(_STOP_TABLE)}")
        table = None
        if given:
            table = (_reals(f"{name}['{_STOP_TABLE[0]}']", value[_STOP_TABLE[0]]),
                     _reals(f"{name}['{_STOP_TABLE[1]}']", value[_STOP_TABLE[1]]))
        values = [(k, _number(f"{name}['{k}']", v)) for k, v in value.items() if k not in _STOP_TABLE]
        return values, table
    if isinstance(value, (str, bytes)) or not isinstance(value, (Sequence, np.ndarray)):
        raise TypeError(f"{name} must be a dict of {', '.join(_STOP_VALUES)} or a sequence (gap, k1[, k3[, damping]]), "
                        f"got {type(value).__name__}")
    if not 1 <= len(value) <= len(_STOP_VALUES):
        raise ValueError(f"{name} takes 1 to 4 values (gap[, k1[, k3[, damping]]]), got {len(value)}")
    return [(k, _number(f"{name}[{i}]", v)) for i, (k, v) in enumerate(zip(_STOP_VALUES, value))], None


def _option(name: str, value: Any) -> dict[str, Any]:
    """The core's keyword(s) for the option ``name`` given as ``value`` (not None), checked for
    its type (``TypeError`` naming it): a stop with a table gives two."""
    if name in _OPTIONAL_FLOATS:
        return {name: _number(name, value)}
    if name == "road":
        return {name: _instance(name, value, Road, "a qvm_rs road (DoubleBump, Sine, ...)")}
    if name == "vehicle":
        if isinstance(value, _core.HalfCar):
            raise TypeError("vehicle: this function takes a quarter car's qvm_rs.Vehicle; a qvm_rs.HalfCar "
                            "runs through qvm_rs.simulate, objective, optimize, compare, linearisation, "
                            "frequency_response, objective_grid, sweep and clairvoyant")
        return {name: _instance(name, value, Vehicle, "a qvm_rs.Vehicle")}
    if name in ("tire_contact", "controller", "law", "plant", "mr_damper", "method"):
        return {name: _instance(name, value, str, "a name")}
    if name == "breakpoints":
        return {name: _instance(name, value, bool, "True or False")}
    if name == "max_steps":
        return {name: _integer(name, value, 1)}
    if name == "y0":
        return {name: _numbers(name, value, 4, "[z_s, z_u, dz_s/dt, dz_u/dt]")}
    if name == "low_damping":
        return {name: tuple(_numbers(name, value, 2, "(c1, c2)"))}
    if name in _TABLES:
        return {name: _table(name, value)}
    if name == "damper_tables":
        return {name: _tables(name, value)}
    if name == "damper_levels":
        return {name: _reals(name, value)}
    if name in ("bump_stop", "rebound_stop"):
        values, table = _stop(name, value)
        return {name: values} if table is None else {name: values, f"{name}_table": table}
    return {name: value}


def _config(system: str = _core.DEFAULT_SYSTEM, **kwargs: Any) -> _core.Config:
    """The core configuration: only the options given are passed on (the core holds the
    defaults), each checked for its type here (``TypeError`` naming it) and for its value in the
    core (``ValueError`` naming it)."""
    _instance("system", system, str, "a name such as 'passive'")
    if not kwargs:
        return _core.config(system)
    unknown = kwargs.keys() - _OPTIONS
    if unknown:
        raise ValueError(f"unknown option(s) {sorted(unknown)}; the options are {sorted(_OPTIONS)} (and, where the "
                         f"function runs a half car, model, seat, speed, rear_system and rear_law)")
    kw: dict[str, Any] = {}
    params: list[tuple[str, float]] = []
    for name, value in kwargs.items():
        if name in LAW_PARAMETERS:
            if value is not None:
                params.append((name, _number(name, value)))
        elif name in _FLOATS:
            kw[name] = _number(name, value)
        elif value is None:
            continue
        else:
            kw.update(_option(name, value))
    if params:
        kw["params"] = params
    return _core.config(system, **kw)


def _threads(threads: int | None) -> int | None:
    if threads is None:
        return None
    if isinstance(threads, bool) or not isinstance(threads, numbers.Real):
        raise TypeError(f"threads must be a positive integer or None, got {type(threads).__name__} {threads!r}")
    if not math.isfinite(threads) or int(threads) != threads or not 1 <= threads <= _core.MAX_THREADS:
        raise ValueError(f"threads must be a whole number from 1 to {_core.MAX_THREADS}, or None, got {threads!r}")
    return int(threads)


def _lanes(lanes: Any) -> str | None:
    """A ``lanes`` keyword: ``"auto"``, 1, 4 or 8 (None: the core's default, auto)."""
    if lanes is None:
        return None
    if isinstance(lanes, bool) or not isinstance(lanes, (str, numbers.Integral)):
        raise TypeError(f"lanes must be 'auto', 1, 4 or 8, got {type(lanes).__name__} {lanes!r}")
    if str(lanes) not in ("auto", "1", "4", "8"):
        raise ValueError(f"lanes must be 'auto', 1, 4 or 8, got {lanes!r}")
    return str(lanes)


def _bounds(bounds: Sequence[Sequence[float]], names: Sequence[str] = ("bs", "bu")) -> tuple[list[float], list[float]]:
    b = np.asarray(bounds, dtype=float)
    if b.shape != (len(names), 2):
        pairs = ", ".join(f"({n}_min, {n}_max)" for n in names)
        raise ValueError(f"bounds must be ({pairs}), got shape {b.shape}")
    return b[:, 0].tolist(), b[:, 1].tolist()
