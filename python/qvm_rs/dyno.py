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
    """A dyno test: the stroke and the element's force per sample (:func:`dyno` returns it).

    ``plot()`` draws its loops.

    Attributes
    ----------
    element : str
        The element tested (:data:`DYNO_ELEMENTS`).
    time : numpy.ndarray
        The time of each sample, s.
    displacement : numpy.ndarray
        The stroke's displacement, m, positive in rebound.
    velocity : numpy.ndarray
        The stroke's velocity, m/s.
    force : numpy.ndarray
        The element's force, N, positive resisting rebound.
    level : numpy.ndarray or None
        For an element with command levels, the level of each sample (``levels`` lists
        them); None for an element without.
    level_name : str or None
        The levels' column name with its unit (``"damping_N_s_m"``, ``"voltage_V"``); None
        for an element without levels.

    Examples
    --------
    >>> r = dyno("damper")
    >>> r.element, r.time.size, r.levels
    ('damper', 201, [])
    """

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
        """Draw the loops: force against displacement and against velocity, one curve per level.

        Parameters
        ----------
        axes : pair of matplotlib.axes.Axes, optional
            The axes to draw on (new ones when ``None``).

        Returns
        -------
        tuple of matplotlib.axes.Axes
            The axes of the force-displacement and the force-velocity loops.
        """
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
    """Run a dyno test of a suspension element, as ``qvm-cli device``.

    The element is driven through the stroke ``x = amplitude sin(2 pi frequency t)`` for
    ``cycles`` cycles of ``points`` samples (the core's defaults: 50 mm, 1.5 Hz, one cycle of
    200). ``DynoResult.plot()`` draws the loops.

    Parameters
    ----------
    element : {"damper", "spring", "variable-damper", "mr-damper", "damper-band"}, optional
        The element tested (:data:`DYNO_ELEMENTS`; default: the core's).
    system : str, optional
        The system whose laws the element follows (``"passive-linear"``: Eq. 7-9, else Eq.
        12-14; default: the core's).
    amplitude : float, optional
        The stroke's amplitude, m (the core's default: 50 mm).
    frequency : float, optional
        The stroke's frequency, Hz (the core's default: 1.5 Hz).
    cycles : float, optional
        The cycles driven (the core's default: one).
    points : int, optional
        The samples per cycle (the core's default: 200).
    levels : array_like, optional
        The command levels the element runs at, each from rest: a variable damper's damping
        (N s/m; default its range's ends ``c_min``, ``c_max``), the MR damper's voltage (V;
        default 0 and its largest), or a measured band's levels (default its tables' levels).
    vehicle : Vehicle, optional
        The vehicle whose element is tested; default Table 1.
    c_min, c_max : float, optional
        The variable damper's range, N s/m.
    damper_table, spring_table : pair of sequences, mapping or path, optional
        A measured damper's or spring's table, as :func:`simulate` takes them (``(x, force)``,
        a dict or DataFrame of its columns, or a CSV file's path); the element follows it
        instead of the law.
    mr_damper : {"bouc-wen", "tanh"}, optional
        The MR damper's model.
    damper_tables : sequence of tables, optional
        A measured band, soft to hard, at ``damper_levels``.
    damper_levels : array_like, optional
        The levels of the band's tables.

    Returns
    -------
    DynoResult
        The stroke and the force per sample.

    Raises
    ------
    TypeError
        For an argument of the wrong type; the message names it.
    ValueError
        For an unknown element, an element the run does not have, or other invalid input.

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
