//! How a run ended and what it produced besides its samples: status, counters, mode changes
//! and monitor crossings.

use nalgebra::SVector;

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SolverStatus {
    /// Reached the end time.
    Success,
    /// The step size fell below 10 ulp of `t`.
    StepSizeUnderflow {
        /// Time of the failure.
        t: f64,
    },
    /// More accepted steps than `max_steps`.
    TooManySteps {
        /// Time reached.
        t: f64,
        /// The cap.
        max_steps: usize,
    },
    /// A state component exceeded the divergence limit.
    Diverged {
        /// Time reached.
        t: f64,
        /// The offending magnitude.
        magnitude: f64,
    },
    /// Too many mode changes at the same instant.
    Zeno {
        /// Time of the accumulation.
        t: f64,
    },
    /// Every one of the last `steps` steps ended at one guard: it chatters, as where the
    /// system slides on a surface its modes do not describe.
    Chattering {
        /// The first of those steps' start.
        from: f64,
        /// Time reached.
        t: f64,
        /// Their number.
        steps: usize,
    },
    /// The output sink asked to stop (for example a closed pipe).
    Interrupted {
        /// Time reached.
        t: f64,
    },
}

impl SolverStatus {
    /// Whether the run reached its end time.
    pub fn is_success(&self) -> bool {
        matches!(self, SolverStatus::Success)
    }

    /// A scipy-like integer status: 0 success, -1 failure.
    pub fn code(&self) -> i32 {
        if self.is_success() {
            0
        } else {
            -1
        }
    }

    /// A human-readable message with the time of a failure.
    pub fn message(&self) -> String {
        match *self {
            SolverStatus::Success => {
                "The solver successfully reached the end of the integration interval.".into()
            }
            SolverStatus::StepSizeUnderflow { t } => {
                format!("step size underflow at t = {t}: the step fell below 10 ulp of t")
            }
            SolverStatus::TooManySteps { t, max_steps } => {
                format!("too many steps: {max_steps} accepted steps reached at t = {t}; raise max_steps")
            }
            SolverStatus::Diverged { t, magnitude } => {
                format!("the solution diverged at t = {t}: a state component reached {magnitude:e}")
            }
            SolverStatus::Zeno { t } => {
                format!("mode changes accumulate at t = {t} (Zeno behaviour)")
            }
            SolverStatus::Chattering { from, t, steps } => format!(
                "one guard ended each of {steps} steps from t = {from} to t = {t}: it chatters, as where the system slides on a surface its modes do not describe"
            ),
            SolverStatus::Interrupted { t } => format!("interrupted by the output at t = {t}"),
        }
    }
}

/// Counters of a run.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SolverStats {
    /// Right-hand-side evaluations made by the solver (outputs not included).
    pub nfev: usize,
    /// Accepted steps (including steps shortened at an event).
    pub naccept: usize,
    /// Rejected step attempts.
    pub nreject: usize,
}

/// A mode change.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transition<M> {
    /// When.
    pub t: f64,
    /// The mode left.
    pub from: M,
    /// The mode entered.
    pub to: M,
}

/// A sign change of the monitor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Crossing {
    /// When.
    pub t: f64,
    /// `true` when the monitor went from positive to negative.
    pub downward: bool,
}

/// What a run produced besides its samples.
#[derive(Debug, Clone, PartialEq)]
pub struct SolverReport<const N: usize, M> {
    /// How the run ended.
    pub status: SolverStatus,
    /// The last time reached.
    pub t: f64,
    /// The state at that time.
    pub y: SVector<f64, N>,
    /// The mode at that time.
    pub mode: M,
    /// Counters.
    pub stats: SolverStats,
    /// The integral of [`OdeSystem::integrand`] from `t0` to `t`.
    pub quadrature: f64,
    /// All mode changes.
    pub transitions: Vec<Transition<M>>,
    /// All sign changes of the monitor, and its sign at `t0` (`true` for negative).
    pub crossings: Vec<Crossing>,
    /// Whether the monitor was negative at the start.
    pub monitor_negative_at_start: bool,
}
