"""qvm_rs: fast, verified quarter-vehicle suspension simulation and optimisation.

The model is the 2-DOF quarter vehicle of Lajqi & Pehan in four forms (``"passive-linear"``,
``"passive"``, ``"active"``, ``"semi-active"``), solved by an adaptive Dormand-Prince 5(4)
integrator in Rust. Results are numpy arrays named like the CLI's CSV columns.

Examples
--------
>>> import qvm_rs
>>> r = qvm_rs.simulate("semi-active")
>>> r.success, r.t.shape
(True, (4001,))
>>> round(float(abs(r.body_acceleration).max()), 2)
7.91
"""

from __future__ import annotations

from . import _core
from ._core import (
    Bumps,
    CosineBump,
    DoubleBump,
    Flat,
    FullCar,
    HalfCar,
    Iso8608Road,
    ProfileRoad,
    Road,
    Sine,
    Vehicle,
)
from ._inputs import LAW_PARAMETERS
from .analysis import (
    comfort,
    frequency_response,
    iso8608_class_limits,
    linearisation,
    weight,
    weighting_gain,
)
from .api import (
    COMPARISON_DT_OUT,
    DEFAULT_GAINS,
    MODELS,
    PAPER_TABLE2,
    SIGNALS,
    SYSTEMS,
    TABLE2_STARTS,
    compare,
    objective,
    objective_grid,
    optimize,
    paper_table2,
    simulate,
    simulate_many,
    simulate_model,
    verify,
)
from .control import clairvoyant, compare_laws, laws
from .dyno import DYNO_ELEMENTS, DynoResult, dyno
from .half_car import HALF_CAR_SIGNALS, HalfCarResult, half_car_linearisation
from .results import (
    ClairvoyantResult,
    ModelRunResult,
    OptimizeResult,
    SemiActiveOptimumResult,
    SimulationResult,
    SweepResult,
)
from .roads import road, roads
from .sweeps import SWEEP_METRICS, SWEEP_PARAMETERS, pareto, sensitivity, sweep

__all__ = [
    "COMPARISON_DT_OUT",
    "DEFAULT_GAINS",
    "DYNO_ELEMENTS",
    "HALF_CAR_SIGNALS",
    "LAW_PARAMETERS",
    "MODELS",
    "PAPER_TABLE2",
    "SIGNALS",
    "SWEEP_METRICS",
    "SWEEP_PARAMETERS",
    "SYSTEMS",
    "TABLE2_STARTS",
    "Bumps",
    "ClairvoyantResult",
    "CosineBump",
    "DoubleBump",
    "DynoResult",
    "Flat",
    "FullCar",
    "HalfCar",
    "HalfCarResult",
    "Iso8608Road",
    "ModelRunResult",
    "OptimizeResult",
    "ProfileRoad",
    "Road",
    "SemiActiveOptimumResult",
    "SimulationResult",
    "Sine",
    "SweepResult",
    "Vehicle",
    "clairvoyant",
    "comfort",
    "compare",
    "compare_laws",
    "dyno",
    "frequency_response",
    "half_car_linearisation",
    "iso8608_class_limits",
    "laws",
    "linearisation",
    "objective",
    "objective_grid",
    "optimize",
    "paper_table2",
    "pareto",
    "road",
    "roads",
    "sensitivity",
    "simulate",
    "simulate_many",
    "simulate_model",
    "sweep",
    "verify",
    "weight",
    "weighting_gain",
]

__version__ = _core.__version__

# The __future__ import binds this name; it is no part of the package.
del annotations
