//! One full-car run: the solve, the samples, what each corner reports, and the objective.

use super::config::FullCarConfig;
use super::model::{BarMode, FullCar, FullMode, FullState};
use super::sample::{sample_of, FullCarSample};
use super::vehicle::Corner;
use crate::error::{QvmError, Result};
use crate::half_car::AxleSummary;
use crate::ode::{self, SolverReport, SolverStats, SolverStatus};
use crate::road::Road;
use crate::run::ContactLoss;

/// Everything a full-car run reports besides its samples.
#[derive(Debug, Clone, PartialEq)]
pub struct FullCarSummary {
    /// How the run ended.
    pub status: SolverStatus,
    /// The last time reached, s.
    pub t_final: f64,
    /// Solver counters.
    pub stats: SolverStats,
    /// The mean of the corners' objectives (Eq. 24 at each corner) over the time reached.
    pub objective: f64,
    /// The corners, in [`Corner::ALL`]'s order.
    pub corners: [AxleSummary; 4],
    /// How many times each anti-roll bar (front, rear) took up its free play and engaged.
    pub bar_engagements: [usize; 2],
}

impl FullCarSummary {
    /// How the run ended, in words.
    pub fn explain(&self, solver: &crate::ode::SolverOptions) -> String {
        solver.explain(&self.status, 0.0)
    }
}

/// A full-car run with all its samples.
#[derive(Debug, Clone, PartialEq)]
pub struct FullCarRun {
    /// The samples on the output grid (up to the failure time if the run failed).
    pub samples: Vec<FullCarSample>,
    /// Statistics and status.
    pub summary: FullCarSummary,
}

/// Largest output grid a full-car run keeps (2^21 samples of 63 values: 1 GB).
pub const MAX_FULL_CAR_SAMPLES: usize = 1 << 21;

/// `f` of the validated `config`'s model (each corner's law built once), its start at rest,
/// its end and both tracks' breakpoints.
fn with_model<T>(
    config: &FullCarConfig,
    dt_out: f64,
    f: impl FnOnce(&FullCar<'_>, ode::Problem<'_, 14>) -> Result<T>,
) -> Result<T> {
    let corners = [
        config.corner_config(Corner::FrontLeft)?,
        config.corner_config(Corner::FrontRight)?,
        config.corner_config(Corner::RearLeft)?,
        config.corner_config(Corner::RearRight)?,
    ];
    let car = config.model(&corners)?;
    let t_end = corners[0].t_end;
    let mut breakpoints: Vec<f64> = corners
        .iter()
        .flat_map(|c| c.road.breakpoints(0.0, t_end))
        .collect();
    breakpoints.sort_by(f64::total_cmp);
    breakpoints.dedup();
    let y0 = car.at_rest(car.road_heights(0.0));
    let problem = ode::Problem::new(0.0, t_end, y0, dt_out).breakpoints(&breakpoints);
    f(&car, problem)
}

/// Solve `config` from rest, handing each output point to `sink` with the model.
fn solve_full_car(
    config: &FullCarConfig,
    dt_out: f64,
    mut sink: impl FnMut(&FullCar<'_>, f64, &FullState, FullMode) -> bool,
) -> Result<(SolverReport<14, FullMode>, [f64; 4])> {
    with_model(config, dt_out, |car, problem| {
        let report = ode::solve(car, &problem, &config.solver, &mut |t, y, modes| {
            sink(car, t, y, modes)
        })?;
        Ok((report, car.static_loads()))
    })
}

/// Run `config` and keep every sample (at most [`MAX_FULL_CAR_SAMPLES`], refused before
/// anything is allocated).
///
/// ```
/// use qvm_core::full_car::{simulate_full_car, FullCarConfig};
/// let run = simulate_full_car(&FullCarConfig::default()).unwrap();
/// assert!(run.summary.status.is_success());
/// // The same road under both tracks: the passive car does not roll.
/// assert!(run.samples.iter().all(|s| s.roll == [0.0; 3]));
/// ```
pub fn simulate_full_car(config: &FullCarConfig) -> Result<FullCarRun> {
    let config = config.clone().validated()?;
    let t_end = config.end()?;
    let n = (t_end / config.dt_out).floor() as usize + 2;
    if n > MAX_FULL_CAR_SAMPLES {
        return Err(QvmError::invalid(
            "dt_out",
            config.dt_out,
            &format!(
                "gives {n} samples, more than the full car keeps ({MAX_FULL_CAR_SAMPLES}); use a larger dt_out or a shorter t_end"
            ),
        ));
    }
    let mut samples = Vec::with_capacity(n);
    let (report, loads) = solve_full_car(&config, config.dt_out, |car, t, y, modes| {
        samples.push(sample_of(car, config.seat, t, y, modes));
        true
    })?;
    let mut corners =
        crate::half_car::corner_summaries(loads, &report, &samples, &config.hardware.stops, |s| {
            &s.corners
        });
    // One monitor (the product of the four contact forces) cannot tell mirror wheels that lift
    // together (the product of a pair's is a square): each wheel's loss from its samples.
    for (i, c) in corners.iter_mut().enumerate() {
        c.contact_loss = sampled_contact_loss(&samples, i);
    }
    Ok(FullCarRun {
        summary: FullCarSummary {
            status: report.status,
            t_final: report.t,
            stats: report.stats,
            objective: objective_of(&report),
            corners,
            bar_engagements: std::array::from_fn(|k| {
                report
                    .transitions
                    .iter()
                    .filter(|tr| {
                        tr.from.bars[k] == BarMode::Within && tr.to.bars[k] != BarMode::Within
                    })
                    .count()
            }),
        },
        samples,
    })
}

/// Corner `i`'s loss of contact (`F_z < 0`) from the samples: its episodes, with each crossing
/// placed by linear interpolation between the samples around it.
fn sampled_contact_loss(samples: &[FullCarSample], i: usize) -> ContactLoss {
    let mut loss = ContactLoss::default();
    let mut since: Option<f64> = None;
    let mut prev: Option<(f64, f64)> = None;
    for s in samples {
        let (t, fz) = (s.t, s.corners[i].contact_force);
        let crossing = |(t0, f0): (f64, f64)| t0 + (t - t0) * f0 / (f0 - fz);
        match (prev, fz < 0.0, since) {
            (None, true, _) => since = Some(t),
            (Some(p), true, None) => since = Some(crossing(p)),
            (Some(p), false, Some(start)) => {
                loss.total_time += crossing(p) - start;
                since = None;
            }
            _ => {}
        }
        if fz < 0.0 && prev.is_none_or(|(_, f)| f >= 0.0) {
            loss.episodes += 1;
            loss.first_time
                .get_or_insert(since.expect("an episode has begun"));
        }
        prev = Some((t, fz));
    }
    if let (Some(start), Some((t, _))) = (since, prev) {
        loss.total_time += t - start;
    }
    loss
}

fn objective_of(report: &SolverReport<14, FullMode>) -> f64 {
    if report.t > 0.0 {
        report.quadrature / report.t
    } else {
        0.0
    }
}

/// The full car's objective (the mean of its corners' Eq. 24) and how its run ended, without
/// samples.
pub fn full_car_objective(config: &FullCarConfig) -> Result<(f64, SolverStatus)> {
    let config = config.clone().validated()?;
    let report = solve_full_car(&config, config.end()?, |_, _, _, _| true)?.0;
    Ok((objective_of(&report), report.status))
}
