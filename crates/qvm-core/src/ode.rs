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

use crate::error::{
    require_each, require_finite, require_non_negative, require_positive, QvmError, Result,
};
use nalgebra::SVector;

const SAFETY: f64 = 0.9;
const MIN_FACTOR: f64 = 0.2;
const MAX_FACTOR: f64 = 10.0;
/// Number of guards a system may have.
pub const MAX_GUARDS: usize = 3;
/// Consecutive zero-length restarts after which a run is declared Zeno.
const MAX_ZERO_LENGTH_EVENTS: usize = 64;

const C: [f64; 6] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0];
const A: [[f64; 5]; 6] = [
    [0.0, 0.0, 0.0, 0.0, 0.0],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
    ],
];
const B: [f64; 6] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
];
const E: [f64; 7] = [
    -71.0 / 57600.0,
    0.0,
    71.0 / 16695.0,
    -71.0 / 1920.0,
    17253.0 / 339200.0,
    -22.0 / 525.0,
    1.0 / 40.0,
];
/// The dense output's last coefficients `d_j` (the last column of scipy's `RK45.P`, Shampine's
/// quartic), for the interpolant in Hairer's form (see [`Dense`]).
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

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

/// How the step size is adapted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepController {
    /// scipy's `RK45` controller: `h <- h clamp(0.9 err^(-1/5), 0.2, 10)`.
    Integral,
    /// Lund-stabilised PI controller of Hairer's DOPRI5: `h <- h clamp(0.9 err^(-(0.2 - 0.75
    /// beta)) err_prev^beta, 0.1, 10)`.
    ProportionalIntegral {
        /// The integral weight, 0.04 in DOPRI5.
        beta: f64,
    },
}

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
    /// Land on breakpoints (default) or ignore them.
    pub fn use_breakpoints(mut self, on: bool) -> Self {
        self.use_breakpoints = on;
        self
    }

    /// Check every setting; the error names the setting.
    pub fn validated(self) -> Result<Self> {
        require_positive("rtol", self.rtol)?;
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
        Ok(self)
    }
}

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

/// `y + h Σ c_j k_j`, summed so that only the newest stage's term waits for its evaluation:
/// `(y + h Σ_{j<last} c_j k_j) + (c_last h) k_last`.
#[inline(always)]
fn advance<const N: usize>(
    y: &SVector<f64, N>,
    h: f64,
    k: &[SVector<f64, N>],
    c: &[f64],
) -> SVector<f64, N> {
    let last = k.len() - 1;
    let mut earlier = SVector::<f64, N>::zeros();
    for (kj, cj) in k[..last].iter().zip(c) {
        earlier += kj * *cj;
    }
    (y + earlier * h) + k[last] * (c[last] * h)
}

fn mean_square<const N: usize>(x: &SVector<f64, N>) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>() / N as f64
}

fn rms_norm<const N: usize>(x: &SVector<f64, N>) -> f64 {
    mean_square(x).sqrt()
}

/// The integral controller's `SAFETY ‖err‖^(-1/5)` (scipy's exponent `-1/(order + 1)` for the
/// fourth-order error estimate), from the mean square `‖err‖²`.
#[inline]
fn integral_factor(err_squared: f64) -> f64 {
    SAFETY * crate::root::inv_tenth_root(err_squared)
}

/// The output callback of [`solve`]: `(t, y, mode) -> keep going`.
pub type Sink<'a, const N: usize, M> = dyn FnMut(f64, &SVector<f64, N>, M) -> bool + 'a;

/// Where [`solve_to`] puts its output samples. A sink that stores whole runs overrides
/// [`Output::step_samples`] to take the samples of a step in one tight loop.
pub trait Output<const N: usize, M: Copy> {
    /// One sample; `false` stops the run.
    fn sample(&mut self, t: f64, y: &SVector<f64, N>, mode: M) -> bool;

    /// The grid samples `times` that fall inside one step, in order, from the step's
    /// interpolant; returns the time of the sample at which the run is to stop, if any.
    fn step_samples(
        &mut self,
        times: &mut GridTimes<'_>,
        dense: &Interpolant<'_, N>,
        mode: M,
    ) -> Option<f64> {
        times.find(|&t| !self.sample(t, &dense.at(t), mode))
    }
}

/// A [`Sink`] callback as an [`Output`].
struct Callback<'a, 'b, const N: usize, M>(&'a mut Sink<'b, N, M>);

impl<const N: usize, M: Copy> Output<N, M> for Callback<'_, '_, N, M> {
    #[inline]
    fn sample(&mut self, t: f64, y: &SVector<f64, N>, mode: M) -> bool {
        (self.0)(t, y, mode)
    }
}

