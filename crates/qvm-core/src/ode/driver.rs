//! The integration loop: trial steps, acceptance, events, samples and the quadrature.

use super::controller::ControllerState;
use super::dense::Interpolant;
use super::events::{earliest_guard_crossing, MonitorTracker, ZenoGuard};
use super::lanes::Real;
use super::output::{Callback, GridTimes, Output, OutputGrid, Sink};
use super::problem::Problem;
use super::tableau::{A, B, C, E};
use super::*;
use crate::error::Result;
use nalgebra::SVector;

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

/// The mean square of `x`'s components, summed in their order.
pub(super) fn mean_square<const N: usize>(x: &SVector<f64, N>) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>() / N as f64
}

/// `h` over the error scale `atol + rtol max(|a|, |b|)` of a component that goes from `a` to
/// `b`, in one lane or several.
#[inline(always)]
pub(super) fn error_weight<T: Real>(h: T, a: T, b: T, opts: &SolverOptions) -> T {
    h / (T::splat(opts.atol) + a.abs().max(b.abs()) * T::splat(opts.rtol))
}

/// A trial's five interior stage times and its end, `t + c_s h` and `t_new`, in one lane or
/// several.
#[inline(always)]
pub(super) fn stage_times<T: Real>(t: T, h: T, t_new: T) -> [T; 6] {
    let mut times = [t_new; 6];
    for s in 1..6 {
        times[s - 1] = t + T::splat(C[s]) * h;
    }
    times
}

/// Whether a trial with squared error norm `err_squared` passes (NaN does not).
#[inline(always)]
pub(super) fn passes(err_squared: f64) -> bool {
    err_squared < 1.0
}

fn rms_norm<const N: usize>(x: &SVector<f64, N>) -> f64 {
    mean_square(x).sqrt()
}

/// Hairer's starting-step rule, as scipy's `select_initial_step` (order 4, one evaluation),
/// from `(t0, y0)` with derivative `f0` in `mode`.
pub(super) fn initial_step<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    mode: S::Mode,
    (t0, y0, f0): (f64, &SVector<f64, N>, &SVector<f64, N>),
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

/// Integrate `sys` over `problem`, calling `sink(t, y, mode)` on the output grid
/// `t0, t0 + dt_out, ..., t_end` (from the dense output). The sink returns `false` to stop the
/// run.
///
/// Invalid settings are an `Err`; a numerical failure is `Ok` with a failed
/// [`SolverReport::status`] after the samples up to that point have been emitted.
pub fn solve<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    problem: &Problem<'_, N>,
    opts: &SolverOptions,
    sink: &mut Sink<'_, N, S::Mode>,
) -> Result<SolverReport<N, S::Mode>> {
    solve_to(sys, problem, opts, &mut Callback(sink))
}

/// [`solve`] with the samples going to an [`Output`].
pub fn solve_to<S, O, const N: usize>(
    sys: &S,
    problem: &Problem<'_, N>,
    opts: &SolverOptions,
    sink: &mut O,
) -> Result<SolverReport<N, S::Mode>>
where
    S: OdeSystem<N>,
    O: Output<N, S::Mode>,
{
    let opts = opts.validated()?;
    problem.check(&opts)?;
    if opts.method == super::Method::Rodas4 {
        return super::rosenbrock::solve_to(sys, problem, &opts, sink);
    }
    let mut run = Run::begin(sys, problem, &opts, sink);
    while run.running() {
        run.step(sys, &opts, sink);
    }
    Ok(run.end(sink))
}

/// The state of a run between accepted steps.
pub(super) struct Run<const N: usize, M> {
    pub(super) t: f64,
    pub(super) y: SVector<f64, N>,
    /// The derivative at `(t, y)` (the next step's first stage).
    pub(super) f: SVector<f64, N>,
    pub(super) mode: M,
    /// The proposed size of the next step.
    h_abs: f64,
    t_end: f64,
    bps: Vec<f64>,
    next_bp: usize,
    grid: OutputGrid,
    pub(super) stats: SolverStats,
    transitions: Vec<Transition<M>>,
    pub(super) monitor: MonitorTracker,
    controller: ControllerState,
    zeno: ZenoGuard,
    quadrature: f64,
    pub(super) status: SolverStatus,
}

impl<const N: usize, M: Copy + PartialEq + std::fmt::Debug> Run<N, M> {
    /// The run at its start, with its first sample taken.
    pub(super) fn begin<S, O>(
        sys: &S,
        problem: &Problem<'_, N>,
        opts: &SolverOptions,
        sink: &mut O,
    ) -> Self
    where
        S: OdeSystem<N, Mode = M>,
        O: Output<N, M>,
    {
        let mut run = Run::start(sys, problem, opts);
        if let Some(t_first) = run.grid.take_until(run.t) {
            if !sink.sample(t_first, &run.y, run.mode) {
                run.status = SolverStatus::Interrupted { t: run.t };
            }
        }
        run
    }

