//! Running a model: configuration, per-sample outputs, statistics and the objective.

use crate::error::{
    require_each, require_finite, require_non_negative, require_positive, QvmError, Result,
};
use crate::model::{
    Actuator, DeviceState, Gains, Mode, QuarterCar, State, SystemKind, TireContact,
};
use crate::ode::{self, OdeSystem, SolverOptions, SolverReport, SolverStats, SolverStatus};
use crate::road::{Road, RoadInput};
use crate::vehicle::{Vehicle, G};

/// Everything that defines one run. [`SimulationConfig::default`] is the paper's setting:
/// passive non-linear system, `b_s = 841`, `b_u = 2512`, double bump, 0-4 s, 1 ms output,
/// `rtol = 1e-6`, `atol = 1e-9`, `α = 5`.
///
/// ```
/// use qvm_core::{SimulationConfig, SystemKind};
/// let cfg = SimulationConfig { system: SystemKind::Active, ..Default::default() };
/// assert!(cfg.validated().is_ok());
/// let bad = SimulationConfig { t_end: 0.0, ..Default::default() };
/// assert!(bad.validated().unwrap_err().to_string().contains("t_end"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationConfig {
    /// The system form.
    pub system: SystemKind,
    /// The vehicle.
    pub vehicle: Vehicle,
    /// Skyhook gains (used by the active and semi-active systems).
    pub gains: Gains,
    /// The road.
    pub road: RoadInput,
    /// End time, s (the run starts at 0).
    pub t_end: f64,
    /// Output interval, s.
    pub dt_out: f64,
    /// Solver settings.
    pub solver: SolverOptions,
    /// Initial state `[z_s, z_u, ż_s, ż_u]` relative to static equilibrium on the road at
    /// `t = 0` (a road that starts at height `h0` adds `h0` to both displacements).
    pub y0: [f64; 4],
    /// Weight `α` of the wheel acceleration in the objective (Eq. 24).
    pub alpha: f64,
    /// Bilateral (the paper's default) or unilateral tire contact.
    pub tire_contact: TireContact,
    /// Actuator limits, sampled control, semi-active low state.
    pub actuator: Actuator,
}

impl Default for SimulationConfig {
    fn default() -> Self {
        SimulationConfig {
            system: SystemKind::Passive,
            vehicle: Vehicle::paper(),
            gains: Gains::paper_best(),
            road: RoadInput::double_bump(),
            t_end: 4.0,
            dt_out: 1e-3,
            solver: SolverOptions::default(),
            y0: [0.0; 4],
            alpha: 5.0,
            tire_contact: TireContact::Bilateral,
            actuator: Actuator::default(),
        }
    }
}

impl SimulationConfig {
    /// Check every field; the error names it.
    pub fn validated(self) -> Result<Self> {
        self.vehicle.validated()?;
        Gains::new(self.gains.bs, self.gains.bu)?;
        if !(self.t_end.is_finite() && self.t_end > 0.0) {
            return Err(QvmError::invalid(
                "t_end",
                self.t_end,
                "must be a finite number greater than 0",
            ));
        }
        require_positive("dt_out", self.dt_out)?;
        if self.dt_out > self.t_end {
            return Err(QvmError::invalid(
                "dt_out",
                self.dt_out,
                "must not exceed t_end",
            ));
        }
        self.solver.validated()?;
        require_each("y0", &self.y0, require_finite)?;
        require_non_negative("alpha", self.alpha)?;
        self.actuator.validated()?;
        Ok(self)
    }

    fn model(&self) -> QuarterCar<'_, RoadInput> {
        QuarterCar::new(self.system, self.vehicle, self.gains, &self.road)
            .with_alpha(self.alpha)
            .with_tire_contact(self.tire_contact)
            .with_actuator(self.actuator)
    }
}

