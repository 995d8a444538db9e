"""qvm's interactive design explorer: a local web app (``python -m qvm_rs.explore`` or
``qvm-explore``) whose sliders drive a law, its damper, the road and the vehicle, and whose
figures show the time responses against passive, the objective, ISO 2631-1 ``a_w``, the share
of the gap to the clairvoyant optimum and the law's Pareto front (docs/explorer.md)."""

from .app import main, server
from .compute import Explorer
from .settings import Settings, options

__all__ = ["Explorer", "Settings", "main", "options", "server"]
