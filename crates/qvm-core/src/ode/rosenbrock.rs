//! RODAS4, the L-stable, stiffly accurate Rosenbrock method of order 4(3) of Hairer and
//! Wanner (Solving ODEs II, §IV.7; the coefficients of their rodas.f), for stiff devices (the
//! MR damper's Bouc–Wen states): the exact Jacobian by forward differences each step, its time
//! derivative for the non-autonomous road. It lands on breakpoints and the output grid (cubic
//! Hermite dense output) and follows the monitor's sign (probed at quarters of each step); it
//! does not locate guards, and a system with guards is refused.

use super::output::OutputGrid;
use super::{Crossing, OdeSystem, Output, Problem, SolverOptions, SolverReport, SolverStats};
use super::{SolverStatus, Transition};
use crate::error::{QvmError, Result};
use nalgebra::{DMatrix, DVector, SMatrix, SVector};

/// The diagonal `γ`.
const GAMMA: f64 = 0.25;
/// The stage times `c_i`.
const C: [f64; 6] = [0.0, 0.386, 0.21, 0.63, 1.0, 1.0];
/// The time-derivative weights `d_i` (0 for the last two stages).
const D: [f64; 6] = [0.25, -0.1043, 0.1035, -0.0362, 0.0, 0.0];
/// `a_ij`: stage `i`'s state `y0 + Σ a_ij k_j`.
const A: [[f64; 5]; 6] = [
    [0.0; 5],
    [1.544, 0.0, 0.0, 0.0, 0.0],
    [0.9466785280815826, 0.2557011698983284, 0.0, 0.0, 0.0],
    [
        3.314825187068521,
        2.896124015972201,
        0.9986419139977817,
        0.0,
        0.0,
    ],
    [
        1.221224509226641,
        6.019134481288629,
        12.53708332932087,
        -0.687886036105895,
        0.0,
    ],
    [
        1.221224509226641,
        6.019134481288629,
        12.53708332932087,
        -0.687886036105895,
        1.0,
    ],
];
/// `c_ij`: stage `i`'s right-hand side `f + Σ c_ij k_j / h`.
const CK: [[f64; 5]; 6] = [
    [0.0; 5],
    [-5.6688, 0.0, 0.0, 0.0, 0.0],
    [-2.430093356833875, -0.2063599157091915, 0.0, 0.0, 0.0],
    [
        -0.1073529058151375,
        -9.594562251023355,
        -20.47028614809616,
        0.0,
        0.0,
    ],
    [
        7.496443313967647,
        -10.24680431464352,
        -33.99990352819905,
        11.7089089320616,
        0.0,
    ],
    [
        8.083246795921522,
        -7.981132988064893,
        -31.52159432874371,
        16.31930543123136,
        -6.058818238834054,
    ],
];

/// A step's cubic Hermite interpolant from its ends' states and derivatives.
struct Hermite<'a, const N: usize> {
    t: f64,
    h: f64,
    y0: &'a SVector<f64, N>,
    f0: &'a SVector<f64, N>,
    y1: &'a SVector<f64, N>,
    f1: &'a SVector<f64, N>,
}

impl<const N: usize> Hermite<'_, N> {
    fn at(&self, tau: f64) -> SVector<f64, N> {
        let s = (tau - self.t) / self.h;
        let (s2, s3) = (s * s, s * s * s);
        let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
        let h10 = s3 - 2.0 * s2 + s;
        let h01 = -2.0 * s3 + 3.0 * s2;
        let h11 = s3 - s2;
        self.y0 * h00 + self.f0 * (h10 * self.h) + self.y1 * h01 + self.f1 * (h11 * self.h)
    }
}

