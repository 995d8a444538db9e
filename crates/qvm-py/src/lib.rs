//! `qvm_rs._core`: the Python face of qvm-core. This crate only converts types, maps errors to
//! Python exceptions (invalid input -> `ValueError`) and releases the GIL around every solve.

// PyO3 return types (tuples of bound arrays) are long by nature.
#![allow(clippy::type_complexity)]

use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::intern;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use pyo3::{PyClass, PyClassInitializer};
use qvm_core::analysis::comfort::Weighting;
use qvm_core::batch::objective_grid;
use qvm_core::optimize::{hooke_jeeves, Bounds, HookeJeevesOptions};
use qvm_core::paper::comparison::{compare, Statistic};
use qvm_core::paper::verification::sine_verification;
use qvm_core::paper::{gain_objective_kind, ObjectiveKind, TABLE2_STARTS};
use qvm_core::road::{BumpSequence, CosineBump, Road, RoadInput, Sine};
use qvm_core::road::{DistanceProfile, Iso8608, RoadClass};
use qvm_core::{
    objective, simulate_states, Gains, ModeRecord, QvmError, Sample, SimulationConfig,
    SolverOptions, StateRun, StepController, SystemKind, Vehicle,
};

fn value_error(e: QvmError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// Vehicle parameters (the paper's Table 1 by default), validated on construction.
#[pyclass(name = "Vehicle", module = "qvm_rs", frozen, eq)]
#[derive(Clone, PartialEq)]
struct PyVehicle {
    inner: Vehicle,
}

#[pymethods]
impl PyVehicle {
    #[new]
    #[pyo3(signature = (**params))]
    fn new(params: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut inner = Vehicle::paper();
        if let Some(d) = params {
            for (k, v) in d.iter() {
                let key: String = k.extract()?;
                let value: f64 = v.extract().map_err(|_| {
                    PyValueError::new_err(format!("invalid {key}: expected a number"))
                })?;
                inner.set(&key, value).map_err(value_error)?;
            }
        }
        Ok(PyVehicle { inner })
    }

    /// The twelve parameter names, in Table 1 order.
    #[staticmethod]
    fn field_names() -> Vec<&'static str> {
        Vehicle::field_names().to_vec()
    }

    /// The parameters as a dict.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for name in Vehicle::field_names() {
            d.set_item(name, self.inner.get(name))?;
        }
        Ok(d)
    }

    /// Static tire load g (m_s + m_u), N.
    #[getter]
    fn static_tire_load(&self) -> f64 {
        self.inner.static_tire_load()
    }

    fn __getattr__(&self, name: &str) -> PyResult<f64> {
        self.inner.get(name).ok_or_else(|| {
            pyo3::exceptions::PyAttributeError::new_err(format!(
                "Vehicle has no parameter '{name}'"
            ))
        })
    }

    fn __repr__(&self) -> String {
        let parts: Vec<String> = Vehicle::field_names()
            .iter()
            .map(|n| format!("{n}={}", self.inner.get(n).unwrap_or(f64::NAN)))
            .collect();
        format!("Vehicle({})", parts.join(", "))
    }
}

/// A road input z_r(t). Build one with `DoubleBump`, `CosineBump`, `Bumps`, `Sine` or `Flat`.
#[pyclass(name = "Road", module = "qvm_rs", subclass, frozen)]
#[derive(Clone)]
struct PyRoad {
    inner: RoadInput,
}

#[pymethods]
impl PyRoad {
    /// Road height at each time, m.
    fn height<'py>(&self, py: Python<'py>, t: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
        t.iter()
            .map(|&x| self.inner.height(x))
            .collect::<Vec<f64>>()
            .into_pyarray(py)
    }

    /// Instants in (t0, t1) where the road's formula changes.
    fn breakpoints(&self, t0: f64, t1: f64) -> Vec<f64> {
        self.inner.breakpoints(t0, t1)
    }

    /// Time to drive a profile road, s; None for roads without an end.
    #[getter]
    fn duration(&self) -> Option<f64> {
        self.inner.duration()
    }

    /// The knots (distance, height) of a profile road, m.
    fn profile<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>)> {
        match &self.inner {
            RoadInput::Profile(p) => {
                let (x, z) = p.samples();
                Ok((x.to_vec().into_pyarray(py), z.to_vec().into_pyarray(py)))
            }
            _ => Err(PyValueError::new_err(
                "only profile roads (Iso8608Road, ProfileRoad) have a distance profile",
            )),
        }
    }

    fn __repr__(&self) -> String {
        format!("{:?}", self.inner)
    }
}

