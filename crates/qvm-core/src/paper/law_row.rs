//! One row of the law comparison: its columns, the measures of a tuned law on the double bump
//! and the ISO 8608 road, and its note.

use super::limits::{run_measure, RunLimits};
use crate::analysis::comfort::{ride_metrics, Weighting};
use crate::error::Result;
use crate::model::Plant;
use crate::road::RoadInput;
use crate::run::{simulate, SimulationConfig};
use crate::SystemKind;

/// The comparison's columns, as the CLI's CSV and Python's rows name them.
pub const LAW_COMPARISON_COLUMNS: [&str; 20] = [
    "law",
    "system",
    "device",
    "plant",
    "parameters",
    "at_edge",
    "f",
    "gap_closed",
    "semi_active_gap_closed",
    "peak_body_acceleration_m_s2",
    "rms_body_acceleration_m_s2",
    "peak_dynamic_tire_force_N",
    "max_suspension_travel_m",
    "min_contact_force_N",
    "peak_device_force_N",
    "dissipated_J",
    "injected_J",
    "active_constraints",
    "a_w_m_s2",
    "note",
];

/// One row of the comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct LawRow {
    /// The law's name (`passive` for the passive system).
    pub law: &'static str,
    /// The system it runs on.
    pub system: SystemKind,
    /// The device that produces its force.
    pub device: &'static str,
    /// The plant it is tuned and measured on.
    pub plant: Plant,
    /// The tuned parameters by name, with the variable damper's range as `c_min`, `c_max`.
    pub parameters: Vec<(&'static str, f64)>,
    /// The tuned parameters that ended on an edge of their box: `(name, "lower" | "upper")`.
    pub at_edge: Vec<(&'static str, &'static str)>,
    /// The paper's objective on the double bump.
    pub f: f64,
    /// The share of the passive-to-optimum gap closed.
    pub gap_closed: f64,
    /// For a semi-active row, the share of the passive-to-semi-active-optimum gap closed,
    /// `(f_passive - f) / (f_passive - f_semi)`.
    pub semi_active_gap_closed: Option<f64>,
    /// Peak and RMS body acceleration, m/s².
    pub peak_body_acceleration: f64,
    /// RMS body acceleration, m/s².
    pub rms_body_acceleration: f64,
    /// Peak dynamic tire force, N.
    pub peak_dynamic_tire_force: f64,
    /// Largest suspension travel, m.
    pub max_travel: f64,
    /// Engagements of the end stops in the row's run (0 without stops).
    pub stop_contacts: usize,
    /// Smallest contact force `F_z`, N.
    pub min_contact_force: f64,
    /// Largest device force `|D|`, N.
    pub peak_device_force: f64,
    /// Energy the device dissipated, J.
    pub dissipated: f64,
    /// Energy the device injected, J.
    pub injected: f64,
    /// ISO 2631-1 `a_w` (Wk) on the default ISO 8608 road (class C) with the same settings,
    /// m/s²; `Err` says why the run there failed (a law tuned on the bump can be unstable on a
    /// long road).
    pub a_w: std::result::Result<f64, String>,
    /// The limits active at the row's optimum (within 1 % of binding), or violated.
    pub active_constraints: Vec<&'static str>,
    /// Whether every limit holds.
    pub feasible: bool,
    /// What the row is, where that needs saying (the paper's own device, a law with nothing
    /// to tune, a violated limit).
    pub note: String,
}

