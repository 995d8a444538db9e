//! One half-car run: the solve, the samples, and what each axle reports.

use super::config::HalfCarConfig;
use super::model::{HalfCar, HalfMode, HalfState};
use super::sample::HalfCarSample;
use super::vehicle::Axle;
use crate::error::Result;
use crate::model::{DeviceState, Mode};
use crate::ode::{self, SolverReport, SolverStats, SolverStatus};
use crate::run::summary::{intervals, EffortMeter};
use crate::run::{ActuatorReport, Airborne, ContactLoss, Sample};

/// What one axle reports.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AxleSummary {
    /// Semi-active mode changes.
    pub switches: usize,
    /// Sliding phases.
    pub slides: usize,
    /// Time spent sliding, s.
    pub sliding_time: f64,
    /// Contact loss of the bilateral tire (`F_z < 0`).
    pub contact_loss: ContactLoss,
    /// Flights of the unilateral tire.
    pub airborne: Airborne,
    /// The end stops' contacts.
    pub stops: crate::run::StopReport,
    /// Largest `|travel|` over the samples, m.
    pub peak_travel: f64,
    /// Largest `|F_t|` (dynamic tire force) over the samples, N.
    pub peak_tire_force: f64,
    /// The device's effort and energy over the samples.
    pub device: ActuatorReport,
}

/// Everything a half-car run reports besides its samples.
#[derive(Debug, Clone, PartialEq)]
pub struct HalfCarSummary {
    /// How the run ended.
    pub status: SolverStatus,
    /// The last time reached, s.
    pub t_final: f64,
    /// Solver counters.
    pub stats: SolverStats,
    /// The mean of the two axles' objectives (Eq. 24 at each axle) over the time reached.
    pub objective: f64,
    /// The axles, front first.
    pub axles: [AxleSummary; 2],
    /// The first output sample at which a tire left the range its law holds on, if one did.
    pub range_exit: Option<crate::run::RangeExit>,
}

impl HalfCarSummary {
    /// How the run ended, in words, with where a tire left the range of its law.
    pub fn explain(&self, solver: &crate::ode::SolverOptions) -> String {
        crate::run::RangeExit::appended(solver.explain(&self.status, 0.0), self.range_exit.as_ref())
    }
}

/// A half-car run with all its samples.
#[derive(Debug, Clone, PartialEq)]
pub struct HalfCarRun {
    /// The samples on the output grid (up to the failure time if the run failed).
    pub samples: Vec<HalfCarSample>,
    /// Statistics and status.
    pub summary: HalfCarSummary,
    /// The modes at the start.
    pub start: HalfMode,
    /// Every mode change: when, and the modes entered.
    pub transitions: Vec<(f64, HalfMode)>,
}

/// Largest output grid a half-car run keeps (2^22 samples of 36 values: 1.2 GB).
pub const MAX_HALF_CAR_SAMPLES: usize = 1 << 22;

/// Run `config` and keep every sample (at most [`MAX_HALF_CAR_SAMPLES`], refused before
/// anything is allocated).
///
/// ```
/// use qvm_core::half_car::{simulate_half_car, HalfCarConfig};
/// let run = simulate_half_car(&HalfCarConfig::default()).unwrap();
/// assert!(run.summary.status.is_success());
/// assert_eq!(run.samples.len(), 4865);
/// // The rear wheel meets bump 1 (0.5 s at the front) 2.4 m / (20 km/h) = 0.432 s later.
/// let s = &run.samples[700];
/// assert!(s.axles[0].road > 0.0 && s.axles[1].road == 0.0);
/// ```
pub fn simulate_half_car(config: &HalfCarConfig) -> Result<HalfCarRun> {
    let run = super::states::simulate_half_car_states(config)?;
    run.record.derive(config, &run.t, &run.states)
}

/// Solve the validated `config` from rest, handing each output point at `dt_out` to `sink`
/// with the model; returns the report and the wheels' static loads.
pub(super) fn solve_half_car(
    config: &HalfCarConfig,
    dt_out: f64,
    mut sink: impl FnMut(&HalfCar<'_>, f64, &HalfState, HalfMode) -> bool,
) -> Result<(SolverReport<8, HalfMode>, [f64; 2])> {
    with_model(config, |car, problem| {
        let report = ode::solve(
            car,
            &problem.with_dt_out(dt_out),
            &config.solver,
            &mut |t, y, modes| sink(car, t, y, modes),
        )?;
        Ok((report, car.static_loads()))
    })
}

/// The half car's problem from rest on the run's window: its end, its start and both wheels'
/// breakpoints.
pub(super) struct HalfCarProblem {
    t_end: f64,
    y0: HalfState,
    breakpoints: Vec<f64>,
}

impl HalfCarProblem {
    /// The problem sampled every `dt_out`.
    pub(super) fn with_dt_out(&self, dt_out: f64) -> ode::Problem<'_, 8> {
        ode::Problem::new(0.0, self.t_end, self.y0, dt_out).breakpoints(&self.breakpoints)
    }
}

