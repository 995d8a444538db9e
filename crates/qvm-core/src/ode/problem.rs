//! The initial-value problem a run solves: its interval, start, output grid and breakpoints.

use super::SolverOptions;
use crate::error::{require_each, require_finite, require_positive, QvmError, Result};
use nalgebra::SVector;

/// A run's interval `[t0, t_end]`, its initial state, its output interval and the instants
/// where the right-hand side is not smooth (landed on exactly when
/// [`SolverOptions::use_breakpoints`] is set).
#[derive(Debug, Clone, Copy)]
pub struct Problem<'a, const N: usize> {
    pub t0: f64,
    pub t_end: f64,
    pub y0: SVector<f64, N>,
    pub dt_out: f64,
    pub breakpoints: &'a [f64],
}

impl<'a, const N: usize> Problem<'a, N> {
    /// The run from `(t0, y0)` to `t_end`, sampled every `dt_out`, without breakpoints.
    pub fn new(t0: f64, t_end: f64, y0: SVector<f64, N>, dt_out: f64) -> Self {
        Self {
            t0,
            t_end,
            y0,
            dt_out,
            breakpoints: &[],
        }
    }

    /// The same run with `breakpoints`.
    pub fn breakpoints(self, breakpoints: &'a [f64]) -> Self {
        Self {
            breakpoints,
            ..self
        }
    }

    /// Checks the interval, output interval, initial state and first step.
    pub(super) fn check(&self, opts: &SolverOptions) -> Result<()> {
        let (t0, t_end, dt_out) = (self.t0, self.t_end, self.dt_out);
        if !t0.is_finite() {
            return Err(QvmError::invalid("t0", t0, "must be finite"));
        }
        if !(t_end.is_finite() && t_end > t0) {
            return Err(QvmError::invalid(
                "t_end",
                t_end,
                "must be finite and greater than the start time",
            ));
        }
        require_positive("dt_out", dt_out)?;
        // Grid indices stay exact in an f64 (2^52 samples is beyond any output anyway).
        if (t_end - t0) / dt_out >= (1u64 << 52) as f64 {
            return Err(QvmError::invalid(
                "dt_out",
                dt_out,
                &format!(
                    "gives more than 2^52 output samples over {} s; use a larger dt_out",
                    crate::error::readable(t_end - t0)
                ),
            ));
        }
        require_each("y0", self.y0.as_slice(), require_finite)?;
        if let Some(h) = opts.first_step {
            if h > t_end - t0 {
                return Err(QvmError::invalid(
                    "first_step",
                    h,
                    "must not exceed the integration interval",
                ));
            }
        }
        Ok(())
    }

    /// The breakpoints strictly inside `(t0, t_end)`, sorted and unique (none when the options
    /// ignore breakpoints).
    pub(super) fn breakpoints_inside(&self, opts: &SolverOptions) -> Vec<f64> {
        let mut bps: Vec<f64> = if opts.use_breakpoints {
            self.breakpoints
                .iter()
                .copied()
                .filter(|b| b.is_finite() && *b > self.t0 && *b < self.t_end)
                .collect()
        } else {
            Vec::new()
        };
        bps.sort_by(f64::total_cmp);
        bps.dedup();
        bps
    }
}
