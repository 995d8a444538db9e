//! `HalfCar` and the half car's run, linearisation and frequency response.

use crate::config::PyConfig;
use crate::convert::Real;
use crate::errors::value_error;
use crate::model::{with_spec, ModelKeywords};
use crate::reports;
use crate::vehicle::PyVehicle;
use numpy::{IntoPyArray, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use qvm_core::half_car::{
    half_car_linear_model, half_car_linearisation, seat_comfort, simulate_half_car_states, Axle,
    HalfCarConfig, HalfCarRecord, HalfCarRun, HalfCarSample, HalfCarVehicle,
};
use qvm_core::vehicle_model::half_car_config;

/// A half car: a body in bounce and pitch on two axles, each a quarter car.
///
/// The body has its mass, pitch inertia and the axle distances a (front) and b (rear) from the
/// centre of mass, and each axle its quarter-car parameters (default: the terrain half car of
/// docs/half-car.md, both axles Table 1); the keys given replace the default's.
///
/// Parameters
/// ----------
/// mass : float, optional
///     Body mass m, kg.
/// pitch_inertia : float, optional
///     Pitch inertia I_y, kg m^2.
/// a : float, optional
///     Centre of mass to the front axle, m.
/// b : float, optional
///     Centre of mass to the rear axle, m.
/// front : dict, optional
///     The front axle's quarter-car parameters as `Vehicle` takes them (`{"ks1": 20000.0}`),
///     without ms: its ms is the body's static share m b / L (L = a + b, the wheelbase).
/// rear : dict, optional
///     The rear axle's, likewise; its ms is m a / L.
///
/// Raises
/// ------
/// TypeError
///     For a value that is not a number, or an axle that is not a dict.
/// ValueError
///     For an unknown key or an invalid value; the message names it.
///
/// Examples
/// --------
/// The default half car with a stiffer front spring:
///     >>> car = HalfCar(front={"ks1": 20000.0})
///     >>> car.front.ks1, car.rear.ks1, car.wheelbase
///     (20000.0, 15302.0, 2.4)
#[pyclass(name = "HalfCar", module = "qvm_rs", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyHalfCar {
    pub inner: HalfCarVehicle,
}

fn axle_keys(v: &mut HalfCarVehicle, axle: Axle, d: Option<&Bound<'_, PyAny>>) -> PyResult<()> {
    let Some(d) = d else { return Ok(()) };
    let d = d.cast::<PyDict>().map_err(|_| {
        PyTypeError::new_err(format!(
            "{} must be a dict of quarter-car parameters such as {{'ks1': 20000.0}}, got {}",
            axle.name(),
            d.get_type()
                .name()
                .map_or_else(|_| "?".into(), |n| n.to_string())
        ))
    })?;
    for (k, x) in d.iter() {
        let key: String = k.extract()?;
        let value = x
            .extract::<Real>()
            .map_err(|e| {
                PyTypeError::new_err(format!("{}.{key} {}", axle.name(), e.value(x.py())))
            })?
            .0;
        v.set_axle(axle, &key, value).map_err(value_error)?;
    }
    Ok(())
}

#[pymethods]
impl PyHalfCar {
    #[new]
    #[pyo3(signature = (*, mass=None, pitch_inertia=None, a=None, b=None, front=None, rear=None))]
    fn new(
        mass: Option<Real>,
        pitch_inertia: Option<Real>,
        a: Option<Real>,
        b: Option<Real>,
        front: Option<&Bound<'_, PyAny>>,
        rear: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let mut v = HalfCarVehicle::default();
        for (key, value) in [
            ("mass", mass),
            ("pitch_inertia", pitch_inertia),
            ("a", a),
            ("b", b),
        ] {
            if let Some(Real(x)) = value {
                v.set_body(key, x).map_err(value_error)?;
            }
        }
        axle_keys(&mut v, Axle::Front, front)?;
        axle_keys(&mut v, Axle::Rear, rear)?;
        Ok(PyHalfCar {
            inner: v.validated().map_err(value_error)?,
        })
    }

