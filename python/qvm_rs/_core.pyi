"""Type stubs of the native module qvm_rs._core (PyO3)."""

from collections.abc import Sequence
from typing import Any, Callable, final

import numpy as np
import numpy.typing as npt
from typing_extensions import Self, disjoint_base

__all__ = [
    "CLAIRVOYANT_DT",
    "COLUMNS",
    "COMFORT_LIMIT",
    "COMPARISON_COLUMNS",
    "COMPARISON_DT_OUT",
    "DEFAULT_ALPHA",
    "DEFAULT_GAINS",
    "DEFAULT_LAW",
    "DEFAULT_SEAT",
    "DEFAULT_SYSTEM",
    "DEFAULT_WEIGHTING",
    "DYNO_DEFAULTS",
    "DYNO_ELEMENTS",
    "END_STOP_TABLE_COLUMNS",
    "END_STOP_VALUES",
    "GAIN_BOX",
    "HALF_CAR_COLUMNS",
    "HALF_CAR_SIGNALS",
    "HOOKE_JEEVES_DEFAULTS",
    "LANDSCAPE_GRID",
    "LAW_COMPARISON_COLUMNS",
    "LAW_PARAMETERS",
    "MAX_THREADS",
    "MODELS",
    "PITCH_FACTOR",
    "SAFETY_LIMIT_G",
    "SEMI_ACTIVE_SUBSTEPS",
    "SIGNALS",
    "SWEEP_DEFAULT_METRICS",
    "SWEEP_MAX_POINTS",
    "SWEEP_METRICS",
    "SWEEP_PARAMETERS",
    "SYSTEMS",
    "TABLE2_STARTS",
    "TABLE_COLUMNS",
    "VERIFICATION_RTOLS",
    "Bumps",
    "Config",
    "CosineBump",
    "DoubleBump",
    "Flat",
    "FullCar",
    "HalfCar",
    "HalfCarRecord",
    "Iso8608Road",
    "ModeRecord",
    "ProfileRoad",
    "Road",
    "Sine",
    "Vehicle",
    "__version__",
    "clairvoyant",
    "clairvoyant_semi_active",
    "compare_laws",
    "compare_systems",
    "config",
    "dyno",
    "grid",
    "half_car_linear",
    "iso8608_class_limits",
    "law_box",
    "laws",
    "linear_response",
    "linearisation",
    "model_compare_laws",
    "model_objective",
    "model_optimize",
    "model_optimum",
    "model_parameters",
    "model_run",
    "model_tuning_box",
    "objective_of",
    "objective_road",
    "optimize",
    "road",
    "roads",
    "run",
    "run_half_car",
    "run_many",
    "sweep",
    "sweep_check",
    "verify",
    "weight",
    "weighting_gain",
]

__version__: str
TABLE2_STARTS: list[list[float]]
LANDSCAPE_GRID: list[int]
GAIN_BOX: list[tuple[float, float]]
DEFAULT_GAINS: tuple[float, float]
DEFAULT_ALPHA: float
DEFAULT_SYSTEM: str
MAX_THREADS: int
DEFAULT_WEIGHTING: str
COMPARISON_DT_OUT: float
VERIFICATION_RTOLS: list[float]
HOOKE_JEEVES_DEFAULTS: dict[str, Any]
SYSTEMS: list[str]
MODELS: list[str]
COLUMNS: list[str]
SIGNALS: list[str]
HALF_CAR_COLUMNS: list[str]
HALF_CAR_SIGNALS: list[str]
DEFAULT_SEAT: float
PITCH_FACTOR: float
COMFORT_LIMIT: float
SAFETY_LIMIT_G: float
DEFAULT_LAW: str
LAW_PARAMETERS: list[str]
COMPARISON_COLUMNS: list[str]
LAW_COMPARISON_COLUMNS: list[str]
CLAIRVOYANT_DT: float
SEMI_ACTIVE_SUBSTEPS: int
SWEEP_METRICS: list[str]
SWEEP_DEFAULT_METRICS: list[str]
SWEEP_PARAMETERS: list[str]
SWEEP_MAX_POINTS: int