fn road_subclass<T: PyClass<BaseType = PyRoad>>(t: T, road: RoadInput) -> PyClassInitializer<T> {
    PyClassInitializer::from(PyRoad { inner: road }).add_subclass(t)
}

fn bump(
    height: f64,
    start: f64,
    duration: Option<f64>,
    length: Option<f64>,
    speed: Option<f64>,
) -> PyResult<CosineBump> {
    match (duration, length, speed) {
        (Some(d), None, None) => CosineBump::new(height, start, d),
        (None, Some(l), Some(v)) => CosineBump::from_length(height, start, l, v),
        _ => {
            return Err(PyValueError::new_err(
                "give a bump either duration= or both length= (m) and speed= (m/s)",
            ))
        }
    }
    .map_err(value_error)
}

/// One cosine bump z_r = H/2 (1 - cos(2 pi (t - start)/duration)) on [start, start + duration].
#[pyclass(name = "CosineBump", module = "qvm_rs", extends = PyRoad, frozen)]
struct PyCosineBump;

#[pymethods]
impl PyCosineBump {
    #[new]
    #[pyo3(signature = (height, start, duration=None, *, length=None, speed=None))]
    fn new(
        height: f64,
        start: f64,
        duration: Option<f64>,
        length: Option<f64>,
        speed: Option<f64>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let b = bump(height, start, duration, length, speed)?;
        let seq = BumpSequence::new(vec![b]).map_err(value_error)?;
        Ok(road_subclass(PyCosineBump, RoadInput::Bumps(seq)))
    }
}

/// The paper's double cosine bump (Eq. 23, Table 3), with adjustable heights and timing.
#[pyclass(name = "DoubleBump", module = "qvm_rs", extends = PyRoad, frozen)]
struct PyDoubleBump;

#[pymethods]
impl PyDoubleBump {
    #[new]
    #[pyo3(signature = (height1=0.05, height2=0.1, start1=0.5, duration1=0.25, start2=2.0, duration2=0.5))]
    fn new(
        height1: f64,
        height2: f64,
        start1: f64,
        duration1: f64,
        start2: f64,
        duration2: f64,
    ) -> PyResult<PyClassInitializer<Self>> {
        let first = CosineBump::new(height1, start1, duration1).map_err(value_error)?;
        let second = CosineBump::new(height2, start2, duration2).map_err(value_error)?;
        let seq = BumpSequence::new(vec![first, second]).map_err(value_error)?;
        Ok(road_subclass(PyDoubleBump, RoadInput::Bumps(seq)))
    }
}

/// A sequence of non-overlapping cosine bumps, each given as (height, start, duration).
#[pyclass(name = "Bumps", module = "qvm_rs", extends = PyRoad, frozen)]
struct PyBumps;

#[pymethods]
impl PyBumps {
    #[new]
    fn new(bumps: Vec<(f64, f64, f64)>) -> PyResult<PyClassInitializer<Self>> {
        let list = bumps
            .into_iter()
            .map(|(h, s, d)| CosineBump::new(h, s, d))
            .collect::<Result<Vec<_>, _>>()
            .map_err(value_error)?;
        let seq = BumpSequence::new(list).map_err(value_error)?;
        Ok(road_subclass(PyBumps, RoadInput::Bumps(seq)))
    }
}

/// A sine road z_r = amplitude sin(omega t + phase); the default is the paper's 0.1 sin(2t).
#[pyclass(name = "Sine", module = "qvm_rs", extends = PyRoad, frozen)]
struct PySine;

#[pymethods]
impl PySine {
    #[new]
    #[pyo3(signature = (amplitude=0.1, omega=2.0, phase=0.0))]
    fn new(amplitude: f64, omega: f64, phase: f64) -> PyResult<PyClassInitializer<Self>> {
        let s = Sine::new(amplitude, omega, phase).map_err(value_error)?;
        Ok(road_subclass(PySine, RoadInput::Sine(s)))
    }
}

