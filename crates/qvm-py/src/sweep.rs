//! Sweeps: the core's, with the GIL released, as a 2-D array of metrics and the statuses.

use crate::config::PyConfig;
use crate::errors::value_error;
use crate::roads::PyIso8608Road;
use numpy::{IntoPyArray, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use qvm_core::sweep::{sweep as run_sweep, Metric, Point, SweepBase, Value};

/// A point's value: a number or a name.
#[derive(FromPyObject)]
pub enum PointValue {
    Number(f64),
    Name(String),
}

fn points_of(points: Vec<Vec<(String, PointValue)>>) -> Vec<Point> {
    points
        .into_iter()
        .map(|p| {
            p.into_iter()
                .map(|(k, v)| {
                    let v = match v {
                        PointValue::Number(x) => Value::Number(x),
                        PointValue::Name(n) => Value::Name(n),
                    };
                    (k, v)
                })
                .collect()
        })
        .collect()
}

fn base_of(config: &PyConfig, iso: Option<PyRef<'_, PyIso8608Road>>) -> SweepBase {
    SweepBase {
        config: config.inner.clone(),
        iso: iso.map(|r| r.spec.clone()),
    }
}

/// Checks every point without running any (a `ValueError` naming the first that cannot be
/// applied): what a distributed sweep does before it sends its chunks.
#[pyfunction]
#[pyo3(signature = (config, points, *, iso=None))]
pub fn sweep_check(
    config: PyRef<'_, PyConfig>,
    points: Vec<Vec<(String, PointValue)>>,
    iso: Option<PyRef<'_, PyIso8608Road>>,
) -> PyResult<()> {
    let base = base_of(&config, iso);
    for (k, p) in points_of(points).iter().enumerate() {
        base.apply_with(p, false).map_err(|e| {
            value_error(qvm_core::QvmError::Inconsistent {
                field: e.field().to_string(),
                reason: format!("point {}: {e}", k + 1),
            })
        })?;
    }
    Ok(())
}

/// Every point of `points` (lists of (name, value)) from `config` (whose ISO road `iso`, if
/// given, the road parameters vary): the metrics as an array of shape (points, metrics) and
/// each point's failure (None for success).
#[pyfunction]
#[pyo3(signature = (config, points, metrics, *, iso=None, threads=None))]
pub fn sweep<'py>(
    py: Python<'py>,
    config: PyRef<'_, PyConfig>,
    points: Vec<Vec<(String, PointValue)>>,
    metrics: Vec<String>,
    iso: Option<PyRef<'_, PyIso8608Road>>,
    threads: Option<usize>,
) -> PyResult<(Bound<'py, PyArray2<f64>>, Vec<Option<String>>)> {
    let metrics: Vec<Metric> = metrics
        .iter()
        .map(|m| m.parse())
        .collect::<Result<_, _>>()
        .map_err(value_error)?;
    let points = points_of(points);
    let base = base_of(&config, iso);
    let n_metrics = metrics.len();
    let (values, failures) = py
        .detach(move || {
            let (mut values, mut failures) = (Vec::new(), Vec::new());
            run_sweep(&base, &points, &metrics, threads, &mut |rows| {
                for r in rows {
                    values.extend_from_slice(&r.values);
                    failures.push(r.failure.clone());
                }
                Ok(())
            })
            .map(|()| (values, failures))
        })
        .map_err(value_error)?;
    let n = failures.len();
    Ok((values.into_pyarray(py).reshape([n, n_metrics])?, failures))
}
