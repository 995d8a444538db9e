//! Hooke-Jeeves on a configuration's gains, through the core's gain optimisation.

use crate::config::PyConfig;
use crate::errors::value_error;
use crate::roads::PyIso8608Road;
use numpy::{IntoPyArray, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use qvm_core::optimize::{Bounds, HookeJeevesOptions};
use qvm_core::paper::{tune_law, ObjectiveKind};

/// Hooke-Jeeves over the configuration's law parameters ((bs, bu) for the skyhook) from
/// `start` within `[lower, upper]`, through the core's tuning (the CLI's path); returns a dict.
#[pyfunction]
#[pyo3(signature = (config, start, lower, upper, *, f_tol=HookeJeevesOptions::default().f_tol,
    step_tol=HookeJeevesOptions::default().step_tol, shrink=HookeJeevesOptions::default().shrink,
    initial_step=None, max_iterations=HookeJeevesOptions::default().max_iterations,
    max_evaluations=HookeJeevesOptions::default().max_evaluations, objective="bump"))]
#[allow(clippy::too_many_arguments)]
pub fn optimize<'py>(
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
    let bounds = Bounds::new(lower, upper).map_err(value_error)?;
    let opts = search_options(
        initial_step,
        shrink,
        f_tol,
        step_tol,
        max_iterations,
        max_evaluations,
    );
    let rows = py
        .detach(move || tune_law(&cfg, kind, &[start], &bounds, &opts, None))
        .map_err(value_error)?;
    result_dict(py, &rows[0].result)
}

/// The search's settings as the keywords give them, its history kept (`optimize`'s `history`).
pub fn search_options(
    initial_step: Option<Vec<f64>>,
    shrink: f64,
    f_tol: f64,
    step_tol: f64,
    max_iterations: usize,
    max_evaluations: usize,
) -> HookeJeevesOptions {
    HookeJeevesOptions {
        initial_step,
        shrink,
        f_tol,
        step_tol,
        max_iterations,
        max_evaluations,
        record_history: true,
    }
}

/// A search's outcome as `optimize` returns it.
pub fn result_dict<'py>(
    py: Python<'py>,
    r: &qvm_core::optimize::OptimResult,
) -> PyResult<Bound<'py, PyDict>> {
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
        .flat_map(|h| h.x.iter().copied().chain([h.f]))
        .collect();
    let n = r.history.len();
    let k = r.x.len() + 1;
    d.set_item("history", hist.into_pyarray(py).reshape([n, k])?)?;
    Ok(d)
}

/// The road an objective is defined on when none is given: `None` for the double bump (the
/// configuration's default), an `Iso8608Road` for the weighted objective.
#[pyfunction]
pub fn objective_road<'py>(
    py: Python<'py>,
    objective: &str,
) -> PyResult<Option<Bound<'py, PyIso8608Road>>> {
    let kind: ObjectiveKind = objective.parse().map_err(value_error)?;
    kind.default_iso_road()
        .map(|spec| Bound::new(py, PyIso8608Road::from_spec(&spec)?))
        .transpose()
}
