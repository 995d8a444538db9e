//! `FullCar`: the full car's vehicle, built from its keys as the vehicle file gives them.

use crate::convert::Real;
use crate::errors::value_error;
use crate::vehicle::PyVehicle;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use qvm_core::full_car::{Corner, FullCarVehicle};

/// A full car: a body in bounce, pitch and roll on four corners, each a quarter car.
///
/// Default: the terrain full car of docs/full-car.md; the keys given replace the default's.
///
/// Parameters
/// ----------
/// **keys : float or dict
///     The body's keys (`mass`, `roll_inertia`, `arb_front`, ...), a quarter-car key for every
///     corner (`ks1=...`), and a dict of keys per axle (`front=`, `rear=`) or corner
///     (`front_left=`, ...); the more specific wins.
///
/// Raises
/// ------
/// TypeError
///     For a value that is not a number, or a table that is not a dict.
/// ValueError
///     For an unknown key or an invalid value; the message names it.
///
/// Examples
/// --------
/// The default full car with softer rear springs:
///     >>> car = FullCar(rear={"ks1": 15000.0})
///     >>> car.corner("rear_left").ks1, car.corner("front_left").ks1
///     (15000.0, 15302.0)
#[pyclass(name = "FullCar", module = "qvm_rs", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyFullCar {
    pub inner: FullCarVehicle,
}

/// The tables, least specific first: the axles, then the corners.
const TABLES: [&str; 6] = [
    "front",
    "rear",
    "front_left",
    "front_right",
    "rear_left",
    "rear_right",
];

fn number(key: &str, x: &Bound<'_, PyAny>) -> PyResult<f64> {
    x.extract::<Real>()
        .map(|r| r.0)
        .map_err(|e| PyTypeError::new_err(format!("{key} {}", e.value(x.py()))))
}

#[pymethods]
impl PyFullCar {
    #[new]
    #[pyo3(signature = (**keys))]
    fn new(keys: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut v = FullCarVehicle::default();
        let Some(keys) = keys else {
            return Ok(PyFullCar { inner: v });
        };
        let mut tables: Vec<(usize, String, Bound<'_, PyAny>)> = Vec::new();
        for (k, x) in keys.iter() {
            let key: String = k.extract()?;
            match TABLES.iter().position(|t| *t == key) {
                Some(rank) => tables.push((rank, key, x)),
                None => v.set(&key, number(&key, &x)?).map_err(value_error)?,
            }
        }
        tables.sort_by_key(|t| t.0);
        for (_, table, d) in tables {
            let d = d.cast::<PyDict>().map_err(|_| {
                PyTypeError::new_err(format!(
                    "{table} must be a dict of quarter-car keys such as {{'ks1': 20000.0}}"
                ))
            })?;
            for (k, x) in d.iter() {
                let key = format!("{table}.{}", k.extract::<String>()?);
                v.set(&key, number(&key, &x)?).map_err(value_error)?;
            }
        }
        Ok(PyFullCar {
            inner: v.validated().map_err(value_error)?,
        })
    }

    /// Body mass m, kg.
    #[getter]
    fn mass(&self) -> f64 {
        self.inner.mass
    }
    /// Pitch inertia I_y, kg m².
    #[getter]
    fn pitch_inertia(&self) -> f64 {
        self.inner.pitch_inertia
    }
    /// Roll inertia I_x, kg m².
    #[getter]
    fn roll_inertia(&self) -> f64 {
        self.inner.roll_inertia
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
    /// Front track width, m.
    #[getter]
    fn track_front(&self) -> f64 {
        self.inner.track_front
    }
    /// Rear track width, m.
    #[getter]
    fn track_rear(&self) -> f64 {
        self.inner.track_rear
    }
    /// Front anti-roll bar's roll stiffness at the wheels, N m/rad.
    #[getter]
    fn arb_front(&self) -> f64 {
        self.inner.arb_front
    }
    /// Rear anti-roll bar's roll stiffness at the wheels, N m/rad.
    #[getter]
    fn arb_rear(&self) -> f64 {
        self.inner.arb_rear
    }
    /// Front bar's drop-link free play, m.
    #[getter]
    fn arb_front_play(&self) -> f64 {
        self.inner.arb_front_play
    }
    /// Rear bar's drop-link free play, m.
    #[getter]
    fn arb_rear_play(&self) -> f64 {
        self.inner.arb_rear_play
    }

    /// The wheelbase a + b, m.
    #[getter]
    fn wheelbase(&self) -> f64 {
        self.inner.wheelbase()
    }

    /// A corner as a quarter car (`front_left`, ...; its ms is the body's static share there).
    fn corner(&self, name: &str) -> PyResult<PyVehicle> {
        let c = Corner::ALL
            .into_iter()
            .find(|c| c.name() == name)
            .ok_or_else(|| {
                PyValueError::new_err(format!(
                    "unknown corner '{name}': expected front_left, front_right, rear_left, rear_right"
                ))
            })?;
        Ok(PyVehicle {
            inner: self.inner.corner(c),
        })
    }

    /// The parameters as a dict: the body keys and a dict per corner (without ms).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for key in FullCarVehicle::BODY_KEYS {
            d.set_item(key, self.inner.body_value(key))?;
        }
        for c in Corner::ALL {
            let q = self.inner.corners[c.index()];
            d.set_item(c.name(), crate::vehicle::corner_table(py, &q)?)?;
        }
        Ok(d)
    }

    /// Pickling: the parameters, rebuilt by `qvm_rs._pickle.full_car`.
    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        let f = py.import("qvm_rs._pickle")?.getattr("full_car")?;
        Ok((f, (self.to_dict(py)?,)))
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        let v = &self.inner;
        let f = |x: f64| crate::roads::py_float(py, x);
        format!(
            "FullCar(mass={}, a={}, b={}, track_front={}, track_rear={}, arb_front={}, arb_rear={})",
            f(v.mass),
            f(v.a),
            f(v.b),
            f(v.track_front),
            f(v.track_rear),
            f(v.arb_front),
            f(v.arb_rear)
        )
    }
}
