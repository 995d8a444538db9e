//! The registry's roads: one built by kind and parameters by name, and the list of kinds.

use super::PyRoad;
use crate::errors::value_error;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use qvm_core::road::{road_named, RoadData, RoadInput, RoadKind};

/// The road of the registry's kind `kind` with its parameters by name (the others at their
/// defaults), and a measured road's `profile` as (distance, height).
#[pyfunction]
#[pyo3(signature = (kind, params=None, profile=None, function=None))]
pub fn road(
    py: Python<'_>,
    kind: &str,
    params: Option<Vec<(String, f64)>>,
    profile: Option<(Vec<f64>, Vec<f64>)>,
    function: Option<Py<PyAny>>,
) -> PyResult<PyRoad> {
    let kind = road_named(kind).map_err(value_error)?;
    let params = params.unwrap_or_default();
    let given: Vec<(&str, f64)> = params.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    if let Some(f) = function {
        return function_road(py, kind, &given, f);
    }
    let data = RoadData {
        profile: profile.as_ref().map(|(x, z)| (x.as_slice(), z.as_slice())),
    };
    if data.profile.is_some() && !std::ptr::eq(kind, &qvm_core::road::MEASURED) {
        return Err(PyValueError::new_err(format!(
            "invalid profile: applies to the measured road, not to {}",
            kind.name
        )));
    }
    let values = kind.values(&given, None).map_err(value_error)?;
    Ok(PyRoad {
        inner: (kind.build)(&values, &data).map_err(value_error)?,
        spec: Some((kind, values)),
    })
}

/// A measured road whose profile is the callable `f` of distance, at the kind's speed (no
/// `speed_end`: a callable has no length to slow down over).
fn function_road(
    py: Python<'_>,
    kind: &'static RoadKind,
    given: &[(&str, f64)],
    f: Py<PyAny>,
) -> PyResult<PyRoad> {
    if !std::ptr::eq(kind, &qvm_core::road::MEASURED) {
        return Err(PyValueError::new_err(format!(
            "invalid profile: applies to the measured road, not to {}",
            kind.name
        )));
    }
    if given.iter().any(|(n, _)| *n == "speed_end") {
        return Err(PyValueError::new_err(
            "invalid speed_end: a profile given as a callable has no length to slow down over; give the profile as (distance, height) samples",
        ));
    }
    let values = kind.values(given, None).map_err(value_error)?;
    let road = crate::function_road::FunctionRoad::new(py, f, values[0])?;
    Ok(PyRoad {
        inner: RoadInput::open(road),
        spec: None,
    })
}

/// The registry's road kinds: name, summary, whether a wheel behind reads it by distance, and
/// each parameter's name, unit, summary, default and span (what a study or a slider covers).
#[pyfunction]
pub fn roads(py: Python<'_>) -> PyResult<Vec<Bound<'_, PyDict>>> {
    qvm_core::road::roads()
        .iter()
        .map(|k| {
            let d = PyDict::new(py);
            d.set_item("name", k.name)?;
            d.set_item("summary", k.summary)?;
            d.set_item("by_distance", k.by_distance)?;
            let params = k
                .parameters
                .iter()
                .map(|p| {
                    let x = PyDict::new(py);
                    x.set_item("name", p.name)?;
                    x.set_item("unit", p.unit)?;
                    x.set_item("summary", p.summary)?;
                    x.set_item("default", p.default)?;
                    x.set_item("span", p.span)?;
                    Ok(x)
                })
                .collect::<PyResult<Vec<_>>>()?;
            d.set_item("parameters", params)?;
            Ok(d)
        })
        .collect()
}
