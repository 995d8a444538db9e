"""A Hooke-Jeeves search's result, scipy's ``OptimizeResult`` style."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np


@dataclass(frozen=True)
class OptimizeResult:
    """A Hooke-Jeeves search, scipy-style (:func:`optimize` returns it).

    Every field is also an item (``result["x"]``, as scipy's results allow).

    Attributes
    ----------
    x : numpy.ndarray
        The best point found: bs, bu, or the law's parameters.
    fun : float
        Its objective.
    nit : int
        Iterations (base moves plus step shrinks).
    nfev : int
        Objective evaluations.
    success : bool
        Whether the search converged (a cap did not stop it).
    message : str
        Why it stopped, in a sentence.
    stop_reason : str
        Why it stopped: ``"f_tol"``, ``"step_tol"``, ``"max_iterations"`` or
        ``"max_evaluations"``.
    history : numpy.ndarray
        An array of shape ``(nit + 1, len(x) + 1)`` with rows ``[*x, f]`` of the base points.
    start : tuple of float
        The start of the search.
    non_finite_evaluations : int
        Evaluations that returned a non-finite value.
    names : tuple of str
        The parameters' names, in the order of ``x`` (a half car's ``front_bs``, ...,
        ``rear_bu``).
    status : int
        scipy's convention: 0 when the search converged, 1 when a cap stopped it.

    Examples
    --------
    >>> r = optimize("active", max_iterations=3)
    >>> r.success, r.stop_reason, r.names, r["nit"]
    (False, 'max_iterations', ('bs', 'bu'), 3)
    """

    x: np.ndarray
    fun: float
    nit: int
    nfev: int
    success: bool
    message: str
    stop_reason: str
    history: np.ndarray = field(repr=False)
    start: tuple[float, ...]
    non_finite_evaluations: int = 0
    #: The parameters' names, in the order of ``x`` (a half car's ``front_bs``, ..., ``rear_bu``).
    names: tuple[str, ...] = ()

    @property
    def status(self) -> int:
        """scipy's convention: 0 when the search converged, 1 when a cap stopped it."""
        return 0 if self.success else 1

    def __getitem__(self, key: str) -> Any:
        """``result["x"]``, as scipy's results allow."""
        return getattr(self, key)
