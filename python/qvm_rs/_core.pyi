"""Type stubs of the native module qvm_rs._core (PyO3)."""

from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

__version__: str
TABLE2_STARTS: List[List[float]]
LANDSCAPE_GRID: List[int]
GAIN_BOX: List[Tuple[float, float]]
DEFAULT_GAINS: Tuple[float, float]
DEFAULT_ALPHA: float
DEFAULT_SYSTEM: str
MAX_THREADS: int
DEFAULT_WEIGHTING: str
COMPARISON_DT_OUT: float
VERIFICATION_RTOLS: List[float]
HOOKE_JEEVES_DEFAULTS: Dict[str, Any]
SYSTEMS: List[str]
COLUMNS: List[str]
SIGNALS: List[str]
HALF_CAR_COLUMNS: List[str]
HALF_CAR_SIGNALS: List[str]
DEFAULT_SEAT: float
PITCH_FACTOR: float
COMFORT_LIMIT: float
SAFETY_LIMIT_G: float
DEFAULT_LAW: str
LAW_PARAMETERS: List[str]
COMPARISON_COLUMNS: List[str]
LAW_COMPARISON_COLUMNS: List[str]
CLAIRVOYANT_DT: float
SEMI_ACTIVE_SUBSTEPS: int
SWEEP_METRICS: List[str]
SWEEP_DEFAULT_METRICS: List[str]
SWEEP_PARAMETERS: List[str]
SWEEP_MAX_POINTS: int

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
    damper_range: Tuple[float, float]
    """The variable damper's default (c_min, c_max) on this vehicle: csh1 / 2 to 2 csh1, N s/m."""
    def __init__(self, **params: float) -> None: ...
    @staticmethod
    def field_names() -> List[str]: ...
    def to_dict(self) -> Dict[str, float]: ...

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
    def __init__(
        self,
        *,
        mass: Optional[float] = None,
        pitch_inertia: Optional[float] = None,
        a: Optional[float] = None,
        b: Optional[float] = None,
        front: Optional[Dict[str, float]] = None,
        rear: Optional[Dict[str, float]] = None,
    ) -> None: ...
    def to_dict(self) -> Dict[str, Any]: ...

def run_half_car(config: "Config", vehicle: HalfCar, keywords: Dict[str, Any]) -> Dict[str, Any]: ...
def half_car_linear(config: "Config", vehicle: HalfCar, f: List[float], keywords: Dict[str, Any]) -> Dict[str, Any]: ...
def half_car_objective_of(config: "Config", vehicle: HalfCar, keywords: Dict[str, Any]) -> Tuple[float, bool, str]: ...
def half_car_compare_rows(
    config: "Config", vehicle: HalfCar, keywords: Dict[str, Any]
) -> Tuple[List[Dict[str, Any]], List[Tuple[float, float]]]: ...
def half_car_tuning_box(
    config: "Config", vehicle: HalfCar, keywords: Dict[str, Any]
) -> Tuple[List[str], List[float], List[float]]: ...
def optimize_half_car(
    config: "Config",
    vehicle: HalfCar,
    keywords: Dict[str, Any],
    start: List[float],
    lower: List[float],
    upper: List[float],
    *,
    f_tol: float = ...,
    step_tol: float = ...,
    shrink: float = ...,
    initial_step: Optional[List[float]] = None,
    max_iterations: int = ...,
    max_evaluations: int = ...,
) -> Dict[str, Any]: ...

class Road:
    duration: Optional[float]
    def height(self, t: Sequence[float]) -> npt.NDArray[np.float64]: ...
    def profile(self) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def breakpoints(self, t0: float, t1: float) -> List[float]: ...

class CosineBump(Road):
    def __init__(
        self,
        height: float,
        start: float,
        duration: Optional[float] = None,
        *,
        length: Optional[float] = None,
        speed: Optional[float] = None,
    ) -> None: ...

class DoubleBump(Road):
    def __init__(
        self,
        height1: float = ...,
        height2: float = ...,
        start1: float = ...,
        duration1: float = ...,
        start2: float = ...,
        duration2: float = ...,
    ) -> None: ...

class Bumps(Road):
    def __init__(self, bumps: Sequence[Tuple[float, float, float]]) -> None: ...

class Sine(Road):
    def __init__(self, amplitude: float = ..., omega: float = ..., phase: float = ...) -> None: ...

class Flat(Road):
    def __init__(self) -> None: ...

class Iso8608Road(Road):
    rms_height: float
    gd_n0: float
    waviness: float
    n_min: float
    n_max: float
    def __init__(
        self,
        road_class: Optional[str] = ...,
        speed: float = ...,
        length: float = ...,
        seed: int = ...,
        *,
        gd_n0: Optional[float] = None,
        waviness: float = ...,
        n_min: float = ...,
        n_max: float = ...,
        speed_end: Optional[float] = None,
        harmonics: Optional[int] = None,
    ) -> None: ...

class ProfileRoad(Road):
    def __init__(
        self, distance: Sequence[float], height: Sequence[float], speed: float, speed_end: Optional[float] = None
    ) -> None: ...

