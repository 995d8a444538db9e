//! The paper's section 6 comparison and section 3 verification.

use crate::config::PyConfig;
use crate::errors::value_error;
use crate::model::{compared_model, vehicle_model, ModelKeywords};
use crate::progress::report;
use crate::vehicle::PyVehicle;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use qvm_core::analysis::clairvoyant::TravelLimit;
use qvm_core::model::Plant;
use qvm_core::paper::comparison::{ComparisonRow, LimitRow, COMPARISON_COLUMNS};
use qvm_core::paper::verification::sine_verification;
use qvm_core::paper::{ComparisonSetup, RangeChoice, LAW_COMPARISON_COLUMNS};
use qvm_core::vehicle_model::comparison::{compare, COMPARED_SYSTEMS};
use qvm_core::vehicle_model::laws::{LawSetup, MODEL_LAW_COLUMNS};
use qvm_core::{SystemKind, Vehicle};

/// The section 6 comparison of the run's model (the quarter car of `config`, or the half car
/// of `vehicle` with its axles' `keywords`): a list of row dicts and the bump windows. The
/// device's hardware given here (a damper table, a band, an MR damper) is fitted to each
/// compared system's run that has the device.
#[pyfunction]
#[pyo3(signature = (config, *, keywords=None, damper_table=None, damper_tables=None,
    damper_levels=None, mr_damper=None, mr_voltage=None))]
#[allow(clippy::too_many_arguments)]
pub fn compare_systems<'py>(
    py: Python<'py>,
    config: PyRef<'_, PyConfig>,
    keywords: Option<ModelKeywords>,
    damper_table: Option<(Vec<f64>, Vec<f64>)>,
    damper_tables: Option<Vec<(Vec<f64>, Vec<f64>)>>,
    damper_levels: Option<Vec<f64>>,
    mr_damper: Option<&str>,
    mr_voltage: Option<f64>,
) -> PyResult<(Bound<'py, PyList>, Vec<(f64, f64)>)> {
    let given = crate::config::device_hardware(
        damper_table,
        damper_tables,
        damper_levels,
        mr_damper,
        mr_voltage,
    )?;
    let model = compared_model(&config, keywords, &COMPARED_SYSTEMS, given)?;
    let c = py.detach(move || compare(&*model)).map_err(value_error)?;
    Ok((comparison_rows(py, &c.rows, &c.limits)?, c.windows))
}

/// A comparison's rows and limits as row dicts with the CLI's column names.
pub fn comparison_rows<'py>(
    py: Python<'py>,
    rows: &[ComparisonRow],
    limits: &[LimitRow],
) -> PyResult<Bound<'py, PyList>> {
    let list = PyList::empty(py);
    // The CLI's column names; a limit row has no reductions.
    let [signal, bump, passive, active, semi_active, active_pct, semi_active_pct] =
        COMPARISON_COLUMNS;
    for r in rows {
        let d = PyDict::new(py);
        d.set_item(signal, r.label())?;
        d.set_item(bump, r.bump)?;
        d.set_item(passive, r.passive)?;
        d.set_item(active, r.active)?;
        d.set_item(semi_active, r.semi_active)?;
        d.set_item(active_pct, r.reduction_pct(r.active))?;
        d.set_item(semi_active_pct, r.reduction_pct(r.semi_active))?;
        list.append(d)?;
    }
    for l in limits {
        let d = PyDict::new(py);
        d.set_item(signal, l.label())?;
        d.set_item(bump, l.bump)?;
        d.set_item(passive, l.passive)?;
        d.set_item(active, l.active)?;
        d.set_item(semi_active, l.semi_active)?;
        list.append(d)?;
    }
    Ok(list)
}

/// The sine verification: a list of (rtol, max_abs_error_body, max_abs_error_wheel, nfev,
/// success, message).
#[pyfunction]
#[pyo3(signature = (rtols, vehicle=None))]
pub fn verify(
    py: Python<'_>,
    rtols: Vec<f64>,
    vehicle: Option<PyRef<'_, PyVehicle>>,
) -> PyResult<Vec<(f64, f64, f64, usize, bool, String)>> {
    let v = vehicle.map_or_else(Vehicle::paper, |v| v.inner);
    let rows = py
        .detach(move || sine_verification(&v, &rtols))
        .map_err(value_error)?;
    Ok(rows
        .into_iter()
        .map(|r| {
            (
                r.rtol,
                r.max_abs_error_body,
                r.max_abs_error_wheel,
                r.nfev,
                r.status.is_success(),
                r.status.message(),
            )
        })
        .collect())
}

/// Every law tuned on the double bump under the bound's limits, on each plant, against passive
/// and the clairvoyant optimum: a list of row dicts with the CLI's column names (`parameters` a
/// dict, `at_edge` a dict of name to "lower" or "upper", `active_constraints` a list,
/// `a_w_m_s2` None where the run on the ISO road failed or for the optimum, and `note` says
/// why).
#[pyfunction]
#[pyo3(signature = (config, *, plants=None, travel_limit=None, unlimited_travel=false,
    contact=true, force_limit=None, c_min=None, c_max=None, c_box_min=None, c_box_max=None,
    dt=qvm_core::analysis::clairvoyant::Clairvoyant::DEFAULT_DT, laws=None, progress=None,
    damper_tables=None, damper_levels=None))]
