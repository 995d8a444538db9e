//! The paper's section 6 comparison for the half car: passive, active and semi-active half cars
//! per bump, at the seat and at each axle, with the comfort limit at the seat and the safety
//! limit at each wheel.

use super::config::HalfCarConfig;
use super::run::{simulate_system, HalfCarRun};
use super::sample::HalfCarSample;
use super::vehicle::Axle;
use crate::error::Result;
use crate::model::SystemKind;
use crate::paper::comparison::{
    bump_windows, check_peak_resolution, window_value, Comparison, ComparisonRow, LimitRow,
    Statistic, COMFORT_LIMIT, SAFETY_LIMIT_G,
};

/// A signal of a half car's sample.
pub type HalfCarSignal = fn(&HalfCarSample) -> f64;

/// The half car's compared signals, by name.
pub const HALF_CAR_COMPARED: [(&str, HalfCarSignal); 6] = [
    ("seat_acceleration", |s| s.seat_acceleration),
    ("bounce_acceleration", |s| s.bounce[2]),
    ("pitch_acceleration", |s| s.pitch[2]),
    ("pitch", |s| s.pitch[0]),
    ("front_tire_force", |s| s.axles[0].tire_force),
    ("rear_tire_force", |s| s.axles[1].tire_force),
];

/// The half car's comparison: per bump, the rows of [`HALF_CAR_COMPARED`], the comfort limit
/// at the seat and the safety limit at each wheel; each bump's window runs from the front
/// wheel's arrival.
pub type HalfCarComparison = Comparison<HalfCarRun>;

/// Run the passive, active and semi-active half cars of `config` (both axles on each system,
/// with the law where it runs there) and compare them bump by bump. Each bump's window runs
/// from the front wheel's arrival to the next bump's, so it holds the rear wheel's crossing.
///
/// ```
/// use qvm_core::half_car::{half_car_compare, HalfCarConfig};
/// let c = half_car_compare(&HalfCarConfig { dt_out: 2e-3, ..Default::default() }).unwrap();
/// assert_eq!(c.rows.len(), 2 * 6 * 2);
/// assert_eq!(c.limits.len(), 2 * 3);
/// ```
pub fn half_car_compare(config: &HalfCarConfig) -> Result<HalfCarComparison> {
    check_peak_resolution(&config.road, config.dt_out)?;
    let systems = [
        SystemKind::Passive,
        SystemKind::Active,
        SystemKind::SemiActive,
    ];
    let mut runs = Vec::with_capacity(3);
    for system in systems {
        runs.push(simulate_system(config, system)?);
    }
    let runs: [HalfCarRun; 3] = runs.try_into().expect("three runs");
    let windows = bump_windows(&config.road, config.end()?);
    let (mut rows, mut limits) = (Vec::new(), Vec::new());
    let safety = Axle::BOTH.map(|a| SAFETY_LIMIT_G * config.vehicle.axle(a).static_tire_load());
    for (i, w) in windows.iter().enumerate() {
        let last = i + 1 == windows.len();
        let stat = |k: usize, get: HalfCarSignal, st| {
            window_value(&runs[k].samples, *w, last, |s| s.t, get, st)
        };
        for st in [Statistic::Peak, Statistic::Rms] {
            for (name, get) in HALF_CAR_COMPARED {
                rows.push(ComparisonRow {
                    signal: name,
                    statistic: st,
                    bump: i + 1,
                    passive: stat(0, get, st),
                    active: stat(1, get, st),
                    semi_active: stat(2, get, st),
                });
            }
        }
        let within = |get: HalfCarSignal, limit: f64| {
            [0, 1, 2].map(|k| stat(k, get, Statistic::Peak) < limit)
        };
        let checks: [(&'static str, HalfCarSignal, f64); 3] = [
            ("comfort", |s| s.seat_acceleration, COMFORT_LIMIT),
            ("front_safety", |s| s.axles[0].tire_force, safety[0]),
            ("rear_safety", |s| s.axles[1].tire_force, safety[1]),
        ];
        for (limit, get, value) in checks {
            let [passive, active, semi_active] = within(get, value);
            limits.push(LimitRow {
                limit,
                bump: i + 1,
                passive,
                active,
                semi_active,
            });
        }
    }
    Ok(Comparison {
        rows,
        limits,
        windows,
        runs,
    })
}
