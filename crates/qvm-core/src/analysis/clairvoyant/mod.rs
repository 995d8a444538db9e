//! The clairvoyant optimum: the force trajectory `F(t)` that minimises the paper's objective
//! on the linear active plant (`k_s1`, `k_t1`, no damper) with the whole road known in
//! advance. No causal law can do better on that plant, so it bounds every law from below.
//!
//! The force is held over intervals of `dt`; the plant is discretised exactly and the cost
//! integrated exactly over each interval ([`discretise`]), which makes the problem a sparse
//! convex QP ([`qp`], solved by Clarabel). The optimum respects a travel limit (by default the
//! passive non-linear system's peak travel on the same road), `F_z >= 0` at the nodes and an
//! optional force limit. The forces are then replayed open-loop through the adaptive solver, on
//! the linear plant (which reproduces `f*`) and on the non-linear elements.

pub mod damper_plant;
pub mod discretise;
pub(crate) mod qp;
mod replay;
pub mod semi_active;
mod travel;

use crate::error::{require_positive, QvmError, Result};
use crate::lq::{LinearPlant, LqWeights};
use crate::model::{ElementForm, Elements};
use crate::ode::{self, SolverOptions, SolverStatus};
use crate::road::{Road, RoadInput};
use crate::run::{simulate, SimulationConfig};
use crate::vehicle::{Vehicle, G};
use crate::SystemKind;
use clarabel::solver::SolverStatus as QpStatus;
use discretise::Interval;
use nalgebra::Vector4;
use qp::Limits;
use replay::{Held, Replay};
pub use semi_active::{
    law_damping, DampingStart, SemiActiveClairvoyant, SemiActiveOptimum, StartOutcome,
};
pub use travel::{TravelBounds, TravelLimit};

/// How far the adaptive replay of an optimum on the linear plant may stray from the discrete
/// optimum, relative: at the default 1 ms they agree to 1e-4, at 10 ms to 1 %; an interval too
/// coarse for the road is refused by this check (at 0.5 s, f* = 7e-28 replayed as 11.1).
pub const REPLAY_TOLERANCE: f64 = 0.05;

/// `run`, if its objective agrees with the discrete optimum `f` to [`REPLAY_TOLERANCE`] and its
/// travel keeps the bounds `travel` to the same tolerance.
fn check_replay(
    run: ReplayRun,
    f: f64,
    h: f64,
    dt: f64,
    travel: TravelBounds,
) -> Result<ReplayRun> {
    if !run.status.is_success() || (run.f - f).abs() > REPLAY_TOLERANCE * run.f.abs().max(f.abs()) {
        return Err(QvmError::invalid(
            "dt",
            dt,
            &format!(
                "the optimum on intervals of {} s (f = {}) replays through the adaptive solver as f = {}{}: the interval is too coarse for the road; use a smaller dt",
                crate::error::readable(h),
                crate::error::readable(f),
                crate::error::readable(run.f),
                if run.status.is_success() {
                    String::new()
                } else {
                    format!(" ({})", run.status.message())
                }
            ),
        ));
    }
    // The limits hold at the nodes; a limit far tighter than the road's travel is held there
    // only by forces that chatter between them (1 mm: f* = 4e8, 1 m of travel replayed).
    // (A micrometre absolute: a road that has not yet risen gives passive's peak, 0.)
    if let Some((side, l, reached)) = travel.passed(
        run.lowest_travel,
        run.highest_travel,
        REPLAY_TOLERANCE,
        1e-6,
    ) {
        return Err(QvmError::invalid(
            "travel_limit",
            l,
            &format!(
                "is held only at the optimum's nodes, {} s apart, by forces that chatter between them: replayed through the adaptive solver its travel reaches {} m in {side} (f = {}); the limit is too tight for this road: loosen travel_limit (or, where end stops set it, widen their gaps)",
                crate::error::readable(h),
                crate::error::readable(reached),
                crate::error::readable(run.f)
            ),
        ));
    }
    Ok(run)
}

