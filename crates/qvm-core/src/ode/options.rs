//! Solver settings.

use super::{SolverStatus, StepController};
use crate::error::{require_non_negative, require_positive, QvmError, Result};

/// Solver settings with scipy's defaults where scipy has one.
///
/// ```
/// use qvm_core::ode::SolverOptions;
/// let o = SolverOptions::default().rtol(1e-8).max_step(0.01);
/// assert!(o.validated().is_ok());
/// assert!(SolverOptions::default().rtol(0.0).validated().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverOptions {
    /// Relative tolerance (> 0).
    pub rtol: f64,
    /// Absolute tolerance (>= 0).
    pub atol: f64,
    /// Largest step, s (> 0, may be infinite).
    pub max_step: f64,
    /// First step, s; Hairer's rule when `None`.
    pub first_step: Option<f64>,
    /// Largest number of accepted steps.
    pub max_steps: usize,
    /// Step-size controller.
    pub controller: StepController,
    /// Land steps on the breakpoints given to [`solve`].
    pub use_breakpoints: bool,
    /// A state component larger than this in magnitude ends the run as diverged.
    pub divergence_limit: f64,
    /// The integration method.
    pub method: Method,
}

/// The integration method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Dormand–Prince 5(4), explicit, with events (the default).
    #[default]
    DormandPrince,
    /// RODAS4, the L-stable Rosenbrock method of order 4(3) for stiff devices, without events.
    Rodas4,
}

impl Method {
    /// Every method, the default first.
    pub const ALL: [Method; 2] = [Method::DormandPrince, Method::Rodas4];

    /// The name in the CLI and Python.
    pub fn name(self) -> &'static str {
        match self {
            Method::DormandPrince => "dopri5",
            Method::Rodas4 => "rodas4",
        }
    }
}

impl std::str::FromStr for Method {
    type Err = QvmError;
    fn from_str(s: &str) -> Result<Self> {
        Method::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| QvmError::UnknownName {
                kind: "method".into(),
                name: s.into(),
                expected: Method::ALL.map(Method::name).join(", "),
            })
    }
}

impl Default for SolverOptions {
    fn default() -> Self {
        SolverOptions {
            rtol: 1e-6,
            atol: 1e-9,
            max_step: f64::INFINITY,
            first_step: None,
            max_steps: 10_000_000,
            controller: StepController::Integral,
            use_breakpoints: true,
            divergence_limit: 1e6,
            method: Method::DormandPrince,
        }
    }
}

impl SolverOptions {
    /// Set `rtol`.
    pub fn rtol(mut self, rtol: f64) -> Self {
        self.rtol = rtol;
        self
    }
    /// Set `atol`.
    pub fn atol(mut self, atol: f64) -> Self {
        self.atol = atol;
        self
    }
    /// Set `max_step`.
    pub fn max_step(mut self, max_step: f64) -> Self {
        self.max_step = max_step;
        self
    }
    /// Set `first_step`.
    pub fn first_step(mut self, first_step: f64) -> Self {
        self.first_step = Some(first_step);
        self
    }
    /// Set `max_steps`.
    pub fn max_steps(mut self, max_steps: usize) -> Self {
        self.max_steps = max_steps;
        self
    }
    /// Set the controller.
    pub fn controller(mut self, controller: StepController) -> Self {
        self.controller = controller;
        self
    }
    /// Set the method.
    pub fn method(mut self, method: Method) -> Self {
        self.method = method;
        self
    }
    /// Land on breakpoints (default) or ignore them.
    pub fn use_breakpoints(mut self, on: bool) -> Self {
        self.use_breakpoints = on;
        self
    }

    /// The message of a run that ended with `status` under these settings started at `t0`, with
    /// a hint where the settings explain the failure.
    ///
    /// ```
    /// use qvm_core::ode::{SolverOptions, SolverStatus};
    /// let m = SolverOptions::default().atol(0.0).explain(&SolverStatus::StepSizeUnderflow { t: 0.0 }, 0.0);
    /// assert!(m.contains("atol > 0"));
    /// ```
    pub fn explain(&self, status: &SolverStatus, t0: f64) -> String {
        let message = status.message();
        match status {
            SolverStatus::StepSizeUnderflow { t } if *t == t0 && self.atol == 0.0 => format!(
                "{message}; with atol = 0 a state that starts at 0 has no error scale: use \
                 atol > 0 (the default is {})",
                crate::error::readable(SolverOptions::default().atol)
            ),
            _ => message,
        }
    }

    /// Check every setting; the error names the setting.
    pub fn validated(self) -> Result<Self> {
        require_positive("rtol", self.rtol)?;
        if self.rtol >= 1.0 {
            return Err(QvmError::invalid(
                "rtol",
                self.rtol,
                "must be below 1: a relative tolerance of 100 % or more controls nothing",
            ));
        }
        require_non_negative("atol", self.atol)?;
        if self.max_step.is_nan() || self.max_step <= 0.0 {
            return Err(QvmError::invalid(
                "max_step",
                self.max_step,
                "must be greater than 0 (or infinite)",
            ));
        }
        if let Some(h) = self.first_step {
            require_positive("first_step", h)?;
        }
        if self.max_steps == 0 {
            return Err(QvmError::invalid("max_steps", 0.0, "must be at least 1"));
        }
        if let StepController::ProportionalIntegral { beta } = self.controller {
            if !(beta.is_finite() && (0.0..0.2).contains(&beta)) {
                return Err(QvmError::invalid("beta", beta, "must be in [0, 0.2)"));
            }
        }
        require_positive("divergence_limit", self.divergence_limit)?;
        if self.method == Method::Rodas4 && self.controller != StepController::Integral {
            return Err(QvmError::Inconsistent {
                field: "controller".into(),
                reason: "applies to dopri5; rodas4 has its own step control (the error's 4th root)"
                    .into(),
            });
        }
        Ok(self)
    }
}
