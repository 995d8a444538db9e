//! What a run reports besides its samples: status, counters, switching and sliding, contact
//! loss, flights, and the device's effort.

use super::sample::Sample;
use crate::model::{DeviceState, Mode, StopContact};
use crate::ode::{SolverReport, SolverStats, SolverStatus};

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
pub(crate) struct EffortMeter {
    pub(super) report: ActuatorReport,
    pub(super) sum_sq: f64,
    pub(super) n: usize,
    pub(super) last: Option<(f64, f64)>,
    t0: f64,
}

impl EffortMeter {
    pub(crate) fn add(&mut self, s: &Sample) {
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

    pub(crate) fn finish(mut self) -> ActuatorReport {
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

/// The contacts of one end stop.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StopContacts {
    /// Number of engagements.
    pub episodes: usize,
    /// Total time engaged, s.
    pub total_time: f64,
    /// First engagement, s.
    pub first_time: Option<f64>,
    /// The deepest penetration over the output samples, m (0 where no run kept samples).
    pub peak_penetration: f64,
    /// The elastic energy the stop holds at that penetration, J: what it absorbs on its
    /// hardest contact, as a bump stop is rated.
    pub peak_energy: f64,
    /// The energy the stop took out of the suspension over the samples, J: the work done on
    /// it (trapezoids over the samples) less the elastic energy it gained from the first sample
    /// to the last, what its damping dissipated.
    pub dissipated: f64,
}

impl StopContacts {
    /// The contacts of the intervals `during`.
    fn of(during: &[(f64, f64)]) -> Self {
        StopContacts {
            episodes: during.len(),
            total_time: during
                .iter()
                .map(|(a, b)| b - a)
                .fold(0.0, |acc, d| acc + d),
            first_time: during.first().map(|f| f.0),
            peak_penetration: 0.0,
            peak_energy: 0.0,
            dissipated: 0.0,
        }
    }
}

impl StopReport {
    /// Each stop's contacts from a run's transitions, its stop contact by `stop_of` (starting
    /// at `t0` in `start`).
    pub(crate) fn of_modes<const N: usize, M>(
        report: &SolverReport<N, M>,
        t0: f64,
        start: StopContact,
        stop_of: impl Fn(&M) -> StopContact,
    ) -> Self {
        let contacts = |side: StopContact| {
            StopContacts::of(&intervals(report, t0, start == side, |m| {
                stop_of(m) == side
            }))
        };
        StopReport {
            bump: contacts(StopContact::Bump),
            rebound: contacts(StopContact::Rebound),
        }
    }

    /// With what `meter` measured of the stops over a run's samples.
    pub(crate) fn with_samples(self, meter: &StopMeter) -> Self {
        let stops = &meter.stops;
        let side = |c: StopContacts, s: Option<&crate::model::EndStop>, i: usize| StopContacts {
            peak_penetration: meter.peaks[i],
            peak_energy: s.map_or(0.0, |s| s.energy(meter.peaks[i])),
            dissipated: meter.work[i]
                - s.map_or(0.0, |s| {
                    s.energy(meter.last_penetration[i]) - s.energy(meter.first_penetration[i])
                }),
            ..c
        };
        StopReport {
            bump: side(self.bump, stops.bump.as_ref(), 0),
            rebound: side(self.rebound, stops.rebound.as_ref(), 1),
        }
    }
}

/// The stops over a run's samples `(t, d, v)`: the deepest penetrations, the work done on
/// each (trapezoids of its power), and the penetration at the last sample; `[bump, rebound]`.
#[derive(Debug, Clone)]
pub(crate) struct StopMeter {
    stops: crate::model::EndStops,
    peaks: [f64; 2],
    work: [f64; 2],
    first_penetration: [f64; 2],
    last_penetration: [f64; 2],
    last: Option<(f64, [f64; 2])>,
}

impl StopMeter {
    pub(crate) fn new(stops: &crate::model::EndStops) -> Self {
        StopMeter {
            stops: stops.clone(),
            peaks: [0.0; 2],
            work: [0.0; 2],
            first_penetration: [0.0; 2],
            last_penetration: [0.0; 2],
            last: None,
        }
    }

    /// The sample at `t` with travel `d` and its rate `v`.
    #[inline]
    pub(crate) fn add(&mut self, t: f64, d: f64, v: f64) {
        if !self.stops.any() {
            return;
        }
        let e = self.stops.penetrations(d);
        let p = self.stops.powers(d, v);
        if self.last.is_none() {
            self.first_penetration = e;
        }
        for i in 0..2 {
            self.peaks[i] = self.peaks[i].max(e[i]);
            if let Some((t0, p0)) = self.last {
                self.work[i] += 0.5 * (p0[i] + p[i]) * (t - t0);
            }
        }
        self.last_penetration = e;
        self.last = Some((t, p));
    }
}

/// The end stops' contacts: bump, then rebound.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StopReport {
    /// The bump (compression) stop's.
    pub bump: StopContacts,
    /// The rebound stop's.
    pub rebound: StopContacts,
}

impl StopReport {
    /// Engagements of either stop.
    pub fn contacts(&self) -> usize {
        self.bump.episodes + self.rebound.episodes
    }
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
    /// The end stops' contacts.
    pub stops: StopReport,
    /// Effort and energy of the device, from the output samples; `None` when the run kept
    /// only its states ([`simulate_states`], [`objective`]): [`StateRun::derive`] computes it.
    pub actuator: Option<ActuatorReport>,
    /// The objective `f = (1/T) ∫ [(z̈_s/g)^2 + α (z̈_u/g)^2] dt` over the time reached.
    pub objective: f64,
    /// Peak of `|z_s|`, m, over the output samples.
    pub peak_body_displacement: f64,
    /// The first output sample at which the tire left the range its law holds on, if it did
    /// (not watched by [`objective`], which keeps no samples).
    pub range_exit: Option<super::RangeExit>,
}

impl RunSummary {
    /// How the run ended, in words ([`SolverOptions::explain`]), with where the tire left the
    /// range of its law, when it did.
    ///
    /// [`SolverOptions::explain`]: crate::ode::SolverOptions::explain
    pub fn explain(&self, solver: &crate::ode::SolverOptions) -> String {
        super::RangeExit::appended(solver.explain(&self.status, 0.0), self.range_exit.as_ref())
    }

    /// How the run ended, in words, with where the tire left the range of its law.
    pub fn message(&self) -> String {
        super::RangeExit::appended(self.status.message(), self.range_exit.as_ref())
    }
}

/// Intervals during which `inside(mode)` holds, from the transitions.
pub(crate) fn intervals<const N: usize, M>(
    report: &SolverReport<N, M>,
    t0: f64,
    start_inside: bool,
    inside: impl Fn(&M) -> bool,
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

pub(super) fn summarise<const N: usize>(
    report: &SolverReport<N, Mode>,
    t0: f64,
    start: Mode,
) -> RunSummary {
    let sliding = intervals(report, t0, start.device == DeviceState::Sliding, |m| {
        m.device == DeviceState::Sliding
    });
    let flights = intervals(report, t0, start.airborne, |m| m.airborne);
    let stops = StopReport::of_modes(report, t0, start.stop, |m| m.stop);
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
        stops,
        actuator: None,
        objective: if span > 0.0 {
            report.quadrature / span
        } else {
            0.0
        },
        peak_body_displacement: 0.0,
        range_exit: None,
    }
}