/// An ISO 8608 random road of class A-H (or explicit gd_n0, m^3) driven at `speed` m/s.
#[pyclass(name = "Iso8608Road", module = "qvm_rs", extends = PyRoad, frozen)]
struct PyIso8608Road {
    #[pyo3(get)]
    rms_height: f64,
    #[pyo3(get)]
    gd_n0: f64,
    #[pyo3(get)]
    waviness: f64,
    #[pyo3(get)]
    n_min: f64,
    #[pyo3(get)]
    n_max: f64,
}

#[pymethods]
impl PyIso8608Road {
    #[new]
    #[pyo3(signature = (road_class="C", speed=15.0, length=500.0, seed=1, *, gd_n0=None,
        waviness=2.0, n_min=0.011, n_max=2.83, speed_end=None, harmonics=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        road_class: &str,
        speed: f64,
        length: f64,
        seed: u64,
        gd_n0: Option<f64>,
        waviness: f64,
        n_min: f64,
        n_max: f64,
        speed_end: Option<f64>,
        harmonics: Option<usize>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let class: RoadClass = road_class.parse().map_err(value_error)?;
        let spec = Iso8608 {
            gd_n0: gd_n0.unwrap_or(class.gd_n0()),
            waviness,
            n_min,
            n_max,
            speed_end,
            harmonics,
            ..Iso8608::class(class, speed, length, seed)
        };
        let profile = spec.realise().map_err(value_error)?;
        let me = PyIso8608Road {
            rms_height: spec.rms_height(),
            gd_n0: spec.gd_n0,
            waviness: spec.waviness,
            n_min: spec.n_min,
            n_max: spec.n_max,
        };
        Ok(road_subclass(me, RoadInput::from(profile)))
    }
}

/// A measured profile (distances in m, strictly increasing; heights in m), driven at `speed`.
#[pyclass(name = "ProfileRoad", module = "qvm_rs", extends = PyRoad, frozen)]
struct PyProfileRoad;

#[pymethods]
impl PyProfileRoad {
    #[new]
    #[pyo3(signature = (distance, height, speed, speed_end=None))]
    fn new(
        distance: Vec<f64>,
        height: Vec<f64>,
        speed: f64,
        speed_end: Option<f64>,
    ) -> PyResult<PyClassInitializer<Self>> {
        let p = DistanceProfile::from_samples(distance, height, speed, speed_end)
            .map_err(value_error)?;
        Ok(road_subclass(PyProfileRoad, RoadInput::from(p)))
    }
}

/// The class limits (lower, upper) of Gd(n0) of an ISO 8608 class, m^3.
#[pyfunction]
fn iso8608_class_limits(road_class: &str) -> PyResult<(f64, f64, f64)> {
    let c: RoadClass = road_class.parse().map_err(value_error)?;
    let (lo, hi) = c.limits();
    Ok((lo, c.gd_n0(), hi))
}

fn weighting_of(name: &str) -> PyResult<Weighting> {
    name.parse().map_err(value_error)
}

/// |W(j 2 pi f)| of an ISO 2631-1 weighting at each frequency (Hz).
#[pyfunction]
fn weighting_gain<'py>(
    py: Python<'py>,
    weighting: &str,
    f: Vec<f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let w = weighting_of(weighting)?;
    Ok(f.iter()
        .map(|&x| w.gain(x))
        .collect::<Vec<f64>>()
        .into_pyarray(py))
}

/// The weighting applied causally to a signal sampled at fs Hz.
#[pyfunction]
fn weight<'py>(
    py: Python<'py>,
    signal: Vec<f64>,
    fs: f64,
    weighting: &str,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let w = weighting_of(weighting)?;
    Ok(w.filter(&signal, fs).map_err(value_error)?.into_pyarray(py))
}

/// A flat road.
#[pyclass(name = "Flat", module = "qvm_rs", extends = PyRoad, frozen)]
struct PyFlat;

#[pymethods]
impl PyFlat {
    #[new]
    fn new() -> PyClassInitializer<Self> {
        road_subclass(PyFlat, RoadInput::Flat)
    }
}

/// A validated run configuration (see `qvm_rs.simulate` for the arguments).
#[pyclass(name = "Config", module = "qvm_rs", frozen)]
#[derive(Clone)]
struct PyConfig {
    inner: SimulationConfig,
}

