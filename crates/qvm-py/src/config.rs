//! `Config`: one validated run specification, built from keyword arguments.

use crate::errors::value_error;
use crate::roads::PyRoad;
use crate::vehicle::PyVehicle;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use qvm_core::model::laws::choose;
use qvm_core::model::{DamperBand, ElementTable, EndStop, EndStops, Hardware, MrDamper, TableKind};
use qvm_core::road::RoadInput;
use qvm_core::{Actuator, SimulationConfig, SolverOptions, StepController, SystemKind, Vehicle};

/// A validated run configuration (see `qvm_rs.simulate` for the arguments).
#[pyclass(name = "Config", module = "qvm_rs", frozen)]
#[derive(Clone)]
pub struct PyConfig {
    pub inner: SimulationConfig,
}

#[pymethods]
impl PyConfig {
    fn __repr__(&self) -> String {
        format!("{:?}", self.inner)
    }
}

fn controller(name: &str) -> PyResult<StepController> {
    match name {
        "integral" | "scipy" => Ok(StepController::Integral),
        "pi" => Ok(StepController::ProportionalIntegral { beta: 0.04 }),
        _ => Err(PyValueError::new_err(format!(
            "unknown controller '{name}': expected 'integral' (scipy's) or 'pi'"
        ))),
    }
}

/// A measured element of `kind` from its rows, where given.
fn table(
    kind: TableKind,
    t: Option<(Vec<f64>, Vec<f64>)>,
) -> PyResult<Option<std::sync::Arc<ElementTable>>> {
    t.map(|(x, f)| ElementTable::new(kind, &x, &f).map(std::sync::Arc::new))
        .transpose()
        .map_err(value_error)
}

/// The MR damper named, at its fixed voltage where given.
fn mr(name: Option<&str>, voltage: Option<f64>) -> PyResult<Option<MrDamper>> {
    match (name, voltage) {
        (None, None) => Ok(None),
        (None, Some(_)) => Err(PyValueError::new_err(
            "mr_voltage: is the MR damper's fixed voltage; give mr_damper too",
        )),
        (Some(name), v) => {
            let mut mr = MrDamper::named(name)
                .map_err(|e| PyValueError::new_err(format!("mr_damper: {e}")))?;
            mr.voltage = v;
            Ok(Some(mr.validated().map_err(value_error)?))
        }
    }
}

/// The hardware of a device: the damper's table, the variable damper's band and the MR
/// damper, where given (a comparison fits each to the runs that have its device).
pub(crate) fn device_hardware(
    damper_table: Option<(Vec<f64>, Vec<f64>)>,
    damper_tables: Option<Vec<(Vec<f64>, Vec<f64>)>>,
    damper_levels: Option<Vec<f64>>,
    mr_damper: Option<&str>,
    mr_voltage: Option<f64>,
) -> PyResult<Hardware> {
    Ok(Hardware {
        damper: table(TableKind::Damper, damper_table)?,
        damper_band: band(damper_tables, damper_levels)?,
        mr_damper: mr(mr_damper, mr_voltage)?,
        ..Hardware::default()
    })
}

/// A variable damper's band from its tables' rows, soft to hard, at their levels.
pub(crate) fn band(
    tables: Option<Vec<(Vec<f64>, Vec<f64>)>>,
    levels: Option<Vec<f64>>,
) -> PyResult<Option<std::sync::Arc<DamperBand>>> {
    let Some(tables) = tables else {
        return match levels {
            None => Ok(None),
            Some(_) => Err(PyValueError::new_err(
                "damper_levels: are the levels of damper_tables; give damper_tables too",
            )),
        };
    };
    DamperBand::of_rows(&tables, levels)
        .map(|b| Some(std::sync::Arc::new(b)))
        .map_err(value_error)
}

/// Build and validate a configuration.
#[pyfunction]
#[pyo3(signature = (system=qvm_core::SystemKind::DEFAULT.name(), *, bs=None, bu=None,
    road=None, vehicle=None, t_end=None,
    dt_out=SimulationConfig::DEFAULT_DT_OUT, rtol=SolverOptions::default().rtol,
    atol=SolverOptions::default().atol, max_step=None, first_step=None,
    max_steps=SolverOptions::default().max_steps, breakpoints=SolverOptions::default().use_breakpoints,
    y0=None, alpha=SimulationConfig::DEFAULT_ALPHA, controller="integral", tire_contact="bilateral",
    force_limit=None, sample_rate=None, low_damping=None, lag=Actuator::default().lag,
    law=None, params=None, c_min=None, c_max=None, plant=qvm_core::model::Plant::default().name(),
    damper_table=None, spring_table=None, bump_stop=None, rebound_stop=None, mr_damper=None,
    mr_voltage=None, method=qvm_core::ode::Method::default().name(), damper_tables=None,
    damper_levels=None, bump_stop_table=None, rebound_stop_table=None))]
