//! A run's reports as dicts, the same keys for the quarter car and each axle of a half car.

use pyo3::intern;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use qvm_core::run::{ActuatorReport, Airborne, ContactLoss, StopReport};

/// `episodes`, `total_time`, `first_time` of `F_z < 0`.
pub fn contact_loss<'py>(py: Python<'py>, c: &ContactLoss) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item(intern!(py, "episodes"), c.episodes)?;
    d.set_item(intern!(py, "total_time"), c.total_time)?;
    d.set_item(intern!(py, "first_time"), c.first_time)?;
    Ok(d)
}

/// `episodes`, `total_time`, `longest`, `first_time` of the flights.
pub fn airborne<'py>(py: Python<'py>, a: &Airborne) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item(intern!(py, "episodes"), a.episodes)?;
    d.set_item(intern!(py, "total_time"), a.total_time)?;
    d.set_item(intern!(py, "longest"), a.longest)?;
    d.set_item(intern!(py, "first_time"), a.first_time)?;
    Ok(d)
}

/// Each stop's `episodes`, `total_time`, `first_time` of contact, and its `peak_penetration`
/// and `peak_energy` over the samples, and the energy it `dissipated`: `bump`, `rebound`.
pub fn stops<'py>(py: Python<'py>, s: &StopReport) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (side, c) in [("bump", &s.bump), ("rebound", &s.rebound)] {
        let e = PyDict::new(py);
        e.set_item(intern!(py, "episodes"), c.episodes)?;
        e.set_item(intern!(py, "total_time"), c.total_time)?;
        e.set_item(intern!(py, "first_time"), c.first_time)?;
        e.set_item(intern!(py, "peak_penetration"), c.peak_penetration)?;
        e.set_item(intern!(py, "peak_energy"), c.peak_energy)?;
        e.set_item(intern!(py, "dissipated"), c.dissipated)?;
        d.set_item(side, e)?;
    }
    Ok(d)
}

/// The device's effort and energy.
pub fn actuator<'py>(py: Python<'py>, e: &ActuatorReport) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("peak_force", e.peak_force)?;
    d.set_item("rms_force", e.rms_force)?;
    d.set_item("energy", e.energy)?;
    d.set_item("mean_power", e.mean_power)?;
    d.set_item("dissipated", e.dissipated)?;
    d.set_item("injected", e.injected)?;
    Ok(d)
}
