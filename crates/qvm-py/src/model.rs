//! A vehicle model of the core's registry from Python's settings: the model's name, its
//! vehicle's keys and the keywords each corner takes where they apply.

use crate::config::PyConfig;
use crate::errors::value_error;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use qvm_core::model::Hardware;
use qvm_core::vehicle_model::{model_named, CornerLaw, ModelSpec, VehicleKey, VehicleModel};
use qvm_core::{Actuator, QvmError, SystemKind};

/// What a model's run takes besides the quarter car's `config` (its road, solver, output
/// interval, weight and tire contact): the model, its vehicle's keys, the corners' systems,
/// laws and device settings, the speed, the seat and the end time.
#[derive(FromPyObject)]
pub struct ModelKeywords {
    #[pyo3(item)]
    model: String,
    #[pyo3(item)]
    vehicle: Vec<(String, f64)>,
    /// The vehicle's keys were given one by one (a dict), not as a whole vehicle.
    #[pyo3(item)]
    keyed: bool,
    #[pyo3(item)]
    system: String,
    #[pyo3(item)]
    law: Option<String>,
    #[pyo3(item)]
    rear_system: Option<String>,
    #[pyo3(item)]
    rear_law: Option<String>,
    /// Corners with their own system or law: (corner, system or None, law or None).
    #[pyo3(item)]
    corners: Vec<(String, Option<String>, Option<String>)>,
    #[pyo3(item)]
    params: Vec<(String, f64)>,
    #[pyo3(item)]
    c_min: Option<f64>,
    #[pyo3(item)]
    c_max: Option<f64>,
    #[pyo3(item)]
    force_limit: Option<f64>,
    #[pyo3(item)]
    sample_rate: Option<f64>,
    #[pyo3(item)]
    low_damping: Option<(f64, f64)>,
    #[pyo3(item)]
    lag: Option<f64>,
    #[pyo3(item)]
    speed: Option<f64>,
    #[pyo3(item)]
    seat: Option<f64>,
    #[pyo3(item)]
    seat_y: Option<f64>,
    #[pyo3(item)]
    track: Option<String>,
    #[pyo3(item)]
    track_offset: Option<f64>,
    #[pyo3(item)]
    road_right: Option<Py<crate::roads::PyRoad>>,
    #[pyo3(item)]
    coherence: Option<String>,
    #[pyo3(item)]
    t_end: Option<f64>,
    /// A variable damper's band (its corners take it where they have one).
    #[pyo3(item)]
    damper_tables: Option<Vec<(Vec<f64>, Vec<f64>)>>,
    #[pyo3(item)]
    damper_levels: Option<Vec<f64>>,
}

impl ModelKeywords {
    /// The speed, taken out (a frequency response's, not the run's road's).
    pub(crate) fn take_speed(&mut self) -> Option<f64> {
        self.speed.take()
    }
}

/// A core error in Python's names: a corner's own law and system are `rear_law` and
/// `rear_system`.
fn python_error(e: QvmError) -> PyErr {
    let field = e.field().to_string();
    match field.as_str() {
        "rear.law" | "rear.system" => {
            PyValueError::new_err(e.to_string().replacen("rear.", "rear_", 1))
        }
        // An axle's or corner's own law parameter: the keyword that gave it.
        f if f.starts_with(qvm_core::half_car::OWN_PARAM_FIELD) => {
            let own = &f[qvm_core::half_car::OWN_PARAM_FIELD.len()..];
            let (unit, p) = own.split_once('.').unwrap_or((own, ""));
            PyValueError::new_err(e.to_string().replacen(
                f,
                &format!("corner_params['{unit}']['{p}']"),
                1,
            ))
        }
        _ => value_error(e),
    }
}