/// The clairvoyant problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Clairvoyant {
    /// The vehicle (its `m_s`, `m_u`, `k_s1`, `k_t1`; the non-linear replay uses all of it).
    pub vehicle: Vehicle,
    /// The objective's weight `α`.
    pub alpha: f64,
    /// The road, known in advance.
    pub road: RoadInput,
    /// The horizon, s.
    pub t_end: f64,
    /// The interval over which the force is held, s.
    pub dt: f64,
    /// The travel limit.
    pub travel_limit: TravelLimit,
    /// `F_z >= 0` at every node.
    pub contact: bool,
    /// `|F| <= force_limit`, N.
    pub force_limit: Option<f64>,
}

impl Clairvoyant {
    /// The default interval, s.
    pub const DEFAULT_DT: f64 = 1e-3;
    /// The most intervals a problem may have (the QP's memory grows with them).
    pub const MAX_INTERVALS: usize = 200_000;
}

impl Default for Clairvoyant {
    fn default() -> Self {
        let road = RoadInput::double_bump();
        Clairvoyant {
            vehicle: Vehicle::paper(),
            alpha: SimulationConfig::DEFAULT_ALPHA,
            t_end: SimulationConfig::end_time(&road, None),
            road,
            dt: Clairvoyant::DEFAULT_DT,
            travel_limit: TravelLimit::PassivePeak,
            contact: true,
            force_limit: None,
        }
    }
}

/// The number of intervals of at most `dt` over `t_end` (at least one), refused beyond
/// [`Clairvoyant::MAX_INTERVALS`] naming `dt`.
pub(crate) fn intervals(t_end: f64, dt: f64) -> Result<usize> {
    let n = (t_end / dt - 1e-9).ceil().max(1.0);
    if n > Clairvoyant::MAX_INTERVALS as f64 {
        return Err(QvmError::invalid(
            "dt",
            dt,
            &format!(
                "gives {} intervals over {} s; the QP takes at most {}: use a larger dt or a shorter t_end",
                crate::error::readable(n),
                crate::error::readable(t_end),
                Clairvoyant::MAX_INTERVALS
            ),
        ));
    }
    Ok(n as usize)
}

/// A replay of the optimal forces through the adaptive solver.
#[derive(Debug, Clone, PartialEq)]
pub struct ReplayRun {
    /// The objective of the replayed run.
    pub f: f64,
    /// The solver's status.
    pub status: SolverStatus,
    /// The largest suspension travel of the run, m.
    pub peak_travel: f64,
    /// The least `z_s - z_u` of the run (the deepest compression is its negative), m.
    pub lowest_travel: f64,
    /// The greatest `z_s - z_u` of the run, m.
    pub highest_travel: f64,
    /// The smallest contact force `F_z` of the run, N.
    pub min_contact_force: f64,
}

/// The optimum.
#[derive(Debug, Clone, PartialEq)]
pub struct ClairvoyantResult {
    /// The node times `k dt`, s.
    pub t: Vec<f64>,
    /// The road height at the nodes, m.
    pub road: Vec<f64>,
    /// The state `[z_s - z_u, ż_s, z_u - z_r, ż_u]` at the nodes.
    pub states: Vec<[f64; 4]>,
    /// The force held over each interval, N (one fewer than the nodes).
    pub force: Vec<f64>,
    /// The optimal objective `f*`.
    pub f_star: f64,
    /// The travel bounds the optimum respected.
    pub travel_limit: TravelBounds,
    /// Clarabel's iterations.
    pub iterations: u32,
    /// The forces replayed on the linear plant.
    pub linear_replay: ReplayRun,
    /// The forces replayed on the non-linear elements.
    pub nonlinear_replay: ReplayRun,
}

impl ClairvoyantResult {
    /// Body and wheel accelerations at node `k` with the force of interval `k` (the last
    /// node takes the last force), on the linear plant.
    pub fn accelerations(&self, vehicle: &Vehicle, k: usize) -> (f64, f64) {
        let x = &self.states[k];
        let u = self.force[k.min(self.force.len() - 1)];
        let (fs, ft) = (vehicle.ks1 * x[0], vehicle.kt1 * x[2]);
        ((-fs + u) / vehicle.ms, (fs - u - ft) / vehicle.mu)
    }
}

impl Clairvoyant {
    fn validated(&self) -> Result<usize> {
        self.vehicle.validated()?;
        crate::error::require_non_negative("alpha", self.alpha)?;
        require_positive("dt", self.dt)?;
        if !(self.t_end.is_finite() && self.t_end > 0.0) {
            return Err(QvmError::invalid(
                "t_end",
                self.t_end,
                "must be finite and positive",
            ));
        }
        let n = intervals(self.t_end, self.dt)?;
        self.travel_limit.validated()?;
        if let Some(f) = self.force_limit {
            require_positive("force_limit", f)?;
        }
        Ok(n)
    }