/// The outputs at one time sample (docs/model.md, Outputs). Accelerations come from the model's own
/// right-hand side; `device_force` is the force of the damper or actuator on the body (the
/// wheel receives its opposite).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Road height `z_r`, m.
    pub road: f64,
    /// `z_s`, m.
    pub body_displacement: f64,
    /// `ż_s`, m/s.
    pub body_velocity: f64,
    /// `z̈_s`, m/s^2.
    pub body_acceleration: f64,
    /// `z_u`, m.
    pub wheel_displacement: f64,
    /// `ż_u`, m/s.
    pub wheel_velocity: f64,
    /// `z̈_u`, m/s^2.
    pub wheel_acceleration: f64,
    /// `z_s - z_u`, m.
    pub suspension_travel: f64,
    /// `z_u - z_r`, m.
    pub tire_deflection: f64,
    /// Device force on the body, N.
    pub device_force: f64,
    /// 1 active / ON, 0 passive / OFF, the ON weight while sliding.
    pub device_on: f64,
    /// Dynamic tire force `F_t`, N.
    pub tire_force: f64,
    /// Vertical contact force `F_z = g (m_s + m_u) - F_t`, N.
    pub contact_force: f64,
}

impl Sample {
    /// The CSV column names (with units), in field order.
    pub const COLUMNS: [&'static str; 14] = [
        "t_s",
        "road_m",
        "body_displacement_m",
        "body_velocity_m_s",
        "body_acceleration_m_s2",
        "wheel_displacement_m",
        "wheel_velocity_m_s",
        "wheel_acceleration_m_s2",
        "suspension_travel_m",
        "tire_deflection_m",
        "device_force_N",
        "device_on",
        "tire_force_N",
        "contact_force_N",
    ];

    /// The signal names (the columns without their units), in field order.
    pub const NAMES: [&'static str; 14] = [
        "t",
        "road",
        "body_displacement",
        "body_velocity",
        "body_acceleration",
        "wheel_displacement",
        "wheel_velocity",
        "wheel_acceleration",
        "suspension_travel",
        "tire_deflection",
        "device_force",
        "device_on",
        "tire_force",
        "contact_force",
    ];

    /// The values in [`Sample::COLUMNS`] order.
    pub fn values(&self) -> [f64; 14] {
        [
            self.t,
            self.road,
            self.body_displacement,
            self.body_velocity,
            self.body_acceleration,
            self.wheel_displacement,
            self.wheel_velocity,
            self.wheel_acceleration,
            self.suspension_travel,
            self.tire_deflection,
            self.device_force,
            self.device_on,
            self.tire_force,
            self.contact_force,
        ]
    }
}

fn sample<R: Road + ?Sized>(
    car: &QuarterCar<'_, R>,
    t: f64,
    x: &State,
    mode: Mode,
    lagged: Option<f64>,
) -> Sample {
    sample_on(car, t, car.road.height(t), x, mode, lagged)
}

/// [`sample`] with the road's height at `t` given.
#[inline(always)]
fn sample_on<R: Road + ?Sized>(
    car: &QuarterCar<'_, R>,
    t: f64,
    road: f64,
    x: &State,
    mode: Mode,
    lagged: Option<f64>,
) -> Sample {
    let forces = car.forces(x, mode, road, lagged);
    let (body_acceleration, wheel_acceleration) = car.accelerations(&forces, mode);
    Sample {
        t,
        road,
        body_displacement: x[0],
        body_velocity: x[2],
        body_acceleration,
        wheel_displacement: x[1],
        wheel_velocity: x[3],
        wheel_acceleration,
        suspension_travel: x[0] - x[1],
        tire_deflection: x[1] - road,
        device_force: forces.device,
        device_on: forces.device_on,
        tire_force: forces.tire,
        contact_force: car.contact_force(forces.tire),
    }
}

/// Contact loss: intervals where the contact force `F_z` is negative (the wheel would have to
/// pull on the road).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactLoss {
    /// Number of episodes.
    pub episodes: usize,
    /// Total time with `F_z < 0`, s.
    pub total_time: f64,
    /// Start of the first episode, s.
    pub first_time: Option<f64>,
}