/// `f` of the validated `config`'s model (each axle's law built once) and its problem.
pub(super) fn with_model<T>(
    config: &HalfCarConfig,
    f: impl FnOnce(&HalfCar<'_>, &HalfCarProblem) -> Result<T>,
) -> Result<T> {
    let axles = [
        config.axle_config(Axle::Front)?,
        config.axle_config(Axle::Rear)?,
    ];
    let car = config.model(&axles)?;
    let t_end = axles[0].t_end;
    let breakpoints = config.breakpoints(&[axles[0].road.clone(), axles[1].road.clone()], t_end);
    let y0 = car.at_rest(car.road_heights(0.0));
    f(
        &car,
        &HalfCarProblem {
            t_end,
            y0,
            breakpoints,
        },
    )
}

pub(super) fn summarise(
    loads: [f64; 2],
    report: &SolverReport<8, HalfMode>,
    samples: &[HalfCarSample],
    stops: &crate::model::EndStops,
) -> HalfCarSummary {
    let span = report.t;
    HalfCarSummary {
        status: report.status,
        t_final: report.t,
        stats: report.stats,
        objective: if span > 0.0 {
            report.quadrature / span
        } else {
            0.0
        },
        axles: corner_summaries(loads, report, samples, stops, |s| &s.axles),
        range_exit: None,
    }
}

/// What each of a model's `C` corners reports over its run: its switches and slides from the
/// modes, its flights and its contacts with `stops`, its contact loss, and its peaks and effort
/// over the samples (each sample's corners by `corners`).
pub(crate) fn corner_summaries<S, M, const N: usize, const C: usize>(
    loads: [f64; C],
    report: &SolverReport<N, M>,
    samples: &[S],
    stops: &crate::model::EndStops,
    corners: impl Fn(&S) -> &[Sample; C],
) -> [AxleSummary; C]
where
    M: Copy + std::ops::Index<usize, Output = Mode>,
{
    let start = report.transitions.first().map_or(report.mode, |tr| tr.from);
    let losses = contact_losses(loads, report, samples, &corners);
    std::array::from_fn(|i| {
        let sliding = intervals(report, 0.0, start[i].device == DeviceState::Sliding, |m| {
            m[i].device == DeviceState::Sliding
        });
        let flights = intervals(report, 0.0, start[i].airborne, |m| m[i].airborne);
        let mut meter = crate::run::summary::StopMeter::new(stops);
        for s in samples {
            let a = &corners(s)[i];
            meter.add(a.t, a.suspension_travel, a.body_velocity - a.wheel_velocity);
        }
        let stops = crate::run::StopReport::of_modes(report, 0.0, start[i].stop, |m| m[i].stop)
            .with_samples(&meter);
        let mut effort = EffortMeter::default();
        let (mut peak_travel, mut peak_tire) = (0.0f64, 0.0f64);
        for s in samples {
            let a = &corners(s)[i];
            peak_travel = peak_travel.max(a.suspension_travel.abs());
            peak_tire = peak_tire.max(a.tire_force.abs());
            effort.add(a);
        }
        AxleSummary {
            switches: report
                .transitions
                .iter()
                .filter(|tr| tr.from[i].device != tr.to[i].device)
                .count(),
            slides: sliding.len(),
            // (A fold from +0: an empty f64 sum is -0.)
            sliding_time: sliding.iter().fold(0.0, |acc, (a, b)| acc + (b - a)),
            contact_loss: losses[i],
            airborne: Airborne {
                episodes: flights.len(),
                total_time: flights.iter().fold(0.0, |acc, (a, b)| acc + (b - a)),
                longest: flights.iter().map(|(a, b)| b - a).fold(0.0, f64::max),
                first_time: flights.first().map(|f| f.0),
            },
            stops,
            peak_travel,
            peak_tire_force: peak_tire,
            device: effort.finish(),
        }
    })
}

/// Each wheel's contact loss from the located sign changes of the product of the contact
/// forces: each change is the wheel whose contact force changes sign between the output
/// samples around it (or, when both or neither do, the one nearer zero).
fn contact_losses<S, M, const N: usize, const C: usize>(
    load: [f64; C],
    report: &SolverReport<N, M>,
    samples: &[S],
    corners: &impl Fn(&S) -> &[Sample; C],
) -> [ContactLoss; C]
where
    M: Copy + std::ops::Index<usize, Output = Mode>,
{
    let mut loss = [ContactLoss::default(); C];
    let Some(first) = samples.first().map(corners) else {
        return loss;
    };
    let mut negative_since: [Option<f64>; C] =
        std::array::from_fn(|i| (first[i].contact_force < 0.0).then_some(first[i].t));
    for (i, since) in negative_since.iter().enumerate() {
        if since.is_some() {
            loss[i].episodes = 1;
            loss[i].first_time = Some(first[i].t);
        }
    }
    for c in &report.crossings {
        let k = samples.partition_point(|s| corners(s)[0].t <= c.t);
        let (before, after) = (
            corners(&samples[k.saturating_sub(1)]),
            corners(&samples[k.min(samples.len() - 1)]),
        );
        let flips: Vec<usize> = (0..C)
            .filter(|&i| (before[i].contact_force < 0.0) != (after[i].contact_force < 0.0))
            .collect();
        let wheel = match flips[..] {
            [only] => only,
            _ => {
                // Both or neither flipped between the samples: the one nearer to zero.
                let near = if c.t - before[0].t <= after[0].t - c.t {
                    before
                } else {
                    after
                };
                let rel = |i: usize| near[i].contact_force.abs() / load[i];
                (0..C)
                    .min_by(|&a, &b| rel(a).total_cmp(&rel(b)))
                    .expect("a corner")
            }
        };
        match negative_since[wheel].take() {
            Some(s) => loss[wheel].total_time += c.t - s,
            None => {
                loss[wheel].episodes += 1;
                loss[wheel].first_time.get_or_insert(c.t);
                negative_since[wheel] = Some(c.t);
            }
        }
    }
    for i in 0..C {
        if let Some(s) = negative_since[i] {
            loss[i].total_time += report.t - s;
        }
    }
    loss
}