    /// Body mass m, kg.
    #[getter]
    fn mass(&self) -> f64 {
        self.inner.mass
    }
    /// Pitch inertia I_y, kg m^2.
    #[getter]
    fn pitch_inertia(&self) -> f64 {
        self.inner.pitch_inertia
    }
    /// Centre of mass to the front axle, m.
    #[getter]
    fn a(&self) -> f64 {
        self.inner.a
    }
    /// Centre of mass to the rear axle, m.
    #[getter]
    fn b(&self) -> f64 {
        self.inner.b
    }
    /// Wheelbase a + b, m.
    #[getter]
    fn wheelbase(&self) -> f64 {
        self.inner.wheelbase()
    }
    /// Dynamic index I_y / (m a b); 1 decouples the axles.
    #[getter]
    fn dynamic_index(&self) -> f64 {
        self.inner.dynamic_index()
    }
    /// The front axle as a quarter car (its ms is the body's static share m b / L).
    #[getter]
    fn front(&self) -> PyVehicle {
        PyVehicle {
            inner: self.inner.axle(Axle::Front),
        }
    }
    /// The rear axle as a quarter car (its ms is m a / L).
    #[getter]
    fn rear(&self) -> PyVehicle {
        PyVehicle {
            inner: self.inner.axle(Axle::Rear),
        }
    }

    /// The parameters as a dict: the body keys and a dict per axle (without ms).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let v = &self.inner;
        d.set_item("mass", v.mass)?;
        d.set_item("pitch_inertia", v.pitch_inertia)?;
        d.set_item("a", v.a)?;
        d.set_item("b", v.b)?;
        for (axle, q) in [(Axle::Front, v.front), (Axle::Rear, v.rear)] {
            d.set_item(axle.name(), crate::vehicle::corner_table(py, &q)?)?;
        }
        Ok(d)
    }

    /// Pickling: the parameters, rebuilt by `qvm_rs._pickle.half_car`.
    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        let f = py.import("qvm_rs._pickle")?.getattr("half_car")?;
        Ok((f, (self.to_dict(py)?,)))
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        let v = &self.inner;
        let f = |x: f64| crate::roads::py_float(py, x);
        format!(
            "HalfCar(mass={}, pitch_inertia={}, a={}, b={}, axles={})",
            f(v.mass),
            f(v.pitch_inertia),
            f(v.a),
            f(v.b),
            if v.front == v.rear {
                "identical"
            } else {
                "differ"
            }
        )
    }
}

/// The half car of `keywords` over the quarter car's `config`.
fn half_config(config: &PyConfig, keywords: &ModelKeywords) -> PyResult<HalfCarConfig> {
    with_spec(config, keywords, half_car_config)
}

/// What a run reports that needs no sample: its status, counters and objective.
fn brief_dict<'py>(
    py: Python<'py>,
    cfg: &HalfCarConfig,
    s: &qvm_core::half_car::HalfCarSummary,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("success", s.status.is_success())?;
    d.set_item("status", s.status.code())?;
    d.set_item("message", s.explain(&cfg.solver))?;
    d.set_item("t_final", s.t_final)?;
    d.set_item("nfev", s.stats.nfev)?;
    d.set_item("naccept", s.stats.naccept)?;
    d.set_item("nreject", s.stats.nreject)?;
    d.set_item("objective", s.objective)?;
    Ok(d)
}

/// What each axle and the seat report, from the run's samples.
fn sampled_dict<'py>(py: Python<'py>, run: &HalfCarRun) -> PyResult<Bound<'py, PyDict>> {
    let s = &run.summary;
    let d = PyDict::new(py);
    for axle in Axle::BOTH {
        let a = &s.axles[axle.index()];
        let x = PyDict::new(py);
        x.set_item("switches", a.switches)?;
        x.set_item("slides", a.slides)?;
        x.set_item("sliding_time", a.sliding_time)?;
        x.set_item("contact_loss", reports::contact_loss(py, &a.contact_loss)?)?;
        x.set_item("airborne", reports::airborne(py, &a.airborne)?)?;
        x.set_item("stops", reports::stops(py, &a.stops)?)?;
        x.set_item("peak_travel", a.peak_travel)?;
        x.set_item("peak_tire_force", a.peak_tire_force)?;
        x.set_item("actuator", reports::actuator(py, &a.device)?)?;
        d.set_item(axle.name(), x)?;
    }
    match seat_comfort(&run.samples) {
        Ok(c) => {
            let x = PyDict::new(py);
            x.set_item("a_w_vertical", c.vertical.a_w)?;
            x.set_item("a_w_pitch", c.pitch.a_w)?;
            x.set_item("a_v", c.combined)?;
            x.set_item("band", c.vertical.band)?;
            d.set_item("seat", x)?;
        }
        Err(e) => d.set_item("seat", e.to_string())?,
    }
    Ok(d)
}