    /// Whether the run goes on: it has not failed and not reached its end.
    #[inline(always)]
    pub(super) fn running(&self) -> bool {
        self.status.is_success() && self.t < self.t_end
    }

    /// The run's report, after its last sample.
    pub(super) fn end<O: Output<N, M>>(mut self, sink: &mut O) -> SolverReport<N, M> {
        // An event at the end time leaves the last sample, taken in the mode that begins there.
        if self.status.is_success() {
            if let Some(t_last) = self.grid.take_until(self.t) {
                if !sink.sample(t_last, &self.y, self.mode) {
                    self.status = SolverStatus::Interrupted { t: self.t };
                }
            }
        }
        self.report()
    }

    /// The run at its start: the initial mode, derivative and step size.
    fn start<S: OdeSystem<N, Mode = M>>(
        sys: &S,
        problem: &Problem<'_, N>,
        opts: &SolverOptions,
    ) -> Self {
        let (t, y) = (problem.t0, problem.y0);
        let mode = sys.initial_mode(t, &y);
        let mut stats = SolverStats::default();
        let f = sys.rhs(t, &y, mode);
        stats.nfev += 1;
        let h_abs = match opts.first_step {
            Some(h) => h,
            None => {
                stats.nfev += 1;
                initial_step(sys, mode, (t, &y, &f), problem.t_end, opts)
            }
        };
        Self {
            t,
            y,
            f,
            mode,
            h_abs,
            t_end: problem.t_end,
            bps: problem.breakpoints_inside(opts),
            next_bp: 0,
            grid: OutputGrid::new(t, problem.t_end, problem.dt_out),
            stats,
            transitions: Vec::new(),
            monitor: MonitorTracker::start(sys, t, &y, mode),
            controller: ControllerState::new(opts.controller),
            zeno: ZenoGuard::default(),
            quadrature: 0.0,
            status: SolverStatus::Success,
        }
    }

    /// One accepted step: its samples, then the event it meets (a restart) or its end; a
    /// failure sets the status.
    #[inline(always)]
    fn step<S, O>(&mut self, sys: &S, opts: &SolverOptions, sink: &mut O)
    where
        S: OdeSystem<N, Mode = M>,
        O: Output<N, M>,
    {
        let Some(begun) = self.begin_step(opts) else {
            return;
        };
        // The stages live here, in the step, so that nothing copies them.
        let mut k = [SVector::<f64, N>::zeros(); 7];
        let mut stage_y = [SVector::<f64, N>::zeros(); 6];
        let mut stage_g = [0.0f64; 6];
        let Some(trial) = self.trial(sys, opts, begun, (&mut k, &mut stage_y, &mut stage_g)) else {
            self.status = SolverStatus::StepSizeUnderflow { t: self.t };
            return;
        };
        self.finish_step(sys, opts, sink, trial, (&k, &stage_y, &stage_g), begun.stop);
    }

    /// Before a step's trials: `None` (with the status set) when the step budget is spent, else
    /// the point no step passes and the smallest step, with the proposed size clamped to them.
    #[inline(always)]
    pub(super) fn begin_step(&mut self, opts: &SolverOptions) -> Option<Begun> {
        if self.stats.naccept >= opts.max_steps {
            self.status = SolverStatus::TooManySteps {
                t: self.t,
                max_steps: opts.max_steps,
            };
            return None;
        }
        let stop = self.bps.get(self.next_bp).copied().unwrap_or(self.t_end);
        let min_step = 10.0 * (self.t.next_up() - self.t).abs();
        self.h_abs = self.h_abs.min(opts.max_step).max(min_step);
        Some(Begun {
            stop,
            min_step,
            rejected: false,
        })
    }

    /// The next trial's end and signed size from the proposed size, or `None` when it has
    /// underflowed.
    #[inline(always)]
    pub(super) fn attempt(&mut self, begun: &Begun) -> Option<(f64, f64)> {
        if self.h_abs < begun.min_step {
            return None;
        }
        let mut t_new = self.t + self.h_abs;
        if t_new > begun.stop {
            t_new = begun.stop;
        }
        let h = t_new - self.t;
        self.h_abs = h.abs();
        Some((t_new, h))
    }

    /// A trial with squared error norm `err_squared` failed: shrink the step.
    #[inline(always)]
    pub(super) fn reject(&mut self, begun: &mut Begun, err_squared: f64) {
        self.stats.nreject += 1;
        self.h_abs *= self.controller.reject_factor(err_squared);
        begun.rejected = true;
    }

