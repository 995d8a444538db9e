"""The results of qvm_rs, one kind per module: a simulation (scipy's ``solve_ivp`` style), an
optimisation (scipy's ``OptimizeResult`` style), the clairvoyant optima, a sweep and a vehicle
model's run."""

from .model_run import ModelRunResult
from .optima import ClairvoyantResult, ModelOptimumResult, SemiActiveOptimumResult
from .optimize import OptimizeResult
from .simulation import SimulationResult
from .sweep import SweepResult

__all__ = ["ClairvoyantResult", "ModelOptimumResult", "ModelRunResult", "OptimizeResult", "SemiActiveOptimumResult",
           "SimulationResult", "SweepResult"]
