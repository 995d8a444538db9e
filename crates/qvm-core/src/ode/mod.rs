//! Adaptive Dormand-Prince 5(4) with dense output, breakpoints and hybrid modes.
//!
//! The method is the one of MATLAB's `ode45` and scipy's `RK45`: the Dormand-Prince pair with
//! FSAL (first same as last: the derivative at the end of an accepted step is the first stage of
//! the next), local extrapolation (the step advances with the 5th-order solution), and the
//! quartic dense output of Shampine (the polynomial of scipy's `P` matrix, computed in Hairer's
//! form). The default step-size controller is scipy's, formula for formula (the arithmetic is
//! arranged for speed, so values agree to rounding), so that evaluation and step counts can be
//! checked against scipy:
//!
//! * error norm `||e||_RMS` with `e_i = h (K^T E)_i / (atol + rtol max(|y_i|, |y_new,i|))`;
//! * accept when `||e|| < 1`, then `h <- h min(10, 0.9 ||e||^(-1/5))` (no growth right after a
//!   rejection), reject otherwise with `h <- h max(0.2, 0.9 ||e||^(-1/5))`;
//! * the first step by Hairer's rule (`select_initial_step` in scipy), unless given.
//!
//! The Lund-stabilised PI controller of Hairer's DOPRI5 (`beta = 0.04`) is an option.
//!
//! Beyond scipy the solver handles *hybrid* systems: a system may have a discrete mode, a guard
//! function that is positive while the mode is valid, and a transition that picks the next mode
//! (and may project the state) when the guard crosses zero. Crossings are located on the dense
//! output and the integration restarts there. A sliding mode (Filippov) is simply another mode of
//! the system with its own guard, so the solver itself stays generic. Breakpoints (instants where
//! the right-hand side is not smooth in `t`) are landed on exactly. Non-terminal *monitors* are
//! located on the dense output without restarting (the model uses one for contact loss): the
//! monitor comes with each stage's right-hand side, its sign is probed at the interior stages
//! (values confirmed on the dense output before they count) and at the step's end, and a change
//! is bracketed and located by regula falsi.
//!
//! Output goes to a closure per sample ([`solve`]) or to an [`Output`] ([`solve_to`]), which may
//! take all the samples of a step at once from its [`Interpolant`].

mod controller;
mod dense;
mod driver;
mod events;
mod lanes;
mod options;
mod output;
mod problem;
mod report;
mod root;
mod rosenbrock;
mod tableau;

pub use controller::StepController;
pub use dense::Interpolant;
pub use driver::{solve, solve_to};
pub(crate) use lanes::solve_lanes_on;
pub use lanes::{solve_lanes, Lane, LaneReports, LaneSystem, LaneWidth, Occupancy, Real};
pub use options::{Method, SolverOptions};
pub use output::{output_len, GridTimes, Output, Sink};
pub use problem::Problem;
pub use report::{Crossing, SolverReport, SolverStats, SolverStatus, Transition};

use nalgebra::SVector;

