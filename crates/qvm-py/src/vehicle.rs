//! `Vehicle`: the Table 1 parameters.

use crate::errors::value_error;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use qvm_core::Vehicle;

/// Vehicle parameters (the paper's Table 1 by default), validated on construction.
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