/// Effort and energy of the damper or actuator, from the output samples (trapezoidal rule:
/// use a fine `dt_out` for accurate energies).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ActuatorReport {
    /// Largest `|D|`, N.
    pub peak_force: f64,
    /// RMS of `D` over the samples, N.
    pub rms_force: f64,
    /// Net work done on the masses `∫ D (ż_s - ż_u) dt`, J (negative when the device dissipates).
    pub energy: f64,
    /// `energy` over the time span, W.
    pub mean_power: f64,
    /// Energy taken out of the masses, `∫ max(0, -D v) dt`, J.
    pub dissipated: f64,
    /// Energy put into the masses, `∫ max(0, D v) dt`, J (zero for a passive or semi-active
    /// device).
    pub injected: f64,
}

#[derive(Default)]
struct EffortMeter {
    report: ActuatorReport,
    sum_sq: f64,
    n: usize,
    last: Option<(f64, f64)>,
    t0: f64,
}

impl EffortMeter {
    fn add(&mut self, s: &Sample) {
        let power = s.device_force * (s.body_velocity - s.wheel_velocity);
        self.report.peak_force = self.report.peak_force.max(s.device_force.abs());
        self.sum_sq += s.device_force * s.device_force;
        self.n += 1;
        match self.last {
            Some((t, p)) => {
                let dt = s.t - t;
                self.report.energy += 0.5 * (p + power) * dt;
                self.report.injected += 0.5 * (p.max(0.0) + power.max(0.0)) * dt;
                self.report.dissipated += 0.5 * ((-p).max(0.0) + (-power).max(0.0)) * dt;
            }
            None => self.t0 = s.t,
        }
        self.last = Some((s.t, power));
    }

    fn finish(mut self) -> ActuatorReport {
        if self.n > 0 {
            self.report.rms_force = (self.sum_sq / self.n as f64).sqrt();
        }
        if let Some((t, _)) = self.last {
            if t > self.t0 {
                self.report.mean_power = self.report.energy / (t - self.t0);
            }
        }
        self.report
    }
}

/// Airborne phases of a unilateral tire.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Airborne {
    /// Number of lift-offs.
    pub episodes: usize,
    /// Total time in the air, s.
    pub total_time: f64,
    /// Longest flight, s.
    pub longest: f64,
    /// First lift-off, s.
    pub first_time: Option<f64>,
}

/// Everything a run reports besides its samples.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSummary {
    /// How the run ended.
    pub status: SolverStatus,
    /// The last time reached, s.
    pub t_final: f64,
    /// The state there.
    pub y_final: [f64; 4],
    /// Solver counters.
    pub stats: SolverStats,
    /// Semi-active mode changes (ON/OFF switches and sliding entries and exits).
    pub switches: usize,
    /// Sliding phases.
    pub slides: usize,
    /// Time spent sliding, s.
    pub sliding_time: f64,
    /// Contact-loss report (bilateral tire: `F_z < 0`).
    pub contact_loss: ContactLoss,
    /// Airborne phases (unilateral tire).
    pub airborne: Airborne,
    /// Effort and energy of the device, from the output samples; `None` when the run kept
    /// only its states ([`simulate_states`], [`objective`]): [`StateRun::derive`] computes it.
    pub actuator: Option<ActuatorReport>,
    /// The objective `f = (1/T) ∫ [(z̈_s/g)^2 + α (z̈_u/g)^2] dt` over the time reached.
    pub objective: f64,
    /// Peak of `|z_s|`, m, over the output samples.
    pub peak_body_displacement: f64,
}