/// The output times of one step: the grid points not after the step's end, taken in order.
pub struct GridTimes<'g> {
    grid: &'g mut OutputGrid,
    until: f64,
}

impl Iterator for GridTimes<'_> {
    type Item = f64;
    #[inline]
    fn next(&mut self) -> Option<f64> {
        self.grid.take_until(self.until)
    }
}

impl GridTimes<'_> {
    /// Whether no time remains.
    #[inline]
    pub fn is_empty(&self) -> bool {
        let g = &self.grid;
        !(g.next < g.count && g.time(g.next) <= self.until)
    }

    /// Sets the samples of the remaining times, at most `limit` of them, through `f(j, t, y)`
    /// (`j` counts them from 0) from the step's interpolant, exact at the step's end; returns
    /// how many it set, and the first time the limit left out (taken, like the others), if
    /// any.
    ///
    /// The grid's position stays in a local for the loop, and the step's coefficients in
    /// copies (a caller's stores cannot alias them), so the loop keeps both in registers. Grid
    /// times are monotone in their index, so in a step that ends before the end time (every
    /// step but the last) the loop tests only `t <= until`: no count and no clamp at the end
    /// time.
    #[inline(always)]
    pub fn fill<const N: usize>(
        &mut self,
        dense: &Interpolant<'_, N>,
        limit: usize,
        mut f: impl FnMut(usize, f64, &SVector<f64, N>),
    ) -> (usize, Option<f64>) {
        let grid = *self.grid;
        let until = self.until;
        let dense = dense.evaluator();
        let room = grid.count - grid.next;
        let most = room.min(limit);
        let mut j = 0;
        // Before the end time no time is clamped, and no index beyond the grid passes.
        if most == room && until < grid.t_end && until < grid.unclamped(grid.count) {
            loop {
                let t = grid.unclamped(grid.next + j);
                if t > until {
                    break;
                }
                f(j, t, &dense.at(t));
                j += 1;
            }
        } else {
            while j < most {
                let t = grid.time(grid.next + j);
                if t > until {
                    break;
                }
                f(j, t, &dense.at(t));
                j += 1;
            }
        }
        self.grid.next += j;
        (j, self.grid.take_until(until))
    }
}

/// The dense output of one accepted step (Shampine's quartic for Dormand-Prince), exact at the
/// step's end.
pub struct Interpolant<'s, const N: usize> {
    step: &'s Step<'s, N>,
}

impl<const N: usize> Interpolant<'_, N> {
    /// The solution at `t` inside the step.
    #[inline]
    pub fn at(&self, t: f64) -> SVector<f64, N> {
        self.step.at(t)
    }

    /// [`Interpolant::at`] for many times: the step's coefficients, computed once, with the
    /// step's end.
    #[inline]
    fn evaluator(&self) -> Evaluator<N> {
        // Copies, not references: a caller's stores cannot then alias them, so a loop keeps
        // them in registers. Coefficients no guard or monitor has asked for yet are computed
        // in place rather than through the step's cell.
        let step = self.step;
        let dense = match step.dense.get() {
            Some(d) => *d,
            None => step.new_coefficients(),
        };
        Evaluator {
            t_old: step.t_old,
            y_old: step.y_old,
            dense,
            t_new: step.t_new,
            y_new: step.y_new,
        }
    }
}

/// A step's dense output with its coefficients at hand, and the step's own solution at its
/// end.
#[derive(Clone, Copy)]
struct Evaluator<const N: usize> {
    t_old: f64,
    y_old: SVector<f64, N>,
    dense: Dense<N>,
    t_new: f64,
    y_new: SVector<f64, N>,
}

impl<const N: usize> Evaluator<N> {
    /// The solution at `t` inside the step.
    #[inline(always)]
    fn at(&self, t: f64) -> SVector<f64, N> {
        if t == self.t_new {
            self.y_new
        } else {
            self.dense.at(self.t_old, &self.y_old, t)
        }
    }
}

/// Shampine's quartic dense output of Dormand-Prince (the polynomial of scipy's `RK45.P`). In
/// Hairer's form (DOPRI5's `CONTD5`), with `θ = (t - t_old) / h`,
///
/// `y(t) = y_old + θ (Δ + (1 - θ) (c_3 + θ (c_4 + (1 - θ) c_5)))`,
///
/// `Δ = y_new - y_old`, `c_3 = h f_old - Δ`, `c_4 = Δ - h f_new - c_3`, `c_5 = h Σ d_j k_j`:
/// one combination of the stages instead of the four of `K^T P`. Multiplied out in powers of
/// `s = t - t_old` it is `y_old + s (R_0 + s (R_1 + s (R_2 + s R_3)))` with `R_0 = f_old`,
/// `R_1 = (c_4 + c_5 - c_3) / h²`, `R_2 = -(c_4 + 2 c_5) / h³`, `R_3 = c_5 / h⁴`, which is what
/// a sample evaluates (no division by `h` per sample). A test checks it against scipy's matrix.
#[derive(Clone, Copy)]
struct Dense<const N: usize> {
    r: [SVector<f64, N>; 4],
}