    /// The accepted `trial` with its stages: the next step size, the samples, then the event it
    /// meets (a restart) or its end.
    #[inline(always)]
    pub(super) fn finish_step<S, O>(
        &mut self,
        sys: &S,
        opts: &SolverOptions,
        sink: &mut O,
        trial: Trial<N>,
        (k, stage_y, stage_g): (&[SVector<f64, N>; 7], &[SVector<f64, N>; 6], &[f64; 6]),
        stop: f64,
    ) where
        S: OdeSystem<N, Mode = M>,
        O: Output<N, M>,
    {
        self.stats.naccept += 1;
        self.h_abs *= self
            .controller
            .accept_factor(trial.err_squared, trial.rejected);
        let step = Interpolant {
            t_old: self.t,
            h: trial.h,
            t_new: trial.t_new,
            y_old: self.y,
            y_new: trial.y_new,
            k,
            dense: std::cell::OnceCell::new(),
        };
        let grace = std::mem::take(&mut self.zeno.grace);
        let event = earliest_guard_crossing(sys, &step, self.mode, grace);
        let t_reached = event.map_or(trial.t_new, |(te, _)| te);
        // Samples on (t, t_reached], or (t, te) before an event: a sample at the event's
        // instant shows the mode that begins there (a sampled controller's new force).
        let until = event.map_or(trial.t_new, |(te, _)| te.next_down());
        let mut times = GridTimes {
            grid: &mut self.grid,
            until,
        };
        if let Some(ts) = sink.step_samples(&mut times, &step, self.mode) {
            self.status = SolverStatus::Interrupted { t: ts };
        }
        let (t_old, mode) = (self.t, self.mode);
        self.monitor
            .after_step(sys, &step, mode, t_reached, stage_g, trial.monitor_end);
        match event {
            Some((te, which)) => {
                if !self.restart(sys, &step, (te, which), stop) {
                    return;
                }
            }
            None => {
                step_quadrature(
                    sys,
                    (t_old, trial.h),
                    (k, stage_y),
                    mode,
                    &mut self.quadrature,
                );
                self.zeno.step_completed();
                (self.t, self.y, self.f) = (trial.t_new, trial.y_new, trial.f_new);
                if trial.t_new == stop && stop < self.t_end {
                    self.next_bp += 1;
                    // The right-hand side may change at a breakpoint: start afresh from it.
                    self.f = sys.rhs(self.t, &self.y, self.mode);
                    self.stats.nfev += 1;
                }
            }
        }
        let magnitude = self.y.amax();
        if magnitude.is_nan() || magnitude > opts.divergence_limit {
            self.status = SolverStatus::Diverged {
                t: self.t,
                magnitude,
            };
        }
    }

    /// Ends the step at guard `which`'s crossing `te` and restarts in the mode the system
    /// picks there; `false` when the restarts pile up at one instant (Zeno), which ends the run.
    fn restart<S: OdeSystem<N, Mode = M>>(
        &mut self,
        sys: &S,
        step: &Interpolant<'_, N>,
        (te, which): (f64, S::Guard),
        stop: f64,
    ) -> bool {
        let (t, mode) = (self.t, self.mode);
        let y_event = step.at(te);
        if te > t {
            self.quadrature += gauss_quadrature(sys, step, mode, t, te, &mut self.stats);
        }
        let guard = sys
            .guard_instant(mode, which)
            .is_none()
            .then(|| S::GUARDS.iter().position(|g| *g == which))
            .flatten();
        if self.zeno.restart_is_zeno(t, te, guard) {
            self.status = SolverStatus::Zeno { t: te };
            (self.t, self.y) = (te, y_event);
            return false;
        }
        if let Some(from) = self.zeno.chatter() {
            self.status = SolverStatus::Chattering {
                from,
                t: te,
                steps: super::events::MAX_CHATTER_STEPS,
            };
            (self.t, self.y) = (te, y_event);
            return false;
        }
        // The mode after the crossing, read just after it; where restarts pile up there, the
        // fields of the modes agree to rounding and only the trial step's end tells them apart.
        let unresolved = te <= t && self.zeno.unresolved();
        let probe = if te > t {
            y_event
        } else if unresolved {
            step.y_new
        } else {
            step.dense(t + step.h / 16.0)
        };
        let new_mode = sys.transition(te, &probe, mode, which);
        self.zeno.grace = unresolved;
        self.transitions.push(Transition {
            t: te,
            from: mode,
            to: new_mode,
        });
        self.mode = new_mode;
        self.t = te;
        self.y = sys.project(te, &y_event, new_mode);
        self.monitor.restart(sys, te, &self.y, new_mode);
        self.f = sys.rhs(te, &self.y, new_mode);
        self.stats.nfev += 1;
        if te >= stop && self.next_bp < self.bps.len() && stop < self.t_end {
            self.next_bp += 1;
        }
        true
    }

