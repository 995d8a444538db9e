//! ISO 2631-1 weightings, the linearisation and the frequency response.

use crate::config::PyConfig;
use crate::errors::value_error;
use crate::model::{vehicle_model, ModelKeywords};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayMethods};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use qvm_core::analysis::comfort::Weighting;
use qvm_core::analysis::frequency::{log_frequencies, DEFAULT_BAND};
use qvm_core::analysis::linear_model::LinearModel;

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

/// The response of `model` at `f` (Hz; the core's default band without it): `f`, each named
/// output as a complex array, and `modes` as `(natural frequency, damping ratio)`.
pub(crate) fn response_dict<'py>(
    py: Python<'py>,
    model: &LinearModel,
    speed: Option<f64>,
    f: Option<Vec<f64>>,
) -> PyResult<Bound<'py, PyDict>> {
    let (f_min, f_max, n) = DEFAULT_BAND;
    let f = f.unwrap_or_else(|| log_frequencies(f_min, f_max, n));
    let rows = py
        .detach(|| model.response(speed, &f))
        .map_err(value_error)?;
    let d = PyDict::new(py);
    d.set_item("f", f.into_pyarray(py))?;
    for (k, o) in model.outputs.iter().enumerate() {
        // nalgebra and numpy share num-complex: the values cross as complex128.
        let col: Vec<numpy::Complex64> = rows.iter().map(|r| r.gains[k]).collect();
        d.set_item(&o.name, col.into_pyarray(py))?;
    }
    let modes: Vec<(f64, f64)> = model
        .modes()
        .iter()
        .map(|m| (m.natural_frequency, m.damping_ratio))
        .collect();
    d.set_item("modes", modes)?;
    Ok(d)
}

/// The frequency response of the run's model (the quarter car of `config`, or the half car of
/// `vehicle` with its axles' `keywords`) at `f` (Hz), a wheel behind meeting the road at
/// `speed` (m/s).
#[pyfunction]
#[pyo3(signature = (config, f=None, *, keywords=None, speed=None))]
pub fn linear_response<'py>(
    py: Python<'py>,
    config: PyRef<'_, PyConfig>,
    f: Option<Vec<f64>>,
    keywords: Option<ModelKeywords>,
    speed: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let model = vehicle_model(&config, keywords)?;
    let linear = model.linear_model().map_err(value_error)?;
    response_dict(py, &linear, speed, f)
}