impl<const N: usize> Dense<N> {
    #[inline(always)]
    fn new(
        h: f64,
        y_old: &SVector<f64, N>,
        y_new: &SVector<f64, N>,
        k: &[SVector<f64, N>; 7],
    ) -> Self {
        let delta = y_new - y_old;
        let c3 = k[0] * h - delta;
        let c4 = delta - k[6] * h - c3;
        let mut d = SVector::<f64, N>::zeros();
        for (kj, dj) in k.iter().zip(D.iter()) {
            if *dj != 0.0 {
                d += kj * *dj;
            }
        }
        // c_5 / h = d; divide the rest by the powers of h.
        let inv_h = 1.0 / h;
        let inv_h2 = inv_h * inv_h;
        Dense {
            r: [
                k[0],
                (c4 - c3) * inv_h2 + d * inv_h,
                -(c4 * (inv_h2 * inv_h) + d * (2.0 * inv_h2)),
                d * (inv_h2 * inv_h),
            ],
        }
    }

    #[inline(always)]
    fn at(&self, t_old: f64, y_old: &SVector<f64, N>, t: f64) -> SVector<f64, N> {
        let (r, s) = (&self.r, t - t_old);
        y_old + (((r[3] * s + r[2]) * s + r[1]) * s + r[0]) * s
    }
}

/// The output grid `t0, t0 + dt, ...` up to and including `t_end`.
#[derive(Debug, Clone, Copy)]
struct OutputGrid {
    t0: f64,
    dt: f64,
    t_end: f64,
    next: usize,
    count: usize,
}

impl OutputGrid {
    fn new(t0: f64, t_end: f64, dt: f64) -> Self {
        let span = (t_end - t0) / dt;
        let mut count = (span + 1e-9).floor() as usize + 1;
        if t0 + (count - 1) as f64 * dt < t_end - 1e-9 * dt {
            count += 1;
        }
        OutputGrid {
            t0,
            dt,
            t_end,
            next: 0,
            count,
        }
    }
    /// `t0 + k dt`, not clamped at the end time (monotone in `k`).
    #[inline]
    fn unclamped(&self, k: usize) -> f64 {
        // (k <= count fits an i64, whose conversion is one instruction.)
        self.t0 + k as i64 as f64 * self.dt
    }
    #[inline]
    fn time(&self, k: usize) -> f64 {
        let tk = self.unclamped(k);
        if tk > self.t_end {
            self.t_end
        } else {
            tk
        }
    }
    /// The next sample time not after `t`, if any remains.
    fn take_until(&mut self, t: f64) -> Option<f64> {
        if self.next < self.count {
            let tk = self.time(self.next);
            if tk <= t {
                self.next += 1;
                return Some(tk);
            }
        }
        None
    }
}

/// Number of samples on the grid `t0, t0 + dt, ..., t_end` that [`solve`] emits.
///
/// ```
/// assert_eq!(qvm_core::ode::output_len(0.0, 4.0, 0.001), 4001);
/// assert_eq!(qvm_core::ode::output_len(0.0, 1.0, 0.3), 5);
/// ```
pub fn output_len(t0: f64, t_end: f64, dt: f64) -> usize {
    OutputGrid::new(t0, t_end, dt).count
}

/// One accepted step with its stages, for dense output.
struct Step<'k, const N: usize> {
    t_old: f64,
    h: f64,
    t_new: f64,
    y_old: SVector<f64, N>,
    y_new: SVector<f64, N>,
    k: &'k [SVector<f64, N>; 7],
    /// The interpolant's coefficients, computed on first use.
    dense: std::cell::OnceCell<Dense<N>>,
}

impl<const N: usize> Step<'_, N> {
    /// The interpolant's coefficients, computed afresh.
    #[inline(always)]
    fn new_coefficients(&self) -> Dense<N> {
        Dense::new(self.h, &self.y_old, &self.y_new, self.k)
    }

    #[inline]
    fn coefficients(&self) -> &Dense<N> {
        self.dense.get_or_init(|| self.new_coefficients())
    }

    /// The interpolating polynomial at `t`.
    #[inline]
    fn dense(&self, t: f64) -> SVector<f64, N> {
        self.coefficients().at(self.t_old, &self.y_old, t)
    }

    /// The solution at `t` inside the step: the polynomial, but the step's own solution at its
    /// end.
    #[inline]
    fn at(&self, t: f64) -> SVector<f64, N> {
        if t == self.t_new {
            self.y_new
        } else {
            self.dense(t)
        }
    }
}

