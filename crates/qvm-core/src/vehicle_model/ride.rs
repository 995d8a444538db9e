//! ISO 2631-1 comfort and road holding of any model: its comfort axes weighted and combined,
//! and each corner's dynamic tire load and travel, for each system of the ride comparison.

use super::{corner_column, corner_prefixes, Table, VehicleModel};
use crate::analysis::comfort::{
    assess, comfort_band, road_holding, uniform_samples, Weighting, RIDE_SYSTEMS,
};
use crate::error::Result;
use crate::SystemKind;

/// One axis of ISO 2631-1 comfort: a signal, its frequency weighting and its multiplying
/// factor in the total value `a_v = sqrt(Σ (k a_w)^2)` (ISO 2631-1 Eq. 9).
#[derive(Debug, Clone, PartialEq)]
pub struct ComfortAxis {
    /// The axis's name (`vertical`, `pitch`).
    pub name: &'static str,
    /// The signal's column.
    pub column: String,
    /// The signal's unit as columns spell it (`m_s2`, `rad_s2`).
    pub unit: &'static str,
    /// Its frequency weighting.
    pub weighting: Weighting,
    /// Its multiplying factor `k` (m/rad for a rotation).
    pub factor: f64,
}

/// A value of a ride row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RideValue {
    /// A number in the unit its column names.
    Number(f64),
    /// ISO 2631-1 Annex C's band in words.
    Band(&'static str),
}

/// The ride's columns for `axes` and `model`'s corners. One axis gives its `a_w`, VDV, MTVV
/// and crest factor; several give each axis's `a_w` and their total `a_v`. Then the comfort
/// band, and each corner's RMS dynamic tire load, its ratio to the static load and the
/// largest travel.
pub fn ride_columns(model: &dyn VehicleModel, axes: &[ComfortAxis]) -> Vec<String> {
    let mut out: Vec<String> = if let [axis] = axes {
        let u = axis.unit;
        vec![
            format!("a_w_{u}"),
            "vdv_m_s1_75".into(),
            format!("mtvv_{u}"),
            "crest_factor".into(),
        ]
    } else {
        let mut v: Vec<String> = axes
            .iter()
            .map(|a| format!("a_w_{}_{}", a.name, a.unit))
            .collect();
        v.push("a_v_m_s2".into());
        v
    };
    out.push("comfort_band".into());
    for corner in corner_prefixes(model) {
        for c in [
            "rms_dynamic_tire_load_N",
            "dynamic_load_ratio",
            "max_suspension_travel_m",
        ] {
            out.push(corner_column(corner, c));
        }
    }
    out
}

/// One system's ride: its values in [`ride_columns`]' order, or why its run failed, and what
/// the run warns of (a negative contact force, a tire past its law's range).
#[derive(Debug, Clone, PartialEq)]
pub struct Ride {
    /// The values, or why the run failed.
    pub values: std::result::Result<Vec<RideValue>, String>,
    /// The run's warnings.
    pub warnings: Vec<String>,
}

/// The ride of one run of `model` on `axes`, calling `at(t)` at each row.
pub fn ride(
    model: &dyn VehicleModel,
    axes: &[ComfortAxis],
    at: &mut dyn FnMut(f64),
) -> Result<Ride> {
    Ok(ride_of(model, axes, &Table::of(model, at)?))
}

/// The ride of `table`, a run of `model`, on `axes`.
pub fn ride_of(model: &dyn VehicleModel, axes: &[ComfortAxis], table: &Table) -> Ride {
    let report = &table.report;
    if let Some(why) = &report.failure {
        return Ride {
            values: Err(format!("the run failed: {why}")),
            warnings: Vec::new(),
        };
    }
    let mut warnings = Vec::new();
    for (corner, loss) in &report.contact_loss {
        if loss.episodes > 0 {
            warnings.push(format!(
                "{}the contact force F_z is negative (the tire would pull on the road) in {} episode(s), {:.4} s in all",
                corner.map_or(String::new(), |c| format!("{c}: ")),
                loss.episodes,
                loss.total_time
            ));
        }
    }
    if let Some(exit) = report.range_exit {
        warnings.push(exit.to_string());
    }
    Ride {
        values: values(model, axes, table).map_err(|e| e.to_string()),
        warnings,
    }
}

fn values(model: &dyn VehicleModel, axes: &[ComfortAxis], table: &Table) -> Result<Vec<RideValue>> {
    let (n, dt) = uniform_samples(&table.column_at(0))?;
    let mut out = Vec::new();
    let mut metrics = Vec::with_capacity(axes.len());
    for axis in axes {
        let signal = table.column(&axis.column)?;
        metrics.push(assess(&signal[..n], 1.0 / dt, axis.weighting)?);
    }
    let total = if let [m] = metrics[..] {
        out.extend([m.a_w, m.vdv, m.mtvv, m.crest_factor].map(RideValue::Number));
        m.a_w
    } else {
        let total = axes
            .iter()
            .zip(&metrics)
            .fold(0.0f64, |acc, (a, m)| acc.hypot(a.factor * m.a_w));
        out.extend(metrics.iter().map(|m| RideValue::Number(m.a_w)));
        out.push(RideValue::Number(total));
        total
    };
    out.push(RideValue::Band(comfort_band(total)));
    for (corner, load) in corner_prefixes(model).into_iter().zip(model.static_loads()) {
        let tire = table.column(&corner_column(corner, "tire_force_N"))?;
        let travel = table.column(&corner_column(corner, "suspension_travel_m"))?;
        let (rms, ratio, max) = road_holding(&tire[..n], &travel[..n], load)?;
        out.extend([rms, ratio, max].map(RideValue::Number));
    }
    Ok(out)
}

/// The ride of each of [`RIDE_SYSTEMS`] on `model` (every corner on the system, with its law
/// where the law runs there), calling `at(i, t)` with the system's index and each row's time.
/// A failed run is that system's ride, saying why; a bad input is an error.
pub fn ride_comparison(
    model: &dyn VehicleModel,
    weighting: Weighting,
    at: &mut dyn FnMut(usize, f64),
) -> Result<Vec<(SystemKind, Ride)>> {
    super::compared::check_compared(model, &RIDE_SYSTEMS)?;
    let axes = model.comfort_axes(weighting)?;
    for axis in &axes {
        axis.weighting.check_rate(1.0 / model.dt_out())?;
    }
    RIDE_SYSTEMS
        .into_iter()
        .enumerate()
        .map(|(i, system)| {
            Ok((
                system,
                ride(&*model.on_system(system), &axes, &mut |t| at(i, t))?,
            ))
        })
        .collect()
}