/// `f` of the settings of `k` over the quarter car's `config`.
pub(crate) fn with_spec<R>(
    config: &PyConfig,
    k: &ModelKeywords,
    f: impl FnOnce(&ModelSpec) -> qvm_core::Result<R>,
) -> PyResult<R> {
    let q = &config.inner;
    if q.y0 != [0.0; 4] {
        return Err(PyValueError::new_err(format!(
            "invalid y0: applies to the quarter car; a {} starts at rest in equilibrium",
            k.model
        )));
    }
    let system = |name: &str, field: &str| {
        name.parse::<SystemKind>().map_err(|e| match field {
            "" => value_error(e),
            f => PyValueError::new_err(format!("invalid {f}: {e}")),
        })
    };
    let params: Vec<(&str, f64)> = k.params.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    let keys: Vec<VehicleKey> = k
        .vehicle
        .iter()
        .map(|(key, v)| VehicleKey::given(key, *v))
        .collect();
    let rear_system = k
        .rear_system
        .as_deref()
        .map(|s| system(s, "rear_system"))
        .transpose()?;
    let mut corner_laws: Vec<CornerLaw> = if rear_system.is_some() || k.rear_law.is_some() {
        vec![CornerLaw {
            corner: "rear",
            system: rear_system,
            law: k.rear_law.as_deref(),
        }]
    } else {
        Vec::new()
    };
    for (corner, own, law) in &k.corners {
        corner_laws.push(CornerLaw {
            corner,
            system: own
                .as_deref()
                .map(|s| system(s, &format!("corner_system[{corner:?}]")))
                .transpose()?,
            law: law.as_deref(),
        });
    }
    let ideal = Actuator::default();
    let spec = ModelSpec {
        system: system(&k.system, "")?,
        law: k.law.as_deref(),
        params: &params,
        c_min: k.c_min,
        c_max: k.c_max,
        actuator: Actuator {
            force_limit: k.force_limit.unwrap_or(ideal.force_limit),
            sample_rate: k.sample_rate,
            low_damping: k.low_damping,
            lag: k.lag.unwrap_or(ideal.lag),
        },
        corner_laws: &corner_laws,
        vehicle: &keys,
        road: q.road.clone(),
        speed: k.speed,
        t_end: k.t_end,
        dt_out: q.dt_out,
        solver: q.solver,
        alpha: q.alpha,
        tire_contact: q.tire_contact,
        hardware: qvm_core::model::Hardware {
            damper_band: crate::config::band(k.damper_tables.clone(), k.damper_levels.clone())?,
            ..q.hardware.clone()
        },
        plant: q.plant,
        seat: k.seat,
        seat_y: k.seat_y,
        track: crate::convert::parsed("track", k.track.as_deref())?,
        track_offset: k.track_offset,
        road_right: k.road_right.as_ref().map(|r| r.get().inner.clone()),
        coherence: crate::convert::parsed("coherence", k.coherence.as_deref())?,
    };
    f(&spec).map_err(python_error)
}

/// The run's vehicle model: the quarter car of `config` without `keywords`, else the model
/// they name, built by the registry.
pub(crate) fn vehicle_model(
    config: &PyConfig,
    keywords: Option<ModelKeywords>,
) -> PyResult<Box<dyn VehicleModel>> {
    match keywords {
        None => Ok(Box::new(config.inner.clone())),
        Some(k) => {
            let info = model_named(&k.model).map_err(value_error)?;
            with_spec(config, &k, |spec| (info.build)(spec))
        }
    }
}

/// [`vehicle_model`] for a call whose runs are the model's own: a key of a `vehicle=` dict that
/// none of them reads is refused, naming it, as the CLI's `--vehicle-key` is, unless it holds
/// Table 1's value (a whole vehicle's dict, such as `FullCar.to_dict()`, holds every key).
pub(crate) fn own_runs_model(
    config: &PyConfig,
    keywords: ModelKeywords,
) -> PyResult<Box<dyn VehicleModel>> {
    let keys: Vec<(String, f64)> = if keywords.keyed {
        keywords.vehicle.clone()
    } else {
        Vec::new()
    };
    let model = vehicle_model(config, Some(keywords))?;
    let reads = model.vehicle_reads();
    let given = keys.iter().map(|(k, v)| (k.as_str(), Some(*v)));
    if let Some(key) = qvm_core::vehicle_model::unread_key(given, &reads) {
        return Err(pyo3::exceptions::PyValueError::new_err(format!(
            "invalid vehicle key {key}: no run of this call reads it; they read {} (an actuator has no damper; a damper_table or spring_table replaces its element's keys)",
            reads.join(", ")
        )));
    }
    Ok(model)
}

