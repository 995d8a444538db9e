//! Hooke-Jeeves pattern search with box bounds.
//!
//! From a base point `x_k`, an *exploratory move* tries `x_i ± step_i` along each coordinate in
//! turn and keeps every improvement. If the exploration improves on the base, the result becomes
//! the new base `x_{k+1}` and a *pattern move* jumps to `x_{k+1} + (x_{k+1} - x_k)`, followed by
//! another exploration there; otherwise the steps shrink. Every trial point is projected onto the
//! bounds. The search stops when the improvement between two successive base points falls below
//! `f_tol` (the paper's 1e-9), when every step is below `step_tol` times its variable's range, or
//! at an iteration or evaluation cap. A non-finite objective value counts as worse than any
//! finite one and is never accepted.

use crate::error::{require_each, require_positive, QvmError, Result};

/// Settings of [`hooke_jeeves`].
///
/// ```
/// let o = qvm_core::optimize::HookeJeevesOptions::default();
/// assert_eq!((o.shrink, o.f_tol), (0.5, 1e-9));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct HookeJeevesOptions {
    /// Initial step per variable; a tenth of each variable's range when `None`.
    pub initial_step: Option<Vec<f64>>,
    /// Factor by which the steps shrink after a failed exploration, in (0, 1).
    pub shrink: f64,
    /// Stop when the improvement between successive base points is below this.
    pub f_tol: f64,
    /// Stop when every step is below `step_tol` times its variable's range.
    pub step_tol: f64,
    /// Largest number of iterations (base moves plus step shrinks).
    pub max_iterations: usize,
    /// Largest number of objective evaluations.
    pub max_evaluations: usize,
    /// Keep every base point in [`OptimResult::history`].
    pub record_history: bool,
}

impl Default for HookeJeevesOptions {
    fn default() -> Self {
        HookeJeevesOptions {
            initial_step: None,
            shrink: 0.5,
            f_tol: 1e-9,
            step_tol: 1e-6,
            max_iterations: 10_000,
            max_evaluations: 100_000,
            record_history: false,
        }
    }
}

/// Why the search stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    /// The improvement between successive base points fell below `f_tol`.
    FunctionTolerance,
    /// Every step fell below `step_tol` of its range.
    StepTolerance,
    /// The iteration cap was reached.
    MaxIterations,
    /// The evaluation cap was reached.
    MaxEvaluations,
}

impl StopReason {
    /// A short machine-readable name (`f_tol`, `step_tol`, `max_iterations`, `max_evaluations`).
    pub fn name(self) -> &'static str {
        match self {
            StopReason::FunctionTolerance => "f_tol",
            StopReason::StepTolerance => "step_tol",
            StopReason::MaxIterations => "max_iterations",
            StopReason::MaxEvaluations => "max_evaluations",
        }
    }

    /// A sentence for people.
    pub fn message(self) -> &'static str {
        match self {
            StopReason::FunctionTolerance => {
                "the improvement between successive base points fell below f_tol"
            }
            StopReason::StepTolerance => "every step fell below step_tol of its range",
            StopReason::MaxIterations => "the iteration cap was reached",
            StopReason::MaxEvaluations => "the evaluation cap was reached",
        }
    }

    /// Whether the search converged (a tolerance, not a cap, stopped it).
    pub fn converged(self) -> bool {
        matches!(
            self,
            StopReason::FunctionTolerance | StopReason::StepTolerance
        )
    }
}

/// One base point of the search.
#[derive(Debug, Clone, PartialEq)]
pub struct Iteration {
    /// Iteration number (0 for the start).
    pub iteration: usize,
    /// The base point.
    pub x: Vec<f64>,
    /// Its objective value.
    pub f: f64,
    /// The current steps.
    pub step: Vec<f64>,
    /// Evaluations so far.
    pub evaluations: usize,
}

/// The outcome of a search.
#[derive(Debug, Clone, PartialEq)]
pub struct OptimResult {
    /// The best point found.
    pub x: Vec<f64>,
    /// Its objective value.
    pub f: f64,
    /// Iterations (base moves plus step shrinks).
    pub iterations: usize,
    /// Objective evaluations.
    pub evaluations: usize,
    /// Evaluations that returned a non-finite value.
    pub non_finite_evaluations: usize,
    /// Why it stopped.
    pub stop: StopReason,
    /// The base points, when requested (the start first).
    pub history: Vec<Iteration>,
}