/// Solve `problem` for `sys` by RODAS4 (the options validated), samples to `sink`.
pub(super) fn solve_to<S, O, const N: usize>(
    sys: &S,
    problem: &Problem<'_, N>,
    opts: &SolverOptions,
    sink: &mut O,
) -> Result<SolverReport<N, S::Mode>>
where
    S: OdeSystem<N>,
    O: Output<N, S::Mode>,
{
    let (mut t, mut y) = (problem.t0, problem.y0);
    let mode = sys.initial_mode(t, &y);
    if !S::GUARDS.is_empty() && sys.has_guards(mode) {
        return Err(QvmError::Inconsistent {
            field: "method".into(),
            reason: format!(
                "{} does not locate events, and this run has them (a unilateral tire, end stops, a sampled controller or a switching device); use {}",
                super::Method::Rodas4.name(),
                super::Method::DormandPrince.name()
            ),
        });
    }
    let mut stats = SolverStats::default();
    let rhs = |t: f64, y: &SVector<f64, N>, stats: &mut SolverStats| {
        stats.nfev += 1;
        sys.rhs(t, y, mode)
    };
    let mut f = rhs(t, &y, &mut stats);
    let bps = problem.breakpoints_inside(opts);
    let mut next_bp = 0;
    let mut grid = OutputGrid::new(t, problem.t_end, problem.dt_out);
    let mut status = SolverStatus::Success;
    if let Some(t0) = grid.take_until(t) {
        if !sink.sample(t0, &y, mode) {
            status = SolverStatus::Interrupted { t };
        }
    }
    let monitor_start = sys.monitor(t, &y, mode);
    let mut negative = monitor_start.is_some_and(|g| g < 0.0);
    let mut crossings = Vec::new();
    let mut quadrature = 0.0;
    let mut h = match opts.first_step {
        Some(h) => h,
        None => {
            stats.nfev += 1;
            super::driver::initial_step(sys, mode, (t, &y, &f), problem.t_end, opts)
        }
    };
    let mut rejected = false;
    let mut jacobian: Option<(SMatrix<f64, N, N>, SVector<f64, N>)> = None;
    while status.is_success() && t < problem.t_end {
        if stats.naccept >= opts.max_steps {
            status = SolverStatus::TooManySteps {
                t,
                max_steps: opts.max_steps,
            };
            break;
        }
        let stop = bps.get(next_bp).copied().unwrap_or(problem.t_end);
        let min_step = 10.0 * (t.next_up() - t);
        h = h.min(opts.max_step).min(stop - t);
        // A step that would leave a sliver before the stop lands on it.
        if stop - (t + h) < 100.0 * min_step {
            h = stop - t;
        }
        if h < min_step {
            status = SolverStatus::StepSizeUnderflow { t };
            break;
        }
        // The Jacobian in y and in t, by forward differences (backward in t at a breakpoint),
        // once per point: a rejected step retries with it.
        let (jac, ft) = *jacobian.get_or_insert_with(|| {
            let mut jac = SMatrix::<f64, N, N>::zeros();
            for j in 0..N {
                let dj = f64::EPSILON.sqrt() * y[j].abs().max(1e-3);
                let mut yj = y;
                yj[j] += dj;
                let fj = rhs(t, &yj, &mut stats);
                jac.set_column(j, &((fj - f) / dj));
            }
            let dt = f64::EPSILON.sqrt() * t.abs().max(1e-3);
            let ft = if t + dt <= stop {
                (rhs(t + dt, &y, &mut stats) - f) / dt
            } else {
                (f - rhs(t - dt, &y, &mut stats)) / dt
            };
            (jac, ft)
        });
        let t_new = if h == stop - t { stop } else { t + h };
        // (A dynamic matrix: nalgebra's LU of a generic fixed size needs bounds the solver's
        // callers do not carry.)
        let lu = DMatrix::from_fn(N, N, |i, j| f64::from(i == j) / (GAMMA * h) - jac[(i, j)]).lu();
        let solve = |b: SVector<f64, N>| {
            lu.solve(&DVector::from_column_slice(b.as_slice()))
                .map(|x| SVector::<f64, N>::from_column_slice(x.as_slice()))
        };
        // The stages; the last one's solution is the error estimate.
        let mut k = [SVector::<f64, N>::zeros(); 6];
        let mut singular = false;
        for i in 0..6 {
            let mut yi = y;
            let mut carry = SVector::<f64, N>::zeros();
            for j in 0..i {
                yi += k[j] * A[i][j];
                carry += k[j] * CK[i][j];
            }
            let fi = if i == 0 {
                f
            } else {
                let ti = if C[i] == 1.0 { t_new } else { t + C[i] * h };
                rhs(ti, &yi, &mut stats)
            };
            match solve(fi + ft * (D[i] * h) + carry / h) {
                Some(ki) => k[i] = ki,
                None => {
                    singular = true;
                    break;
                }
            }
        }
        if singular {
            h *= 0.25;
            rejected = true;
            stats.nreject += 1;
            continue;
        }
        let mut y_new = y;
        for (kj, aj) in k.iter().zip(A[5]) {
            y_new += kj * aj;
        }
        y_new += k[5];
        let err = k[5];
        let mut sum = 0.0;
        for i in 0..N {
            let scale = opts.atol + opts.rtol * y[i].abs().max(y_new[i].abs());
            sum += (err[i] / scale).powi(2);
        }
        let norm = (sum / N as f64).sqrt();
        if norm.is_nan() || norm > 1.0 {
            stats.nreject += 1;
            h *= if norm.is_finite() {
                (0.9 * norm.powf(-0.25)).max(0.2)
            } else {
                0.25
            };
            rejected = true;
            continue;
        }
        stats.naccept += 1;
        let f_new = rhs(t_new, &y_new, &mut stats);
        let step = Hermite {
            t,
            h: t_new - t,
            y0: &y,
            f0: &f,
            y1: &y_new,
            f1: &f_new,
        };
        while let Some(ts) = grid.take_until(t_new) {
            if !sink.sample(ts, &step.at(ts), mode) {
                status = SolverStatus::Interrupted { t: ts };
                break;
            }
        }
        // The objective's integrand by two-point Gauss on the step's interpolant.
        let half = 0.5 * (t_new - t);
        for node in [-1.0 / 3f64.sqrt(), 1.0 / 3f64.sqrt()] {
            let tg = t + half * (1.0 + node);
            let yg = step.at(tg);
            let fg = rhs(tg, &yg, &mut stats);
            quadrature += half * sys.integrand(tg, &yg, &fg, mode);
        }
        // The monitor's sign changes: probed at quarters of the step (so that a brief excursion
        // inside a long step is seen), each located by bisection on the interpolant.
        if monitor_start.is_some() {
            let mut left = t;
            for q in 1..=4 {
                let tau = if q == 4 {
                    t_new
                } else {
                    t + 0.25 * q as f64 * (t_new - t)
                };
                let y_tau = if q == 4 { y_new } else { step.at(tau) };
                let g = sys.monitor(tau, &y_tau, mode).unwrap_or(0.0);
                if (g < 0.0) != negative {
                    let (mut a, mut b) = (left, tau);
                    for _ in 0..60 {
                        let m = 0.5 * (a + b);
                        let gm = sys.monitor(m, &step.at(m), mode).unwrap_or(0.0);
                        if (gm < 0.0) == negative {
                            a = m;
                        } else {
                            b = m;
                        }
                    }
                    negative = g < 0.0;
                    crossings.push(Crossing {
                        t: b,
                        downward: negative,
                    });
                }
                left = tau;
            }
        }
        let h_done = t_new - t;
        (t, y, f) = (t_new, y_new, f_new);
        jacobian = None;
        if t == stop && stop < problem.t_end {
            next_bp += 1;
            // The right-hand side may change at a breakpoint: start afresh from it.
            f = rhs(t, &y, &mut stats);
        }
        let magnitude = y.amax();
        if magnitude.is_nan() || magnitude > opts.divergence_limit {
            status = SolverStatus::Diverged { t, magnitude };
        }
        let grow = if rejected { 1.0 } else { 6.0 };
        h = h_done * (0.9 * norm.max(1e-12).powf(-0.25)).clamp(0.2, grow);
        rejected = false;
    }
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
        transitions: Vec::<Transition<S::Mode>>::new(),
        crossings,
        monitor_negative_at_start: monitor_start.is_some_and(|g| g < 0.0),
    })
}