#[pymethods]
impl PyConfig {
    fn __repr__(&self) -> String {
        format!("{:?}", self.inner)
    }
}

fn controller(name: &str) -> PyResult<StepController> {
    match name {
        "integral" | "scipy" => Ok(StepController::Integral),
        "pi" => Ok(StepController::ProportionalIntegral { beta: 0.04 }),
        _ => Err(PyValueError::new_err(format!(
            "unknown controller '{name}': expected 'integral' (scipy's) or 'pi'"
        ))),
    }
}

/// Build and validate a configuration.
#[pyfunction]
#[pyo3(signature = (system="passive", *, bs=841.0, bu=2512.0, road=None, vehicle=None, t_end=4.0,
    dt_out=1e-3, rtol=1e-6, atol=1e-9, max_step=None, first_step=None, max_steps=10_000_000,
    breakpoints=true, y0=None, alpha=5.0, controller="integral", tire_contact="bilateral",
    force_limit=None, sample_rate=None, low_damping=None, lag=0.0))]
#[allow(clippy::too_many_arguments)]
fn config(
    system: &str,
    bs: f64,
    bu: f64,
    road: Option<PyRef<'_, PyRoad>>,
    vehicle: Option<PyRef<'_, PyVehicle>>,
    t_end: f64,
    dt_out: f64,
    rtol: f64,
    atol: f64,
    max_step: Option<f64>,
    first_step: Option<f64>,
    max_steps: usize,
    breakpoints: bool,
    y0: Option<Vec<f64>>,
    alpha: f64,
    controller: &str,
    tire_contact: &str,
    force_limit: Option<f64>,
    sample_rate: Option<f64>,
    low_damping: Option<(f64, f64)>,
    lag: f64,
) -> PyResult<PyConfig> {
    let tire_contact: qvm_core::TireContact = tire_contact.parse().map_err(value_error)?;
    let system: SystemKind = system.parse().map_err(value_error)?;
    let y0 = match y0 {
        None => [0.0; 4],
        Some(v) => <[f64; 4]>::try_from(v.as_slice()).map_err(|_| {
            PyValueError::new_err(format!(
                "y0 must have 4 values [z_s, z_u, dz_s/dt, dz_u/dt], got {}",
                v.len()
            ))
        })?,
    };
    let mut solver = SolverOptions::default()
        .rtol(rtol)
        .atol(atol)
        .max_steps(max_steps)
        .use_breakpoints(breakpoints)
        .controller(self::controller(controller)?);
    if let Some(h) = max_step {
        solver = solver.max_step(h);
    }
    if let Some(h) = first_step {
        solver = solver.first_step(h);
    }
    let inner = SimulationConfig {
        system,
        vehicle: vehicle.map_or_else(Vehicle::paper, |v| v.inner),
        gains: Gains { bs, bu },
        road: road.map_or_else(RoadInput::double_bump, |r| r.inner.clone()),
        t_end,
        dt_out,
        solver,
        y0,
        alpha,
        tire_contact,
        actuator: qvm_core::Actuator {
            force_limit: force_limit.unwrap_or(f64::INFINITY),
            sample_rate,
            low_damping,
            lag,
        },
    }
    .validated()
    .map_err(value_error)?;
    Ok(PyConfig { inner })
}

/// What a run's states do not tell (its modes, an actuator lag's force) and its configuration:
/// derives every other signal from the states.
#[pyclass(name = "ModeRecord", module = "qvm_rs", frozen)]
struct PyModeRecord {
    config: SimulationConfig,
    record: ModeRecord,
}