/// Hairer's starting-step rule, as scipy's `select_initial_step` (order 4, one evaluation).
#[allow(clippy::too_many_arguments)]
fn initial_step<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    mode: S::Mode,
    t0: f64,
    y0: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    t_bound: f64,
    opts: &SolverOptions,
) -> f64 {
    let interval = (t_bound - t0).abs();
    let scale = y0.map(|v| opts.atol + v.abs() * opts.rtol);
    let d0 = rms_norm(&y0.component_div(&scale));
    let d1 = rms_norm(&f0.component_div(&scale));
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    let h0 = h0.min(interval);
    let y1 = y0 + f0 * h0;
    let f1 = sys.rhs(t0 + h0, &y1, mode);
    let d2 = rms_norm(&(f1 - f0).component_div(&scale)) / h0;
    let h1 = if d1 <= 1e-15 && d2 <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / d1.max(d2)).powf(1.0 / 5.0)
    };
    (100.0 * h0).min(h1).min(interval).min(opts.max_step)
}

/// Locate where `g` turns negative in `(a, b]`, given `g(a) > 0 > g(b)`; returns the right end
/// of the final bracket (a point just past the crossing).
fn locate(mut a: f64, mut ga: f64, mut b: f64, mut gb: f64, g: &mut dyn FnMut(f64) -> f64) -> f64 {
    // Illinois variant of regula falsi, with bisection when it stalls.
    let mut side = 0i8;
    for _ in 0..200 {
        if b - a <= 4.0 * f64::EPSILON * a.abs().max(b.abs()).max(1e-300) {
            break;
        }
        let mut m = (a * gb - b * ga) / (gb - ga);
        if !(m > a && m < b) {
            m = 0.5 * (a + b);
        }
        let gm = g(m);
        if gm > 0.0 {
            a = m;
            ga = gm;
            if side == 1 {
                gb *= 0.5;
            }
            side = 1;
        } else {
            b = m;
            gb = gm;
            if side == -1 {
                ga *= 0.5;
            }
            side = -1;
        }
    }
    b
}

/// Integrate `sys` from `(t0, y0)` to `t_end`, calling `sink(t, y, mode)` on the output grid
/// `t0, t0 + dt_out, ..., t_end` (from the dense output). `breakpoints` are instants where the
/// right-hand side is not smooth; steps land on them exactly when
/// [`SolverOptions::use_breakpoints`] is set. The sink returns `false` to stop the run.
///
/// Invalid settings are an `Err`; a numerical failure is `Ok` with a failed
/// [`SolverReport::status`] after the samples up to that point have been emitted.
#[allow(clippy::too_many_arguments)]
pub fn solve<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    t0: f64,
    t_end: f64,
    y0: SVector<f64, N>,
    opts: &SolverOptions,
    dt_out: f64,
    breakpoints: &[f64],
    sink: &mut Sink<'_, N, S::Mode>,
) -> Result<SolverReport<N, S::Mode>> {
    solve_to(
        sys,
        t0,
        t_end,
        y0,
        opts,
        dt_out,
        breakpoints,
        &mut Callback(sink),
    )
}

