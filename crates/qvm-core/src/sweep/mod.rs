//! Design studies: many runs that differ in any named parameter, on all cores, as a table of
//! scalar metrics per point. No trajectory is kept, so memory grows with points x metrics; a
//! point that fails numerically gets NaN metrics and its status, and the sweep goes on; the
//! results come in input order whatever the thread count.

mod given;
mod half_car;
mod metrics;
mod model;
mod params;

pub use given::GivenLaw;
pub use half_car::HalfCarFrame;
pub use metrics::Metric;
pub use model::ModelFrame;
pub use params::{parameter_names_all, road_parameters, SweepBase, SweptRoad, Value};

use crate::error::{QvmError, Result};
use crate::run::{objectives, SimulationConfig};
use rayon::prelude::*;

/// The metric a sweep reports when none is named: the paper's objective.
pub const DEFAULT_METRICS: [Metric; 1] = [Metric::F];

/// One point: a value per parameter, by name.
pub type Point = Vec<(String, Value)>;

/// The most points one sweep takes (its table, 2^24 rows).
pub const MAX_POINTS: usize = 1 << 24;

/// The full grid of `axes` (the first axis varies slowest), refused beyond [`MAX_POINTS`].
///
/// ```
/// use qvm_core::sweep::{grid, Value};
/// let g = grid(&[("bs".into(), vec![Value::Number(0.0), Value::Number(1.0)]),
///                ("system".into(), vec![Value::Name("active".into()), Value::Name("semi-active".into())])]).unwrap();
/// assert_eq!(g.len(), 4);
/// assert_eq!(g[1][1].1, Value::Name("semi-active".into()));
/// ```
pub fn grid(axes: &[(String, Vec<Value>)]) -> Result<Vec<Point>> {
    let mut n: usize = 1;
    for (name, values) in axes {
        if values.is_empty() {
            return Err(QvmError::Inconsistent {
                field: name.clone(),
                reason: "has no values".into(),
            });
        }
        n = n
            .checked_mul(values.len())
            .filter(|n| *n <= MAX_POINTS)
            .ok_or_else(|| QvmError::Inconsistent {
                field: "param".into(),
                reason: format!("the grid has more than {MAX_POINTS} points"),
            })?;
    }
    Ok((0..n)
        .map(|mut k| {
            let mut point: Point = Vec::with_capacity(axes.len());
            for (name, values) in axes.iter().rev() {
                point.push((name.clone(), values[k % values.len()].clone()));
                k /= values.len();
            }
            point.reverse();
            point
        })
        .collect())
}

/// An error of point `k` (from 0) as the sweep's, naming the point.
fn at_point(k: usize, e: QvmError) -> QvmError {
    let field = match &e {
        QvmError::InvalidParameter { field, .. } | QvmError::Inconsistent { field, .. } => {
            field.clone()
        }
        _ => "param".into(),
    };
    QvmError::Inconsistent {
        field,
        reason: format!("point {}: {e}", k + 1),
    }
}

/// Checks every point without running any (roads are checked, not realised), that every
/// given law setting reaches a point and that every swept vehicle parameter is read by one: an
/// error names the first that fails. Returns the vehicle parameters the points read.
pub fn check(base: &SweepBase, points: &[Point]) -> Result<Vec<&'static str>> {
    let mut reached = vec![false; base.law.names().len()];
    let mut laws: Vec<String> = Vec::new();
    let mut read: Vec<&'static str> = Vec::new();
    for (k, p) in points.iter().enumerate() {
        let (run, cfg, took) = base.run_of(p, false).map_err(|e| at_point(k, e))?;
        // The law is built too: its own checks (a blend above 1, an LQR without a solution)
        // are input errors, not numerical failures of the runs.
        run.check().map_err(|e| at_point(k, e))?;
        reached.iter_mut().zip(took).for_each(|(r, t)| *r |= t);
        for f in cfg.vehicle_fields() {
            if !read.contains(&f) {
                read.push(f);
            }
        }
        let law = cfg.law.info.name.to_string();
        if cfg.system.uses_gains() && !laws.contains(&law) {
            laws.push(law);
        }
    }
    base.law.check_reached(&reached, &laws)?;
    // A swept vehicle parameter that no point's run reads would give the same row at every
    // value.
    let vehicle = crate::vehicle::Vehicle::field_names();
    if let Some(name) = points
        .iter()
        .flatten()
        .map(|(n, _)| n.as_str())
        .find(|n| vehicle.contains(n) && !read.contains(n))
    {
        return Err(QvmError::Inconsistent {
            field: name.into(),
            reason: format!(
                "no point's run reads it: they read {}; an axis of it would give the same row at every value",
                read.join(", ")
            ),
        });
    }
    Ok(read)
}

impl SweepBase {
    /// Whether any of `points` runs in SIMD lanes when measured by `metrics`: a quarter car's
    /// smooth run measured by its summary alone ([`crate::run::runs_in_lanes`]).
    pub fn lanes_apply(&self, points: &[Point], metrics: &[Metric]) -> bool {
        metrics::summary_only(metrics)
            && points.iter().any(|p| {
                self.run_of(p, false).is_ok_and(|(run, _, _)| {
                    run.quarter_car().is_some_and(crate::run::runs_in_lanes)
                })
            })
    }
}

/// One row of a sweep: the metrics of a point and its status (`None` for success).
#[derive(Debug, Clone, PartialEq)]
pub struct SweepRow {
    /// The metrics, in the order asked for.
    pub values: Vec<f64>,
    /// Why the run failed, if it did.
    pub failure: Option<String>,
}