/// Intervals during which `inside(mode)` holds, from the transitions.
fn intervals<const N: usize>(
    report: &SolverReport<N, Mode>,
    t0: f64,
    start_inside: bool,
    inside: impl Fn(&Mode) -> bool,
) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut start = start_inside.then_some(t0);
    for tr in &report.transitions {
        match (inside(&tr.from), inside(&tr.to)) {
            (false, true) => start = Some(tr.t),
            (true, false) => {
                if let Some(s) = start.take() {
                    out.push((s, tr.t));
                }
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        out.push((s, report.t));
    }
    out
}

fn summarise<const N: usize>(report: &SolverReport<N, Mode>, t0: f64, start: Mode) -> RunSummary {
    let sliding = intervals(report, t0, start.device == DeviceState::Sliding, |m| {
        m.device == DeviceState::Sliding
    });
    let flights = intervals(report, t0, start.airborne, |m| m.airborne);
    let switches = report
        .transitions
        .iter()
        .filter(|tr| tr.from.device != tr.to.device)
        .count();
    let airborne = Airborne {
        episodes: flights.len(),
        total_time: flights
            .iter()
            .map(|(a, b)| b - a)
            .fold(0.0, |acc, d| acc + d),
        longest: flights.iter().map(|(a, b)| b - a).fold(0.0, f64::max),
        first_time: flights.first().map(|f| f.0),
    };
    let mut loss = ContactLoss::default();
    let mut loss_start = if report.monitor_negative_at_start {
        loss.episodes = 1;
        loss.first_time = Some(t0);
        Some(t0)
    } else {
        None
    };
    for c in &report.crossings {
        if c.downward {
            loss.episodes += 1;
            loss.first_time.get_or_insert(c.t);
            loss_start = Some(c.t);
        } else if let Some(s) = loss_start.take() {
            loss.total_time += c.t - s;
        }
    }
    if let Some(s) = loss_start {
        loss.total_time += report.t - s;
    }
    let span = report.t - t0;
    RunSummary {
        status: report.status,
        t_final: report.t,
        y_final: [report.y[0], report.y[1], report.y[2], report.y[3]],
        stats: report.stats,
        switches,
        slides: sliding.len(),
        sliding_time: sliding
            .iter()
            .map(|(a, b)| b - a)
            .fold(0.0, |acc, d| acc + d),
        contact_loss: loss,
        airborne,
        actuator: None,
        objective: if span > 0.0 {
            report.quadrature / span
        } else {
            0.0
        },
        peak_body_displacement: 0.0,
    }
}

/// The samples of [`run_raw`] as a callback `(t, x, mode, lagged device force) -> keep going`,
/// for both the plain and the lagged (five-state) model.
struct Emit<F>(F);

fn emit<F: FnMut(f64, &State, Mode, Option<f64>) -> bool>(f: F) -> Emit<F> {
    Emit(f)
}

impl<F: FnMut(f64, &State, Mode, Option<f64>) -> bool> ode::Output<4, Mode> for Emit<F> {
    #[inline]
    fn sample(&mut self, t: f64, x: &State, mode: Mode) -> bool {
        (self.0)(t, x, mode, None)
    }
}

impl<F: FnMut(f64, &State, Mode, Option<f64>) -> bool> ode::Output<5, Mode> for Emit<F> {
    #[inline]
    fn sample(&mut self, t: f64, y: &crate::model::LagState, mode: Mode) -> bool {
        (self.0)(t, &State::new(y[0], y[1], y[2], y[3]), mode, Some(y[4]))
    }
}

/// Solve `config` (validated) for `car`, handing each output point to `out`; returns the
/// summary without the sample statistics, and the modes (without a lag record).
fn run_raw<O>(
    config: &SimulationConfig,
    car: &QuarterCar<'_, RoadInput>,
    out: &mut O,
) -> Result<(RunSummary, ModeRecord)>
where
    O: ode::Output<4, Mode> + ode::Output<5, Mode>,
{
    let breakpoints = config.road.breakpoints(0.0, config.t_end);
    // The run starts from rest in static equilibrium on the road as it is at t = 0, plus y0
    // (for a road that starts at height 0, as the paper's bumps do, that is y0 itself).
    let h0 = config.road.height(0.0);
    let x0 = State::from(config.y0) + State::new(h0, h0, 0.0, 0.0);
    let start = car.initial_mode(0.0, &x0);
    let lag = config.actuator.lag;
    let (summary, transitions) = if lag > 0.0 && config.system.uses_gains() {
        let lagged = crate::model::LaggedQuarterCar { car, tau: lag };
        let f0 = car.commanded_force(&x0, start);
        let y0 = crate::model::LagState::from([x0[0], x0[1], x0[2], x0[3], f0]);
        let report = ode::solve_to(
            &lagged,
            0.0,
            config.t_end,
            y0,
            &config.solver,
            config.dt_out,
            &breakpoints,
            out,
        )?;
        (summarise(&report, 0.0, start), report.transitions)
    } else {
        let report = ode::solve_to(
            car,
            0.0,
            config.t_end,
            x0,
            &config.solver,
            config.dt_out,
            &breakpoints,
            out,
        )?;
        (summarise(&report, 0.0, start), report.transitions)
    };
    let record = ModeRecord {
        start,
        transitions: transitions.into_iter().map(|tr| (tr.t, tr.to)).collect(),
        lagged: None,
    };
    Ok((summary, record))
}

/// The output grid's times and state rows, filled in place (see [`simulate_states`]).
struct Rows<'a> {
    all: RowSlices<'a>,
    /// Rows filled so far.
    len: usize,
}