/// [`solve`] with the samples going to an [`Output`].
#[allow(clippy::too_many_arguments)]
pub fn solve_to<S, O, const N: usize>(
    sys: &S,
    t0: f64,
    t_end: f64,
    y0: SVector<f64, N>,
    opts: &SolverOptions,
    dt_out: f64,
    breakpoints: &[f64],
    sink: &mut O,
) -> Result<SolverReport<N, S::Mode>>
where
    S: OdeSystem<N>,
    O: Output<N, S::Mode>,
{
    let opts = opts.validated()?;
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
    require_each("y0", y0.as_slice(), require_finite)?;
    if let Some(h) = opts.first_step {
        if h > t_end - t0 {
            return Err(QvmError::invalid(
                "first_step",
                h,
                "must not exceed the integration interval",
            ));
        }
    }
    let mut bps: Vec<f64> = if opts.use_breakpoints {
        breakpoints
            .iter()
            .copied()
            .filter(|b| b.is_finite() && *b > t0 && *b < t_end)
            .collect()
    } else {
        Vec::new()
    };
    bps.sort_by(f64::total_cmp);
    bps.dedup();
    let mut next_bp = 0usize;

    let mut grid = OutputGrid::new(t0, t_end, dt_out);
    let mut t = t0;
    let mut y = y0;
    let mut mode = sys.initial_mode(t0, &y0);
    let mut stats = SolverStats::default();
    let mut f = sys.rhs(t, &y, mode);
    stats.nfev += 1;
    let mut h_abs = match opts.first_step {
        Some(h) => h,
        None => {
            stats.nfev += 1;
            initial_step(sys, mode, t, &y, &f, t_end, &opts)
        }
    };
    let mut report = SolverReport {
        status: SolverStatus::Success,
        t,
        y,
        mode,
        stats,
        quadrature: 0.0,
        transitions: Vec::new(),
        crossings: Vec::new(),
        monitor_negative_at_start: false,
    };
    let monitor_start = sys.monitor(t, &y, mode);
    let has_monitor = monitor_start.is_some();
    let mut monitor_prev = monitor_start.unwrap_or(0.0);
    report.monitor_negative_at_start = monitor_prev < 0.0;
    let mut monitor_negative = report.monitor_negative_at_start;
    let mut quadrature = 0.0;
    let mut err_prev = 1e-4_f64;
    let mut zero_length_events = 0usize;
    let mut status = SolverStatus::Success;

    if let Some(t_first) = grid.take_until(t) {
        if !sink.sample(t_first, &y, mode) {
            status = SolverStatus::Interrupted { t };
        }
    }

    'outer: while status.is_success() && t < t_end {
        if stats.naccept >= opts.max_steps {
            status = SolverStatus::TooManySteps {
                t,
                max_steps: opts.max_steps,
            };
            break;
        }
        let stop = bps.get(next_bp).copied().unwrap_or(t_end);
        let min_step = 10.0 * (t.next_up() - t).abs();
        h_abs = h_abs.min(opts.max_step).max(min_step);
        let mut rejected = false;
        let mut k = [SVector::<f64, N>::zeros(); 7];
        let mut stage_y = [SVector::<f64, N>::zeros(); 6];
        let mut stage_g = [0.0f64; 6];
        let mut monitor_end = 0.0f64;
        let (t_new, h, y_new, f_new, err_squared) = loop {
            if h_abs < min_step {
                status = SolverStatus::StepSizeUnderflow { t };
                break 'outer;
            }
            let mut t_new = t + h_abs;
            if t_new > stop {
                t_new = stop;
            }
            let h = t_new - t;
            h_abs = h.abs();
            k[0] = f;
            stage_y[0] = y;
            // The stage times and the end, and the system's input there, all ahead of the
            // stages.
            let mut times = [t_new; 6];
            for s in 1..6 {
                times[s - 1] = t + C[s] * h;
            }
            let mut inputs = [0.0; 6];
            sys.inputs(&times, &mut inputs);
            for s in 1..6 {
                stage_y[s] = advance(&y, h, &k[..s], &A[s][..s]);
                let (ts, input) = (times[s - 1], inputs[s - 1]);
                if has_monitor {
                    (k[s], stage_g[s]) = sys.rhs_monitor_input(ts, &stage_y[s], mode, input);
                } else {
                    k[s] = sys.rhs_input(ts, &stage_y[s], mode, input);
                }
            }
            let y_new = advance(&y, h, &k[..6], &B);
            // h over the error scale, computed while the last stage is evaluated.
            let h_over_scale = y.zip_map(&y_new, |a, b| {
                h / (opts.atol + a.abs().max(b.abs()) * opts.rtol)
            });
            let f_new = if has_monitor {
                let (f_new, g_new) = sys.rhs_monitor_input(t_new, &y_new, mode, inputs[5]);
                monitor_end = g_new;
                f_new
            } else {
                sys.rhs_input(t_new, &y_new, mode, inputs[5])
            };
            k[6] = f_new;
            stats.nfev += 6;
            let mut e = SVector::<f64, N>::zeros();
            for (kj, ej) in k.iter().zip(E.iter()) {
                e += kj * *ej;
            }
            // The squared norm decides (‖err‖ < 1 as ‖err‖² < 1), and the integral controller
            // takes its factor from the square, so no square root delays the next step.
            let err_squared = mean_square(&e.component_mul(&h_over_scale));
            if err_squared < 1.0 {
                break (t_new, h, y_new, f_new, err_squared);
            }
            stats.nreject += 1;
            let shrink = match opts.controller {
                StepController::Integral => integral_factor(err_squared),
                StepController::ProportionalIntegral { beta } => {
                    SAFETY * err_squared.sqrt().powf(-(0.2 - 0.75 * beta))
                }
            };
            // NaN (a non-finite trial) shrinks by the minimum factor.
            h_abs *= if shrink.is_nan() {
                MIN_FACTOR
            } else {
                shrink.max(MIN_FACTOR)
            };
            rejected = true;
        };
        stats.naccept += 1;
        let mut factor = match opts.controller {
            StepController::Integral => {
                if err_squared == 0.0 {
                    MAX_FACTOR
                } else {
                    integral_factor(err_squared).min(MAX_FACTOR)
                }
            }
            StepController::ProportionalIntegral { beta } => {
                let err = err_squared.sqrt();
                let fac = SAFETY * err.powf(-(0.2 - 0.75 * beta)) * err_prev.powf(beta);
                err_prev = err.max(1e-4);
                if fac.is_finite() {
                    fac.clamp(MIN_FACTOR / 2.0, MAX_FACTOR)
                } else {
                    MAX_FACTOR
                }
            }
        };
        if rejected {
            factor = factor.min(1.0);
        }
        h_abs *= factor;

        let step = Step {
            t_old: t,
            h,
            t_new,
            y_old: y,
            y_new,
            k: &k,
            dense: std::cell::OnceCell::new(),
        };

        // Guard: has the mode's region been left during this step?
        // Each guard is checked at the quarter points of the step, so that a brief excursion is
        // not missed; the earliest crossing wins.
        let mut event: Option<(f64, usize)> = None;
        let guarded = if sys.has_guards(mode) { MAX_GUARDS } else { 0 };
        for which in 0..guarded {
            let Some(g_start) = sys.guard(t, &y, mode, which) else {
                continue;
            };
            let mut g = |tau: f64| {
                let yt = step.at(tau);
                sys.guard(tau, &yt, mode, which).unwrap_or(1.0)
            };
            let mut prev = (t, g_start);
            for j in 1..=4 {
                let tau = if j == 4 {
                    t_new
                } else {
                    t + h * j as f64 / 4.0
                };
                if event.is_some_and(|(te, _)| prev.0 >= te) {
                    break;
                }
                let g_tau = g(tau);
                if g_tau < 0.0 {
                    let left = if prev.1 > 0.0 {
                        Some(prev)
                    } else {
                        // Right after a restart the guard starts at (rounding) zero.
                        (1..16)
                            .map(|i| prev.0 + (tau - prev.0) * i as f64 / 16.0)
                            .map(|s| (s, g(s)))
                            .find(|(_, v)| *v > 0.0)
                    };
                    let te = match left {
                        Some((a, ga)) => locate(a, ga, tau, g_tau, &mut g),
                        None => prev.0,
                    };
                    if event.is_none_or(|(best, _)| te < best) {
                        event = Some((te, which));
                    }
                    break;
                }
                prev = (tau, g_tau);
            }
        }
        let event_time = event.map(|(te, _)| te);

        let t_reached = event_time.unwrap_or(t_new);
        // Samples and monitor crossings on (t, t_reached].
        let stopped = sink.step_samples(
            &mut GridTimes {
                grid: &mut grid,
                until: t_reached,
            },
            &Interpolant { step: &step },
            mode,
        );
        if let Some(ts) = stopped {
            status = SolverStatus::Interrupted { t: ts };
        }
        if has_monitor && t_reached > t {
            let g_reached = if t_reached == t_new {
                monitor_end
            } else {
                sys.monitor(t_reached, &step.dense(t_reached), mode)
                    .unwrap_or(0.0)
            };
            // Probes: the interior stages (approximate values, confirmed on the dense output
            // before they count), then the exact value where the step ends. Nothing to look
            // into when every probe keeps the current sign.
            let same = |g: f64| (g < 0.0) == monitor_negative;
            let quiet = same(g_reached) && stage_g[1..5].iter().all(|&g| same(g));
            if quiet {
                monitor_prev = g_reached;
            } else {
                let mut probes = [(0.0, 0.0, false); 5];
                let mut n_probes = 0;
                for s in 1..5 {
                    let tau = t + C[s] * h;
                    if tau < t_reached {
                        probes[n_probes] = (tau, stage_g[s], false);
                        n_probes += 1;
                    }
                }
                probes[n_probes] = (t_reached, g_reached, true);
                locate_monitor(
                    sys,
                    &step,
                    mode,
                    (t, monitor_prev),
                    &probes[..=n_probes],
                    &mut monitor_negative,
                    &mut report.crossings,
                );
                monitor_prev = g_reached;
            }
        }

        match event_time {
            Some(te) => {
                let y_event = step.at(te);
                if te > t {
                    quadrature += gauss_quadrature(sys, &step, mode, t, te, &mut stats);
                }
                if te - t <= 16.0 * f64::EPSILON * t.abs().max(1.0) {
                    zero_length_events += 1;
                    if zero_length_events > MAX_ZERO_LENGTH_EVENTS {
                        status = SolverStatus::Zeno { t: te };
                        t = te;
                        y = y_event;
                        break;
                    }
                } else {
                    zero_length_events = 0;
                }
                let probe = if te > t {
                    y_event
                } else {
                    step.dense(t + h / 16.0)
                };
                let which = event.map_or(0, |(_, w)| w);
                let new_mode = sys.transition(te, &probe, mode, which);
                report.transitions.push(Transition {
                    t: te,
                    from: mode,
                    to: new_mode,
                });
                mode = new_mode;
                t = te;
                y = sys.project(te, &y_event, mode);
                if has_monitor {
                    monitor_prev = sys.monitor(t, &y, mode).unwrap_or(0.0);
                }
                f = sys.rhs(t, &y, mode);
                stats.nfev += 1;
                if t >= stop && next_bp < bps.len() && stop < t_end {
                    next_bp += 1;
                }
            }
            None => {
                for (i, ki) in k.iter().take(6).enumerate() {
                    if B[i] != 0.0 {
                        quadrature += h * B[i] * sys.integrand(t + C[i] * h, &stage_y[i], ki, mode);
                    }
                }
                zero_length_events = 0;
                t = t_new;
                y = y_new;
                f = f_new;
                if t_new == stop && stop < t_end {
                    next_bp += 1;
                    // The right-hand side may change at a breakpoint: start afresh from it.
                    f = sys.rhs(t, &y, mode);
                    stats.nfev += 1;
                }
            }
        }
        let magnitude = y.amax();
        if magnitude.is_nan() || magnitude > opts.divergence_limit {
            status = SolverStatus::Diverged { t, magnitude };
        }
    }

    report.status = status;
    report.t = t;
    report.y = y;
    report.mode = mode;
    report.stats = stats;
    report.quadrature = quadrature;
    Ok(report)
}