@final
class Vehicle:
    """Vehicle parameters (Table 1 by default); keyword arguments ms, mu, csh, csh1, csh2, ks,
    ks1, ks2, kt, kt1, kt2, kt3. Invalid values raise ValueError naming the parameter."""

    ms: float
    mu: float
    csh: float
    csh1: float
    csh2: float
    ks: float
    ks1: float
    ks2: float
    kt: float
    kt1: float
    kt2: float
    kt3: float
    static_tire_load: float
    damper_range: tuple[float, float]
    """The variable damper's default (c_min, c_max) on this vehicle: csh1 / 2 to 2 csh1, N s/m."""
    def __new__(cls, **params: float) -> Self: ...
    @staticmethod
    def field_names() -> list[str]: ...
    @staticmethod
    def units() -> list[tuple[str, str]]: ...
    def to_dict(self) -> dict[str, float]: ...

@final
class HalfCar:
    """A half car: body mass, pitch inertia, the axle distances a and b from the centre of
    mass, and each axle's quarter-car parameters as a dict (without ms)."""

    mass: float
    pitch_inertia: float
    a: float
    b: float
    wheelbase: float
    dynamic_index: float
    front: Vehicle
    rear: Vehicle
    def __new__(
        cls,
        *,
        mass: float | None = None,
        pitch_inertia: float | None = None,
        a: float | None = None,
        b: float | None = None,
        front: dict[str, float] | None = None,
        rear: dict[str, float] | None = None,
    ) -> Self: ...
    def to_dict(self) -> dict[str, Any]: ...

@final
class FullCar:
    """A full car: the body's keys, a quarter-car key for every corner, and a dict of keys per
    axle or corner (the more specific wins)."""

    mass: float
    pitch_inertia: float
    roll_inertia: float
    a: float
    b: float
    track_front: float
    track_rear: float
    arb_front: float
    arb_rear: float
    arb_front_play: float
    arb_rear_play: float
    wheelbase: float
    def __new__(cls, **keys: float | dict[str, float]) -> Self: ...
    def corner(self, name: str) -> Vehicle: ...
    def to_dict(self) -> dict[str, Any]: ...

@final
class HalfCarRecord:
    def derive(self, t: np.ndarray, y: np.ndarray) -> dict[str, Any]: ...

def run_half_car(config: Config, keywords: dict[str, Any]) -> dict[str, Any]: ...
def half_car_linear(config: Config, f: list[float], keywords: dict[str, Any]) -> dict[str, Any]: ...
def model_objective(config: Config, keywords: dict[str, Any]) -> tuple[float, bool, str]: ...
def model_parameters(config: Config, keywords: dict[str, Any]) -> list[tuple[str, float, str]]: ...
def model_run(config: Config, keywords: dict[str, Any]) -> dict[str, Any]: ...
def model_tuning_box(config: Config, keywords: dict[str, Any]) -> tuple[list[str], list[float], list[float]]: ...
def model_optimize(
    config: Config,
    keywords: dict[str, Any],
    start: list[float],
    lower: list[float],
    upper: list[float],
    *,
    f_tol: float = ...,
    step_tol: float = ...,
    shrink: float = ...,
    initial_step: list[float] | None = None,
    max_iterations: int = ...,
    max_evaluations: int = ...,
) -> dict[str, Any]: ...

@disjoint_base
class Road:
    duration: float | None
    def height(self, t: Sequence[float]) -> npt.NDArray[np.float64]: ...
    def profile(self) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def breakpoints(self, t0: float, t1: float) -> list[float]: ...

@final
class CosineBump(Road):
    def __new__(
        cls,
        height: float,
        start: float,
        duration: float | None = None,
        *,
        length: float | None = None,
        speed: float | None = None,
    ) -> Self: ...

@final
class DoubleBump(Road):
    def __new__(
        cls,
        height1: float = ...,
        height2: float = ...,
        start1: float = ...,
        duration1: float = ...,
        start2: float = ...,
        duration2: float = ...,
    ) -> Self: ...

@final
class Bumps(Road):
    def __new__(cls, bumps: Sequence[tuple[float, float, float]]) -> Self: ...

@final
class Sine(Road):
    def __new__(cls, amplitude: float = ..., omega: float = ..., phase: float = ...) -> Self: ...

@final
class Flat(Road):
    def __new__(cls) -> Self: ...