#[allow(clippy::too_many_arguments)]
pub fn config(
    system: &str,
    bs: Option<f64>,
    bu: Option<f64>,
    road: Option<PyRef<'_, PyRoad>>,
    vehicle: Option<PyRef<'_, PyVehicle>>,
    t_end: Option<f64>,
    dt_out: f64,
    rtol: f64,
    atol: f64,
    max_step: Option<f64>,
    first_step: Option<f64>,
    max_steps: usize,
    breakpoints: bool,
    y0: Option<Vec<f64>>,
    alpha: f64,
    controller: &str,
    tire_contact: &str,
    force_limit: Option<f64>,
    sample_rate: Option<f64>,
    low_damping: Option<(f64, f64)>,
    lag: f64,
    law: Option<&str>,
    params: Option<Vec<(String, f64)>>,
    c_min: Option<f64>,
    c_max: Option<f64>,
    plant: &str,
    damper_table: Option<(Vec<f64>, Vec<f64>)>,
    spring_table: Option<(Vec<f64>, Vec<f64>)>,
    bump_stop: Option<Vec<(String, f64)>>,
    rebound_stop: Option<Vec<(String, f64)>>,
    mr_damper: Option<&str>,
    mr_voltage: Option<f64>,
    method: &str,
    damper_tables: Option<Vec<(Vec<f64>, Vec<f64>)>>,
    damper_levels: Option<Vec<f64>>,
    bump_stop_table: Option<(Vec<f64>, Vec<f64>)>,
    rebound_stop_table: Option<(Vec<f64>, Vec<f64>)>,
) -> PyResult<PyConfig> {
    let method: qvm_core::ode::Method = method
        .parse()
        .map_err(|e| PyValueError::new_err(format!("method: {e}")))?;
    let mr_damper = mr(mr_damper, mr_voltage)?;
    let stop =
        |field: &str, given: Option<Vec<(String, f64)>>, table: Option<(Vec<f64>, Vec<f64>)>| {
            let Some(v) = given else {
                return match table {
                    None => Ok(None),
                    Some(_) => Err(PyValueError::new_err(format!(
                        "{field}_table: is the push of {field}; give {field} (its gap) too"
                    ))),
                };
            };
            let named: Vec<(&str, f64)> = v.iter().map(|(n, x)| (n.as_str(), *x)).collect();
            let s = EndStop::named(field, &named).map_err(value_error)?;
            match table {
                None => s.validated(field),
                Some((x, f)) => s.with_table(field, &x, &f),
            }
            .map(Some)
            .map_err(value_error)
        };
    let hardware = Hardware {
        damper: table(TableKind::Damper, damper_table)?,
        spring: table(TableKind::Spring, spring_table)?,
        stops: EndStops {
            bump: stop("bump_stop", bump_stop, bump_stop_table)?,
            rebound: stop("rebound_stop", rebound_stop, rebound_stop_table)?,
        },
        mr_damper,
        damper_band: band(damper_tables, damper_levels)?,
    };
    let tire_contact: qvm_core::TireContact = tire_contact.parse().map_err(value_error)?;
    let system: SystemKind = system.parse().map_err(value_error)?;
    let y0 = match y0 {
        None => [0.0; 4],
        Some(v) => <[f64; 4]>::try_from(v.as_slice()).map_err(|_| {
            PyValueError::new_err(format!(
                "y0 must have 4 values [z_s, z_u, dz_s/dt, dz_u/dt], got {}",
                v.len()
            ))
        })?,
    };
    let mut solver = SolverOptions::default()
        .rtol(rtol)
        .atol(atol)
        .max_steps(max_steps)
        .use_breakpoints(breakpoints)
        .controller(self::controller(controller)?)
        .method(method);
    if let Some(h) = max_step {
        solver = solver.max_step(h);
    }
    if let Some(h) = first_step {
        solver = solver.first_step(h);
    }
    let road = road.map_or_else(RoadInput::double_bump, |r| r.inner.clone());
    let mut given: Vec<(&str, f64)> = [("bs", bs), ("bu", bu)]
        .into_iter()
        .filter_map(|(n, v)| v.map(|v| (n, v)))
        .collect();
    let params = params.unwrap_or_default();
    given.extend(params.iter().map(|(n, v)| (n.as_str(), *v)));
    let choice = choose(system, law, &given, c_min, c_max).map_err(value_error)?;
    let inner = SimulationConfig {
        system,
        vehicle: vehicle.map_or_else(Vehicle::paper, |v| v.inner),
        law: choice.law,
        damper: choice.damper,
        plant: plant.parse().map_err(value_error)?,
        t_end: SimulationConfig::end_time(&road, t_end),
        road,
        dt_out,
        solver,
        y0,
        alpha,
        tire_contact,
        actuator: Actuator {
            force_limit: force_limit.unwrap_or(Actuator::default().force_limit),
            sample_rate,
            low_damping,
            lag,
        },
        hardware,
    }
    .validated()
    .map_err(value_error)?;
    Ok(PyConfig { inner })
}
