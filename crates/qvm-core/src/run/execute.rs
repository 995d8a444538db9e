//! Solving one run: the initial state, the plain or lagged model, and the sample callback.

use super::modes::ModeRecord;
use super::spec::SimulationConfig;
use super::summary::{summarise, RunSummary};
use crate::error::Result;
use crate::model::{Mode, QuarterCar, State};
use crate::ode::{self, OdeSystem};
use crate::road::{Road, RoadInput};

pub(super) use super::sample::{Drive, DrivenState};

/// The samples of [`solve_run`] as a callback `(t, x, mode, drive) -> keep going`, for the
/// plain, the lagged (five-state) and the MR damper's model.
pub(super) struct SampleCallback<F>(F);

pub(super) fn each_sample<F: FnMut(f64, &State, Mode, Option<Drive>) -> bool>(
    f: F,
) -> SampleCallback<F> {
    SampleCallback(f)
}

impl<F: FnMut(f64, &State, Mode, Option<Drive>) -> bool> ode::Output<4, Mode>
    for SampleCallback<F>
{
    #[inline]
    fn sample(&mut self, t: f64, x: &State, mode: Mode) -> bool {
        (self.0)(t, x, mode, None)
    }
}

impl<F: FnMut(f64, &State, Mode, Option<Drive>) -> bool> ode::Output<5, Mode>
    for SampleCallback<F>
{
    #[inline]
    fn sample(&mut self, t: f64, y: &crate::model::LagState, mode: Mode) -> bool {
        let x = State::new(y[0], y[1], y[2], y[3]);
        (self.0)(t, &x, mode, Some(Drive::force(y[4])))
    }
}

impl<F: FnMut(f64, &State, Mode, Option<Drive>) -> bool> ode::Output<6, Mode>
    for SampleCallback<F>
{
    #[inline]
    fn sample(&mut self, t: f64, y: &DrivenState, mode: Mode) -> bool {
        let x = State::new(y[0], y[1], y[2], y[3]);
        (self.0)(t, &x, mode, Some(Drive::of(y)))
    }
}

/// Where `config`'s run starts, the road's height there, and the road's breakpoints: the run
/// starts from rest in static equilibrium on the road as it is at t = 0, plus y0 (for a road
/// that starts at height 0, as the paper's bumps do, that is y0 itself).
pub(super) fn start_of(config: &SimulationConfig) -> (State, f64, Vec<f64>) {
    let h0 = config.road.height(0.0);
    let x0 = State::from(config.y0) + State::new(h0, h0, 0.0, 0.0);
    (x0, h0, config.road.breakpoints(0.0, config.t_end))
}

/// Solve `config` (validated) for `car`, handing each output point to `out`; returns the
/// summary without the sample statistics, and the modes (without a lag record).
pub(super) fn solve_run<O>(
    config: &SimulationConfig,
    car: &QuarterCar<'_, RoadInput, crate::model::laws::RunLaw>,
    out: &mut O,
) -> Result<(RunSummary, ModeRecord)>
where
    O: ode::Output<4, Mode> + ode::Output<5, Mode> + ode::Output<6, Mode>,
{
    let (x0, h0, breakpoints) = start_of(config);
    let start = car.initial_mode(0.0, &x0);
    if let Some(mr) = config.hardware.mr_damper {
        return super::mr::solve(config, car, mr, (x0, h0, &breakpoints), out);
    }
    let lag = config.actuator.lag;
    if lag > 0.0 && config.system.uses_gains() {
        let lagged = crate::model::LaggedQuarterCar { car, tau: lag };
        let f0 = car.commanded_force(&x0, start, h0);
        let y0 = crate::model::LagState::from([x0[0], x0[1], x0[2], x0[3], f0]);
        let report = ode::solve_to(
            &lagged,
            &ode::Problem::new(0.0, config.t_end, y0, config.dt_out).breakpoints(&breakpoints),
            &config.solver,
            out,
        )?;
        Ok(summarise_solve(&report, start))
    } else {
        let report = ode::solve_to(
            car,
            &ode::Problem::new(0.0, config.t_end, x0, config.dt_out).breakpoints(&breakpoints),
            &config.solver,
            out,
        )?;
        Ok(summarise_solve(&report, start))
    }
}

/// A solve's summary (without the sample statistics) and its modes (without the columns
/// the states do not tell).
pub(super) fn summarise_solve<const N: usize>(
    report: &ode::SolverReport<N, Mode>,
    start: Mode,
) -> (RunSummary, ModeRecord) {
    let record = ModeRecord {
        start,
        transitions: report.transitions.iter().map(|tr| (tr.t, tr.to)).collect(),
        lagged: None,
        on_weight: None,
    };
    (summarise(report, 0.0, start), record)
}