#[pymethods]
impl PyModeRecord {
    /// The signals of `SIGNALS` that are not states (a dict of arrays) and the device's effort
    /// (`"actuator"`, a dict), from the run's times `t` and states `y` (shape (4, n)).
    fn derive<'py>(
        &self,
        py: Python<'py>,
        t: PyReadonlyArray1<'py, f64>,
        y: PyReadonlyArray2<'py, f64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let (t, y) = (t.as_slice()?, y.as_slice()?);
        // The GIL stays held: the arrays are Python's and are read in place.
        let (block, effort) = self
            .record
            .derive_rows(&self.config, t, y)
            .map_err(value_error)?;
        // Each signal is a row of one read-only block.
        let rows = ModeRecord::DERIVED.len();
        let block = read_only(block.into_pyarray(py).reshape([rows, t.len()])?)?;
        let d = PyDict::new(py);
        for (i, &k) in ModeRecord::DERIVED.iter().enumerate() {
            d.set_item(Sample::NAMES[k], block.get_item(i)?)?;
        }
        let act = PyDict::new(py);
        act.set_item("peak_force", effort.peak_force)?;
        act.set_item("rms_force", effort.rms_force)?;
        act.set_item("energy", effort.energy)?;
        act.set_item("mean_power", effort.mean_power)?;
        act.set_item("dissipated", effort.dissipated)?;
        act.set_item("injected", effort.injected)?;
        d.set_item("actuator", act)?;
        Ok(d)
    }

    /// ISO 2631-1 ride comfort and road holding of the run from its times `t` and states `y`
    /// (the same numbers as `qvm-cli comfort` from the same run).
    fn ride_metrics<'py>(
        &self,
        py: Python<'py>,
        t: PyReadonlyArray1<'py, f64>,
        y: PyReadonlyArray2<'py, f64>,
        weighting: &str,
    ) -> PyResult<Bound<'py, PyDict>> {
        let w = weighting_of(weighting)?;
        let m = qvm_core::analysis::comfort::ride_metrics_of_states(
            &self.config,
            &self.record,
            t.as_slice()?,
            y.as_slice()?,
            w,
        )
        .map_err(value_error)?;
        let d = PyDict::new(py);
        d.set_item("a_w", m.comfort.a_w)?;
        d.set_item("vdv", m.comfort.vdv)?;
        d.set_item("mtvv", m.comfort.mtvv)?;
        d.set_item("crest_factor", m.comfort.crest_factor)?;
        d.set_item("comfort_band", m.comfort.band)?;
        d.set_item("rms_dynamic_tire_load", m.rms_dynamic_tire_load)?;
        d.set_item("dynamic_load_ratio", m.dynamic_load_ratio)?;
        d.set_item("max_suspension_travel", m.max_suspension_travel)?;
        Ok(d)
    }
}

/// `a`, made read-only: a run's signals all follow from one another, so none may be edited.
fn read_only<'py, T>(a: Bound<'py, T>) -> PyResult<Bound<'py, T>> {
    a.as_any()
        .call_method1(intern!(a.py(), "setflags"), (false,))?;
    Ok(a)
}

fn to_dict<'py>(
    py: Python<'py>,
    config: SimulationConfig,
    run: StateRun,
) -> PyResult<Bound<'py, PyDict>> {
    // The keys are interned: the same string objects every run, hashed once.
    let d = PyDict::new(py);
    let n = run.t.len();
    d.set_item(intern!(py, "t"), read_only(run.t.into_pyarray(py))?)?;
    d.set_item(
        intern!(py, "y"),
        read_only(run.states.into_pyarray(py).reshape([4, n])?)?,
    )?;
    let s = &run.summary;
    d.set_item(intern!(py, "status"), s.status.code())?;
    d.set_item(intern!(py, "success"), s.status.is_success())?;
    d.set_item(intern!(py, "message"), s.status.message())?;
    d.set_item(intern!(py, "t_final"), s.t_final)?;
    d.set_item(intern!(py, "nfev"), s.stats.nfev)?;
    d.set_item(intern!(py, "naccept"), s.stats.naccept)?;
    d.set_item(intern!(py, "nreject"), s.stats.nreject)?;
    d.set_item(intern!(py, "switches"), s.switches)?;
    d.set_item(intern!(py, "slides"), s.slides)?;
    d.set_item(intern!(py, "sliding_time"), s.sliding_time)?;
    let loss = PyDict::new(py);
    loss.set_item(intern!(py, "episodes"), s.contact_loss.episodes)?;
    loss.set_item(intern!(py, "total_time"), s.contact_loss.total_time)?;
    loss.set_item(intern!(py, "first_time"), s.contact_loss.first_time)?;
    d.set_item(intern!(py, "contact_loss"), loss)?;
    let air = PyDict::new(py);
    air.set_item(intern!(py, "episodes"), s.airborne.episodes)?;
    air.set_item(intern!(py, "total_time"), s.airborne.total_time)?;
    air.set_item(intern!(py, "longest"), s.airborne.longest)?;
    air.set_item(intern!(py, "first_time"), s.airborne.first_time)?;
    d.set_item(intern!(py, "airborne"), air)?;
    d.set_item(intern!(py, "objective"), s.objective)?;
    d.set_item(
        intern!(py, "record"),
        PyModeRecord {
            config,
            record: run.record,
        },
    )?;
    Ok(d)
}

