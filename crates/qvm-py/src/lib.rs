//! `qvm_rs._core`: the Python face of qvm-core. This crate only converts types, maps errors to
//! Python exceptions (invalid input -> `ValueError`) and releases the GIL around every solve.

// PyO3 return types (tuples of bound arrays) are long by nature.
#![allow(clippy::type_complexity)]

mod analysis;
mod clairvoyant;
mod config;
mod convert;
mod dyno;
mod errors;
mod full_car;
mod function_road;
mod half_car;
mod laws;
mod model;
mod model_tuning;
mod optimize;
mod paper;
mod progress;
mod reports;
mod roads;
mod run;
mod sweep;
mod vehicle;

use pyo3::prelude::*;
use qvm_core::paper::TABLE2_STARTS;
use qvm_core::{Sample, SystemKind};

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<vehicle::PyVehicle>()?;
    m.add_class::<half_car::PyHalfCar>()?;
    m.add_class::<full_car::PyFullCar>()?;
    m.add_class::<half_car::PyHalfCarRecord>()?;
    m.add_function(wrap_pyfunction!(half_car::run_half_car, m)?)?;
    m.add_function(wrap_pyfunction!(half_car::half_car_linear, m)?)?;
    m.add_function(wrap_pyfunction!(model::model_run, m)?)?;
    m.add_function(wrap_pyfunction!(model::model_parameters, m)?)?;
    m.add_function(wrap_pyfunction!(model_tuning::model_objective, m)?)?;
    m.add_function(wrap_pyfunction!(model_tuning::model_optimize, m)?)?;
    m.add_function(wrap_pyfunction!(model_tuning::model_tuning_box, m)?)?;
    m.add(
        "HALF_CAR_COLUMNS",
        qvm_core::half_car::HalfCarSample::columns(),
    )?;
    m.add(
        "HALF_CAR_SIGNALS",
        qvm_core::half_car::HalfCarSample::names(),
    )?;
    m.add(
        "DEFAULT_SEAT",
        qvm_core::half_car::HalfCarConfig::DEFAULT_SEAT,
    )?;
    m.add("PITCH_FACTOR", qvm_core::half_car::PITCH_FACTOR)?;
    m.add("COMFORT_LIMIT", qvm_core::paper::comparison::COMFORT_LIMIT)?;
    m.add(
        "SAFETY_LIMIT_G",
        qvm_core::paper::comparison::SAFETY_LIMIT_G,
    )?;
    m.add_class::<roads::PyRoad>()?;
    m.add_class::<roads::PyCosineBump>()?;
    m.add_class::<roads::PyDoubleBump>()?;
    m.add_class::<roads::PyBumps>()?;
    m.add_class::<roads::PySine>()?;
    m.add_class::<roads::PyFlat>()?;
    m.add_class::<roads::PyIso8608Road>()?;
    m.add_class::<roads::PyProfileRoad>()?;
    m.add_function(wrap_pyfunction!(roads::iso8608_class_limits, m)?)?;
    m.add_function(wrap_pyfunction!(roads::road, m)?)?;
    m.add_function(wrap_pyfunction!(roads::roads, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::weighting_gain, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::weight, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::linear_response, m)?)?;
    m.add_class::<config::PyConfig>()?;
    m.add_class::<run::PyModeRecord>()?;
    m.add_function(wrap_pyfunction!(config::config, m)?)?;
    m.add_function(wrap_pyfunction!(dyno::dyno, m)?)?;
    m.add("END_STOP_VALUES", qvm_core::model::EndStop::NAMES)?;
    m.add(
        "END_STOP_TABLE_COLUMNS",
        qvm_core::model::EndStop::TABLE_COLUMNS,
    )?;
    m.add(
        "TABLE_COLUMNS",
        qvm_core::model::TableKind::ALL.map(|k| (k.field(), k.abscissa(), k.force())),
    )?;
    m.add(
        "DYNO_DEFAULTS",
        (
            qvm_core::analysis::dyno::DynoElement::DEFAULT.name(),
            qvm_core::analysis::dyno::DynoElement::DEFAULT_SYSTEM.name(),
        ),
    )?;
    m.add(
        "DYNO_ELEMENTS",
        qvm_core::analysis::dyno::DynoElement::ALL.map(|e| e.name()),
    )?;
    m.add_function(wrap_pyfunction!(laws::laws, m)?)?;
    m.add_function(wrap_pyfunction!(clairvoyant::clairvoyant, m)?)?;
    m.add_function(wrap_pyfunction!(clairvoyant::model_optimum, m)?)?;
    m.add_function(wrap_pyfunction!(clairvoyant::clairvoyant_semi_active, m)?)?;
    m.add_function(wrap_pyfunction!(paper::compare_laws, m)?)?;
    m.add_function(wrap_pyfunction!(paper::model_compare_laws, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_check, m)?)?;
    m.add(
        "SWEEP_METRICS",
        qvm_core::sweep::Metric::ALL
            .iter()
            .map(|m| m.name())
            .collect::<Vec<_>>(),
    )?;
    m.add("SWEEP_PARAMETERS", qvm_core::sweep::parameter_names_all())?;
    m.add(
        "SWEEP_DEFAULT_METRICS",
        qvm_core::sweep::DEFAULT_METRICS
            .iter()
            .map(|m| m.name())
            .collect::<Vec<_>>(),
    )?;
    m.add("SWEEP_MAX_POINTS", qvm_core::sweep::MAX_POINTS)?;
    m.add("MAX_THREADS", qvm_core::batch::MAX_THREADS)?;
    m.add("DEFAULT_SYSTEM", qvm_core::SystemKind::DEFAULT.name())?;
    m.add_function(wrap_pyfunction!(laws::law_box, m)?)?;
    m.add("LAW_PARAMETERS", laws::names())?;
    m.add("DEFAULT_LAW", qvm_core::model::laws::SKYHOOK.name)?;
    m.add(
        "LAW_COMPARISON_COLUMNS",
        qvm_core::paper::LAW_COMPARISON_COLUMNS.to_vec(),
    )?;
    m.add(
        "CLAIRVOYANT_DT",
        qvm_core::analysis::clairvoyant::Clairvoyant::DEFAULT_DT,
    )?;
    m.add(
        "SEMI_ACTIVE_SUBSTEPS",
        qvm_core::analysis::clairvoyant::SemiActiveClairvoyant::DEFAULT_SUBSTEPS,
    )?;
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_function(wrap_pyfunction!(run::run_many, m)?)?;
    m.add_function(wrap_pyfunction!(run::objective_of, m)?)?;
    m.add_function(wrap_pyfunction!(run::grid, m)?)?;
    m.add_function(wrap_pyfunction!(optimize::optimize, m)?)?;
    m.add_function(wrap_pyfunction!(paper::compare_systems, m)?)?;
    m.add_function(wrap_pyfunction!(paper::verify, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::linearisation, m)?)?;
    m.add_function(wrap_pyfunction!(optimize::objective_road, m)?)?;
    m.add("TABLE2_STARTS", TABLE2_STARTS.to_vec())?;
    m.add("LANDSCAPE_GRID", qvm_core::paper::LANDSCAPE_GRID.to_vec())?;
    // The core's defaults, for the Python signatures.
    let gain_box = qvm_core::paper::gain_box();
    m.add(
        "GAIN_BOX",
        vec![
            (gain_box.lower()[0], gain_box.upper()[0]),
            (gain_box.lower()[1], gain_box.upper()[1]),
        ],
    )?;
    let gains = qvm_core::Gains::paper_best();
    m.add("DEFAULT_GAINS", (gains.bs, gains.bu))?;
    m.add("DEFAULT_ALPHA", qvm_core::SimulationConfig::DEFAULT_ALPHA)?;
    m.add(
        "DEFAULT_WEIGHTING",
        qvm_core::analysis::comfort::Weighting::default().to_string(),
    )?;
    m.add(
        "COMPARISON_DT_OUT",
        qvm_core::paper::comparison::COMPARISON_DT_OUT,
    )?;
    m.add(
        "VERIFICATION_RTOLS",
        qvm_core::paper::verification::VERIFICATION_RTOLS.to_vec(),
    )?;
    let hj = qvm_core::optimize::HookeJeevesOptions::default();
    let defaults = pyo3::types::PyDict::new(m.py());
    defaults.set_item("f_tol", hj.f_tol)?;
    defaults.set_item("step_tol", hj.step_tol)?;
    defaults.set_item("shrink", hj.shrink)?;
    defaults.set_item("max_iterations", hj.max_iterations)?;
    defaults.set_item("max_evaluations", hj.max_evaluations)?;
    m.add("HOOKE_JEEVES_DEFAULTS", defaults)?;
    m.add("SYSTEMS", SystemKind::ALL.map(|k| k.name()).to_vec())?;
    let models: Vec<&str> = qvm_core::vehicle_model::models()
        .iter()
        .map(|m| m.name)
        .collect();
    m.add("MODELS", models)?;
    m.add("COLUMNS", Sample::COLUMNS.to_vec())?;
    m.add(
        "COMPARISON_COLUMNS",
        qvm_core::paper::comparison::COMPARISON_COLUMNS.to_vec(),
    )?;
    m.add("SIGNALS", Sample::NAMES.to_vec())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
