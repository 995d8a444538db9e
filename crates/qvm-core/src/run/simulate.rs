//! The entry points: a streamed run, a run with all its samples, and the objective.

use super::execute::{each_sample, solve_run};
use super::range::RangeWatch;
use super::sample::{sample_at, Sample};
use super::spec::SimulationConfig;
use super::states::kept_samples;
use super::summary::{EffortMeter, RunSummary};
use crate::error::Result;
use crate::model::Mode;
use crate::vehicle::G;

/// Run `config`, handing each output sample to `sink` as it is produced (nothing is kept in
/// memory); the sink returns `false` to stop early.
///
/// ```
/// use qvm_core::{simulate_with, SimulationConfig};
/// let mut n = 0;
/// let s = simulate_with(&SimulationConfig::default(), &mut |_| { n += 1; true }).unwrap();
/// assert!(s.status.is_success());
/// assert_eq!(n, 4001);
/// ```
pub fn simulate_with(
    config: &SimulationConfig,
    sink: &mut dyn FnMut(&Sample) -> bool,
) -> Result<RunSummary> {
    let config = config.clone().validated()?;
    let car = config.model()?;
    let mut peak = 0.0f64;
    let mut stop_meter = super::summary::StopMeter::new(&config.hardware.stops);
    let mut effort = EffortMeter::default();
    let mut watch = RangeWatch::new(&config);
    let (summary, _) = solve_run(
        &config,
        &car,
        &mut each_sample(|t, x, mode, drive| {
            let s = sample_at(&car, t, x, mode, drive);
            peak = peak.max(s.body_displacement.abs());
            stop_meter.add(t, s.suspension_travel, s.body_velocity - s.wheel_velocity);
            effort.add(&s);
            watch.check(t, s.tire_deflection);
            sink(&s)
        }),
    )?;
    Ok(RunSummary {
        actuator: Some(effort.finish()),
        peak_body_displacement: peak,
        range_exit: watch.exit,
        stops: summary.stops.with_samples(&stop_meter),
        ..summary
    })
}

/// A run with all its samples.
#[derive(Debug, Clone, PartialEq)]
pub struct Simulation {
    /// The samples on the output grid (up to the failure time if the run failed).
    pub samples: Vec<Sample>,
    /// Statistics and status.
    pub summary: RunSummary,
}

/// Run `config` and keep every sample.
///
/// ```
/// use qvm_core::{simulate, SimulationConfig};
/// let run = simulate(&SimulationConfig::default()).unwrap();
/// assert!(run.summary.status.is_success());
/// let peak = run.samples.iter().map(|s| s.body_displacement).fold(0.0, f64::max);
/// assert!(peak > 0.05);
/// ```
pub fn simulate(config: &SimulationConfig) -> Result<Simulation> {
    simulate_observed(config, &mut |_| ())
}

/// [`simulate`], calling `at(t)` with each sample's time, for a progress display.
pub fn simulate_observed(config: &SimulationConfig, at: &mut dyn FnMut(f64)) -> Result<Simulation> {
    let config = config.clone().validated()?;
    let n = kept_samples(&config)?;
    let mut samples = Vec::with_capacity(n);
    let summary = simulate_with(&config, &mut |s| {
        at(s.t);
        samples.push(*s);
        true
    })?;
    Ok(Simulation { samples, summary })
}

/// The objective of Eq. (24) made precise (docs/model.md), as the time mean of
/// `(z̈_s/g)^2 + α (z̈_u/g)^2` over the run, integrated alongside the solution. Returns the full
/// summary so that a failed run can be told apart; its `objective` then covers the time reached.
///
/// ```
/// use qvm_core::{objective, SimulationConfig, SystemKind};
/// let cfg = SimulationConfig { system: SystemKind::Active, ..Default::default() };
/// let f = objective(&cfg).unwrap().objective;
/// assert!(f > 0.1 && f < 1.0);
/// ```
pub fn objective(config: &SimulationConfig) -> Result<RunSummary> {
    let run = objective_config(config)?;
    let car = run.model()?;
    let mut peak = Peak::default();
    let (summary, _) = solve_run(&run, &car, &mut peak)?;
    Ok(objective_summary(config, summary, peak.0))
}

/// The objective's one output: the largest body displacement `|z_s|` of its samples (its ends).
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Peak(pub(super) f64);

impl crate::ode::Output<4, Mode> for Peak {
    #[inline]
    fn sample(&mut self, _t: f64, x: &crate::model::State, _mode: Mode) -> bool {
        self.0 = self.0.max(x[0].abs());
        true
    }
}

impl crate::ode::Output<5, Mode> for Peak {
    #[inline]
    fn sample(&mut self, _t: f64, y: &crate::model::LagState, _mode: Mode) -> bool {
        self.0 = self.0.max(y[0].abs());
        true
    }
}

impl crate::ode::Output<6, Mode> for Peak {
    #[inline]
    fn sample(&mut self, _t: f64, y: &super::sample::DrivenState, _mode: Mode) -> bool {
        self.0 = self.0.max(y[0].abs());
        true
    }
}

/// The objective's run of `config`: validated, with no samples between its ends.
pub(super) fn objective_config(config: &SimulationConfig) -> Result<SimulationConfig> {
    SimulationConfig {
        dt_out: config.t_end,
        ..config.clone()
    }
    .validated()
}

/// The objective's summary of the run of `given` from its solve's `summary` and the largest
/// body displacement of its samples.
pub(super) fn objective_summary(
    given: &SimulationConfig,
    summary: RunSummary,
    peak: f64,
) -> RunSummary {
    // A failed run keeps no samples to tell where the tire left its law's range: run again
    // with them (failures are rare, and this costs only them).
    let range_exit = if summary.status.is_success() {
        None
    } else {
        super::states::simulate_states(given)
            .ok()
            .and_then(|r| r.summary.range_exit)
    };
    RunSummary {
        peak_body_displacement: peak,
        range_exit,
        ..summary
    }
}

/// Gravity as used by the objective, m/s^2.
pub const GRAVITY: f64 = G;
