//! Projected L-BFGS in a box (the two-metric projection method, Bertsekas 1982): the
//! quasi-Newton step on the variables that are free, none on those held at a bound by their
//! gradient, and an Armijo backtracking along the projected path.
//!
//! Written here rather than taken from a crate: the Rust L-BFGS-B crates wrap the 1997 Fortran
//! or C code (unmaintained since 2016 and 2023) or are single-release ports, and argmin's
//! L-BFGS takes no bounds. Thousands of variables with cheap exact gradients need nothing more.

use super::Bounds;
use std::collections::VecDeque;

/// Settings of [`projected_lbfgs`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LbfgsOptions {
    /// Correction pairs kept.
    pub memory: usize,
    /// Stop when the projected gradient's largest entry is at most this.
    pub pg_tol: f64,
    /// Stop when an iteration lowers `f` by less than this times `max(|f|, 1)`.
    pub f_tol: f64,
    /// The most iterations.
    pub max_iterations: usize,
}

impl Default for LbfgsOptions {
    fn default() -> Self {
        LbfgsOptions {
            memory: 10,
            pg_tol: 1e-9,
            f_tol: 1e-12,
            max_iterations: 500,
        }
    }
}

/// What [`projected_lbfgs`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct LbfgsResult {
    /// The best point.
    pub x: Vec<f64>,
    /// Its value.
    pub f: f64,
    /// Iterations taken.
    pub iterations: usize,
    /// Value-and-gradient evaluations.
    pub evaluations: usize,
    /// The projected gradient's largest entry at `x`.
    pub projected_gradient: f64,
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// The largest entry of the projected gradient `P(x - g) - x`.
fn projected_gradient(x: &[f64], g: &[f64], b: &Bounds) -> f64 {
    x.iter()
        .zip(g)
        .enumerate()
        .map(|(i, (&xi, &gi))| ((xi - gi).clamp(b.lower()[i], b.upper()[i]) - xi).abs())
        .fold(0.0, f64::max)
}

/// Minimise `fg` (value and gradient) over `bounds` from `x0`.
///
/// ```
/// use qvm_core::optimize::{projected_lbfgs, Bounds, LbfgsOptions};
/// // (x - 2)^2 + 10 (y + 1)^2 in [0, 1] x [0, 1]: the corner (1, 0).
/// let mut fg = |x: &[f64], g: &mut [f64]| {
///     g[0] = 2.0 * (x[0] - 2.0);
///     g[1] = 20.0 * (x[1] + 1.0);
///     (x[0] - 2.0).powi(2) + 10.0 * (x[1] + 1.0).powi(2)
/// };
/// let b = Bounds::new(vec![0.0, 0.0], vec![1.0, 1.0]).unwrap();
/// let r = projected_lbfgs(&mut fg, &[0.5, 0.5], &b, &LbfgsOptions::default());
/// assert_eq!(r.x, vec![1.0, 0.0]);
/// ```
pub fn projected_lbfgs(
    fg: &mut dyn FnMut(&[f64], &mut [f64]) -> f64,
    x0: &[f64],
    bounds: &Bounds,
    opts: &LbfgsOptions,
) -> LbfgsResult {
    let n = x0.len();
    let mut x = bounds.project(x0);
    let mut g = vec![0.0; n];
    let mut f = fg(&x, &mut g);
    let mut evaluations = 1;
    let mut pairs: VecDeque<(Vec<f64>, Vec<f64>, f64)> = VecDeque::new();
    let (lo, hi) = (bounds.lower(), bounds.upper());
    let mut iterations = 0;
    let (mut x_new, mut g_new) = (vec![0.0; n], vec![0.0; n]);
    while iterations < opts.max_iterations && f.is_finite() {
        if projected_gradient(&x, &g, bounds) <= opts.pg_tol {
            break;
        }
        iterations += 1;
        // Held: at a bound with the gradient pushing outwards.
        let held: Vec<bool> = (0..n)
            .map(|i| (x[i] <= lo[i] && g[i] > 0.0) || (x[i] >= hi[i] && g[i] < 0.0))
            .collect();
        let mut d: Vec<f64> = (0..n).map(|i| if held[i] { 0.0 } else { -g[i] }).collect();
        // The two-loop recursion on the free variables.
        let mut alphas = Vec::with_capacity(pairs.len());
        for (s, y, rho) in pairs.iter().rev() {
            let a = rho
                * (0..n)
                    .filter(|&i| !held[i])
                    .map(|i| s[i] * d[i])
                    .sum::<f64>();
            for i in (0..n).filter(|&i| !held[i]) {
                d[i] -= a * y[i];
            }
            alphas.push(a);
        }
        if let Some((s, y, _)) = pairs.back() {
            let gamma = dot(s, y) / dot(y, y);
            d.iter_mut().for_each(|v| *v *= gamma);
        }
        for ((s, y, rho), a) in pairs.iter().zip(alphas.iter().rev()) {
            let b = rho
                * (0..n)
                    .filter(|&i| !held[i])
                    .map(|i| y[i] * d[i])
                    .sum::<f64>();
            for i in (0..n).filter(|&i| !held[i]) {
                d[i] += (a - b) * s[i];
            }
        }
        if dot(&d, &g) >= 0.0 {
            pairs.clear();
            d = (0..n).map(|i| if held[i] { 0.0 } else { -g[i] }).collect();
        }
        // Armijo along the projected path, from the full step.
        let mut step = 1.0;
        let mut accepted = false;
        for _ in 0..40 {
            for i in 0..n {
                x_new[i] = (x[i] + step * d[i]).clamp(lo[i], hi[i]);
            }
            let f_new = fg(&x_new, &mut g_new);
            evaluations += 1;
            let moved: Vec<f64> = (0..n).map(|i| x_new[i] - x[i]).collect();
            if f_new.is_finite() && f_new <= f + 1e-4 * dot(&g, &moved) {
                accepted = true;
                let y: Vec<f64> = (0..n).map(|i| g_new[i] - g[i]).collect();
                let sy = dot(&moved, &y);
                if sy > 1e-12 * dot(&moved, &moved).sqrt() * dot(&y, &y).sqrt() {
                    if pairs.len() == opts.memory {
                        pairs.pop_front();
                    }
                    pairs.push_back((moved, y, 1.0 / sy));
                }
                let decrease = f - f_new;
                std::mem::swap(&mut x, &mut x_new);
                std::mem::swap(&mut g, &mut g_new);
                f = f_new;
                if decrease <= opts.f_tol * f.abs().max(1.0) {
                    return LbfgsResult {
                        projected_gradient: projected_gradient(&x, &g, bounds),
                        x,
                        f,
                        iterations,
                        evaluations,
                    };
                }
                break;
            }
            step *= 0.5;
        }
        if !accepted {
            break;
        }
    }
    LbfgsResult {
        projected_gradient: projected_gradient(&x, &g, bounds),
        x,
        f,
        iterations,
        evaluations,
    }
}
