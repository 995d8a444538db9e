//! The paper's section 6 comparison: passive (non-linear) against active and semi-active, per
//! bump, with the comfort and safety limits it quotes.

use crate::error::Result;
use crate::road::RoadInput;
use crate::run::{simulate, Sample, Simulation, SimulationConfig};
use crate::vehicle::G;
use crate::{QvmError, SystemKind};

/// A compared signal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Signal {
    /// Body acceleration `z̈_s`.
    BodyAcceleration,
    /// Body velocity `ż_s`.
    BodyVelocity,
    /// Body displacement `z_s`.
    BodyDisplacement,
    /// Dynamic tire force `F_t` (the vertical tire force less the static load).
    TireForce,
}

impl Signal {
    /// All signals, in the paper's order (Figs. 12-15).
    pub const ALL: [Signal; 4] = [
        Signal::BodyAcceleration,
        Signal::BodyVelocity,
        Signal::BodyDisplacement,
        Signal::TireForce,
    ];

    /// The name used in CSV files.
    pub fn name(self) -> &'static str {
        match self {
            Signal::BodyAcceleration => "body_acceleration",
            Signal::BodyVelocity => "body_velocity",
            Signal::BodyDisplacement => "body_displacement",
            Signal::TireForce => "tire_force",
        }
    }

    /// The value of this signal in a sample.
    pub fn of(self, s: &Sample) -> f64 {
        match self {
            Signal::BodyAcceleration => s.body_acceleration,
            Signal::BodyVelocity => s.body_velocity,
            Signal::BodyDisplacement => s.body_displacement,
            Signal::TireForce => s.tire_force,
        }
    }
}

/// Peak (max |x|) or root mean square over a window.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Statistic {
    /// `max |x|`.
    Peak,
    /// `sqrt(mean x^2)` over the samples.
    Rms,
}

/// One signal over one bump for the three systems.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ComparisonRow {
    /// The signal's name ([`Signal::name`], or a half car's signal).
    pub signal: &'static str,
    /// Peak or RMS.
    pub statistic: Statistic,
    /// Bump number, from 1.
    pub bump: usize,
    /// Passive non-linear value.
    pub passive: f64,
    /// Active value.
    pub active: f64,
    /// Semi-active value.
    pub semi_active: f64,
}

/// The comparison's columns, as the CLI's CSV and Python's rows name them.
pub const COMPARISON_COLUMNS: [&str; 7] = [
    "signal",
    "bump",
    "passive_peak",
    "active_peak",
    "semi_active_peak",
    "active_reduction_pct",
    "semi_active_reduction_pct",
];

impl ComparisonRow {
    /// The row's name: the signal, with `_rms` for the RMS row.
    pub fn label(&self) -> String {
        match self.statistic {
            Statistic::Peak => self.signal.to_string(),
            Statistic::Rms => format!("{}_rms", self.signal),
        }
    }

    /// `100 (1 - value / passive)`: positive when the controlled system is better.
    pub fn reduction_pct(&self, value: f64) -> f64 {
        100.0 * (1.0 - value / self.passive)
    }
}

/// Whether each system meets a limit over one bump.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LimitRow {
    /// `comfort` (`|z̈_s| < 4 m/s^2`) or `safety` (`|F_z - F_static| < 1.4 g (m_s + m_u)`).
    pub limit: &'static str,
    /// Bump number, from 1.
    pub bump: usize,
    /// Passive meets it.
    pub passive: bool,
    /// Active meets it.
    pub active: bool,
    /// Semi-active meets it.
    pub semi_active: bool,
}

impl LimitRow {
    /// The row's name: `comfort_ok` or `safety_ok`.
    pub fn label(&self) -> String {
        format!("{}_ok", self.limit)
    }
}

/// The comparison and the three runs it came from (quarter-car runs by default; a half car's
/// are [`crate::half_car::HalfCarRun`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison<R = Simulation> {
    /// Peak and RMS rows per signal and bump.
    pub rows: Vec<ComparisonRow>,
    /// Comfort and safety rows per bump.
    pub limits: Vec<LimitRow>,
    /// The time window of each bump `[start, end)`, s.
    pub windows: Vec<(f64, f64)>,
    /// The runs: passive, active, semi-active.
    pub runs: [R; 3],
}

/// Comfort limit on `|z̈_s|`, m/s^2 (the paper's section 6).
pub const COMFORT_LIMIT: f64 = 4.0;
/// Safety limit on `|F_t|` in units of the static load `g (m_s + m_u)`.
pub const SAFETY_LIMIT_G: f64 = 1.4;

/// Time windows: from each bump's start to the next bump's start (the last to `t_end`); one
/// window over the whole run for a road without bumps.
pub fn bump_windows(road: &RoadInput, t_end: f64) -> Vec<(f64, f64)> {
    match road {
        RoadInput::Bumps(seq) if !seq.bumps().is_empty() => {
            let starts: Vec<f64> = seq.bumps().iter().map(|b| b.start).collect();
            starts
                .iter()
                .enumerate()
                .map(|(i, s)| (*s, starts.get(i + 1).copied().unwrap_or(t_end)))
                .filter(|(s, _)| *s < t_end)
                .collect()
        }
        _ => vec![(0.0, t_end)],
    }
}