/// Box bounds `lower <= x <= upper`.
///
/// ```
/// let b = qvm_core::optimize::Bounds::new(vec![0.0, 0.0], vec![5000.0, 2800.0]).unwrap();
/// assert_eq!(b.project(&[6000.0, -1.0]), vec![5000.0, 0.0]);
/// assert!(qvm_core::optimize::Bounds::new(vec![1.0], vec![0.0]).is_err());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Bounds {
    lower: Vec<f64>,
    upper: Vec<f64>,
}

impl Bounds {
    /// Finite bounds with `lower < upper` per variable.
    pub fn new(lower: Vec<f64>, upper: Vec<f64>) -> Result<Self> {
        if lower.len() != upper.len() || lower.is_empty() {
            return Err(QvmError::Inconsistent {
                field: "bounds".into(),
                reason: format!(
                    "need one (lower, upper) pair per variable, got {} lower and {} upper",
                    lower.len(),
                    upper.len()
                ),
            });
        }
        for (i, (l, u)) in lower.iter().zip(&upper).enumerate() {
            if !(l.is_finite() && u.is_finite() && l < u) {
                return Err(QvmError::Inconsistent {
                    field: format!("bounds[{i}]"),
                    reason: format!("need finite lower < upper, got ({l}, {u})"),
                });
            }
        }
        Ok(Bounds { lower, upper })
    }

    /// Number of variables.
    pub fn len(&self) -> usize {
        self.lower.len()
    }

    /// Always false: bounds have at least one variable.
    pub fn is_empty(&self) -> bool {
        self.lower.is_empty()
    }

    /// Lower bounds.
    pub fn lower(&self) -> &[f64] {
        &self.lower
    }

    /// Upper bounds.
    pub fn upper(&self) -> &[f64] {
        &self.upper
    }

    /// The nearest point inside the box.
    pub fn project(&self, x: &[f64]) -> Vec<f64> {
        x.iter()
            .zip(self.lower.iter().zip(&self.upper))
            .map(|(v, (l, u))| v.clamp(*l, *u))
            .collect()
    }

    /// Whether `x` lies inside the box.
    pub fn contains(&self, x: &[f64]) -> bool {
        x.len() == self.len()
            && x.iter()
                .zip(self.lower.iter().zip(&self.upper))
                .all(|(v, (l, u))| *v >= *l && *v <= *u)
    }
}

struct Counter<'f> {
    f: &'f mut dyn FnMut(&[f64]) -> f64,
    evaluations: usize,
    non_finite: usize,
}

impl Counter<'_> {
    fn eval(&mut self, x: &[f64]) -> f64 {
        self.evaluations += 1;
        let v = (self.f)(x);
        if v.is_finite() {
            v
        } else {
            self.non_finite += 1;
            f64::INFINITY
        }
    }
}

/// Exploratory move around `x` (value `fx`): returns the best point found and its value.
fn explore(
    counter: &mut Counter<'_>,
    bounds: &Bounds,
    mut x: Vec<f64>,
    mut fx: f64,
    step: &[f64],
    max_evaluations: usize,
) -> (Vec<f64>, f64) {
    for i in 0..x.len() {
        for dir in [1.0, -1.0] {
            if counter.evaluations >= max_evaluations {
                return (x, fx);
            }
            let trial_value = (x[i] + dir * step[i]).clamp(bounds.lower[i], bounds.upper[i]);
            if trial_value == x[i] {
                continue;
            }
            let mut trial = x.clone();
            trial[i] = trial_value;
            let ft = counter.eval(&trial);
            if ft < fx {
                x = trial;
                fx = ft;
                break;
            }
        }
    }
    (x, fx)
}

