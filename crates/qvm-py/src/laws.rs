//! The registry of control laws, as Python data.

use crate::errors::value_error;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use qvm_core::model::laws::{law_named, parameter_names, LAWS};

/// Every law: name, summary, systems, device and parameters (name, unit, lower, upper,
/// default), as a list of dicts.
#[pyfunction]
pub fn laws(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
    let list = PyList::empty(py);
    for info in LAWS {
        let d = PyDict::new(py);
        d.set_item("name", info.name)?;
        d.set_item("summary", info.summary)?;
        d.set_item(
            "systems",
            info.systems.iter().map(|s| s.name()).collect::<Vec<_>>(),
        )?;
        d.set_item(
            "semi_active_device",
            if info.paper_device {
                "the paper's on-off device (Eq. 19)"
            } else {
                "variable damper (c_min to c_max)"
            },
        )?;
        let params = PyList::empty(py);
        for p in info.parameters {
            let pd = PyDict::new(py);
            pd.set_item("name", p.name)?;
            pd.set_item("unit", p.unit)?;
            pd.set_item("lower", p.lower)?;
            pd.set_item("upper", p.upper)?;
            pd.set_item("default", p.default)?;
            pd.set_item("log_reference", p.log_reference)?;
            params.append(pd)?;
        }
        d.set_item("parameters", params)?;
        list.append(d)?;
    }
    Ok(list)
}

/// The box `(lower, upper)` of a law's parameters.
#[pyfunction]
pub fn law_box(name: &str) -> PyResult<(Vec<f64>, Vec<f64>)> {
    let b = qvm_core::paper::law_box(law_named(name).map_err(value_error)?).map_err(value_error)?;
    Ok((b.lower().to_vec(), b.upper().to_vec()))
}

/// Every law parameter's name, once each.
pub fn names() -> Vec<&'static str> {
    parameter_names()
}