/// Run one configuration; returns a dict with the times, the states (4, n), the statistics
/// and the record that derives the other signals.
#[pyfunction]
fn run<'py>(py: Python<'py>, config: PyRef<'_, PyConfig>) -> PyResult<Bound<'py, PyDict>> {
    let cfg = config.inner.clone();
    let run = py.detach(|| simulate_states(&cfg)).map_err(value_error)?;
    to_dict(py, cfg, run)
}

/// Run many configurations in parallel (`threads=None`: all cores).
#[pyfunction]
#[pyo3(signature = (configs, threads=None))]
fn run_many<'py>(
    py: Python<'py>,
    configs: Vec<PyRef<'_, PyConfig>>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyList>> {
    let cfgs: Vec<SimulationConfig> = configs.iter().map(|c| c.inner.clone()).collect();
    let results = py
        .detach(|| qvm_core::batch::map_parallel(&cfgs, threads, simulate_states))
        .map_err(value_error)?;
    let list = PyList::empty(py);
    for (r, cfg) in results.into_iter().zip(cfgs) {
        list.append(to_dict(py, cfg, r.map_err(value_error)?)?)?;
    }
    Ok(list)
}

/// The objective of one configuration: (f, success, message).
#[pyfunction]
fn objective_of(py: Python<'_>, config: PyRef<'_, PyConfig>) -> PyResult<(f64, bool, String)> {
    let cfg = config.inner.clone();
    let s = py.detach(move || objective(&cfg)).map_err(value_error)?;
    Ok((s.objective, s.status.is_success(), s.status.message()))
}

/// The objective over a (bs, bu) grid: an array of shape (len(bs_values), len(bu_values)).
#[pyfunction]
#[pyo3(signature = (config, bs_values, bu_values, threads=None))]
fn grid<'py>(
    py: Python<'py>,
    config: PyRef<'_, PyConfig>,
    bs_values: Vec<f64>,
    bu_values: Vec<f64>,
    threads: Option<usize>,
) -> PyResult<(Bound<'py, PyArray2<f64>>, usize)> {
    let cfg = config.inner.clone();
    let (nb, nu) = (bs_values.len(), bu_values.len());
    let g = py
        .detach(move || objective_grid(&cfg, &bs_values, &bu_values, threads))
        .map_err(value_error)?;
    let arr = g.f.into_pyarray(py).reshape([nb, nu])?;
    Ok((arr, g.failures))
}

/// Hooke-Jeeves over (bs, bu) for the configuration's system; returns a dict.
#[pyfunction]
#[pyo3(signature = (config, start, lower, upper, *, f_tol=1e-9, step_tol=1e-6, shrink=0.5,
    initial_step=None, max_iterations=10_000, max_evaluations=100_000, objective="bump"))]