/// The base of a comparison of `systems`: [`vehicle_model`] with the device's hardware
/// `given` besides the run's, each piece fitted to the systems' runs that have its device.
pub(crate) fn compared_model(
    config: &PyConfig,
    keywords: Option<ModelKeywords>,
    systems: &[SystemKind],
    given: Hardware,
) -> PyResult<Box<dyn VehicleModel>> {
    let merged = |h: &Hardware| Hardware {
        damper: given.damper.clone().or(h.damper.clone()),
        damper_band: given.damper_band.clone().or(h.damper_band.clone()),
        mr_damper: given.mr_damper.or(h.mr_damper),
        ..h.clone()
    };
    match keywords {
        // The comparison checks the quarter car on each system.
        None => Ok(Box::new(qvm_core::SimulationConfig {
            hardware: merged(&config.inner.hardware),
            ..config.inner.clone()
        })),
        Some(k) => {
            let info = model_named(&k.model).map_err(value_error)?;
            with_spec(config, &k, |spec| {
                let spec = ModelSpec {
                    hardware: merged(&spec.hardware),
                    ..spec.clone()
                };
                qvm_core::vehicle_model::compared::build_compared(info.build, &spec, systems)
            })
        }
    }
}

/// A model's vehicle parameters, each with its value and unit, as its reports list them (the
/// body's keys, the seat, every corner's keys).
#[pyfunction]
pub fn model_parameters(
    config: PyRef<'_, PyConfig>,
    keywords: ModelKeywords,
) -> PyResult<Vec<(String, f64, &'static str)>> {
    Ok(vehicle_model(&config, Some(keywords))?.vehicle_parameters())
}

/// Any model's run through the door: a dict with its `columns`, its rows as `values` (shape
/// (n, columns)), what it reports (`report`: a dict per labelled line, `"run"` for the
/// unlabelled) and, for a run that failed, why (`failure`; its rows stop there).
#[pyfunction]
pub fn model_run<'py>(
    py: Python<'py>,
    config: PyRef<'_, PyConfig>,
    keywords: ModelKeywords,
) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
    use numpy::{IntoPyArray, PyArrayMethods};
    use qvm_core::vehicle_model::Stat;
    let model = own_runs_model(&config, keywords)?;
    let columns = model.columns();
    let width = columns.len();
    // The rows' room up front, capped at the largest grid a model keeps (it refuses a larger one
    // itself): a growing buffer cost three times the full car's run (benchmarks/half_car_wall.md).
    let (_, t_end) = model.wheel_roads().map_err(value_error)?;
    let most =
        qvm_core::half_car::MAX_HALF_CAR_SAMPLES.max(qvm_core::full_car::MAX_FULL_CAR_SAMPLES);
    let rows = ((t_end / model.dt_out()).floor() + 2.0).min(most as f64) as usize;
    let mut values: Vec<f64> = Vec::with_capacity(rows * width);
    let report = py
        .detach(|| {
            model.stream(
                &mut |row| {
                    values.extend_from_slice(row);
                    true
                },
                true,
            )
        })
        .map_err(value_error)?;
    let d = pyo3::types::PyDict::new(py);
    let n = values.len() / width;
    d.set_item("columns", columns)?;
    d.set_item("values", values.into_pyarray(py).reshape([n, width])?)?;
    let lines = pyo3::types::PyDict::new(py);
    for line in &report.stats {
        let entry = pyo3::types::PyDict::new(py);
        for (name, v) in &line.values {
            match v {
                Stat::Count(c) => entry.set_item(name, *c)?,
                Stat::Value(x) => entry.set_item(name, *x)?,
            }
        }
        if let Some(note) = &line.note {
            entry.set_item("note", note)?;
        }
        lines.set_item(line.label.as_deref().unwrap_or("run"), entry)?;
    }
    d.set_item("report", lines)?;
    d.set_item("failure", report.failure)?;
    Ok(d)
}
