"""A design study's result: its points' parameters, metrics and status."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass(frozen=True, repr=False)
class SweepResult:
    """A sweep's table: one array per parameter and per metric, in the order of the points.

    :func:`sweep` returns it; ``result[name]`` is a parameter's or a metric's column, and
    ``len(result)`` the number of points.

    Attributes
    ----------
    params : dict of numpy.ndarray
        One array per parameter (``params[name]``).
    metrics : dict of numpy.ndarray
        One array per metric (``metrics[name]``), NaN where the point failed.
    status : numpy.ndarray
        Per point ``"success"`` or why the run failed.
    index : optional
        The index of a DataFrame of points, which :meth:`to_pandas` keeps (None: 0, 1, ...).
    success : numpy.ndarray
        Whether each point's run succeeded.

    Examples
    --------
    >>> r = sweep({"bs": [500.0, 1000.0]}, ["f"])
    >>> len(r), [round(float(v), 4) for v in r["f"]], bool(r.success.all())
    (2, [0.4644, 0.4219], True)
    """

    params: dict[str, np.ndarray]
    metrics: dict[str, np.ndarray]
    status: np.ndarray
    #: The index of a DataFrame of points, which :meth:`to_pandas` keeps (None: 0, 1, ...).
    index: Any = None

    def __len__(self) -> int:
        return int(self.status.size)

    def __getitem__(self, key: str) -> np.ndarray:
        """A parameter's or a metric's column by name."""
        if key in self.params:
            return self.params[key]
        if key in self.metrics:
            return self.metrics[key]
        raise KeyError(f"{key!r}: the columns are {', '.join([*self.params, *self.metrics])}")

    @property
    def success(self) -> np.ndarray:
        """Whether each point's run succeeded."""
        return self.status == "success"

    def __repr__(self) -> str:
        failed = int((~self.success).sum())
        return (f"SweepResult(points={len(self)}, params={list(self.params)}, metrics={list(self.metrics)}, "
                f"failed={failed})")

    def to_pandas(self):
        """Give one row per point: the parameters, the metrics and the status (the CLI's columns).

        Returns
        -------
        pandas.DataFrame
            The table, with the index of the points' DataFrame where they came from one.
        """
        import pandas as pd

        return pd.DataFrame({**self.params, **self.metrics, "status": self.status}, index=self.index)