#[allow(clippy::too_many_arguments)]
fn optimize<'py>(
    py: Python<'py>,
    config: PyRef<'_, PyConfig>,
    start: Vec<f64>,
    lower: Vec<f64>,
    upper: Vec<f64>,
    f_tol: f64,
    step_tol: f64,
    shrink: f64,
    initial_step: Option<Vec<f64>>,
    max_iterations: usize,
    max_evaluations: usize,
    objective: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let kind: ObjectiveKind = objective.parse().map_err(value_error)?;
    let cfg = config.inner.clone();
    if kind == ObjectiveKind::Weighted {
        Weighting::Wk
            .check_rate(1.0 / cfg.dt_out)
            .map_err(value_error)?;
    }
    if !cfg.system.uses_gains() {
        return Err(PyValueError::new_err(format!(
            "system '{}' has no gains to optimise: use 'active' or 'semi-active'",
            cfg.system
        )));
    }
    let bounds = Bounds::new(lower, upper).map_err(value_error)?;
    if bounds.len() != 2 {
        return Err(PyValueError::new_err(
            "bounds must be ((bs_min, bs_max), (bu_min, bu_max))",
        ));
    }
    let opts = HookeJeevesOptions {
        initial_step,
        shrink,
        f_tol,
        step_tol,
        max_iterations,
        max_evaluations,
        record_history: true,
    };
    let r = py
        .detach(move || {
            let f = gain_objective_kind(&cfg, kind);
            let mut obj = |x: &[f64]| f(x);
            hooke_jeeves(&mut obj, &start, &bounds, &opts, None)
        })
        .map_err(value_error)?;
    let d = PyDict::new(py);
    d.set_item("x", r.x.clone().into_pyarray(py))?;
    d.set_item("fun", r.f)?;
    d.set_item("nit", r.iterations)?;
    d.set_item("nfev", r.evaluations)?;
    d.set_item("non_finite_evaluations", r.non_finite_evaluations)?;
    d.set_item("stop_reason", r.stop.name())?;
    d.set_item("message", r.stop.message())?;
    d.set_item("success", r.stop.converged() && r.f.is_finite())?;
    let hist: Vec<f64> = r
        .history
        .iter()
        .flat_map(|h| [h.x[0], h.x[1], h.f])
        .collect();
    let n = r.history.len();
    d.set_item("history", hist.into_pyarray(py).reshape([n, 3])?)?;
    Ok(d)
}

/// The section 6 comparison: a list of row dicts and the bump windows.
#[pyfunction]
fn compare_systems<'py>(
    py: Python<'py>,
    config: PyRef<'_, PyConfig>,
) -> PyResult<(Bound<'py, PyList>, Vec<(f64, f64)>)> {
    let cfg = config.inner.clone();
    let c = py.detach(move || compare(&cfg)).map_err(value_error)?;
    let list = PyList::empty(py);
    for r in &c.rows {
        let d = PyDict::new(py);
        let name = match r.statistic {
            Statistic::Peak => r.signal.name().to_string(),
            Statistic::Rms => format!("{}_rms", r.signal.name()),
        };
        d.set_item("signal", name)?;
        d.set_item("bump", r.bump)?;
        d.set_item("passive", r.passive)?;
        d.set_item("active", r.active)?;
        d.set_item("semi_active", r.semi_active)?;
        d.set_item("active_reduction_pct", r.reduction_pct(r.active))?;
        d.set_item("semi_active_reduction_pct", r.reduction_pct(r.semi_active))?;
        list.append(d)?;
    }
    for l in &c.limits {
        let d = PyDict::new(py);
        d.set_item("signal", format!("{}_ok", l.limit))?;
        d.set_item("bump", l.bump)?;
        d.set_item("passive", l.passive)?;
        d.set_item("active", l.active)?;
        d.set_item("semi_active", l.semi_active)?;
        list.append(d)?;
    }
    Ok((list, c.windows))
}

/// The sine verification: a list of (rtol, max_abs_error_body, max_abs_error_wheel, nfev).
#[pyfunction]
#[pyo3(signature = (rtols, vehicle=None))]
fn verify(
    py: Python<'_>,
    rtols: Vec<f64>,
    vehicle: Option<PyRef<'_, PyVehicle>>,
) -> PyResult<Vec<(f64, f64, f64, usize)>> {
    let v = vehicle.map_or_else(Vehicle::paper, |v| v.inner);
    let rows = py
        .detach(move || sine_verification(&v, &rtols))
        .map_err(value_error)?;
    Ok(rows
        .into_iter()
        .map(|r| (r.rtol, r.max_abs_error_body, r.max_abs_error_wheel, r.nfev))
        .collect())
}

/// The linearisation (A, b) of a linear system (passive-linear, passive with its linear terms,
/// active): x' = A x + b z_r.
#[pyfunction]
#[pyo3(signature = (system, *, bs=841.0, bu=2512.0, vehicle=None))]
fn linearisation<'py>(
    py: Python<'py>,
    system: &str,
    bs: f64,
    bu: f64,
    vehicle: Option<PyRef<'_, PyVehicle>>,
) -> PyResult<(Bound<'py, PyArray2<f64>>, Bound<'py, PyArray1<f64>>)> {
    let kind: SystemKind = system.parse().map_err(value_error)?;
    let gains = Gains::new(bs, bu).map_err(value_error)?;
    let v = vehicle.map_or_else(Vehicle::paper, |v| v.inner);
    let car = qvm_core::model::QuarterCar::new(kind, v, gains, &qvm_core::road::Flat);
    let (a, b) = car.linearisation().ok_or_else(|| {
        PyTypeError::new_err(format!("system '{kind}' switches and has no linearisation"))
    })?;
    let rows: Vec<f64> = (0..4)
        .flat_map(|i| (0..4).map(move |j| (i, j)))
        .map(|(i, j)| a[(i, j)])
        .collect();
    Ok((
        rows.into_pyarray(py).reshape([4, 4])?,
        b.iter().copied().collect::<Vec<f64>>().into_pyarray(py),
    ))
}