/// Time and state rows of one common length.
struct RowSlices<'r> {
    t: &'r mut [f64],
    z_s: &'r mut [f64],
    z_u: &'r mut [f64],
    v_s: &'r mut [f64],
    v_u: &'r mut [f64],
    /// The lag's force state, for the five-state model.
    lagged: Option<&'r mut [f64]>,
}

impl RowSlices<'_> {
    /// Store the point `(t, y)` in row `j`.
    #[inline(always)]
    fn put<const N: usize>(&mut self, j: usize, t: f64, y: &nalgebra::SVector<f64, N>) {
        (
            self.t[j],
            self.z_s[j],
            self.z_u[j],
            self.v_s[j],
            self.v_u[j],
        ) = (t, y[0], y[1], y[2], y[3]);
        if N == 5 {
            if let Some(col) = self.lagged.as_mut() {
                col[j] = y[N - 1];
            }
        }
    }
}

impl Rows<'_> {
    /// The free part of each row as local slices of one common length: a loop then stores
    /// without reloading the rows or checking their bounds.
    #[inline(always)]
    fn free(&mut self) -> RowSlices<'_> {
        let (start, all) = (self.len, &mut self.all);
        let t = &mut all.t[start..];
        let end = start + t.len();
        RowSlices {
            t,
            z_s: &mut all.z_s[start..end],
            z_u: &mut all.z_u[start..end],
            v_s: &mut all.v_s[start..end],
            v_u: &mut all.v_u[start..end],
            lagged: all.lagged.as_deref_mut().map(|l| &mut l[start..end]),
        }
    }
}

// The grid has exactly as many points as there are rows: a point that does not fit would be a
// solver defect, reported as its time.
impl<const N: usize> ode::Output<N, Mode> for Rows<'_> {
    fn sample(&mut self, t: f64, y: &nalgebra::SVector<f64, N>, _mode: Mode) -> bool {
        let mut rows = self.free();
        if rows.t.is_empty() {
            return false;
        }
        rows.put(0, t, y);
        self.len += 1;
        true
    }

    #[inline(always)]
    fn step_samples(
        &mut self,
        times: &mut ode::GridTimes<'_>,
        dense: &ode::Interpolant<'_, N>,
        _mode: Mode,
    ) -> Option<f64> {
        if times.is_empty() {
            // (Short steps hold no sample; their coefficients need not be computed.)
            return None;
        }
        let mut rows = self.free();
        let free = rows.t.len();
        let (set, declined) = times.fill(dense, free, |j, t, y| rows.put(j, t, y));
        self.len += set;
        declined
    }
}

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
    let car = config.model();
    let mut peak = 0.0f64;
    let mut effort = EffortMeter::default();
    let (summary, _) = run_raw(
        &config,
        &car,
        &mut emit(|t, x, mode, lagged| {
            let s = sample(&car, t, x, mode, lagged);
            peak = peak.max(s.body_displacement.abs());
            effort.add(&s);
            sink(&s)
        }),
    )?;
    Ok(RunSummary {
        actuator: Some(effort.finish()),
        peak_body_displacement: peak,
        ..summary
    })
}