@final
class Iso8608Road(Road):
    speed: float
    length: float
    seed: int
    rms_height: float
    gd_n0: float
    waviness: float
    n_min: float
    n_max: float
    def __new__(
        cls,
        road_class: str | None = ...,
        speed: float = ...,
        length: float = ...,
        seed: int | None = None,
        *,
        gd_n0: float | None = None,
        waviness: float = ...,
        n_min: float = ...,
        n_max: float = ...,
        speed_end: float | None = None,
        harmonics: int | None = None,
    ) -> Self: ...
    def tracks(
        self, separation: float, coherence: str = ...
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def coherence(self, n: Sequence[float], separation: float, coherence: str = ...) -> npt.NDArray[np.float64]: ...

@final
class ProfileRoad(Road):
    def __new__(
        cls, distance: Sequence[float], height: Sequence[float], speed: float, speed_end: float | None = None
    ) -> Self: ...

def road(
    kind: str,
    params: list[tuple[str, float]] | None = None,
    profile: tuple[list[float], list[float]] | None = None,
    function: Callable[[float], float] | None = None,
) -> Road: ...
def roads() -> list[dict[str, Any]]: ...
def iso8608_class_limits(road_class: str) -> tuple[float, float, float]: ...
def weighting_gain(weighting: str, f: list[float]) -> npt.NDArray[np.float64]: ...
def weight(signal: list[float], fs: float, weighting: str) -> npt.NDArray[np.float64]: ...

@final
class Config: ...

def config(
    system: str = ...,
    *,
    bs: float | None = ...,
    bu: float | None = ...,
    road: Road | None = None,
    vehicle: Vehicle | None = None,
    t_end: float | None = ...,
    dt_out: float = ...,
    rtol: float = ...,
    atol: float = ...,
    max_step: float | None = None,
    first_step: float | None = None,
    max_steps: int = ...,
    breakpoints: bool = ...,
    y0: list[float] | None = None,
    alpha: float = ...,
    controller: str = ...,
    tire_contact: str = ...,
    force_limit: float | None = None,
    sample_rate: float | None = None,
    low_damping: tuple[float, float] | None = None,
    lag: float = ...,
    law: str | None = None,
    params: list[tuple[str, float]] | None = None,
    c_min: float | None = None,
    c_max: float | None = None,
    plant: str = ...,
    damper_table: tuple[list[float], list[float]] | None = None,
    spring_table: tuple[list[float], list[float]] | None = None,
    bump_stop: list[tuple[str, float]] | None = None,
    rebound_stop: list[tuple[str, float]] | None = None,
    mr_damper: str | None = None,
    mr_voltage: float | None = None,
    method: str = ...,
    damper_tables: list[tuple[list[float], list[float]]] | None = None,
    damper_levels: list[float] | None = None,
    bump_stop_table: tuple[list[float], list[float]] | None = None,
    rebound_stop_table: tuple[list[float], list[float]] | None = None,
) -> Config: ...
def dyno(
    config: Config,
    element: str,
    *,
    amplitude: float = ...,
    frequency: float = ...,
    cycles: float = ...,
    points: int = ...,
    levels: list[float] | None = None,
    c_min: float | None = None,
    c_max: float | None = None,
    damper_tables: list[tuple[list[float], list[float]]] | None = None,
    damper_levels: list[float] | None = None,
) -> dict[str, Any]: ...

DYNO_ELEMENTS: list[str]
END_STOP_VALUES: list[str]
END_STOP_TABLE_COLUMNS: list[str]
TABLE_COLUMNS: list[tuple[str, str, str]]
DYNO_DEFAULTS: tuple[str, str]
@final
class ModeRecord:
    def derive(self, t: np.ndarray, y: np.ndarray) -> dict[str, Any]: ...
    def ride_metrics(self, t: np.ndarray, y: np.ndarray, weighting: str) -> dict[str, Any]: ...

def run(config: Config) -> dict[str, Any]: ...
def run_many(configs: list[Config], threads: int | None = None) -> list[dict[str, Any]]: ...
def objective_of(config: Config) -> tuple[float, bool, str]: ...
def grid(
    config: Config,
    bs_values: list[float],
    bu_values: list[float],
    threads: int | None = None,
    *,
    lanes: str | None = None,
    keywords: dict[str, Any] | None = None,
) -> tuple[npt.NDArray[np.float64], int]: ...
def optimize(
    config: Config,
    start: list[float],
    lower: list[float],
    upper: list[float],
    *,
    f_tol: float = ...,
    step_tol: float = ...,
    shrink: float = ...,
    initial_step: list[float] | None = None,
    max_iterations: int = ...,
    max_evaluations: int = ...,
    objective: str = ...,
) -> dict[str, Any]: ...
def objective_road(objective: str) -> Iso8608Road | None: ...
def compare_systems(
    config: Config,
    *,
    keywords: dict[str, Any] | None = None,
    damper_table: tuple[list[float], list[float]] | None = None,
    damper_tables: list[tuple[list[float], list[float]]] | None = None,
    damper_levels: list[float] | None = None,
    mr_damper: str | None = None,
    mr_voltage: float | None = None,
) -> tuple[list[dict[str, Any]], list[tuple[float, float]]]: ...
def verify(rtols: list[float], vehicle: Vehicle | None = None) -> list[tuple[float, float, float, int, bool, str]]: ...
def linearisation(config: Config) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def linear_response(
    config: Config,
    f: list[float] | None = None,
    *,
    keywords: dict[str, Any] | None = None,
    speed: float | None = None,
) -> dict[str, Any]: ...
def laws() -> list[dict[str, Any]]: ...
def law_box(name: str) -> tuple[list[float], list[float]]: ...
def model_optimum(
    config: Config,
    *,
    keywords: dict[str, Any] | None = None,
    dt: float = ...,
    travel_limit: float | None = None,
    unlimited_travel: bool = False,
    contact: bool = True,
    force_limit: float | None = None,
) -> dict[str, Any]: ...
def clairvoyant(
    *,
    vehicle: Vehicle | None = None,
    alpha: float = ...,
    road: Road | None = None,
    t_end: float | None = None,
    dt: float = ...,
    travel_limit: float | None = None,
    unlimited_travel: bool = False,
    contact: bool = True,
    force_limit: float | None = None,
) -> dict[str, Any]: ...
def clairvoyant_semi_active(
    *,
    vehicle: Vehicle | None = None,
    alpha: float = ...,
    road: Road | None = None,
    t_end: float | None = None,
    dt: float = ...,
    travel_limit: float | None = None,
    unlimited_travel: bool = False,
    contact: bool = True,
    force_limit: float | None = None,
    c_min: float | None = None,
    c_max: float | None = None,
    damper_tables: list[tuple[list[float], list[float]]] | None = None,
    damper_levels: list[float] | None = None,
) -> dict[str, Any]: ...
def compare_laws(
    config: Config,
    *,
    plants: list[str] | None = None,
    travel_limit: float | None = None,
    unlimited_travel: bool = False,
    contact: bool = True,
    force_limit: float | None = None,
    c_min: float | None = None,
    c_max: float | None = None,
    c_box_min: float | None = None,
    c_box_max: float | None = None,
    dt: float = ...,
    laws: list[str] | None = None,
    progress: Callable[[int, int, str], None] | None = None,
    damper_tables: list[tuple[list[float], list[float]]] | None = None,
    damper_levels: list[float] | None = None,
) -> list[dict[str, Any]]: ...
def model_compare_laws(
    config: Config,
    *,
    keywords: dict[str, Any] | None = None,
    travel_limit: float | None = None,
    unlimited_travel: bool = False,
    contact: bool = True,
    force_limit: float | None = None,
    c_min: float | None = None,
    c_max: float | None = None,
    dt: float = ...,
    laws: list[str] | None = None,
    progress: Callable[[int, int, str], None] | None = None,
) -> list[dict[str, Any]]: ...
def sweep(
    config: Config,
    names: list[str],
    columns: list[Any],
    metrics: list[str],
    *,
    given: dict[str, Any] | None = None,
    road: Road | None = None,
    threads: int | None = None,
    lanes: str | None = None,
    part: bool = False,
    progress: Callable[[int, int, str], None] | None = None,
) -> tuple[npt.NDArray[np.float64], list[str | None], list[str]]: ...
def sweep_check(
    config: Config,
    names: list[str],
    columns: list[Any],
    *,
    given: dict[str, Any] | None = None,
    road: Road | None = None,
) -> list[str]: ...
