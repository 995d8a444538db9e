//! The integration loop: trial steps, acceptance, events, samples and the quadrature.

use super::controller::ControllerState;
use super::dense::Interpolant;
use super::events::{earliest_guard_crossing, MonitorTracker, ZenoGuard};
use super::output::{Callback, GridTimes, Output, OutputGrid, Sink};
use super::tableau::{A, B, C, E};
use super::*;
use crate::error::{require_each, require_finite, require_positive, QvmError, Result};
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

fn mean_square<const N: usize>(x: &SVector<f64, N>) -> f64 {
    x.iter().map(|v| v * v).sum::<f64>() / N as f64
}

fn rms_norm<const N: usize>(x: &SVector<f64, N>) -> f64 {
    mean_square(x).sqrt()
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
    check_run(t0, t_end, dt_out, &y0, &opts)?;
    let bps = breakpoints_inside(breakpoints, t0, t_end, &opts);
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
    let mut transitions = Vec::new();
    let mut monitor = MonitorTracker::start(sys, t, &y, mode);
    let mut controller = ControllerState::new(opts.controller);
    let mut zeno = ZenoGuard::default();
    let mut quadrature = 0.0;
    let mut status = SolverStatus::Success;

    if let Some(t_first) = grid.take_until(t) {
        if !sink.sample(t_first, &y, mode) {
            status = SolverStatus::Interrupted { t };
        }
    }

    while status.is_success() && t < t_end {
        if stats.naccept >= opts.max_steps {
            status = SolverStatus::TooManySteps {
                t,
                max_steps: opts.max_steps,
            };
            break;
        }
        let stop = bps.get(next_bp).copied().unwrap_or(t_end);
        // The stages live here, in the loop, so that nothing copies them.
        let mut k = [SVector::<f64, N>::zeros(); 7];
        let mut stage_y = [SVector::<f64, N>::zeros(); 6];
        let mut stage_g = [0.0f64; 6];
        let Some(trial) = trial_steps(
            sys,
            (t, &y, &f),
            mode,
            stop,
            &mut h_abs,
            &opts,
            &mut controller,
            monitor.active(),
            &mut stats,
            (&mut k, &mut stage_y, &mut stage_g),
        ) else {
            status = SolverStatus::StepSizeUnderflow { t };
            break;
        };
        stats.naccept += 1;
        h_abs *= controller.accept_factor(trial.err_squared, trial.rejected);
        let (t_new, h) = (trial.t_new, trial.h);
        let step = Interpolant {
            t_old: t,
            h,
            t_new,
            y_old: y,
            y_new: trial.y_new,
            k: &k,
            dense: std::cell::OnceCell::new(),
        };

        let event = earliest_guard_crossing(sys, &step, mode);
        let t_reached = event.map_or(t_new, |(te, _)| te);
        // Samples on (t, t_reached], or (t, te) before an event: a sample at the event's
        // instant shows the mode that begins there (a sampled controller's new force).
        let until = event.map_or(t_new, |(te, _)| te.next_down());
        let stopped = sink.step_samples(
            &mut GridTimes {
                grid: &mut grid,
                until,
            },
            &step,
            mode,
        );
        if let Some(ts) = stopped {
            status = SolverStatus::Interrupted { t: ts };
        }
        monitor.after_step(sys, &step, mode, t_reached, &stage_g, trial.monitor_end);

        match event {
            Some((te, which)) => {
                let y_event = step.at(te);
                if te > t {
                    quadrature += gauss_quadrature(sys, &step, mode, t, te, &mut stats);
                }
                if zeno.restart_is_zeno(t, te) {
                    status = SolverStatus::Zeno { t: te };
                    t = te;
                    y = y_event;
                    break;
                }
                let probe = if te > t {
                    y_event
                } else {
                    step.dense(t + h / 16.0)
                };
                let new_mode = sys.transition(te, &probe, mode, which);
                transitions.push(Transition {
                    t: te,
                    from: mode,
                    to: new_mode,
                });
                mode = new_mode;
                t = te;
                y = sys.project(te, &y_event, mode);
                monitor.restart(sys, t, &y, mode);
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
                zeno.step_completed();
                t = t_new;
                y = trial.y_new;
                f = trial.f_new;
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

    // An event at the end time leaves the last sample, taken in the mode that begins there.
    if status.is_success() {
        if let Some(t_last) = grid.take_until(t) {
            if !sink.sample(t_last, &y, mode) {
                status = SolverStatus::Interrupted { t };
            }
        }
    }

    Ok(SolverReport {
        status,
        t,
        y,
        mode,
        stats,
        quadrature,
        transitions,
        monitor_negative_at_start: monitor.negative_at_start,
        crossings: monitor.crossings,
    })
}

/// Checks the run's interval, output interval, initial state and first step.
fn check_run<const N: usize>(
    t0: f64,
    t_end: f64,
    dt_out: f64,
    y0: &SVector<f64, N>,
    opts: &SolverOptions,
) -> Result<()> {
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
    Ok(())
}

/// The breakpoints strictly inside `(t0, t_end)`, sorted and unique (none when the options
/// ignore breakpoints).
fn breakpoints_inside(breakpoints: &[f64], t0: f64, t_end: f64, opts: &SolverOptions) -> Vec<f64> {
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
    bps
}

/// An accepted trial step: its end, error and the monitor's value there.
struct Trial<const N: usize> {
    t_new: f64,
    h: f64,
    y_new: SVector<f64, N>,
    f_new: SVector<f64, N>,
    monitor_end: f64,
    err_squared: f64,
    rejected: bool,
}

/// A trial step's stage derivatives, stage states and the monitor's values there, filled in
/// place (the caller keeps them for the dense output and the quadrature).
type Stages<'s, const N: usize> = (
    &'s mut [SVector<f64, N>; 7],
    &'s mut [SVector<f64, N>; 6],
    &'s mut [f64; 6],
);

/// Trial steps from `(t, y)` with derivative `f` until one passes the error test (`None` when
/// the step size underflows). `h_abs` comes in as the proposed size and leaves as the size of
/// the accepted step; no step passes `stop`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn trial_steps<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    (t, y, f): (f64, &SVector<f64, N>, &SVector<f64, N>),
    mode: S::Mode,
    stop: f64,
    h_abs: &mut f64,
    opts: &SolverOptions,
    controller: &mut ControllerState,
    has_monitor: bool,
    stats: &mut SolverStats,
    (k, stage_y, stage_g): Stages<'_, N>,
) -> Option<Trial<N>> {
    let min_step = 10.0 * (t.next_up() - t).abs();
    *h_abs = h_abs.min(opts.max_step).max(min_step);
    let mut rejected = false;
    let mut monitor_end = 0.0f64;
    loop {
        if *h_abs < min_step {
            return None;
        }
        let mut t_new = t + *h_abs;
        if t_new > stop {
            t_new = stop;
        }
        let h = t_new - t;
        *h_abs = h.abs();
        k[0] = *f;
        stage_y[0] = *y;
        // The stage times and the end, and the system's input there, all ahead of the stages.
        let mut times = [t_new; 6];
        for s in 1..6 {
            times[s - 1] = t + C[s] * h;
        }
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
        let h_over_scale = y.zip_map(&y_new, |a, b| {
            h / (opts.atol + a.abs().max(b.abs()) * opts.rtol)
        });
        let f_new = if has_monitor {
            let (f_new, g_new) = sys.derivative(t_new, &y_new, mode, inputs[5]);
            monitor_end = g_new;
            f_new
        } else {
            sys.derivative(t_new, &y_new, mode, inputs[5]).0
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
            return Some(Trial {
                t_new,
                h,
                y_new,
                f_new,
                monitor_end,
                err_squared,
                rejected,
            });
        }
        stats.nreject += 1;
        *h_abs *= controller.reject_factor(err_squared);
        rejected = true;
    }
}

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
