//! The clairvoyant optimum, as a dict of numpy arrays.

use crate::errors::value_error;
use crate::roads::PyRoad;
use crate::vehicle::PyVehicle;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use pyo3::IntoPyObjectExt;
use qvm_core::analysis::clairvoyant::{
    Clairvoyant, ReplayRun, SemiActiveClairvoyant, TravelBounds, TravelLimit,
};
use qvm_core::model::DamperSetting;
use qvm_core::road::RoadInput;
use qvm_core::{SimulationConfig, Vehicle};

/// An optimum's travel bounds as Python sees them: the limit of a symmetric rattle space, None
/// without one, or `(compression, extension)` (each None where that side is free).
fn travel_bounds<'py>(py: Python<'py>, b: &TravelBounds) -> PyResult<Bound<'py, PyAny>> {
    match (b.symmetric_limit(), b.any()) {
        (Some(l), _) => l.into_bound_py_any(py),
        (None, false) => Ok(py.None().into_bound(py)),
        (None, true) => (b.compression, b.extension).into_bound_py_any(py),
    }
}

fn replay<'py>(py: Python<'py>, r: &ReplayRun) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("f", r.f)?;
    d.set_item("success", r.status.is_success())?;
    d.set_item("message", r.status.message())?;
    d.set_item("peak_travel", r.peak_travel)?;
    d.set_item("min_contact_force", r.min_contact_force)?;
    Ok(d)
}

/// The active problem from the keywords both optima take.
#[allow(clippy::too_many_arguments)]
fn problem(
    vehicle: Option<PyRef<'_, PyVehicle>>,
    alpha: f64,
    road: Option<PyRef<'_, PyRoad>>,
    t_end: Option<f64>,
    dt: f64,
    travel_limit: Option<f64>,
    unlimited_travel: bool,
    contact: bool,
    force_limit: Option<f64>,
) -> PyResult<Clairvoyant> {
    let road = road.map_or_else(RoadInput::double_bump, |r| r.inner.clone());
    Ok(Clairvoyant {
        vehicle: vehicle.map_or_else(Vehicle::paper, |v| v.inner),
        alpha,
        t_end: SimulationConfig::end_time(&road, t_end),
        road,
        dt,
        travel_limit: TravelLimit::given(travel_limit, unlimited_travel).map_err(value_error)?,
        contact,
        force_limit,
    })
}

/// The node times, road heights and state columns into `d`.
fn nodes_into(d: &Bound<'_, PyDict>, t: &[f64], road: &[f64], states: &[[f64; 4]]) -> PyResult<()> {
    let py = d.py();
    d.set_item("t", t.to_vec().into_pyarray(py))?;
    d.set_item("road", road.to_vec().into_pyarray(py))?;
    for (i, name) in [
        "suspension_travel",
        "body_velocity",
        "tire_deflection",
        "wheel_velocity",
    ]
    .iter()
    .enumerate()
    {
        let col: Vec<f64> = states.iter().map(|x| x[i]).collect();
        d.set_item(*name, col.into_pyarray(py))?;
    }
    Ok(())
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
    let problem = problem(
        vehicle,
        alpha,
        road,
        t_end,
        dt,
        travel_limit,
        unlimited_travel,
        contact,
        force_limit,
    )?;
    let r = py.detach(move || problem.solve()).map_err(value_error)?;
    let d = PyDict::new(py);
    nodes_into(&d, &r.t, &r.road, &r.states)?;
    d.set_item("force", r.force.clone().into_pyarray(py))?;
    d.set_item("f_star", r.f_star)?;
    d.set_item("travel_limit", travel_bounds(py, &r.travel_limit)?)?;
    d.set_item("iterations", r.iterations)?;
    d.set_item("linear_replay", replay(py, &r.linear_replay)?)?;
    d.set_item("nonlinear_replay", replay(py, &r.nonlinear_replay)?)?;
    Ok(d)
}

/// Solve the clairvoyant semi-active problem: `c(t)` in the damper's range, or the share of a
/// measured band (`damper_tables`, soft to hard); the arrays are per node (`damping` per
/// interval, `force` per node with the interval's command).
#[pyfunction]
#[pyo3(signature = (*, vehicle=None, alpha=SimulationConfig::DEFAULT_ALPHA, road=None, t_end=None,
    dt=Clairvoyant::DEFAULT_DT, travel_limit=None, unlimited_travel=false, contact=true,
    force_limit=None, c_min=None, c_max=None, damper_tables=None, damper_levels=None))]