/// What a half-car run's states do not tell (its modes, its solver report) and its
/// configuration: derives its samples and what they report from its states.
#[pyclass(name = "HalfCarRecord", module = "qvm_rs", frozen)]
pub struct PyHalfCarRecord {
    config: HalfCarConfig,
    record: HalfCarRecord,
}

#[pymethods]
impl PyHalfCarRecord {
    /// The samples (`values`, shape (n, columns)) and what each axle and the seat report
    /// (`summary`), from the run's times `t` and states `y` (shape (n, 8)).
    fn derive<'py>(
        &self,
        py: Python<'py>,
        t: PyReadonlyArray1<'py, f64>,
        y: PyReadonlyArray2<'py, f64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let run = self
            .record
            .derive(&self.config, t.as_slice()?, y.as_slice()?)
            .map_err(value_error)?;
        let n = run.samples.len();
        let values = HalfCarSample::rows(&run.samples)
            .into_pyarray(py)
            .reshape([n, HalfCarSample::WIDTH])?;
        let d = PyDict::new(py);
        d.set_item("values", values)?;
        d.set_item("summary", sampled_dict(py, &run)?)?;
        Ok(d)
    }
}

/// Run a half car: a dict with `t`, `states` (shape (n, 8)), `columns`, what the run reports
/// without its samples (`summary`) and the `record` that derives them.
#[pyfunction]
pub fn run_half_car<'py>(
    py: Python<'py>,
    config: PyRef<'_, PyConfig>,
    keywords: ModelKeywords,
) -> PyResult<Bound<'py, PyDict>> {
    let cfg = half_config(&config, &keywords)?;
    let run = py
        .detach(|| simulate_half_car_states(&cfg))
        .map_err(value_error)?;
    let d = PyDict::new(py);
    let n = run.t.len();
    d.set_item("columns", PyList::new(py, HalfCarSample::columns())?)?;
    d.set_item("t", run.t.into_pyarray(py))?;
    d.set_item("states", run.states.into_pyarray(py).reshape([n, 8])?)?;
    d.set_item("n", n)?;
    d.set_item("summary", brief_dict(py, &cfg, &run.record.brief())?)?;
    d.set_item("wheelbase", cfg.vehicle.wheelbase())?;
    d.set_item("seat_position", cfg.seat)?;
    d.set_item(
        "record",
        PyHalfCarRecord {
            config: cfg,
            record: run.record,
        },
    )?;
    Ok(d)
}

/// The linearisation (A of shape (8, 8), B of shape (8, 2)) in the states
/// [z, theta, z_uf, z_ur, dz, dtheta, dz_uf, dz_ur], and the frequency response at `f` (Hz) to
/// the front road with the rear's delayed by L / speed.
#[pyfunction]
pub fn half_car_linear<'py>(
    py: Python<'py>,
    config: PyRef<'_, PyConfig>,
    f: Vec<f64>,
    mut keywords: ModelKeywords,
) -> PyResult<Bound<'py, PyDict>> {
    // The speed is the frequency response's, not the run's road's.
    let speed = keywords.take_speed();
    let cfg = half_config(&config, &keywords)?;
    let (a, b) = half_car_linearisation(&cfg).map_err(value_error)?;
    let d = PyDict::new(py);
    let rows = |m: &dyn Fn(usize, usize) -> f64, r: usize, c: usize| {
        (0..r)
            .map(|i| (0..c).map(|j| m(i, j)).collect::<Vec<f64>>())
            .collect::<Vec<_>>()
    };
    d.set_item(
        "A",
        PyArray2::from_vec2(py, &rows(&|i, j| a[(i, j)], 8, 8))
            .map_err(|e| PyValueError::new_err(e.to_string()))?,
    )?;
    d.set_item(
        "B",
        PyArray2::from_vec2(py, &rows(&|i, j| b[(i, j)], 8, 2))
            .map_err(|e| PyValueError::new_err(e.to_string()))?,
    )?;
    if !f.is_empty() {
        let linear = half_car_linear_model(&cfg).map_err(value_error)?;
        d.update(crate::analysis::response_dict(py, &linear, speed, Some(f))?.as_mapping())?;
    }
    Ok(d)
}
