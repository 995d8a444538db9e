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
mod options;
mod output;
mod report;
mod root;
mod tableau;

pub use controller::StepController;
pub use dense::Interpolant;
pub use driver::{solve, solve_to};
pub use events::MAX_GUARDS;
pub use options::SolverOptions;
pub use output::{output_len, GridTimes, Output, Sink};
pub use report::{Crossing, SolverReport, SolverStats, SolverStatus, Transition};

use nalgebra::SVector;

/// A first-order system `y' = f(t, y, mode)` with an optional discrete mode.
///
/// Smooth systems use `type Mode = ()` and implement only [`OdeSystem::rhs`]:
///
/// ```
/// use nalgebra::SVector;
/// use qvm_core::ode::{solve, OdeSystem, SolverOptions};
/// struct Decay;
/// impl OdeSystem<1> for Decay {
///     type Mode = ();
///     fn initial_mode(&self, _t: f64, _y: &SVector<f64, 1>) {}
///     fn rhs(&self, _t: f64, y: &SVector<f64, 1>, _m: ()) -> SVector<f64, 1> { -y }
/// }
/// let opts = SolverOptions::default().rtol(1e-10).atol(1e-12);
/// let mut last = 0.0;
/// let rep = solve(&Decay, 0.0, 1.0, SVector::from([1.0]), &opts, 0.5, &[], &mut |_, y, _| {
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
    /// The mode at the initial point.
    fn initial_mode(&self, t: f64, y: &SVector<f64, N>) -> Self::Mode;
    /// The right-hand side in `mode` (smooth in `(t, y)` between breakpoints).
    fn rhs(&self, t: f64, y: &SVector<f64, N>, mode: Self::Mode) -> SVector<f64, N>;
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
    /// Guard number `which` (0 to [`MAX_GUARDS`] - 1): a function that is positive while
    /// `mode` is valid, or `None` when the mode has no such guard. The solver locates the first
    /// guard to become negative and calls [`OdeSystem::transition`] there.
    fn guard(
        &self,
        _t: f64,
        _y: &SVector<f64, N>,
        _mode: Self::Mode,
        _which: usize,
    ) -> Option<f64> {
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
        _which: usize,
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
    /// The right-hand side and the monitor together (0 without a monitor). The solver calls
    /// this at every stage of a system that has a monitor, and probes the monitor's sign at the
    /// interior stages; override it when the two share work.
    fn rhs_monitor(&self, t: f64, y: &SVector<f64, N>, mode: Self::Mode) -> (SVector<f64, N>, f64) {
        (
            self.rhs(t, y, mode),
            self.monitor(t, y, mode).unwrap_or(0.0),
        )
    }
    /// A time-only input of the right-hand side (the quarter car's road height) at the times
    /// `ts`, into `out`; none (`0.0`) by default. The solver asks for it at all the stage times
    /// of a trial step at once, ahead of the stages, and hands each value to
    /// [`OdeSystem::rhs_input`] or [`OdeSystem::rhs_monitor_input`].
    fn inputs(&self, _ts: &[f64], out: &mut [f64]) {
        out.fill(0.0);
    }
    /// [`OdeSystem::rhs`] with its input at `t` given.
    fn rhs_input(
        &self,
        t: f64,
        y: &SVector<f64, N>,
        mode: Self::Mode,
        _input: f64,
    ) -> SVector<f64, N> {
        self.rhs(t, y, mode)
    }
    /// [`OdeSystem::rhs_monitor`] with its input at `t` given.
    fn rhs_monitor_input(
        &self,
        t: f64,
        y: &SVector<f64, N>,
        mode: Self::Mode,
        _input: f64,
    ) -> (SVector<f64, N>, f64) {
        self.rhs_monitor(t, y, mode)
    }
}