/// The largest `|v|`, 0 for none (four running maxima, so that the fold does not wait on each
/// comparison). A NaN is passed over, as `f64::max` would; the comparison form lets each
/// maximum be one instruction.
fn peak_abs(v: &[f64]) -> f64 {
    #[inline(always)]
    fn keep_larger(m: f64, x: f64) -> f64 {
        let x = x.abs();
        if x > m {
            x
        } else {
            m
        }
    }
    let mut acc = [0.0f64; 4];
    let chunks = v.chunks_exact(4);
    let rest = chunks.remainder();
    for c in chunks {
        for (a, x) in acc.iter_mut().zip(c) {
            *a = keep_larger(*a, *x);
        }
    }
    let m = acc[0].max(acc[1]).max(acc[2].max(acc[3]));
    rest.iter().fold(m, |m, x| keep_larger(m, *x))
}

/// A run kept as its output times and states, with the record of its modes: everything the
/// other signals of [`Sample`] follow from. It is the cheapest complete result (the front ends
/// hand the states over at once and derive the rest when asked); [`StateRun::derive`] gives
/// exactly the samples [`simulate`] would.
#[derive(Debug, Clone, PartialEq)]
pub struct StateRun {
    /// Output times, s.
    pub t: Vec<f64>,
    /// `z_s, z_u, ż_s, ż_u` as four rows of `t.len()` values (row-major `(4, n)`).
    pub states: Vec<f64>,
    /// Statistics and status (`actuator` is `None` until derived).
    pub summary: RunSummary,
    /// What the states do not tell: the modes and an actuator lag's force state.
    pub record: ModeRecord,
}

/// The discrete part of a run: its initial mode, every mode change, and the device-force state
/// of an actuator with lag at each sample.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeRecord {
    start: Mode,
    transitions: Vec<(f64, Mode)>,
    lagged: Option<Vec<f64>>,
}

/// Largest output grid [`simulate_states`] allocates at once (2^28 samples, 8.6 GB of states).
const MAX_STATE_SAMPLES: usize = 1 << 28;

/// Run `config` and keep the states on the output grid (see [`StateRun`]).
///
/// ```
/// use qvm_core::{simulate, simulate_states, SimulationConfig, SystemKind};
/// let cfg = SimulationConfig { system: SystemKind::SemiActive, ..Default::default() };
/// let run = simulate_states(&cfg).unwrap();
/// assert_eq!(run.states.len(), 4 * run.t.len());
/// let (samples, effort) = run.derive(&cfg).unwrap();
/// assert_eq!(samples, simulate(&cfg).unwrap().samples);
/// assert!(effort.dissipated > 0.0);
/// ```
pub fn simulate_states(config: &SimulationConfig) -> Result<StateRun> {
    let config = config.clone().validated()?;
    let n = ode::output_len(0.0, config.t_end, config.dt_out);
    if n > MAX_STATE_SAMPLES {
        return Err(QvmError::invalid(
            "dt_out",
            config.dt_out,
            &format!(
                "gives {n} output samples, more than the {MAX_STATE_SAMPLES} a run keeps in \
                 memory; use a larger dt_out or a shorter t_end (or stream the run)"
            ),
        ));
    }
    let car = config.model();
    let mut t = vec![0.0; n];
    let mut states = vec![0.0; 4 * n];
    let lag = config.actuator.lag > 0.0 && config.system.uses_gains();
    let mut lagged = lag.then(|| vec![0.0; n]);
    let (summary, record, len) = {
        let (z_s, rest) = states.split_at_mut(n);
        let (z_u, rest) = rest.split_at_mut(n);
        let (v_s, v_u) = rest.split_at_mut(n);
        let mut rows = Rows {
            all: RowSlices {
                t: &mut t,
                z_s,
                z_u,
                v_s,
                v_u,
                lagged: lagged.as_deref_mut(),
            },
            len: 0,
        };
        let (summary, record) = run_raw(&config, &car, &mut rows)?;
        (summary, record, rows.len)
    };
    t.truncate(len);
    if let Some(col) = lagged.as_mut() {
        col.truncate(len);
    }
    if len < n {
        // A failed run: close the rows up.
        for i in 1..4 {
            states.copy_within(i * n..i * n + len, i * len);
        }
        states.truncate(4 * len);
    }
    let peak = peak_abs(&states[..len]);
    Ok(StateRun {
        t,
        states,
        summary: RunSummary {
            peak_body_displacement: peak,
            ..summary
        },
        record: ModeRecord { lagged, ..record },
    })
}

