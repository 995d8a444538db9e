//! The solver flags.

use clap::Args;
use qvm_core::ode::Method;
use qvm_core::SolverOptions;

/// Solver settings.
#[derive(Debug, Clone, Args)]
pub struct SolverArgs {
    /// Relative tolerance.
    #[arg(long, default_value_t = SolverOptions::default().rtol, allow_negative_numbers = true)]
    pub rtol: f64,
    /// Absolute tolerance.
    #[arg(long, default_value_t = SolverOptions::default().atol, allow_negative_numbers = true)]
    pub atol: f64,
    /// Largest step, s (no limit by default).
    #[arg(long, allow_negative_numbers = true)]
    pub max_step: Option<f64>,
    /// Largest number of accepted steps; a run that needs more fails with exit code 1.
    #[arg(long, default_value_t = SolverOptions::default().max_steps)]
    pub max_steps: usize,
    /// Ignore the road's breakpoints (only to reproduce solvers that do; bumps may be missed).
    #[arg(long)]
    pub no_breakpoints: bool,
    /// The integration method: dopri5 (explicit, with events) or rodas4 (L-stable Rosenbrock,
    /// for the MR damper's stiff Bouc-Wen states; runs without events).
    #[arg(long, default_value = Method::default().name(), value_parser = parse_method)]
    pub method: Method,
}

fn parse_method(s: &str) -> Result<Method, String> {
    s.parse().map_err(|e: qvm_core::QvmError| e.to_string())
}

impl SolverArgs {
    pub fn options(&self) -> SolverOptions {
        let mut o = SolverOptions::default()
            .rtol(self.rtol)
            .atol(self.atol)
            .max_steps(self.max_steps)
            .use_breakpoints(!self.no_breakpoints)
            .method(self.method);
        if let Some(h) = self.max_step {
            o = o.max_step(h);
        }
        o
    }
}