#[allow(clippy::too_many_arguments)]
pub fn clairvoyant_semi_active<'py>(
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
    c_min: Option<f64>,
    c_max: Option<f64>,
    damper_tables: Option<Vec<(Vec<f64>, Vec<f64>)>>,
    damper_levels: Option<Vec<f64>>,
) -> PyResult<Bound<'py, PyDict>> {
    let problem = SemiActiveClairvoyant {
        band: crate::config::band(damper_tables, damper_levels)?,
        problem: problem(
            vehicle,
            alpha,
            road,
            t_end,
            dt,
            travel_limit,
            unlimited_travel,
            contact,
            force_limit,
        )?,
        damper: DamperSetting::given(c_min, c_max).map_err(value_error)?,
        ..Default::default()
    };
    let r = py.detach(move || problem.solve()).map_err(value_error)?;
    let d = PyDict::new(py);
    nodes_into(&d, &r.t, &r.road, &r.states)?;
    d.set_item("damping", r.damping.clone().into_pyarray(py))?;
    let force: Vec<f64> = (0..r.states.len()).map(|k| r.force(k)).collect();
    d.set_item("force", force.into_pyarray(py))?;
    d.set_item("f", r.f)?;
    // A band has no range: its ends are its curves.
    let range = r.range();
    d.set_item("c_min", range.map(|r| r.c_min))?;
    d.set_item("c_max", range.map(|r| r.c_max))?;
    d.set_item("travel_limit", travel_bounds(py, &r.travel_limit)?)?;
    d.set_item("violation", r.violation)?;
    d.set_item("best_start", r.best_start.clone())?;
    let starts = pyo3::types::PyList::empty(py);
    for s in &r.starts {
        let e = PyDict::new(py);
        e.set_item("label", s.label.clone())?;
        e.set_item("f_start", s.f_start)?;
        e.set_item("violation_start", s.violation_start)?;
        e.set_item("f", s.f)?;
        e.set_item("violation", s.violation)?;
        starts.append(e)?;
    }
    d.set_item("starts", starts)?;
    d.set_item("skipped_starts", r.skipped_starts.clone())?;
    d.set_item("iterations", r.iterations)?;
    d.set_item("linear_replay", replay(py, &r.linear_replay)?)?;
    d.set_item("nonlinear_replay", replay(py, &r.nonlinear_replay)?)?;
    d.set_item("halved_f", r.halved_f)?;
    Ok(d)
}

/// The clairvoyant optimum of the run's model (the quarter car of `config`, or the half car
/// of `vehicle` with its axles' `keywords`) through the door for vehicle models: per node
/// `t`, each corner's `{corner}_road` and `{corner}_suspension_travel`, per interval its
/// `{corner}_force`, and `f_star`, `travel_limit`, `iterations`, `replay_f`,
/// `replay_peak_travel`.
#[pyfunction]
#[pyo3(signature = (config, *, keywords=None, dt=Clairvoyant::DEFAULT_DT,
    travel_limit=None, unlimited_travel=false, contact=true, force_limit=None))]
#[allow(clippy::too_many_arguments)]
pub fn model_optimum<'py>(
    py: Python<'py>,
    config: PyRef<'_, crate::config::PyConfig>,
    keywords: Option<crate::model::ModelKeywords>,
    dt: f64,
    travel_limit: Option<f64>,
    unlimited_travel: bool,
    contact: bool,
    force_limit: Option<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    use qvm_core::vehicle_model::clairvoyant::{optimum, OptimumLimits};
    let model = crate::model::vehicle_model(&config, keywords)?;
    let limits = OptimumLimits {
        dt,
        travel: TravelLimit::given(travel_limit, unlimited_travel).map_err(value_error)?,
        contact,
        force_limit,
    };
    let r = py
        .detach(|| optimum(&*model, &limits))
        .map_err(value_error)?;
    let corners = model.corners();
    let name = |i: usize, what: &str| match corners.get(i) {
        Some(c) => format!("{c}_{what}"),
        None => what.to_string(),
    };
    let d = PyDict::new(py);
    d.set_item("t", r.t.clone().into_pyarray(py))?;
    for (i, ((z, x), f)) in r.roads.iter().zip(&r.travel).zip(&r.forces).enumerate() {
        d.set_item(name(i, "road"), z.clone().into_pyarray(py))?;
        d.set_item(name(i, "suspension_travel"), x.clone().into_pyarray(py))?;
        d.set_item(name(i, "force"), f.clone().into_pyarray(py))?;
    }
    d.set_item("f_star", r.f_star)?;
    d.set_item("travel_limit", travel_bounds(py, &r.travel_limit)?)?;
    d.set_item("iterations", r.iterations)?;
    d.set_item("replay_f", r.replay_f)?;
    d.set_item("replay_peak_travel", r.replay_peak_travel)?;
    Ok(d)
}
