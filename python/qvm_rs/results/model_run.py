"""A run of any vehicle model through the door: its columns and rows."""

from __future__ import annotations

from typing import Any

import numpy as np


class ModelRunResult:
    """One run of any model through the door (:func:`qvm_rs.simulate_model` returns it).

    Its rows are under the CLI's column names (``r["front_left_tire_force_N"]``,
    ``r.values``, ``r.to_pandas()``).

    Attributes
    ----------
    columns : tuple of str
        The column names with units, as the CLI prints them.
    values : numpy.ndarray
        The rows, shape (n, columns), read-only.
    t : numpy.ndarray
        The output times, s.
    report : dict of dict
        What the run reports: a dict per labelled line (``"run"``, a corner, ``"seat"``),
        such as ``r.report["seat"]["a_v_m_s2"]``.
    success : bool
        Whether the run reached its end.
    message : str
        Why the run failed, or ``"ok"``.

    Examples
    --------
    >>> r = simulate_model("full-car", "passive", t_end=1.0)
    >>> r.success, r.message, r.values.shape[1] == len(r.columns)
    (True, 'ok', True)
    """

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
