//! Any model's objective and its tuning by Hooke-Jeeves over every corner's law parameters.

use crate::config::PyConfig;
use crate::errors::value_error;
use crate::model::{own_runs_model, vehicle_model, ModelKeywords};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use qvm_core::optimize::{Bounds, HookeJeevesOptions};

/// The model's objective at its parameters' values: `(f, success, message)`.
#[pyfunction]
pub fn model_objective(
    py: Python<'_>,
    config: PyRef<'_, PyConfig>,
    keywords: ModelKeywords,
) -> PyResult<(f64, bool, String)> {
    let solver = config.inner.solver;
    let model = own_runs_model(&config, keywords)?;
    let (f, status) = py
        .detach(|| model.objective_at(&model.values()))
        .map_err(value_error)?;
    Ok((f, status.is_success(), solver.explain(&status, 0.0)))
}

/// The names and box of every corner's tunable parameters, front first: `(names, lower,
/// upper)`.
#[pyfunction]
pub fn model_tuning_box(
    config: PyRef<'_, PyConfig>,
    keywords: ModelKeywords,
) -> PyResult<(Vec<String>, Vec<f64>, Vec<f64>)> {
    let model = vehicle_model(&config, Some(keywords))?;
    let b = model.tuning_box().map_err(value_error)?;
    Ok((
        model.parameter_names(),
        b.lower().to_vec(),
        b.upper().to_vec(),
    ))
}

/// Hooke-Jeeves over every corner's law parameters (front first) from `start` within
/// `[lower, upper]` (the model's box where not given); returns `optimize`'s dict with the
/// parameters' `names`.
#[pyfunction]
#[pyo3(signature = (config, keywords, start, lower, upper, *,
    f_tol=HookeJeevesOptions::default().f_tol, step_tol=HookeJeevesOptions::default().step_tol,
    shrink=HookeJeevesOptions::default().shrink, initial_step=None,
    max_iterations=HookeJeevesOptions::default().max_iterations,
    max_evaluations=HookeJeevesOptions::default().max_evaluations))]
#[allow(clippy::too_many_arguments)]
pub fn model_optimize<'py>(
    py: Python<'py>,
    config: PyRef<'_, PyConfig>,
    keywords: ModelKeywords,
    start: Vec<f64>,
    lower: Option<Vec<f64>>,
    upper: Option<Vec<f64>>,
    f_tol: f64,
    step_tol: f64,
    shrink: f64,
    initial_step: Option<Vec<f64>>,
    max_iterations: usize,
    max_evaluations: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let model = own_runs_model(&config, keywords)?;
    let bounds = match (lower, upper) {
        (Some(lo), Some(hi)) => Bounds::new(lo, hi).map_err(value_error)?,
        _ => model.tuning_box().map_err(value_error)?,
    };
    let opts = crate::optimize::search_options(
        initial_step,
        shrink,
        f_tol,
        step_tol,
        max_iterations,
        max_evaluations,
    );
    let rows = py
        .detach(|| qvm_core::vehicle_model::tune(&*model, &[start], &bounds, &opts, None))
        .map_err(value_error)?;
    let d = crate::optimize::result_dict(py, &rows[0].result)?;
    d.set_item("names", model.parameter_names())?;
    d.set_item("lower", bounds.lower().to_vec())?;
    d.set_item("upper", bounds.upper().to_vec())?;
    Ok(d)
}