/// A first-order system `y' = f(t, y, mode, input)` with an optional discrete mode, named
/// guards that end a mode, and an optional monitor.
///
/// Smooth systems use `type Mode = ()`, `type Guard = NoGuard` with no guards, and implement
/// [`OdeSystem::derivative`]:
///
/// ```
/// use nalgebra::SVector;
/// use qvm_core::ode::{solve, NoGuard, OdeSystem, Problem, SolverOptions};
/// struct Decay;
/// impl OdeSystem<1> for Decay {
///     type Mode = ();
///     type Guard = NoGuard;
///     const GUARDS: &'static [NoGuard] = &[];
///     fn initial_mode(&self, _t: f64, _y: &SVector<f64, 1>) {}
///     fn derivative(&self, _t: f64, y: &SVector<f64, 1>, _m: (), _input: f64) -> (SVector<f64, 1>, f64) {
///         (-y, 0.0)
///     }
/// }
/// let opts = SolverOptions::default().rtol(1e-10).atol(1e-12);
/// let mut last = 0.0;
/// let run = Problem::new(0.0, 1.0, SVector::from([1.0]), 0.5);
/// let rep = solve(&Decay, &run, &opts, &mut |_, y, _| {
///     last = y[0];
///     true
/// })
/// .unwrap();
/// assert!(rep.status.is_success());
/// assert!((last - (-1.0f64).exp()).abs() < 1e-9);
/// ```
pub trait OdeSystem<const N: usize> {
    /// The discrete state.
    type Mode: Copy + PartialEq + std::fmt::Debug;
    /// The name of a guard.
    type Guard: Copy + PartialEq + std::fmt::Debug + 'static;
    /// Every guard the solver checks; at equal crossing times the first listed wins.
    const GUARDS: &'static [Self::Guard];
    /// The mode at the initial point.
    fn initial_mode(&self, t: f64, y: &SVector<f64, N>) -> Self::Mode;
    /// The right-hand side in `mode` with the system's input at `t` given (smooth in `(t, y)`
    /// between breakpoints), and the monitor's value there (0 without a monitor). The solver
    /// calls this at every stage and probes the monitor's sign at the interior stages.
    fn derivative(
        &self,
        t: f64,
        y: &SVector<f64, N>,
        mode: Self::Mode,
        input: f64,
    ) -> (SVector<f64, N>, f64);
    /// A time-only input of the right-hand side (the quarter car's road height) at `t`; none
    /// (`0.0`) by default.
    fn input(&self, _t: f64) -> f64 {
        0.0
    }
    /// [`OdeSystem::input`] at the times `ts`, into `out`. The solver asks for all the stage
    /// times of a trial step at once, ahead of the stages.
    fn inputs(&self, ts: &[f64], out: &mut [f64]) {
        for (o, &t) in out.iter_mut().zip(ts) {
            *o = self.input(t);
        }
    }
    /// The right-hand side at `(t, y)` in `mode`.
    #[inline]
    fn rhs(&self, t: f64, y: &SVector<f64, N>, mode: Self::Mode) -> SVector<f64, N> {
        self.derivative(t, y, mode, self.input(t)).0
    }
    /// Integrand of the quadrature the solver accumulates alongside the solution, given the
    /// stage state and its derivative (integrated with the method's own weights, excluded from
    /// error control).
    fn integrand(
        &self,
        _t: f64,
        _y: &SVector<f64, N>,
        _dy: &SVector<f64, N>,
        _mode: Self::Mode,
    ) -> f64 {
        0.0
    }
    /// Guard `which`: a function that is positive while `mode` is valid, or `None` when the
    /// mode has no such guard. The solver locates the first guard to become negative and calls
    /// [`OdeSystem::transition`] there.
    fn guard(
        &self,
        _t: f64,
        _y: &SVector<f64, N>,
        _mode: Self::Mode,
        _which: Self::Guard,
    ) -> Option<f64> {
        None
    }
    /// The instant at which guard `which` of `mode` crosses, when it depends on time alone (a
    /// sampled controller's next sample): the solver takes it exactly instead of locating it.
    fn guard_instant(&self, _mode: Self::Mode, _which: Self::Guard) -> Option<f64> {
        None
    }
    /// Whether `mode` has any guard at all (`false` spares the solver asking for each in every
    /// step); `true` by default.
    fn has_guards(&self, _mode: Self::Mode) -> bool {
        true
    }
    /// The mode to continue in after guard `which` of `mode` crossed zero; `y` is the state
    /// just past the crossing.
    fn transition(
        &self,
        _t: f64,
        _y: &SVector<f64, N>,
        mode: Self::Mode,
        _which: Self::Guard,
    ) -> Self::Mode {
        mode
    }
    /// The state to restart from when entering `mode` (for example a projection onto a sliding
    /// surface); the identity by default.
    fn project(&self, _t: f64, y: &SVector<f64, N>, _mode: Self::Mode) -> SVector<f64, N> {
        *y
    }
    /// A non-terminal event function whose sign changes are located and reported.
    fn monitor(&self, _t: f64, _y: &SVector<f64, N>, _mode: Self::Mode) -> Option<f64> {
        None
    }
}

/// The guard type of a system without guards.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoGuard {}