#[allow(clippy::too_many_arguments)]
pub fn compare_laws<'py>(
    py: Python<'py>,
    config: PyRef<'_, PyConfig>,
    plants: Option<Vec<String>>,
    travel_limit: Option<f64>,
    unlimited_travel: bool,
    contact: bool,
    force_limit: Option<f64>,
    c_min: Option<f64>,
    c_max: Option<f64>,
    c_box_min: Option<f64>,
    c_box_max: Option<f64>,
    dt: f64,
    laws: Option<Vec<String>>,
    progress: Option<Py<PyAny>>,
    damper_tables: Option<Vec<(Vec<f64>, Vec<f64>)>>,
    damper_levels: Option<Vec<f64>>,
) -> PyResult<Bound<'py, PyList>> {
    let defaults = ComparisonSetup::default();
    let plants = match plants {
        Some(p) => p
            .iter()
            .map(|s| s.parse::<Plant>())
            .collect::<qvm_core::Result<Vec<_>>>()
            .map_err(value_error)?,
        None => defaults.plants,
    };
    let setup = ComparisonSetup {
        plants,
        travel_limit: TravelLimit::given(travel_limit, unlimited_travel).map_err(value_error)?,
        contact,
        force_limit,
        damper: RangeChoice::given(c_min, c_max, c_box_min, c_box_max).map_err(value_error)?,
        dt,
        laws: chosen_laws(laws)?,
    };
    // A measured band is the semi-active rows' damper, fitted by the comparison to each run.
    let mut cfg = config.inner.clone();
    cfg.hardware.damper_band = crate::config::band(damper_tables, damper_levels)?;
    let mut callback_error: Option<PyErr> = None;
    let c = py
        .detach(|| {
            let mut observer = law_report(&progress, &mut callback_error);
            qvm_core::paper::compare_laws(
                &cfg,
                &setup,
                &qvm_core::optimize::HookeJeevesOptions::default(),
                Some(&mut observer),
            )
        })
        .map_err(value_error)?;
    if let Some(e) = callback_error {
        return Err(e);
    }
    let cfg_vehicle = config.inner.vehicle;
    let optimum = c.optimum_row(&config.inner.vehicle);
    let semi_optimum = c.semi_active_optimum_row(&config.inner.vehicle);
    let list = PyList::empty(py);
    let [law, system, device, plant, parameters, at_edge, f, gap, semi_gap, peak_acc, rms_acc, peak_tire, travel, contact_force, peak_force, dissipated, injected, active, a_w, note] =
        LAW_COMPARISON_COLUMNS;
    for r in c
        .passive
        .iter()
        .chain(&c.rows)
        .chain([&semi_optimum, &optimum])
    {
        let d = PyDict::new(py);
        d.set_item(law, r.law)?;
        d.set_item(system, r.system.name())?;
        d.set_item(device, r.device)?;
        d.set_item(plant, r.plant.name())?;
        let p = PyDict::new(py);
        for (n, v) in &r.parameters {
            p.set_item(*n, *v)?;
        }
        d.set_item(parameters, p)?;
        let e = PyDict::new(py);
        for (n, v) in &r.at_edge {
            e.set_item(*n, *v)?;
        }
        d.set_item(at_edge, e)?;
        d.set_item(f, r.f)?;
        d.set_item(gap, r.gap_closed)?;
        d.set_item(semi_gap, r.semi_active_gap_closed)?;
        d.set_item(peak_acc, r.peak_body_acceleration)?;
        d.set_item(rms_acc, r.rms_body_acceleration)?;
        d.set_item(peak_tire, r.peak_dynamic_tire_force)?;
        d.set_item(travel, r.max_travel)?;
        d.set_item(contact_force, r.min_contact_force)?;
        d.set_item(peak_force, r.peak_device_force)?;
        d.set_item(dissipated, r.dissipated)?;
        d.set_item(injected, r.injected)?;
        d.set_item(active, r.active_constraints.clone())?;
        d.set_item(a_w, r.a_w.as_ref().ok().copied())?;
        d.set_item(note, r.full_note())?;
        if std::ptr::eq(r, &semi_optimum) {
            d.set_item(
                "trajectory",
                semi_trajectory(py, &c.semi_active_optimum, &cfg_vehicle)?,
            )?;
        }
        list.append(d)?;
    }
    Ok(list)
}

/// The law comparison of the run's model through the one door (the half car of `vehicle`
/// with its axles' `keywords`): every law at every corner tuned on its non-linear plant under
/// the limits, against passive and its clairvoyant optimum; row dicts with the CLI's columns
/// (`parameters` and `at_edge` dicts, `active_constraints` a list, `feasible`).
#[pyfunction]
#[pyo3(signature = (config, *, keywords=None, travel_limit=None,
    unlimited_travel=false, contact=true, force_limit=None, c_min=None, c_max=None,
    dt=qvm_core::analysis::clairvoyant::Clairvoyant::DEFAULT_DT, laws=None, progress=None))]
