//! The clairvoyant optimum, as a dict of numpy arrays.

use crate::errors::value_error;
use crate::roads::PyRoad;
use crate::vehicle::PyVehicle;
use numpy::IntoPyArray;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use qvm_core::analysis::clairvoyant::{Clairvoyant, ReplayRun, TravelLimit};
use qvm_core::road::RoadInput;
use qvm_core::{SimulationConfig, Vehicle};

fn replay<'py>(py: Python<'py>, r: &ReplayRun) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("f", r.f)?;
    d.set_item("success", r.status.is_success())?;
    d.set_item("message", r.status.message())?;
    d.set_item("peak_travel", r.peak_travel)?;
    d.set_item("min_contact_force", r.min_contact_force)?;
    Ok(d)
}

/// Solve the clairvoyant problem; the arrays are per node (`force` per interval).
#[pyfunction]
#[pyo3(signature = (*, vehicle=None, alpha=SimulationConfig::DEFAULT_ALPHA, road=None, t_end=None,
    dt=Clairvoyant::DEFAULT_DT, travel_limit=None, unlimited_travel=false, contact=true,
    force_limit=None))]
#[allow(clippy::too_many_arguments)]
pub fn clairvoyant<'py>(
    py: Python<'py>,
    vehicle: Option<PyRef<'_, PyVehicle>>,
    alpha: f64,
    road: Option<PyRef<'_, PyRoad>>,
    t_end: Option<f64>,
    dt: f64,
    travel_limit: Option<f64>,
    unlimited_travel: bool,
    contact: bool,
    force_limit: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let road = road.map_or_else(RoadInput::double_bump, |r| r.inner.clone());
    let problem = Clairvoyant {
        vehicle: vehicle.map_or_else(Vehicle::paper, |v| v.inner),
        alpha,
        t_end: SimulationConfig::end_time(&road, t_end),
        road,
        dt,
        // The passive peak unless a limit is given or the travel is unlimited.
        travel_limit: match (travel_limit, unlimited_travel) {
            (Some(_), true) => {
                return Err(PyValueError::new_err(
                    "give travel_limit or unlimited_travel, not both",
                ))
            }
            (Some(l), false) => TravelLimit::Given(l),
            (None, true) => TravelLimit::Unlimited,
            (None, false) => TravelLimit::PassivePeak,
        },
        contact,
        force_limit,
    };
    let r = py.detach(move || problem.solve()).map_err(value_error)?;
    let d = PyDict::new(py);
    d.set_item("t", r.t.clone().into_pyarray(py))?;
    d.set_item("road", r.road.clone().into_pyarray(py))?;
    for (i, name) in [
        "suspension_travel",
        "body_velocity",
        "tire_deflection",
        "wheel_velocity",
    ]
    .iter()
    .enumerate()
    {
        let col: Vec<f64> = r.states.iter().map(|x| x[i]).collect();
        d.set_item(*name, col.into_pyarray(py))?;
    }
    d.set_item("force", r.force.clone().into_pyarray(py))?;
    d.set_item("f_star", r.f_star)?;
    d.set_item("travel_limit", r.travel_limit)?;
    d.set_item("iterations", r.iterations)?;
    d.set_item("linear_replay", replay(py, &r.linear_replay)?)?;
    d.set_item("nonlinear_replay", replay(py, &r.nonlinear_replay)?)?;
    Ok(d)
}