    /// The passive non-linear system's peak travel on the problem's road, m.
    pub fn passive_peak_travel(&self, dt_out: f64) -> Result<f64> {
        let run = simulate(&SimulationConfig {
            system: SystemKind::Passive,
            vehicle: self.vehicle,
            road: self.road.clone(),
            t_end: self.t_end,
            dt_out,
            ..Default::default()
        })?;
        if !run.summary.status.is_success() {
            return Err(QvmError::Numerical {
                reason: format!(
                    "the passive run that sets the default travel limit failed: {}",
                    run.summary.message()
                ),
            });
        }
        Ok(run
            .samples
            .iter()
            .map(|s| s.suspension_travel.abs())
            .fold(0.0, f64::max))
    }

    /// Solve the problem and replay its forces.
    pub fn solve(&self) -> Result<ClairvoyantResult> {
        let n = self.validated()?;
        let h = self.t_end / n as f64;
        let plant = LinearPlant::new(&self.vehicle, self.alpha, LqWeights::default());
        let iv = Interval::of(&plant, h);
        let t: Vec<f64> = (0..=n).map(|k| k as f64 * h).collect();
        let road: Vec<f64> = t.iter().map(|&tk| self.road.height(tk)).collect();
        let w: Vec<f64> = road.windows(2).map(|z| (z[1] - z[0]) / h).collect();
        let travel = self.travel_limit.bounds(|| self.passive_peak_travel(h))?;
        let limits = Limits {
            travel,
            tire_deflection: self
                .contact
                .then(|| self.vehicle.static_tire_load() / self.vehicle.kt1),
            force: self.force_limit,
        };
        let scale = 1.0 / (self.t_end * G * G);
        let mut sol = qp::solve(&iv, &w, [0.0; 4], limits, scale);
        match sol.status {
            QpStatus::Solved | QpStatus::AlmostSolved => {}
            QpStatus::PrimalInfeasible | QpStatus::AlmostPrimalInfeasible => {
                return Err(self.infeasible(&iv, &w, limits, scale));
            }
            other => {
                // A limit too loose to bind can upset the solver's scaling (a travel limit of
                // 1e9 m): the optimum without the limits is the optimum with them wherever it
                // keeps them.
                let free = qp::solve(
                    &iv,
                    &w,
                    [0.0; 4],
                    Limits {
                        travel: TravelBounds::UNLIMITED,
                        force: None,
                        ..limits
                    },
                    scale,
                );
                let keeps = free.states.iter().all(|x| travel.keeps(x[0]))
                    && free
                        .forces
                        .iter()
                        .all(|u| self.force_limit.is_none_or(|l| u.abs() <= l));
                if !(matches!(free.status, QpStatus::Solved | QpStatus::AlmostSolved) && keeps) {
                    return Err(QvmError::Numerical {
                        reason: format!(
                            "the QP solver (Clarabel) stopped without an optimum ({other:?}); limits that leave almost no room, or vehicle parameters far from any vehicle's, do this: loosen travel_limit or force_limit"
                        ),
                    });
                }
                sol = free;
            }
        }
        let f_star = sol
            .forces
            .iter()
            .enumerate()
            .map(|(k, &u)| iv.cost(&Vector4::from(sol.states[k]), u, w[k]))
            .sum::<f64>()
            * scale;
        let replay =
            |elements: Option<Elements>| self.replay(Held::Force(&sol.forces), h, elements);
        let linear_replay = check_replay(replay(None)?, f_star, h, self.dt, travel)?;
        Ok(ClairvoyantResult {
            linear_replay,
            nonlinear_replay: replay(Some(Elements::new(ElementForm::NonLinear, self.vehicle)))?,
            t,
            road,
            states: sol.states,
            force: sol.forces,
            f_star,
            travel_limit: travel,
            iterations: sol.iterations,
        })
    }

