//! `Vehicle`: the Table 1 parameters.

use crate::errors::value_error;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use qvm_core::Vehicle;

/// Vehicle parameters (the paper's Table 1 by default), validated on construction.
///
/// Each parameter is also an attribute (`Vehicle().ks1`); `field_names()` lists them in Table 1
/// order.
///
/// Parameters
/// ----------
/// **params : float
///     Any of the twelve parameters by name, the others Table 1's: ms and mu, the sprung
///     (body) and unsprung (wheel) masses, kg; csh, the linear damper (Eq. 9), N s/m; csh1 and
///     csh2, the non-linear damper's linear (N s/m) and quadratic (N s^2/m^2) parts (Eq. 14);
///     ks, the linear spring (Eq. 8), N/m; ks1 and ks2, the non-linear spring's linear (N/m) and
///     cubic (N/m^3) parts (Eq. 13); kt, the linear tire (Eq. 7), N/m; kt1, kt2 and kt3, the
///     non-linear tire's linear (N/m), quadratic (N/m^2) and cubic (N/m^3) parts (Eq. 12).
///
/// Raises
/// ------
/// TypeError
///     For a value that is not a number.
/// ValueError
///     For an unknown parameter or an invalid value, naming it: the masses and the linear
///     stiffnesses (ks, ks1, kt, kt1) must be positive, everything else finite and
///     non-negative.
///
/// Examples
/// --------
/// Table 1 with a stiffer spring:
///     >>> v = Vehicle(ks1=20000.0)
///     >>> v.ks1, v.ms, Vehicle().ks1
///     (20000.0, 295.0, 15302.0)
#[pyclass(name = "Vehicle", module = "qvm_rs", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyVehicle {
    pub inner: Vehicle,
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
                let value = v
                    .extract::<crate::convert::Real>()
                    .map_err(|e| PyTypeError::new_err(format!("{key} {}", e.value(v.py()))))?
                    .0;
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

    /// Each parameter's unit, by name, in Table 1 order (`{"ms": "kg", ...}`).
    #[staticmethod]
    fn units() -> Vec<(&'static str, &'static str)> {
        Vehicle::field_names()
            .iter()
            .map(|n| (*n, Vehicle::unit(n).unwrap_or("")))
            .collect()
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

    /// The variable damper's default range on this vehicle, `(c_min, c_max)` in N s/m: half to
    /// twice its `csh1`.
    #[getter]
    fn damper_range(&self) -> (f64, f64) {
        let r = qvm_core::model::DamperRange::of_vehicle(&self.inner);
        (r.c_min, r.c_max)
    }

    fn __getattr__(&self, name: &str) -> PyResult<f64> {
        self.inner.get(name).ok_or_else(|| {
            pyo3::exceptions::PyAttributeError::new_err(format!(
                "Vehicle has no parameter '{name}'"
            ))
        })
    }

    /// Pickling: the parameters, rebuilt by `qvm_rs._pickle.vehicle`.
    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyDict>,))> {
        let f = py.import("qvm_rs._pickle")?.getattr("vehicle")?;
        Ok((f, (self.to_dict(py)?,)))
    }

    fn __repr__(&self) -> String {
        let parts: Vec<String> = Vehicle::field_names()
            .iter()
            .map(|n| format!("{n}={}", self.inner.get(n).unwrap_or(f64::NAN)))
            .collect();
        format!("Vehicle({})", parts.join(", "))
    }
}

/// A corner's quarter-car parameters as a dict, without `ms` (a body's share, not a key).
pub fn corner_table<'py>(py: Python<'py>, q: &Vehicle) -> PyResult<Bound<'py, PyDict>> {
    let t = PyDict::new(py);
    for name in Vehicle::field_names().iter().filter(|n| **n != "ms") {
        t.set_item(name, q.get(name))?;
    }
    Ok(t)
}