/// 3-point Gauss-Legendre quadrature of the integrand over `[a, b]` inside one step (used for a
/// step cut short at an event, where the method's own weights do not apply).
fn gauss_quadrature<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    step: &Step<'_, N>,
    mode: S::Mode,
    a: f64,
    b: f64,
    stats: &mut SolverStats,
) -> f64 {
    let half = 0.5 * (b - a);
    let mid = 0.5 * (a + b);
    let x = (3.0f64 / 5.0).sqrt();
    [(-x, 5.0 / 9.0), (0.0, 8.0 / 9.0), (x, 5.0 / 9.0)]
        .iter()
        .map(|&(xi, wi)| {
            let tau = mid + half * xi;
            let yt = step.dense(tau);
            let dy = sys.rhs(tau, &yt, mode);
            stats.nfev += 1;
            wi * half * sys.integrand(tau, &yt, &dy, mode)
        })
        .sum()
}

/// Find sign changes of the monitor after `start`, probing it at `probes` `(time, value,
/// exact)` in increasing time. An inexact probe (a stage value) whose sign differs from the
/// current one is confirmed on the dense output first; each confirmed change is bracketed by
/// the last point of the current sign and located.
fn locate_monitor<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    step: &Step<'_, N>,
    mode: S::Mode,
    start: (f64, f64),
    probes: &[(f64, f64, bool)],
    negative: &mut bool,
    out: &mut Vec<Crossing>,
) {
    let mut g = |tau: f64| sys.monitor(tau, &step.dense(tau), mode).unwrap_or(0.0);
    let mut left = start;
    for &(tau, value, exact) in probes {
        if (value < 0.0) == *negative {
            continue;
        }
        let g_tau = if exact { value } else { g(tau) };
        if (g_tau < 0.0) == *negative {
            continue;
        }
        let tc = if *negative {
            let mut flipped = |s: f64| -g(s);
            locate(
                left.0,
                (-left.1).max(f64::MIN_POSITIVE),
                tau,
                -g_tau,
                &mut flipped,
            )
        } else {
            locate(left.0, left.1.max(f64::MIN_POSITIVE), tau, g_tau, &mut g)
        };
        *negative = g_tau < 0.0;
        out.push(Crossing {
            t: tc,
            downward: *negative,
        });
        left = (tau, g_tau);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// scipy's `RK45.P`: `y(t_old + θ h) = y_old + h K^T P [θ, θ², θ³, θ⁴]`.
    const P: [[f64; 4]; 7] = [
        [
            1.0,
            -8048581381.0 / 2820520608.0,
            8663915743.0 / 2820520608.0,
            -12715105075.0 / 11282082432.0,
        ],
        [0.0, 0.0, 0.0, 0.0],
        [
            0.0,
            131558114200.0 / 32700410799.0,
            -68118460800.0 / 10900136933.0,
            87487479700.0 / 32700410799.0,
        ],
        [
            0.0,
            -1754552775.0 / 470086768.0,
            14199869525.0 / 1410260304.0,
            -10690763975.0 / 1880347072.0,
        ],
        [
            0.0,
            127303824393.0 / 49829197408.0,
            -318862633887.0 / 49829197408.0,
            701980252875.0 / 199316789632.0,
        ],
        [
            0.0,
            -282668133.0 / 205662961.0,
            2019193451.0 / 616988883.0,
            -1453857185.0 / 822651844.0,
        ],
        [
            0.0,
            40617522.0 / 29380423.0,
            -110615467.0 / 29380423.0,
            69997945.0 / 29380423.0,
        ],
    ];

    #[test]
    fn dense_output_is_scipys_quartic() {
        // Arbitrary stages (the identity holds for any, given y_new from the weights B).
        let mut seed = 7u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for _ in 0..50 {
            let k: [SVector<f64, 3>; 7] = std::array::from_fn(|_| SVector::from_fn(|_, _| rnd()));
            let y_old = SVector::<f64, 3>::from_fn(|_, _| rnd());
            let (t_old, h) = (1.5 + rnd(), 0.01 + 0.1 * rnd().abs());
            let y_new = y_old
                + k.iter()
                    .zip(B)
                    .fold(SVector::zeros(), |s, (kj, b)| s + kj * b)
                    * h;
            let dense = Dense::new(h, &y_old, &y_new, &k);
            for theta in [0.0f64, 0.1, 0.25, 0.5, 0.77, 0.9, 1.0] {
                let mut q = SVector::<f64, 3>::zeros();
                for (kj, pj) in k.iter().zip(P) {
                    let p: f64 = (0..4).map(|i| pj[i] * theta.powi(i as i32 + 1)).sum();
                    q += kj * p;
                }
                let scipy = y_old + q * h;
                let ours = dense.at(t_old, &y_old, t_old + theta * h);
                assert!(
                    (ours - scipy).amax() < 1e-14,
                    "θ = {theta}: {ours} vs {scipy}"
                );
            }
            assert_eq!(dense.at(t_old, &y_old, t_old), y_old);
        }
    }

    #[test]
    fn fill_sets_the_samples_the_iterator_gives() {
        // Steps of uneven length across grids whose last point is on the grid or clamped at
        // the end time (0.95 on a 0.1 grid), landing on grid points and on the end time, with
        // and without enough room for the step's samples.
        let k: [SVector<f64, 2>; 7] =
            std::array::from_fn(|j| SVector::from([0.3 * j as f64 - 1.0, 0.5 - 0.2 * j as f64]));
        for (t_end, dt) in [(1.0, 0.1), (0.95, 0.1), (0.3, 0.001)] {
            for limit in [usize::MAX, 3, 1, 0] {
                let mut ours = OutputGrid::new(0.0, t_end, dt);
                let mut reference = ours;
                let (mut t, mut y) = (0.0, SVector::from([0.25, -1.5]));
                let mut i = 0;
                while t < t_end {
                    let h = [0.07, 0.13, 0.3 - t, 0.021][i % 4].max(1e-3);
                    i += 1;
                    let t_new = (t + h).min(t_end);
                    let y_new = y + k[0] * (t_new - t);
                    let step = Step {
                        t_old: t,
                        h: t_new - t,
                        t_new,
                        y_old: y,
                        y_new,
                        k: &k,
                        dense: std::cell::OnceCell::new(),
                    };
                    let mut got = Vec::new();
                    let (set, left_out) = GridTimes {
                        grid: &mut ours,
                        until: t_new,
                    }
                    .fill(&Interpolant { step: &step }, limit, |j, t, y| {
                        got.push((j, t, *y))
                    });
                    let mut times = GridTimes {
                        grid: &mut reference,
                        until: t_new,
                    };
                    let want: Vec<_> = times
                        .by_ref()
                        .take(limit)
                        .enumerate()
                        .map(|(j, t)| (j, t, step.at(t)))
                        .collect();
                    let want_left_out = times.next();
                    assert_eq!(
                        got, want,
                        "t_end {t_end}, dt {dt}, limit {limit}, step to {t_new}"
                    );
                    assert_eq!((set, left_out), (want.len(), want_left_out));
                    assert_eq!(ours.next, reference.next);
                    (t, y) = (t_new, y_new);
                }
                if limit == usize::MAX {
                    assert_eq!(ours.next, ours.count, "every point was set");
                }
            }
        }
    }
}
