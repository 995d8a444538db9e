//! The dyno test of a configuration's element.

use crate::config::PyConfig;
use crate::errors::value_error;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use qvm_core::analysis::dyno::{dyno as run_dyno, DynoElement, Stroke};

/// The dyno test of `element` of the configuration (with the variable damper's range `c_min`,
/// `c_max`): a dict of arrays (time, displacement,
/// velocity, force, and level where the element has levels) and the level column's name.
#[pyfunction]
#[pyo3(signature = (config, element, *, amplitude=Stroke::default().amplitude,
    frequency=Stroke::default().frequency, cycles=Stroke::default().cycles,
    points=Stroke::default().points, levels=None, c_min=None, c_max=None, damper_tables=None,
    damper_levels=None))]
#[allow(clippy::too_many_arguments)]
pub fn dyno<'py>(
    py: Python<'py>,
    config: PyRef<'_, PyConfig>,
    element: &str,
    amplitude: f64,
    frequency: f64,
    cycles: f64,
    points: usize,
    levels: Option<Vec<f64>>,
    c_min: Option<f64>,
    c_max: Option<f64>,
    damper_tables: Option<Vec<(Vec<f64>, Vec<f64>)>>,
    damper_levels: Option<Vec<f64>>,
) -> PyResult<Bound<'py, PyDict>> {
    // The variable damper's range and band, set as the CLI's flags set them (the run's law has
    // none).
    let mut config = qvm_core::SimulationConfig {
        damper: qvm_core::model::DamperSetting { c_min, c_max },
        ..config.inner.clone()
    };
    config.hardware.damper_band = crate::config::band(damper_tables, damper_levels)?;
    let element: DynoElement = element.parse().map_err(value_error)?;
    let stroke = Stroke {
        amplitude,
        frequency,
        cycles,
        points,
    };
    let rows = run_dyno(
        &config,
        element,
        stroke,
        levels.as_deref().unwrap_or_default(),
    )
    .map_err(value_error)?;
    let d = PyDict::new(py);
    let column = |f: fn(&qvm_core::analysis::dyno::DynoRow) -> f64| {
        rows.iter().map(f).collect::<Vec<f64>>().into_pyarray(py)
    };
    d.set_item("time", column(|r| r.time))?;
    d.set_item("displacement", column(|r| r.displacement))?;
    d.set_item("velocity", column(|r| r.velocity))?;
    d.set_item("force", column(|r| r.force))?;
    if let Some(name) = element.level_column() {
        d.set_item(
            "level",
            column(|r| r.level.expect("a level element's rows carry their level")),
        )?;
        d.set_item("level_column", name)?;
    }
    Ok(d)
}
