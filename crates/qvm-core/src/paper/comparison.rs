//! The paper's section 6 comparison's terms: its rows per bump, the comfort and safety limits
//! it quotes and the windows it reads them over. [`crate::vehicle_model::comparison`] runs it
//! on any model.

use crate::error::Result;
use crate::road::RoadInput;
use crate::QvmError;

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
    /// The signal's name, as the model names it ([`crate::vehicle_model::VehicleModel::compared`]).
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
#[derive(Debug, Clone, PartialEq)]
pub struct LimitRow {
    /// `comfort` (`|z̈_s| < 4 m/s^2` on the vertical comfort signal) or a wheel's `safety`
    /// (`|F_z - F_static| < 1.4 g (m_s + m_u)`), after its corner where the model has several.
    pub limit: String,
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

/// `stat` of `value` over the samples in window `w` (`[start, end)`, the last one closed),
/// each at `time`.
pub fn window_value<S>(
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
pub fn check_peak_resolution(road: &RoadInput, dt_out: f64) -> Result<()> {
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
