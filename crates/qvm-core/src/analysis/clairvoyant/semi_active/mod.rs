//! The clairvoyant semi-active optimum: the damping trajectory `c(t)` in `[c_min, c_max]`,
//! held over intervals of `dt`, that minimises the paper's objective on the linear plant with
//! the road known in advance, under the same travel, contact and force limits as the active
//! optimum. No damper in that range does better, up to the local optimality of a non-convex
//! problem (`D = -c v`), which starts from every causal law's own `c(t)` and from constants
//! make no worse than any of them.
//!
//! The plant is integrated by RK4 ([`super::damper_plant`]) with its exact discrete adjoint;
//! the limits enter an augmented Lagrangian whose inner problems projected L-BFGS solves in
//! the box. The result is replayed through the adaptive solver, and re-solved at `dt / 2`.

mod search;
mod starts;

use super::damper_plant::Damping;
use super::replay::Held;
use super::{Clairvoyant, ReplayRun};
use crate::error::{QvmError, Result};
use crate::model::{DamperBand, DamperRange, DamperSetting, ElementForm, Elements};
use crate::road::Road;
use rayon::prelude::*;
use search::{NodeLimits, Solver, POLISH, POLISHED, SCREEN, SCREEN_TOLERANCE};
pub use starts::law_damping;

/// A start of the search: a damping trajectory on the intervals, named.
#[derive(Debug, Clone, PartialEq)]
pub struct DampingStart {
    /// Where it comes from (a law's name, or `constant c_min`, ...).
    pub label: String,
    /// `c` on each interval, N s/m.
    pub damping: Vec<f64>,
}

/// What became of one start.
#[derive(Debug, Clone, PartialEq)]
pub struct StartOutcome {
    /// The start's label.
    pub label: String,
    /// The discrete objective of the start itself.
    pub f_start: f64,
    /// Its largest relative limit violation at the nodes.
    pub violation_start: f64,
    /// The objective its search reached.
    pub f: f64,
    /// The largest relative violation there.
    pub violation: f64,
}

/// The semi-active problem: the active problem's road, horizon, interval and limits, and the
/// damper's range.
#[derive(Debug, Clone, PartialEq)]
pub struct SemiActiveClairvoyant {
    /// Vehicle, `α`, road, horizon, interval and limits.
    pub problem: Clairvoyant,
    /// The damper's range (the vehicle's default where an end is not given).
    pub damper: DamperSetting,
    /// A measured band in place of the range: the damper gives any force between its softest
    /// and hardest curves.
    pub band: Option<std::sync::Arc<DamperBand>>,
    /// RK4 substeps per interval.
    pub substeps: usize,
    /// Starts besides the constants (and the library's laws, where `library_starts`).
    pub starts: Vec<DampingStart>,
    /// Start also from every variable-damper law of the library at its defaults.
    pub library_starts: bool,
    /// Re-solve at `dt / 2` from the optimum to measure the interval's effect.
    pub halve: bool,
}

impl Default for SemiActiveClairvoyant {
    fn default() -> Self {
        SemiActiveClairvoyant {
            problem: Clairvoyant::default(),
            damper: DamperSetting::default(),
            band: None,
            substeps: SemiActiveClairvoyant::DEFAULT_SUBSTEPS,
            starts: Vec::new(),
            library_starts: true,
            halve: true,
        }
    }
}

/// The semi-active optimum.
#[derive(Debug, Clone, PartialEq)]
pub struct SemiActiveOptimum {
    /// The node times, s.
    pub t: Vec<f64>,
    /// The road height at the nodes, m.
    pub road: Vec<f64>,
    /// The state `[z_s - z_u, ż_s, z_u - z_r, ż_u]` at the nodes.
    pub states: Vec<[f64; 4]>,
    /// The command held over each interval: `c` (N s/m) on a range, the share of the band
    /// (0 its softest curve, 1 its hardest) on a band.
    pub damping: Vec<f64>,
    /// The damper.
    pub damper: Damping,
    /// The optimal objective.
    pub f: f64,
    /// The travel bounds it respected.
    pub travel_limit: super::TravelBounds,
    /// The largest relative limit violation at the nodes.
    pub violation: f64,
    /// The start the optimum came from.
    pub best_start: String,
    /// Every start and what its search reached.
    pub starts: Vec<StartOutcome>,
    /// The library's laws that gave no start, each with why (its run failed).
    pub skipped_starts: Vec<String>,
    /// L-BFGS iterations over all starts.
    pub iterations: usize,
    /// `c(t)` replayed on the linear plant.
    pub linear_replay: ReplayRun,
    /// `c(t)` replayed on the non-linear elements.
    pub nonlinear_replay: ReplayRun,
    /// The objective re-solved at `dt / 2` from this optimum (`None` when not asked).
    pub halved_f: Option<f64>,
}