impl StateRun {
    /// Every sample and the device's effort, derived from the states for `config` (the
    /// configuration of the run).
    pub fn derive(&self, config: &SimulationConfig) -> Result<(Vec<Sample>, ActuatorReport)> {
        let mut samples = Vec::with_capacity(self.t.len());
        let effort = self
            .record
            .derive(config, &self.t, &self.states, |s| samples.push(*s))?;
        Ok((samples, effort))
    }
}

impl ModeRecord {
    /// The signals that follow from the states (all but the time and the four states), as
    /// positions in [`Sample::NAMES`], in the order of [`ModeRecord::derive_rows`].
    pub const DERIVED: [usize; 9] = [1, 4, 7, 8, 9, 10, 11, 12, 13];

    /// Hand the sample at each of `t` (with `states` as in [`StateRun::states`]) to `sink`, as
    /// the run with this record and `config` produced them; returns the device's effort.
    pub fn derive<F: FnMut(&Sample)>(
        &self,
        config: &SimulationConfig,
        t: &[f64],
        states: &[f64],
        mut sink: F,
    ) -> Result<ActuatorReport> {
        self.each_sample(config, t, states, |_, s| sink(s))
    }

    /// The signals of [`ModeRecord::DERIVED`] at each of `t` (with `states` as in
    /// [`StateRun::states`]) as rows of one block (`DERIVED.len()` rows of `t.len()`), and the
    /// device's effort: the values [`ModeRecord::derive`] gives, a signal to a row.
    pub fn derive_rows(
        &self,
        config: &SimulationConfig,
        t: &[f64],
        states: &[f64],
    ) -> Result<(Vec<f64>, ActuatorReport)> {
        let n = t.len();
        let mut block = vec![0.0; Self::DERIVED.len() * n];
        let effort = {
            // Row i of the block holds the signal at position DERIVED[i] of a sample's values.
            let mut rows = block.chunks_exact_mut(n.max(1));
            let mut rows: [&mut [f64]; ModeRecord::DERIVED.len()] =
                std::array::from_fn(|_| &mut rows.next().unwrap_or_default()[..n]);
            self.each_sample(config, t, states, |k, s| {
                let v = s.values();
                for (row, &i) in rows.iter_mut().zip(&Self::DERIVED) {
                    row[k] = v[i];
                }
            })?
        };
        Ok((block, effort))
    }