fn window_stat(samples: &[Sample], w: (f64, f64), last: bool, sig: Signal, stat: Statistic) -> f64 {
    window_value(samples, w, last, |s| s.t, |s| sig.of(s), stat)
}

/// `stat` of `value` over the samples in window `w` (`[start, end)`, the last one closed),
/// each at `time`.
pub(crate) fn window_value<S>(
    samples: &[S],
    w: (f64, f64),
    last: bool,
    time: impl Fn(&S) -> f64,
    value: impl Fn(&S) -> f64,
    stat: Statistic,
) -> f64 {
    let vals = samples
        .iter()
        .filter(|s| time(s) >= w.0 && (time(s) < w.1 || (last && time(s) <= w.1)))
        .map(value);
    match stat {
        Statistic::Peak => vals.map(f64::abs).fold(0.0, f64::max),
        Statistic::Rms => {
            let (n, sum) = vals.fold((0usize, 0.0), |(n, acc), v| (n + 1, acc + v * v));
            if n == 0 {
                0.0
            } else {
                (sum / n as f64).sqrt()
            }
        }
    }
}

/// A peak needs samples: at least 100 across the shortest bump of `road`.
pub(crate) fn check_peak_resolution(road: &RoadInput, dt_out: f64) -> Result<()> {
    if let RoadInput::Bumps(seq) = road {
        let shortest = seq
            .bumps()
            .iter()
            .map(|b| b.duration)
            .fold(f64::INFINITY, f64::min);
        if dt_out > shortest / 100.0 {
            return Err(QvmError::invalid(
                "dt_out",
                dt_out,
                &format!(
                    "is too coarse for the peaks of a {shortest} s bump; use at most {} s",
                    shortest / 100.0
                ),
            ));
        }
    }
    Ok(())
}

/// The output interval of the comparison, s: fine enough for the peaks.
pub const COMPARISON_DT_OUT: f64 = 1e-4;

/// Run passive (non-linear), active and semi-active with `config`'s vehicle, gains, road and
/// solver settings (its `system` is ignored) and compare them bump by bump. A run that fails is
/// an error naming the system and the solver's message.
///
/// ```
/// use qvm_core::{paper::comparison::compare, SimulationConfig};
/// let c = compare(&SimulationConfig::default()).unwrap();
/// assert_eq!(c.windows.len(), 2);
/// assert_eq!(c.rows.len(), 2 * 4 * 2);
/// ```
pub fn compare(config: &SimulationConfig) -> Result<Comparison> {
    check_peak_resolution(&config.road, config.dt_out)?;
    let systems = [
        SystemKind::Passive,
        SystemKind::Active,
        SystemKind::SemiActive,
    ];
    let mut runs = Vec::with_capacity(3);
    for system in systems {
        let run = simulate(&config.for_system(system))?;
        if !run.summary.status.is_success() {
            return Err(QvmError::Inconsistent {
                field: system.name().into(),
                reason: format!("the run failed: {}", run.summary.message()),
            });
        }
        runs.push(run);
    }
    let runs: [Simulation; 3] = runs.try_into().expect("three runs");
    let windows = bump_windows(&config.road, config.t_end);
    let mut rows = Vec::new();
    let mut limits = Vec::new();
    let safety = SAFETY_LIMIT_G * G * config.vehicle.total_mass();
    for (i, w) in windows.iter().enumerate() {
        let last = i + 1 == windows.len();
        let stat = |k: usize, sig, st| window_stat(&runs[k].samples, *w, last, sig, st);
        for st in [Statistic::Peak, Statistic::Rms] {
            for sig in Signal::ALL {
                rows.push(ComparisonRow {
                    signal: sig.name(),
                    statistic: st,
                    bump: i + 1,
                    passive: stat(0, sig, st),
                    active: stat(1, sig, st),
                    semi_active: stat(2, sig, st),
                });
            }
        }
        let ok = |k: usize, sig, limit: f64| stat(k, sig, Statistic::Peak) < limit;
        limits.push(LimitRow {
            limit: "comfort",
            bump: i + 1,
            passive: ok(0, Signal::BodyAcceleration, COMFORT_LIMIT),
            active: ok(1, Signal::BodyAcceleration, COMFORT_LIMIT),
            semi_active: ok(2, Signal::BodyAcceleration, COMFORT_LIMIT),
        });
        limits.push(LimitRow {
            limit: "safety",
            bump: i + 1,
            passive: ok(0, Signal::TireForce, safety),
            active: ok(1, Signal::TireForce, safety),
            semi_active: ok(2, Signal::TireForce, safety),
        });
    }
    Ok(Comparison {
        rows,
        limits,
        windows,
        runs,
    })
}