impl SemiActiveOptimum {
    /// The damper force on the body at node `k` with the command of interval `k`, N.
    pub fn force(&self, k: usize) -> f64 {
        let x = &self.states[k];
        -self
            .damper
            .force(x[1] - x[3], self.damping[k.min(self.damping.len() - 1)])
    }

    /// The damper's range (`None` on a band).
    pub fn range(&self) -> Option<DamperRange> {
        match self.damper {
            Damping::Range(r) => Some(r),
            Damping::Band { .. } => None,
        }
    }
}

impl SemiActiveClairvoyant {
    /// The default RK4 substeps per interval: at 1 ms and `c = 5 c_sh1` the step's error is
    /// below 1e-7 of the state per interval.
    pub const DEFAULT_SUBSTEPS: usize = 2;

    /// Solve the problem from every start and replay the best.
    pub fn solve(&self) -> Result<SemiActiveOptimum> {
        let p = &self.problem;
        let n = p.validated()?;
        if self.substeps == 0 {
            return Err(QvmError::invalid("substeps", 0.0, "must be at least 1"));
        }
        let damping = match &self.band {
            Some(band) if self.damper != DamperSetting::default() => {
                let field = if self.damper.c_min.is_some() {
                    "c_min"
                } else {
                    "c_max"
                };
                return Err(QvmError::Inconsistent {
                    field: field.into(),
                    reason: format!("sets a range; the damper is the measured band of {} tables (damper_tables), whose curves bound its force: leave {field} out", band.tables().len()),
                });
            }
            Some(band) => {
                band.refuse_levels("the optimum's command is the share of the band between its softest and hardest curves")?;
                Damping::of_band(band)
            }
            None => Damping::Range(self.damper.range(&p.vehicle)?),
        };
        let (lo, hi) = damping.bounds();
        let h = p.t_end / n as f64;
        let travel = p.travel_limit.bounds(|| p.passive_peak_travel(h))?;
        let limits = NodeLimits {
            travel,
            tire: p
                .contact
                .then(|| p.vehicle.static_tire_load() / p.vehicle.kt1),
            force: p.force_limit,
        };
        let mut starts = self.constant_starts(&damping, n);
        let mut skipped_starts = Vec::new();
        if self.library_starts {
            let (laws, skipped) = self.law_starts(&damping, h, n);
            starts.extend(laws);
            skipped_starts = skipped;
        }
        for s in &self.starts {
            if s.damping.len() != n {
                return Err(QvmError::Inconsistent {
                    field: "starts".into(),
                    reason: format!(
                        "the start '{}' has {} values; the problem has {n} intervals",
                        s.label,
                        s.damping.len()
                    ),
                });
            }
            starts.push(DampingStart {
                label: s.label.clone(),
                damping: s.damping.iter().map(|c| c.clamp(lo, hi)).collect(),
            });
        }
        let solver = Solver::new(p, (h, n), self.substeps, limits, damping.clone());
        let mut outcomes = Vec::with_capacity(starts.len());
        let mut screened = Vec::with_capacity(starts.len());
        let mut iterations = 0;
        // The starts are screened on all cores, each on its own; the results keep their order.
        let searched: Vec<_> = starts
            .par_iter()
            .map(|s| {
                (
                    solver.evaluate(&s.damping),
                    solver.search(&s.damping, SCREEN),
                )
            })
            .collect();
        for (s, ((f_start, violation_start), (c, f, violation, it))) in starts.iter().zip(searched)
        {
            iterations += it;
            outcomes.push(StartOutcome {
                label: s.label.clone(),
                f_start,
                violation_start,
                f,
                violation,
            });
            screened.push((c, f, violation));
        }
        // The most promising screened starts are polished; the best polished one is the optimum.
        let mut order: Vec<usize> = (0..screened.len()).collect();
        order.sort_by(|&a, &b| {
            let key = |i: usize| (screened[i].2 > SCREEN_TOLERANCE, screened[i].1);
            let (ka, kb) = (key(a), key(b));
            ka.0.cmp(&kb.0).then(ka.1.total_cmp(&kb.1))
        });
        let mut best: Option<(Vec<f64>, f64, f64, String)> = None;
        let polished: Vec<_> = order
            .iter()
            .take(POLISHED)
            .collect::<Vec<_>>()
            .par_iter()
            .map(|&&i| (i, solver.search(&screened[i].0, POLISH)))
            .collect();
        for (i, (c, f, violation, it)) in polished {
            iterations += it;
            if better(f, violation, best.as_ref().map(|b| (b.1, b.2))) {
                best = Some((c, f, violation, outcomes[i].label.clone()));
            }
        }
        let (c, f, violation, label) = best.ok_or_else(|| QvmError::Numerical {
            reason: "every start of the semi-active optimum failed".into(),
        })?;
        // Limits that no damping meets are a finding about the road, named as the active
        // optimum names them.
        if violation > TOLERANCE {
            // Only the limits in force are named, and offered to loosen.
            let (mut named, mut loosen) = (Vec::new(), Vec::new());
            if travel.any() {
                named.push(travel.describe());
                loosen.push("travel_limit");
            }
            if p.contact {
                named.push("F_z >= 0".into());
                loosen.push("contact");
            }
            if let Some(fl) = p.force_limit {
                named.push(format!("the force limit {} N", crate::error::readable(fl)));
                loosen.push("force_limit");
            }
            let loosen = match loosen.split_last() {
                Some((last, [])) => format!("loosen {last}"),
                Some((last, rest)) => format!("loosen {} or {last}", rest.join(", ")),
                None => {
                    return Err(QvmError::Numerical {
                        reason: format!(
                            "the semi-active optimum breaks no limit, yet its search ended {} outside them",
                            crate::error::readable(violation)
                        ),
                    })
                }
            };
            return Err(QvmError::Infeasible {
                field: if p.force_limit.is_some() {
                    "force_limit"
                } else {
                    "travel_limit"
                }
                .into(),
                reason: format!(
                    "{} meets {} on this road (the best found breaks one by {:.3}%); {loosen}, or widen the {}",
                    match &damping {
                        Damping::Range(r) => format!(
                            "no damping in [{}, {}] N s/m",
                            crate::error::readable(r.c_min),
                            crate::error::readable(r.c_max)
                        ),
                        Damping::Band { .. } => "no force in the band".into(),
                    },
                    named.join(" with "),
                    100.0 * violation,
                    if self.band.is_some() { "band" } else { "range" }
                ),
            });
        }
        let (states, _) = solver.plant.simulate(&c, &solver.w, [0.0; 4]);
        let halved_f = if self.halve {
            let half = SemiActiveClairvoyant {
                problem: Clairvoyant {
                    dt: h / 2.0,
                    travel_limit: super::TravelLimit::of_bounds(travel),
                    ..p.clone()
                },
                starts: vec![DampingStart {
                    label: "the optimum at dt".into(),
                    damping: c.iter().flat_map(|&v| [v, v]).collect(),
                }],
                halve: false,
                ..self.clone()
            };
            let solver_half = Solver::new(
                &half.problem,
                (h / 2.0, 2 * n),
                self.substeps,
                limits,
                damping.clone(),
            );
            Some(solver_half.search(&half.starts[0].damping, POLISH).1)
        } else {
            None
        };
        let replay = |e: Option<Elements>| p.replay(Held::Damping(&c, &damping), h, e);
        let linear_replay = super::check_replay(replay(None)?, f, h, p.dt, travel)?;
        Ok(SemiActiveOptimum {
            t: (0..=n).map(|k| k as f64 * h).collect(),
            road: (0..=n).map(|k| p.road.height(k as f64 * h)).collect(),
            states,
            linear_replay,
            nonlinear_replay: replay(Some(Elements::new(ElementForm::NonLinear, p.vehicle)))?,
            damping: c,
            damper: damping.clone(),
            f,
            travel_limit: travel,
            violation,
            best_start: label,
            starts: outcomes,
            skipped_starts,
            iterations,
            halved_f,
        })
    }
}

/// Feasible beats infeasible; then the lower objective, or the smaller violation.
fn better(f: f64, violation: f64, best: Option<(f64, f64)>) -> bool {
    let ok = |v: f64| v <= TOLERANCE;
    match best {
        None => f.is_finite(),
        Some((bf, bv)) => match (ok(violation), ok(bv)) {
            (true, false) => true,
            (false, true) => false,
            (true, true) => f < bf,
            (false, false) => violation < bv,
        },
    }
}

/// The largest relative violation the optimum may keep at a node.
pub const TOLERANCE: f64 = 1e-6;