/// Frequency response of a linear system at `f` (Hz): a dict of complex arrays and the modes.
#[pyfunction]
#[pyo3(signature = (system, f, *, bs=841.0, bu=2512.0, vehicle=None))]
fn frequency_response<'py>(
    py: Python<'py>,
    system: &str,
    f: Vec<f64>,
    bs: f64,
    bu: f64,
    vehicle: Option<PyRef<'_, PyVehicle>>,
) -> PyResult<Bound<'py, PyDict>> {
    let kind: SystemKind = system.parse().map_err(value_error)?;
    let v = vehicle.map_or_else(Vehicle::paper, |v| v.inner);
    let g = Gains { bs, bu };
    let rows =
        qvm_core::analysis::frequency::frequency_response(kind, &v, g, &f).map_err(value_error)?;
    let d = PyDict::new(py);
    d.set_item("f", f.clone().into_pyarray(py))?;
    let col = |get: fn(
        &qvm_core::analysis::frequency::FrequencyPoint,
    ) -> qvm_core::analysis::frequency::Complex64| {
        // nalgebra and numpy share num-complex: the values cross as complex128.
        rows.iter().map(get).collect::<Vec<numpy::Complex64>>()
    };
    d.set_item(
        "body_displacement",
        col(|p| p.body_displacement).into_pyarray(py),
    )?;
    d.set_item(
        "body_acceleration",
        col(|p| p.body_acceleration).into_pyarray(py),
    )?;
    d.set_item(
        "suspension_travel",
        col(|p| p.suspension_travel).into_pyarray(py),
    )?;
    d.set_item("tire_force", col(|p| p.tire_force).into_pyarray(py))?;
    let modes = qvm_core::analysis::frequency::modes(kind, &v, g).map_err(value_error)?;
    let m: Vec<(f64, f64)> = modes
        .iter()
        .map(|m| (m.natural_frequency, m.damping_ratio))
        .collect();
    d.set_item("modes", m)?;
    Ok(d)
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyVehicle>()?;
    m.add_class::<PyRoad>()?;
    m.add_class::<PyCosineBump>()?;
    m.add_class::<PyDoubleBump>()?;
    m.add_class::<PyBumps>()?;
    m.add_class::<PySine>()?;
    m.add_class::<PyFlat>()?;
    m.add_class::<PyIso8608Road>()?;
    m.add_class::<PyProfileRoad>()?;
    m.add_function(wrap_pyfunction!(iso8608_class_limits, m)?)?;
    m.add_function(wrap_pyfunction!(weighting_gain, m)?)?;
    m.add_function(wrap_pyfunction!(weight, m)?)?;
    m.add_function(wrap_pyfunction!(frequency_response, m)?)?;
    m.add_class::<PyConfig>()?;
    m.add_class::<PyModeRecord>()?;
    m.add_function(wrap_pyfunction!(config, m)?)?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(run_many, m)?)?;
    m.add_function(wrap_pyfunction!(objective_of, m)?)?;
    m.add_function(wrap_pyfunction!(grid, m)?)?;
    m.add_function(wrap_pyfunction!(optimize, m)?)?;
    m.add_function(wrap_pyfunction!(compare_systems, m)?)?;
    m.add_function(wrap_pyfunction!(verify, m)?)?;
    m.add_function(wrap_pyfunction!(linearisation, m)?)?;
    m.add("TABLE2_STARTS", TABLE2_STARTS.to_vec())?;
    m.add("SYSTEMS", SystemKind::ALL.map(|k| k.name()).to_vec())?;
    m.add("COLUMNS", Sample::COLUMNS.to_vec())?;
    m.add("SIGNALS", Sample::NAMES.to_vec())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