#[allow(clippy::too_many_arguments)]
pub fn model_compare_laws<'py>(
    py: Python<'py>,
    config: PyRef<'_, PyConfig>,
    keywords: Option<ModelKeywords>,
    travel_limit: Option<f64>,
    unlimited_travel: bool,
    contact: bool,
    force_limit: Option<f64>,
    c_min: Option<f64>,
    c_max: Option<f64>,
    dt: f64,
    laws: Option<Vec<String>>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Bound<'py, PyList>> {
    let model = vehicle_model(&config, keywords)?;
    let limits = LawSetup {
        travel: TravelLimit::given(travel_limit, unlimited_travel).map_err(value_error)?,
        contact,
        force_limit,
        dt,
        laws: chosen_laws(laws)?,
        damper: qvm_core::model::DamperSetting { c_min, c_max },
    };
    let mut callback_error: Option<PyErr> = None;
    let c = py
        .detach(|| {
            let mut observer = law_report(&progress, &mut callback_error);
            qvm_core::vehicle_model::laws::compare_laws(
                &*model,
                &limits,
                &qvm_core::optimize::HookeJeevesOptions::default(),
                Some(&mut observer),
            )
        })
        .map_err(value_error)?;
    if let Some(e) = callback_error {
        return Err(e);
    }
    let list = PyList::empty(py);
    let [law, system, parameters, at_edge, f, gap, travel, contact_force, peak_force, active, note] =
        MODEL_LAW_COLUMNS;
    for r in std::iter::once(&c.passive)
        .chain(&c.rows)
        .chain(std::iter::once(&c.optimum_row))
    {
        let d = PyDict::new(py);
        d.set_item(law, r.law)?;
        d.set_item(system, r.system.name())?;
        let p = PyDict::new(py);
        for (n, v) in &r.parameters {
            p.set_item(n, *v)?;
        }
        d.set_item(parameters, p)?;
        let e = PyDict::new(py);
        for (n, v) in &r.at_edge {
            e.set_item(n, *v)?;
        }
        d.set_item(at_edge, e)?;
        let m = &r.measure;
        d.set_item(f, m.f)?;
        d.set_item(gap, r.gap_closed)?;
        d.set_item(travel, m.peak_travel)?;
        // The optimum reports no contact force: None, as its note says.
        d.set_item(
            contact_force,
            (!m.min_contact_force.is_nan()).then_some(m.min_contact_force),
        )?;
        d.set_item(peak_force, m.peak_force)?;
        d.set_item(active, r.active_constraints.clone())?;
        d.set_item("feasible", r.feasible)?;
        d.set_item(note, r.note.clone())?;
        list.append(d)?;
    }
    Ok(list)
}

/// The laws named in `laws` from the registry (`None`: every law); an unknown name is a
/// `ValueError` naming `laws`.
fn chosen_laws(
    laws: Option<Vec<String>>,
) -> PyResult<Option<Vec<&'static qvm_core::model::laws::LawInfo>>> {
    laws.map(|names| {
        names
            .iter()
            .map(|n| {
                qvm_core::model::laws::law_named(n).map_err(|e| {
                    pyo3::exceptions::PyValueError::new_err(format!("invalid laws: {e}"))
                })
            })
            .collect()
    })
    .transpose()
}

/// A law comparison's progress for `progress`, keeping the first error its callback raises.
fn law_report<'a>(
    progress: &'a Option<Py<PyAny>>,
    callback_error: &'a mut Option<PyErr>,
) -> impl FnMut(usize, usize, &str, SystemKind) + 'a {
    move |done, total, law, system| {
        report(
            progress,
            callback_error,
            done,
            total,
            &format!("{law} on {system}"),
        )
    }
}

/// The semi-active optimum's arrays per node: `t`, `damping` (the share of the band on one; the
/// last node takes the last interval's), `force`, `body_acceleration`, `suspension_travel`.
fn semi_trajectory<'py>(
    py: Python<'py>,
    o: &qvm_core::analysis::clairvoyant::SemiActiveOptimum,
    v: &Vehicle,
) -> PyResult<Bound<'py, PyDict>> {
    use numpy::IntoPyArray;
    let n = o.states.len();
    let force: Vec<f64> = (0..n).map(|k| o.force(k)).collect();
    let d = PyDict::new(py);
    d.set_item("t", o.t.clone().into_pyarray(py))?;
    let damping: Vec<f64> = (0..n).map(|k| o.damping[k.min(n - 2)]).collect();
    d.set_item("damping", damping.into_pyarray(py))?;
    let acc: Vec<f64> = (0..n)
        .map(|k| (-v.ks1 * o.states[k][0] + force[k]) / v.ms)
        .collect();
    d.set_item("body_acceleration", acc.into_pyarray(py))?;
    let travel: Vec<f64> = o.states.iter().map(|x| x[0]).collect();
    d.set_item("suspension_travel", travel.into_pyarray(py))?;
    d.set_item("force", force.into_pyarray(py))?;
    Ok(d)
}