    /// Which limits cannot hold together: the smallest set of them that is infeasible alone.
    fn infeasible(&self, iv: &Interval, w: &[f64], limits: Limits, scale: f64) -> QvmError {
        let none = Limits {
            travel: TravelBounds::UNLIMITED,
            tire_deflection: None,
            force: None,
        };
        let named = [
            (
                "travel_limit",
                Limits {
                    travel: limits.travel,
                    ..none
                },
                limits.travel.any(),
            ),
            (
                "contact",
                Limits {
                    tire_deflection: limits.tire_deflection,
                    ..none
                },
                limits.tire_deflection.is_some(),
            ),
            (
                "force_limit",
                Limits {
                    force: limits.force,
                    ..none
                },
                limits.force.is_some(),
            ),
        ];
        let present: Vec<_> = named.iter().filter(|(_, _, on)| *on).collect();
        let feasible = |l: Limits| {
            matches!(
                qp::solve(iv, w, [0.0; 4], l, scale).status,
                QpStatus::Solved | QpStatus::AlmostSolved
            )
        };
        let describe = |name: &str| match name {
            "travel_limit" => format!(
                "{}{}",
                limits.travel.describe(),
                if self.travel_limit == TravelLimit::PassivePeak {
                    " (the passive system's peak travel on this road)"
                } else {
                    ""
                }
            ),
            "contact" => "F_z >= 0".to_string(),
            _ => format!(
                "the force limit {} N",
                crate::error::readable(limits.force.unwrap_or(0.0))
            ),
        };
        let culprits: Vec<&str> = match present.iter().find(|(_, l, _)| !feasible(*l)) {
            Some((name, _, _)) => vec![name],
            None => {
                let mut pair = None;
                'outer: for (i, a) in present.iter().enumerate() {
                    for b in &present[i + 1..] {
                        let both = Limits {
                            travel: if a.1.travel.any() {
                                a.1.travel
                            } else {
                                b.1.travel
                            },
                            tire_deflection: a.1.tire_deflection.or(b.1.tire_deflection),
                            force: a.1.force.or(b.1.force),
                        };
                        if !feasible(both) {
                            pair = Some(vec![a.0, b.0]);
                            break 'outer;
                        }
                    }
                }
                pair.unwrap_or_else(|| present.iter().map(|p| p.0).collect())
            }
        };
        infeasible_error(&culprits, describe)
    }

    /// What is held over intervals of `h`, replayed through the adaptive solver.
    fn replay(&self, held: Held<'_>, h: f64, elements: Option<Elements>) -> Result<ReplayRun> {
        let sys = Replay {
            vehicle: self.vehicle,
            elements,
            road: &self.road,
            held,
            h,
            alpha: self.alpha,
        };
        let h0 = self.road.height(0.0);
        let y0 = nalgebra::SVector::from([h0, h0, 0.0, 0.0]);
        let (mut lowest, mut highest, mut min_contact) = (0.0f64, 0.0f64, f64::INFINITY);
        let static_load = self.vehicle.static_tire_load();
        let mut sink = |t: f64, y: &nalgebra::SVector<f64, 4>, _k: usize| {
            lowest = lowest.min(y[0] - y[1]);
            highest = highest.max(y[0] - y[1]);
            let delta = y[1] - self.road.height(t);
            let tire = match &sys.elements {
                None => self.vehicle.kt1 * delta,
                Some(e) => e.tire(delta),
            };
            min_contact = min_contact.min(static_load - tire);
            true
        };
        let report = ode::solve(
            &sys,
            &ode::Problem::new(0.0, self.t_end, y0, h)
                .breakpoints(&self.road.breakpoints(0.0, self.t_end)),
            &SolverOptions::default().rtol(1e-9).atol(1e-12),
            &mut sink,
        )?;
        Ok(ReplayRun {
            f: report.quadrature / self.t_end,
            status: report.status,
            peak_travel: highest.max(-lowest),
            lowest_travel: lowest,
            highest_travel: highest,
            min_contact_force: min_contact,
        })
    }
}

/// The error of an infeasible optimum: the limits `culprits` that make it so, each `describe`d,
/// and which to loosen.
pub(crate) fn infeasible_error(culprits: &[&str], describe: impl Fn(&str) -> String) -> QvmError {
    QvmError::Infeasible {
        field: culprits[0].into(),
        reason: format!(
            "no force trajectory meets {} on this road; loosen {}",
            culprits
                .iter()
                .map(|c| describe(c))
                .collect::<Vec<_>>()
                .join(" with "),
            culprits.join(" or ")
        ),
    }
}