impl LawRow {
    /// The row of a law whose tuning or measurement failed: NaN values and the reason.
    pub fn failed(law: &'static str, cfg: &SimulationConfig, why: &str) -> LawRow {
        LawRow {
            law,
            system: cfg.system,
            device: cfg.device().name(),
            plant: cfg.plant,
            parameters: Vec::new(),
            at_edge: Vec::new(),
            f: f64::NAN,
            gap_closed: f64::NAN,
            semi_active_gap_closed: None,
            peak_body_acceleration: f64::NAN,
            rms_body_acceleration: f64::NAN,
            peak_dynamic_tire_force: f64::NAN,
            max_travel: f64::NAN,
            stop_contacts: 0,
            min_contact_force: f64::NAN,
            peak_device_force: f64::NAN,
            dissipated: f64::NAN,
            injected: f64::NAN,
            a_w: Err(String::new()),
            active_constraints: Vec::new(),
            feasible: false,
            note: format!("failed: {why}"),
        }
    }

    /// Whether the row's law failed (its values are NaN and its note says why).
    pub fn is_failed(&self) -> bool {
        self.f.is_nan()
    }

    /// The row's note with why `a_w` is missing, where it is.
    pub fn full_note(&self) -> String {
        join_note(
            &self.note,
            self.a_w.as_ref().err().map_or("", |w| w.as_str()),
        )
    }
}

/// Measure `cfg` as a row of the comparison.
pub(super) fn row(
    law: &'static str,
    cfg: &SimulationConfig,
    iso: &RoadInput,
    limits: &RunLimits,
    f_passive: f64,
    f_star: f64,
) -> Result<LawRow> {
    let (m, run) = run_measure(cfg)?;
    let s = &run.samples;
    let peak = |f: fn(&crate::Sample) -> f64| s.iter().map(|x| f(x).abs()).fold(0.0, f64::max);
    let rms = (s.iter().map(|x| x.body_acceleration.powi(2)).sum::<f64>() / s.len() as f64).sqrt();
    let effort = run.summary.actuator.unwrap_or_default();
    let iso_cfg = SimulationConfig {
        road: iso.clone(),
        t_end: SimulationConfig::end_time(iso, None),
        ..cfg.clone()
    };
    let iso_run = simulate(&iso_cfg)?;
    let a_w = if iso_run.summary.status.is_success() {
        Ok(ride_metrics(
            &iso_run.samples,
            cfg.vehicle.static_tire_load(),
            Weighting::Wk,
        )?
        .comfort
        .a_w)
    } else {
        Err(format!(
            "on the ISO 8608 road: {}",
            iso_run.summary.message()
        ))
    };
    let mut parameters: Vec<(&'static str, f64)> = if cfg.system.uses_gains() {
        let names = cfg.law.info.parameters.iter().map(|p| p.name);
        names.zip(cfg.law_values()).collect()
    } else {
        Vec::new()
    };
    if let Some(r) = cfg.damper_range() {
        parameters.extend([("c_min", r.c_min), ("c_max", r.c_max)]);
    }
    let violation = limits.violation(&m);
    Ok(LawRow {
        law,
        system: cfg.system,
        device: cfg.device().name(),
        plant: cfg.plant,
        parameters,
        at_edge: Vec::new(),
        f: m.f,
        gap_closed: (f_passive - m.f) / (f_passive - f_star),
        semi_active_gap_closed: None,
        peak_body_acceleration: peak(|x| x.body_acceleration),
        rms_body_acceleration: rms,
        peak_dynamic_tire_force: peak(|x| x.tire_force),
        max_travel: m.peak_travel,
        stop_contacts: m.stop_contacts,
        min_contact_force: m.min_contact_force,
        peak_device_force: m.peak_force,
        dissipated: effort.dissipated,
        injected: effort.injected,
        a_w,
        active_constraints: limits.active(&m),
        feasible: violation == 0.0,
        note: if violation > 0.0 {
            format!(
                "violates the limits (relative excess {})",
                crate::error::readable(violation)
            )
        } else {
            String::new()
        },
    })
}

/// Two notes as one, `a; b`, either of them possibly empty.
pub fn join_note(a: &str, b: &str) -> String {
    match (a.is_empty(), b.is_empty()) {
        (true, _) => b.to_string(),
        (_, true) => a.to_string(),
        _ => format!("{a}; {b}"),
    }
}
