"""The dyno test of a suspension element (a damper's or spring's law or measured table, a
variable damper's levels) and its force loops."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from . import _core
from ._inputs import _config, _integer, _number, _reals, _tables

if TYPE_CHECKING:
    from matplotlib.axes import Axes

#: The dyno's elements.
DYNO_ELEMENTS: tuple[str, ...] = tuple(_core.DYNO_ELEMENTS)

#: The element and the system a dyno test takes when none is named (the core's).
_ELEMENT, _SYSTEM = _core.DYNO_DEFAULTS


@dataclass(frozen=True, repr=False)
class DynoResult:
    """A dyno test: per sample its ``time`` (s), stroke ``displacement`` (m, positive in
    rebound), ``velocity`` (m/s) and the element's ``force`` (N, positive resisting rebound), and
    for an element with command levels the ``level`` of each sample (``levels`` lists them)."""

    element: str
    time: np.ndarray
    displacement: np.ndarray
    velocity: np.ndarray
    force: np.ndarray
    level: np.ndarray | None = field(default=None)
    level_name: str | None = None

    @property
    def levels(self) -> list[float]:
        """The command levels, in the order they ran (empty for an element without)."""
        if self.level is None:
            return []
        return list(dict.fromkeys(float(v) for v in self.level))

    def __repr__(self) -> str:
        peak = float(np.abs(self.force).max())
        at = f", levels={self.levels}" if self.level is not None else ""
        return f"DynoResult({self.element!r}, {self.time.size} samples{at}, peak |force|={peak:.6g} N)"

    def plot(self, *, axes: Any = None) -> tuple[Axes, Axes]:
        """The loops: force against displacement and against velocity, one curve per level.
        ``axes`` is a pair of matplotlib axes (new ones when ``None``); returns them."""
        if axes is None:
            import matplotlib.pyplot as plt

            _, axes = plt.subplots(1, 2, figsize=(10, 4), layout="constrained")
        ax_d, ax_v = axes
        groups = [(None, np.ones(self.time.size, dtype=bool))] if self.level is None else \
            [(c, self.level == c) for c in self.levels]
        unit = {"damping_N_s_m": "N s/m", "voltage_V": "V"}.get(self.level_name or "", "")
        for c, pick in groups:
            label = None if c is None else f"{c:g} {unit}".strip()
            ax_d.plot(self.displacement[pick] * 1e3, self.force[pick], label=label)
            ax_v.plot(self.velocity[pick], self.force[pick], label=label)
        ax_d.set(xlabel="displacement (mm, + rebound)", ylabel="force (N)", title=f"{self.element}: force-displacement")
        ax_v.set(xlabel="velocity (m/s, + rebound)", ylabel="force (N)", title=f"{self.element}: force-velocity")
        for ax in axes:
            ax.grid(alpha=0.3)
            ax.axhline(0, color="0.6", lw=0.6)
            if self.level is not None:
                ax.legend(title={"damping_N_s_m": "damping", "voltage_V": "voltage"}.get(self.level_name or "",
                                                                                       "level"))
        return ax_d, ax_v


def dyno(element: str = _ELEMENT, *, system: str = _SYSTEM, amplitude: float | None = None,
         frequency: float | None = None, cycles: float | None = None, points: int | None = None,
         levels: Any = None, vehicle: Any = None, c_min: float | None = None, c_max: float | None = None,
         damper_table: Any = None, spring_table: Any = None, mr_damper: str | None = None,
         damper_tables: Any = None, damper_levels: Any = None) -> DynoResult:
    """A dyno test: ``element`` (``"damper"``, ``"spring"``, ``"variable-damper"``,
    ``"mr-damper"`` or ``"damper-band"``) driven
    through the stroke ``x = amplitude sin(2 pi frequency t)`` for ``cycles`` cycles of ``points``
    samples (the core's defaults: 50 mm, 1.5 Hz, one cycle of 200), as ``qvm-cli device``.

    The element follows ``system``'s laws (``"passive-linear"``: Eq. 7-9, else Eq. 12-14) of
    ``vehicle``, or the measured ``damper_table`` / ``spring_table`` (as :func:`simulate` takes
    them). A variable damper runs at each of ``levels`` (damping, N s/m; default its range's
    ends ``c_min``, ``c_max``), the MR damper ``mr_damper`` (``"bouc-wen"`` or ``"tanh"``) at
    each of ``levels`` (voltage, V; default 0 and its largest), from rest; a measured band
    ``damper_tables`` (soft to hard, at ``damper_levels``) at each of ``levels`` (default its
    tables' levels). ``DynoResult.plot()`` draws the loops.

    Examples
    --------
    >>> r = dyno("variable-damper", levels=[2000, 4000])
    >>> r.levels
    [2000.0, 4000.0]
    """
    if not isinstance(element, str):
        raise TypeError(f"element must be a name ({', '.join(DYNO_ELEMENTS)}), got {type(element).__name__}")
    run = {k: v for k, v in (("vehicle", vehicle), ("damper_table", damper_table), ("spring_table", spring_table),
                             ("mr_damper", mr_damper)) if v is not None}
    kw: dict[str, Any] = {}
    # The band is the dyno's to drive, as c_min and c_max are (the run's law has none).
    if damper_tables is not None:
        kw["damper_tables"] = _tables("damper_tables", damper_tables)
    if damper_levels is not None:
        kw["damper_levels"] = _reals("damper_levels", damper_levels)
    for k, v in (("c_min", c_min), ("c_max", c_max)):
        if v is not None:
            kw[k] = _number(k, v)
    for k, v in (("amplitude", amplitude), ("frequency", frequency), ("cycles", cycles)):
        if v is not None:
            kw[k] = _number(k, v)
    if points is not None:
        kw["points"] = _integer("points", points, 1)
    if levels is not None:
        kw["levels"] = _reals("levels", levels)
    d = _core.dyno(_config(system, **run), element, **kw)
    return DynoResult(element, d["time"], d["displacement"], d["velocity"], d["force"], d.get("level"),
                      d.get("level_column"))