    /// The sample at each of `t`, with its index, to `f`; the road's heights are taken by
    /// [`Road::heights`] for pieces of times, so that a piece of road is found once for many.
    #[inline(always)]
    fn each_sample(
        &self,
        config: &SimulationConfig,
        t: &[f64],
        states: &[f64],
        mut f: impl FnMut(usize, &Sample),
    ) -> Result<ActuatorReport> {
        const PIECE: usize = 64;
        self.check(t, states)?;
        let n = t.len();
        let config = config.clone().validated()?;
        let car = config.model();
        let mut effort = EffortMeter::default();
        let mut modes = self.modes();
        let (z_s, rest) = states.split_at(n);
        let (z_u, rest) = rest.split_at(n);
        let (v_s, v_u) = rest.split_at(n);
        let (t, v_u) = (&t[..n], &v_u[..n]);
        let mut heights = [0.0; PIECE];
        for (first, ts) in (0..n).step_by(PIECE).zip(t.chunks(PIECE)) {
            let heights = &mut heights[..ts.len()];
            car.road.heights(ts, heights);
            let last = first + ts.len();
            let (z_s, z_u, v_s, v_u) = (
                &z_s[first..last],
                &z_u[first..last],
                &v_s[first..last],
                &v_u[first..last],
            );
            for (i, (&tk, &road)) in ts.iter().zip(heights.iter()).enumerate() {
                let k = first + i;
                let x = State::new(z_s[i], z_u[i], v_s[i], v_u[i]);
                let lagged = self.lagged.as_ref().map(|l| l[k]);
                let s = sample_on(&car, tk, road, &x, modes.at(tk), lagged);
                effort.add(&s);
                f(k, &s);
            }
        }
        Ok(effort.finish())
    }

    /// `states` must hold the four rows of the times `t`, and a lag record their length.
    fn check(&self, t: &[f64], states: &[f64]) -> Result<()> {
        let n = t.len();
        if states.len() != 4 * n {
            return Err(QvmError::Inconsistent {
                field: "states".into(),
                reason: format!(
                    "{} values for {n} times; give the four state rows of the run",
                    states.len()
                ),
            });
        }
        if self.lagged.as_ref().is_some_and(|l| l.len() != n) {
            return Err(QvmError::Inconsistent {
                field: "t".into(),
                reason: format!("{n} times for a run of another length; give the run's own"),
            });
        }
        Ok(())
    }

    /// The mode at increasing times.
    fn modes(&self) -> Modes<'_> {
        Modes {
            mode: self.start,
            next: 0,
            transitions: &self.transitions,
        }
    }
}

/// The mode of a run at increasing times: a sample at a mode change belongs to the mode before
/// it (the solver emits it before it switches).
struct Modes<'r> {
    mode: Mode,
    next: usize,
    transitions: &'r [(f64, Mode)],
}

impl Modes<'_> {
    #[inline(always)]
    fn at(&mut self, t: f64) -> Mode {
        while let Some(&(tc, to)) = self.transitions.get(self.next) {
            if tc >= t {
                break;
            }
            self.mode = to;
            self.next += 1;
        }
        self.mode
    }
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
    let mut samples = Vec::with_capacity(
        ode::output_len(0.0, config.t_end, config.dt_out.max(1e-12)).min(1 << 24),
    );
    let summary = simulate_with(config, &mut |s| {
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
    let config = SimulationConfig {
        dt_out: config.t_end,
        ..config.clone()
    }
    .validated()?;
    let car = config.model();
    let mut peak = 0.0f64;
    let (summary, _) = run_raw(
        &config,
        &car,
        &mut emit(|_, x, _, _| {
            peak = peak.max(x[0].abs());
            true
        }),
    )?;
    Ok(RunSummary {
        peak_body_displacement: peak,
        ..summary
    })
}

/// Gravity as used by the objective, m/s^2.
pub const GRAVITY: f64 = G;

#[cfg(test)]
mod tests {
    use super::peak_abs;

    #[test]
    fn peak_abs_is_the_largest_magnitude_and_passes_over_nan() {
        assert_eq!(peak_abs(&[]), 0.0);
        // Every length up to three chunks and a remainder, with the peak at every position.
        for len in 1..=13 {
            for at in 0..len {
                let mut v: Vec<f64> = (0..len)
                    .map(|i| 0.25 * (i as f64 + 1.0) * (-1f64).powi(i as i32))
                    .collect();
                v[at] = -7.5;
                let expected = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                assert_eq!(expected, 7.5);
                assert_eq!(peak_abs(&v), expected, "len {len}, peak at {at}");
                v[(at + 1) % len] = f64::NAN;
                let expected = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                assert_eq!(
                    peak_abs(&v),
                    expected,
                    "len {len}, peak at {at}, with a NaN"
                );
            }
        }
    }
}