def iso8608_class_limits(road_class: str) -> Tuple[float, float, float]: ...
def weighting_gain(weighting: str, f: List[float]) -> npt.NDArray[np.float64]: ...
def weight(signal: List[float], fs: float, weighting: str) -> npt.NDArray[np.float64]: ...

class Config: ...

def config(
    system: str = ...,
    *,
    bs: Optional[float] = ...,
    bu: Optional[float] = ...,
    road: Optional[Road] = None,
    vehicle: Optional[Vehicle] = None,
    t_end: Optional[float] = ...,
    dt_out: float = ...,
    rtol: float = ...,
    atol: float = ...,
    max_step: Optional[float] = None,
    first_step: Optional[float] = None,
    max_steps: int = ...,
    breakpoints: bool = ...,
    y0: Optional[List[float]] = None,
    alpha: float = ...,
    controller: str = ...,
    tire_contact: str = ...,
    force_limit: Optional[float] = None,
    sample_rate: Optional[float] = None,
    low_damping: Optional[Tuple[float, float]] = None,
    lag: float = ...,
    law: Optional[str] = None,
    params: Optional[List[Tuple[str, float]]] = None,
    c_min: Optional[float] = None,
    c_max: Optional[float] = None,
    plant: str = ...,
) -> Config: ...
class ModeRecord:
    def derive(self, t: np.ndarray, y: np.ndarray) -> Dict[str, Any]: ...
    def ride_metrics(self, t: np.ndarray, y: np.ndarray, weighting: str) -> Dict[str, Any]: ...

def run(config: Config) -> Dict[str, Any]: ...
def run_many(configs: List[Config], threads: Optional[int] = None) -> List[Dict[str, Any]]: ...
def objective_of(config: Config) -> Tuple[float, bool, str]: ...
def grid(
    config: Config, bs_values: List[float], bu_values: List[float], threads: Optional[int] = None
) -> Tuple[npt.NDArray[np.float64], int]: ...
def optimize(
    config: Config,
    start: List[float],
    lower: List[float],
    upper: List[float],
    *,
    f_tol: float = ...,
    step_tol: float = ...,
    shrink: float = ...,
    initial_step: Optional[List[float]] = None,
    max_iterations: int = ...,
    max_evaluations: int = ...,
    objective: str = ...,
) -> Dict[str, Any]: ...
def objective_road(objective: str) -> Optional[Iso8608Road]: ...
def compare_systems(config: Config) -> Tuple[List[Dict[str, Any]], List[Tuple[float, float]]]: ...
def verify(rtols: List[float], vehicle: Optional[Vehicle] = None) -> List[Tuple[float, float, float, int, bool, str]]: ...
def linearisation(config: Config) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def frequency_response(
    system: str, f: Optional[List[float]] = ..., *, bs: Optional[float] = ..., bu: Optional[float] = ..., vehicle: Optional[Vehicle] = None
) -> Dict[str, Any]: ...
def laws() -> List[Dict[str, Any]]: ...
def law_box(name: str) -> Tuple[List[float], List[float]]: ...
def clairvoyant(
    *,
    vehicle: Optional[Vehicle] = None,
    alpha: float = ...,
    road: Optional[Road] = None,
    t_end: Optional[float] = None,
    dt: float = ...,
    travel_limit: Optional[float] = None,
    unlimited_travel: bool = False,
    contact: bool = True,
    force_limit: Optional[float] = None,
) -> Dict[str, Any]: ...
def clairvoyant_semi_active(
    *,
    vehicle: Optional[Vehicle] = None,
    alpha: float = ...,
    road: Optional[Road] = None,
    t_end: Optional[float] = None,
    dt: float = ...,
    travel_limit: Optional[float] = None,
    unlimited_travel: bool = False,
    contact: bool = True,
    force_limit: Optional[float] = None,
    c_min: Optional[float] = None,
    c_max: Optional[float] = None,
) -> Dict[str, Any]: ...
def compare_laws(
    config: Config,
    *,
    plants: Optional[List[str]] = None,
    travel_limit: Optional[float] = None,
    unlimited_travel: bool = False,
    contact: bool = True,
    force_limit: Optional[float] = None,
    c_min: Optional[float] = None,
    c_max: Optional[float] = None,
    c_box_min: Optional[float] = None,
    c_box_max: Optional[float] = None,
    dt: float = ...,
    progress: Optional[Callable[[int, int, str], None]] = None,
) -> List[Dict[str, Any]]: ...
def sweep(
    config: Config,
    names: List[str],
    columns: List[Any],
    metrics: List[str],
    *,
    given: Optional[Dict[str, Any]] = None,
    iso: Optional[Iso8608Road] = None,
    threads: Optional[int] = None,
    part: bool = False,
    progress: Optional[Callable[[int, int, str], None]] = None,
) -> Tuple[npt.NDArray[np.float64], List[Optional[str]]]: ...
def sweep_check(
    config: Config,
    names: List[str],
    columns: List[Any],
    *,
    given: Optional[Dict[str, Any]] = None,
    iso: Optional[Iso8608Road] = None,
) -> None: ...