/// Minimise `f` over `bounds` from `x0` by Hooke-Jeeves pattern search. `observer` sees every
/// base point (the start as iteration 0).
///
/// ```
/// use qvm_core::optimize::{hooke_jeeves, Bounds, HookeJeevesOptions};
/// let bounds = Bounds::new(vec![-5.0, -5.0], vec![5.0, 5.0]).unwrap();
/// let mut sphere = |x: &[f64]| (x[0] - 1.0).powi(2) + (x[1] + 2.0).powi(2);
/// let r = hooke_jeeves(&mut sphere, &[4.0, 4.0], &bounds, &HookeJeevesOptions::default(), None).unwrap();
/// assert!((r.x[0] - 1.0).abs() < 1e-4 && (r.x[1] + 2.0).abs() < 1e-4);
/// ```
pub fn hooke_jeeves(
    f: &mut dyn FnMut(&[f64]) -> f64,
    x0: &[f64],
    bounds: &Bounds,
    opts: &HookeJeevesOptions,
    mut observer: Option<&mut dyn FnMut(&Iteration)>,
) -> Result<OptimResult> {
    if x0.len() != bounds.len() {
        return Err(QvmError::Inconsistent {
            field: "start".into(),
            reason: format!(
                "has {} values but the bounds have {} variables",
                x0.len(),
                bounds.len()
            ),
        });
    }
    for (i, v) in x0.iter().enumerate() {
        if !v.is_finite() || *v < bounds.lower[i] || *v > bounds.upper[i] {
            return Err(QvmError::invalid(
                &format!("start[{i}]"),
                *v,
                &format!(
                    "must lie within the bounds [{}, {}]",
                    bounds.lower[i], bounds.upper[i]
                ),
            ));
        }
    }
    if !(opts.shrink > 0.0 && opts.shrink < 1.0) {
        return Err(QvmError::invalid(
            "shrink",
            opts.shrink,
            "must be in (0, 1)",
        ));
    }
    require_positive("f_tol", opts.f_tol)?;
    require_positive("step_tol", opts.step_tol)?;
    let range: Vec<f64> = bounds
        .lower
        .iter()
        .zip(&bounds.upper)
        .map(|(l, u)| u - l)
        .collect();
    let mut step = match &opts.initial_step {
        Some(s) => {
            if s.len() != x0.len() {
                return Err(QvmError::Inconsistent {
                    field: "initial_step".into(),
                    reason: format!("needs {} values, got {}", x0.len(), s.len()),
                });
            }
            require_each("initial_step", s, require_positive)?;
            s.clone()
        }
        None => range.iter().map(|r| r / 10.0).collect(),
    };

    let mut counter = Counter {
        f,
        evaluations: 0,
        non_finite: 0,
    };
    let mut base = x0.to_vec();
    let mut f_base = counter.eval(&base);
    let mut iterations = 0usize;
    let mut history = Vec::new();
    let mut record = |it: usize,
                      x: &[f64],
                      fx: f64,
                      step: &[f64],
                      evals: usize,
                      history: &mut Vec<Iteration>| {
        let entry = Iteration {
            iteration: it,
            x: x.to_vec(),
            f: fx,
            step: step.to_vec(),
            evaluations: evals,
        };
        if let Some(obs) = observer.as_deref_mut() {
            obs(&entry);
        }
        if opts.record_history {
            history.push(entry);
        }
    };
    record(0, &base, f_base, &step, counter.evaluations, &mut history);

    let stop = 'search: loop {
        if iterations >= opts.max_iterations {
            break StopReason::MaxIterations;
        }
        if counter.evaluations >= opts.max_evaluations {
            break StopReason::MaxEvaluations;
        }
        let (mut x_new, mut f_new) = explore(
            &mut counter,
            bounds,
            base.clone(),
            f_base,
            &step,
            opts.max_evaluations,
        );
        if f_new < f_base {
            // Base moves with pattern moves for as long as they keep improving.
            loop {
                let improvement = f_base - f_new;
                let previous = std::mem::replace(&mut base, x_new);
                f_base = f_new;
                iterations += 1;
                record(
                    iterations,
                    &base,
                    f_base,
                    &step,
                    counter.evaluations,
                    &mut history,
                );
                if improvement < opts.f_tol {
                    break 'search StopReason::FunctionTolerance;
                }
                if iterations >= opts.max_iterations {
                    break 'search StopReason::MaxIterations;
                }
                if counter.evaluations >= opts.max_evaluations {
                    break 'search StopReason::MaxEvaluations;
                }
                let pattern: Vec<f64> = base
                    .iter()
                    .zip(&previous)
                    .map(|(b, p)| 2.0 * b - p)
                    .collect();
                let pattern = bounds.project(&pattern);
                let f_pattern = counter.eval(&pattern);
                let (x_e, f_e) = explore(
                    &mut counter,
                    bounds,
                    pattern,
                    f_pattern,
                    &step,
                    opts.max_evaluations,
                );
                if f_e < f_base {
                    x_new = x_e;
                    f_new = f_e;
                } else {
                    break;
                }
            }
        } else {
            for s in step.iter_mut() {
                *s *= opts.shrink;
            }
            iterations += 1;
            record(
                iterations,
                &base,
                f_base,
                &step,
                counter.evaluations,
                &mut history,
            );
            if step.iter().zip(&range).all(|(s, r)| *s < opts.step_tol * r) {
                break StopReason::StepTolerance;
            }
        }
    };

    Ok(OptimResult {
        x: base,
        f: f_base,
        iterations,
        evaluations: counter.evaluations,
        non_finite_evaluations: counter.non_finite,
        stop,
        history,
    })
}