    /// Trial steps from the run's `(t, y)` with derivative `f` until one passes the error test
    /// (`None` when the step size underflows). `h_abs` comes in as the proposed size and leaves
    /// as the size of the accepted step; no step passes `begun.stop`.
    #[inline(always)]
    fn trial<S: OdeSystem<N, Mode = M>>(
        &mut self,
        sys: &S,
        opts: &SolverOptions,
        mut begun: Begun,
        (k, stage_y, stage_g): Stages<'_, N>,
    ) -> Option<Trial<N>> {
        let has_monitor = self.monitor.active();
        let mut monitor_end = 0.0f64;
        loop {
            let (t_new, h) = self.attempt(&begun)?;
            let (t, y, f, mode) = (self.t, &self.y, &self.f, self.mode);
            k[0] = *f;
            stage_y[0] = *y;
            // The stage times and the end, and the system's input there, all ahead of the stages.
            let times = stage_times(t, h, t_new);
            let mut inputs = [0.0; 6];
            sys.inputs(&times, &mut inputs);
            for s in 1..6 {
                stage_y[s] = advance(y, h, &k[..s], &A[s][..s]);
                let (ts, input) = (times[s - 1], inputs[s - 1]);
                if has_monitor {
                    (k[s], stage_g[s]) = sys.derivative(ts, &stage_y[s], mode, input);
                } else {
                    k[s] = sys.derivative(ts, &stage_y[s], mode, input).0;
                }
            }
            let y_new = advance(y, h, &k[..6], &B);
            // h over the error scale, computed while the last stage is evaluated.
            let h_over_scale = y.zip_map(&y_new, |a, b| error_weight(h, a, b, opts));
            let f_new = if has_monitor {
                let (f_new, g_new) = sys.derivative(t_new, &y_new, mode, inputs[5]);
                monitor_end = g_new;
                f_new
            } else {
                sys.derivative(t_new, &y_new, mode, inputs[5]).0
            };
            k[6] = f_new;
            self.stats.nfev += 6;
            let mut e = SVector::<f64, N>::zeros();
            for (kj, ej) in k.iter().zip(E.iter()) {
                e += kj * *ej;
            }
            // The squared norm decides (‖err‖ < 1 as ‖err‖² < 1), and the integral controller
            // takes its factor from the square, so no square root delays the next step.
            let err_squared = mean_square(&e.component_mul(&h_over_scale));
            if passes(err_squared) {
                return Some(Trial {
                    t_new,
                    h,
                    y_new,
                    f_new,
                    monitor_end,
                    err_squared,
                    rejected: begun.rejected,
                });
            }
            self.reject(&mut begun, err_squared);
        }
    }

    fn report(self) -> SolverReport<N, M> {
        SolverReport {
            status: self.status,
            t: self.t,
            y: self.y,
            mode: self.mode,
            stats: self.stats,
            quadrature: self.quadrature,
            transitions: self.transitions,
            monitor_negative_at_start: self.monitor.negative_at_start,
            crossings: self.monitor.crossings,
        }
    }
}

/// Adds the quadrature over a whole step `(t, h)` to `sum`, term by term, with the method's own
/// weights at its stages.
#[inline(always)]
fn step_quadrature<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    (t, h): (f64, f64),
    (k, stage_y): (&[SVector<f64, N>; 7], &[SVector<f64, N>; 6]),
    mode: S::Mode,
    sum: &mut f64,
) {
    for (i, ki) in k.iter().take(6).enumerate() {
        if B[i] != 0.0 {
            *sum += h * B[i] * sys.integrand(t + C[i] * h, &stage_y[i], ki, mode);
        }
    }
}

/// An accepted trial step: its end, error and the monitor's value there.
pub(super) struct Trial<const N: usize> {
    pub(super) t_new: f64,
    pub(super) h: f64,
    pub(super) y_new: SVector<f64, N>,
    pub(super) f_new: SVector<f64, N>,
    pub(super) monitor_end: f64,
    pub(super) err_squared: f64,
    pub(super) rejected: bool,
}

/// A step under way: the point no trial passes, the smallest step, and whether a trial was
/// rejected.
#[derive(Clone, Copy)]
pub(super) struct Begun {
    pub(super) stop: f64,
    min_step: f64,
    rejected: bool,
}

impl Begun {
    /// Whether a trial of this step was rejected.
    pub(super) fn rejected(&self) -> bool {
        self.rejected
    }
}

/// A trial step's stage derivatives, stage states and the monitor's values there, filled in
/// place (the caller keeps them for the dense output and the quadrature).
type Stages<'s, const N: usize> = (
    &'s mut [SVector<f64, N>; 7],
    &'s mut [SVector<f64, N>; 6],
    &'s mut [f64; 6],
);

/// 3-point Gauss-Legendre quadrature of the integrand over `[a, b]` inside one step (used for a
/// step cut short at an event, where the method's own weights do not apply).
fn gauss_quadrature<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    step: &Interpolant<'_, N>,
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