/// Run every point of `points` from `base` on `threads` threads (all cores by default),
/// calling `done(rows)` with the rows in input order, a block at a time. Every point is
/// checked before any runs: one that cannot be applied is an error naming it.
pub fn sweep(
    base: &SweepBase,
    points: &[Point],
    metrics: &[Metric],
    threads: Option<usize>,
    done: &mut dyn FnMut(&[SweepRow]) -> Result<()>,
) -> Result<()> {
    run(base, points, metrics, threads, done, true)
}

/// [`sweep`] of points that [`check`] accepted, as a whole or as part of a whole (a distributed
/// sweep's chunk): they are not checked again (a given setting need not reach a point of a
/// part).
pub fn sweep_part(
    base: &SweepBase,
    points: &[Point],
    metrics: &[Metric],
    threads: Option<usize>,
    done: &mut dyn FnMut(&[SweepRow]) -> Result<()>,
) -> Result<()> {
    run(base, points, metrics, threads, done, false)
}

fn run(
    base: &SweepBase,
    points: &[Point],
    metrics: &[Metric],
    threads: Option<usize>,
    done: &mut dyn FnMut(&[SweepRow]) -> Result<()>,
    checked_here: bool,
) -> Result<()> {
    if points.len() > MAX_POINTS {
        return Err(QvmError::Inconsistent {
            field: "points".into(),
            reason: format!("a sweep takes at most {MAX_POINTS} points"),
        });
    }
    if metrics.is_empty() {
        return Err(QvmError::Inconsistent {
            field: "metric".into(),
            reason: "name at least one metric".into(),
        });
    }
    if let Some(twice) = metrics
        .iter()
        .enumerate()
        .find_map(|(i, m)| metrics[..i].contains(m).then_some(m))
    {
        return Err(QvmError::Inconsistent {
            field: "metric".into(),
            reason: format!("{} is named twice; name each metric once", twice.name()),
        });
    }
    // Flights are the unilateral tire's: on a bilateral one the metric is 0 whatever happens.
    if metrics.contains(&Metric::AirborneTime)
        && base.config.tire_contact == crate::model::TireContact::Bilateral
    {
        return Err(QvmError::Inconsistent {
            field: "metric".into(),
            reason: "airborne_time measures the flights of a unilateral tire, and this sweep's tire is bilateral (its loss of contact is contact_loss_time); in Python give tire_contact='unilateral'".into(),
        });
    }
    // A seat given for a sweep that measures no comfort at the seat would change no number.
    if (base.half_car.as_ref().is_some_and(|f| f.seat.is_some())
        || base
            .model
            .as_ref()
            .is_some_and(|f| f.seat.is_some() || f.seat_y.is_some()))
        && !metrics
            .iter()
            .any(|m| matches!(m, Metric::AW | Metric::Vdv | Metric::Mtvv))
    {
        return Err(QvmError::Inconsistent {
            field: "seat".into(),
            reason: "places the seat of the comfort metrics a_w, vdv and mtvv, and this sweep measures none of them: name one, or leave the seat out".into(),
        });
    }
    // A comfort metric needs an output rate the Wk weighting can follow: refused up front, as
    // `comfort` refuses it, not as a numerical failure of every point.
    if let Some(m) = metrics.iter().find(|m| m.needs_comfort()) {
        let dt = base.config.dt_out;
        crate::analysis::comfort::Weighting::Wk
            .check_rate(1.0 / dt)
            .map_err(|e| QvmError::Inconsistent {
                field: "dt_out".into(),
                reason: format!(
                    "{} s is too coarse for the metric {}: {e}",
                    crate::error::readable(dt),
                    m.name()
                ),
            })?;
    }
    let pool = crate::batch::pool(threads)?;
    // Every point is checked before any runs, unless the caller's `check` already did.
    if checked_here {
        check(base, points)?;
    }
    // Blocks keep the output streaming (and its progress moving: about 100 of them, of 16 to
    // 256 points) and the configurations of one block in memory.
    let block_size = (points.len() / 100).clamp(16, 256);
    for (b, block) in points.chunks(block_size).enumerate() {
        let configs: Vec<Box<dyn metrics::Measured>> = block
            .iter()
            .enumerate()
            .map(|(i, p)| {
                base.run_of(p, true)
                    .map(|(run, _, _)| run)
                    .map_err(|e| at_point(b * block_size + i, e))
            })
            .collect::<Result<_>>()?;
        let row = |(values, failure)| SweepRow { values, failure };
        // The quarter car's summary metrics: its runs in SIMD lanes.
        let quarter: Option<Vec<SimulationConfig>> =
            if metrics::summary_only(metrics) && base.lanes.lanes() > 1 {
                configs.iter().map(|c| c.quarter_car().cloned()).collect()
            } else {
                None
            };
        let rows: Vec<SweepRow> = pool.install(|| match quarter {
            Some(runs) => runs
                .par_chunks(8 * base.lanes.lanes())
                .flat_map_iter(|part| {
                    objectives(part, base.lanes)
                        .0
                        .into_iter()
                        .map(|r| row(metrics::summary_values(metrics, r)))
                })
                .collect(),
            _ => configs
                .par_iter()
                .map(|run| row(run.measure(metrics)))
                .collect(),
        });
        done(&rows)?;
    }
    Ok(())
}
