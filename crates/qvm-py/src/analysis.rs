//! ISO 2631-1 weightings, the linearisation and the frequency response.

use crate::config::PyConfig;
use crate::errors::value_error;
use crate::vehicle::PyVehicle;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayMethods};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use qvm_core::analysis::comfort::Weighting;
use qvm_core::analysis::frequency::{log_frequencies, DEFAULT_BAND};
use qvm_core::{Gains, SystemKind, Vehicle};

pub fn weighting_of(name: &str) -> PyResult<Weighting> {
    name.parse().map_err(value_error)
}

/// |W(j 2 pi f)| of an ISO 2631-1 weighting at each frequency (Hz).
#[pyfunction]
pub fn weighting_gain<'py>(
    py: Python<'py>,
    weighting: &str,
    f: Vec<f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let w = weighting_of(weighting)?;
    Ok(w.gains(&f).map_err(value_error)?.into_pyarray(py))
}

/// The weighting applied causally to a signal sampled at fs Hz.
#[pyfunction]
pub fn weight<'py>(
    py: Python<'py>,
    signal: Vec<f64>,
    fs: f64,
    weighting: &str,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let w = weighting_of(weighting)?;
    Ok(w.filter(&signal, fs).map_err(value_error)?.into_pyarray(py))
}

/// The linearisation (A, b) of a configuration with a linear device and law (passive-linear,
/// passive with its linear terms, active with a linear law): x' = A x + b z_r.
#[pyfunction]
pub fn linearisation<'py>(
    py: Python<'py>,
    config: PyRef<'_, PyConfig>,
) -> PyResult<(Bound<'py, PyArray2<f64>>, Bound<'py, PyArray1<f64>>)> {
    let cfg = &config.inner;
    let (a, b) = cfg.linearisation().map_err(value_error)?.ok_or_else(|| {
        PyTypeError::new_err(format!(
            "system '{}' with the {} law switches and has no linearisation",
            cfg.system, cfg.law.info.name
        ))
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
#[pyo3(signature = (system, f=None, *, bs=None, bu=None, vehicle=None))]
pub fn frequency_response<'py>(
    py: Python<'py>,
    system: &str,
    f: Option<Vec<f64>>,
    bs: Option<f64>,
    bu: Option<f64>,
    vehicle: Option<PyRef<'_, PyVehicle>>,
) -> PyResult<Bound<'py, PyDict>> {
    let kind: SystemKind = system.parse().map_err(value_error)?;
    let v = vehicle.map_or_else(Vehicle::paper, |v| v.inner);
    let g = Gains::given_for(kind, bs, bu).map_err(value_error)?;
    let (f_min, f_max, n) = DEFAULT_BAND;
    let f = f.unwrap_or_else(|| log_frequencies(f_min, f_max, n));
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
