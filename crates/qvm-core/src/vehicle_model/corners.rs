//! What a model of several corners reports and measures, the half car's and the full car's
//! alike: the run's counters, a line per corner, the law comparison's measure over the
//! corners, and the corners' parameters.

use super::{ReportLine, Stat};
use crate::half_car::AxleSummary;
use crate::ode::SolverStats;
use crate::paper::Measure;
use crate::run::Sample;
use crate::Vehicle;

/// The run's line: its solver counters and its objective.
pub(super) fn run_line(stats: &SolverStats, objective: f64) -> ReportLine {
    ReportLine::of(vec![
        ("nfev", Stat::Count(stats.nfev)),
        ("accepted", Stat::Count(stats.naccept)),
        ("rejected", Stat::Count(stats.nreject)),
        ("objective", Stat::Value(objective)),
    ])
}

/// A corner's line, after its name.
pub(super) fn corner_line(a: &AxleSummary, name: &str) -> ReportLine {
    ReportLine::of(vec![
        ("switches", Stat::Count(a.switches)),
        ("slides", Stat::Count(a.slides)),
        ("sliding_s", Stat::Value(a.sliding_time)),
        ("contact_loss_s", Stat::Value(a.contact_loss.total_time)),
        ("airborne_s", Stat::Value(a.airborne.total_time)),
        ("bump_stop_contacts", Stat::Count(a.stops.bump.episodes)),
        (
            "rebound_stop_contacts",
            Stat::Count(a.stops.rebound.episodes),
        ),
        ("peak_travel_m", Stat::Value(a.peak_travel)),
        ("peak_tire_force_N", Stat::Value(a.peak_tire_force)),
        ("device_peak_force_N", Stat::Value(a.device.peak_force)),
        ("device_rms_force_N", Stat::Value(a.device.rms_force)),
        ("device_mean_power_W", Stat::Value(a.device.mean_power)),
        ("dissipated_J", Stat::Value(a.device.dissipated)),
        ("injected_J", Stat::Value(a.device.injected)),
    ])
    .labelled(name)
}

/// The law comparison's measure of a run: its objective; the largest travel and device force
/// of any corner; and the contact of the wheel nearest to lifting relative to its own static
/// load (`loads`), over the samples' corners.
pub(super) fn measure_over<'a, const C: usize>(
    objective: f64,
    summaries: &[AxleSummary; C],
    samples: impl Iterator<Item = &'a [Sample; C]> + Clone,
    loads: &[f64],
) -> Measure {
    let (min_contact_force, static_load) = (0..C)
        .map(|i| {
            let least = samples
                .clone()
                .map(|s| s[i].contact_force)
                .fold(f64::INFINITY, f64::min);
            (least, loads[i])
        })
        .min_by(|x, y| (x.0 / x.1).total_cmp(&(y.0 / y.1)))
        .expect("a corner");
    let peak_force = samples
        .flat_map(|s| s.iter())
        .map(|a| a.device_force.abs())
        .fold(0.0, f64::max);
    Measure {
        f: objective,
        peak_travel: summaries.iter().map(|a| a.peak_travel).fold(0.0, f64::max),
        min_contact_force,
        peak_force,
        static_load,
        stop_contacts: summaries.iter().map(|a| a.stops.contacts()).sum(),
    }
}

/// Each corner's parameters but `ms` (the body's static share, not a parameter of its own),
/// after the corner's name.
pub(super) fn corner_parameters(
    corners: impl Iterator<Item = (&'static str, Vehicle)>,
) -> Vec<(String, f64, &'static str)> {
    let mut out = Vec::new();
    for (name, v) in corners {
        for n in Vehicle::field_names().into_iter().filter(|n| *n != "ms") {
            out.push((
                format!("{name}_{n}"),
                v.get(n).expect("a field of the vehicle"),
                Vehicle::unit(n).unwrap_or(""),
            ));
        }
    }
    out
}

/// The seat's line: its ISO 2631-1 values, or why it has none.
pub(super) fn seat_line(values: crate::error::Result<Vec<(&str, f64)>>) -> ReportLine {
    match values {
        Ok(v) => ReportLine::of(v.into_iter().map(|(n, x)| (n, Stat::Value(x))).collect())
            .labelled("seat"),
        Err(e) => ReportLine {
            label: Some("seat".into()),
            values: Vec::new(),
            note: Some(format!("no ISO 2631 values: {e}")),
        },
    }
}
