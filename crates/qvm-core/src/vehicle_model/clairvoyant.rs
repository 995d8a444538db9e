//! The clairvoyant optimum of any vehicle model: the force at every corner, held over
//! intervals of `dt`, that minimises the model's objective (the mean of the corners' Eq. 24)
//! on its linear active plant ([`VehicleModel::actuated`]) with every wheel's road known in
//! advance.
//!
//! The plant is taken in its own coordinates with each wheel's road height as a state and its
//! slope, held over each interval, as an input (each road linear between the nodes, as the
//! quarter car's [`crate::analysis::clairvoyant`] takes it). The interval is discretised and
//! its cost integrated exactly (Van Loan 1978), which makes a sparse convex QP for Clarabel:
//! each corner's travel within the limit and its tire force within its static load (`F_z >= 0`)
//! at every node, and an optional force limit. The optimum is then replayed on the same plant
//! with the roads sampled eight times finer, which checks that `dt` resolves them.

use super::VehicleModel;
use crate::analysis::clairvoyant::qp::clarabel;
use crate::analysis::clairvoyant::{intervals, TravelBounds, TravelLimit, REPLAY_TOLERANCE};
use crate::analysis::linear_model::LinearModel;
use crate::error::{require_positive, QvmError, Result};
use crate::road::{Road, RoadInput};
use crate::vehicle::G;
use clarabel::algebra::CscMatrix;
use clarabel::solver::SolverStatus;
use nalgebra::{DMatrix, DVector};

/// The limits of the optimum and its interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OptimumLimits {
    /// The interval over which each force is held, s.
    pub dt: f64,
    /// The travel limit of every corner.
    pub travel: TravelLimit,
    /// `F_z >= 0` at every wheel and node.
    pub contact: bool,
    /// `|F| <= force_limit` at every corner, N.
    pub force_limit: Option<f64>,
}

impl Default for OptimumLimits {
    fn default() -> Self {
        let d = crate::analysis::clairvoyant::Clairvoyant::default();
        OptimumLimits {
            dt: d.dt,
            travel: d.travel_limit,
            contact: d.contact,
            force_limit: d.force_limit,
        }
    }
}

/// The optimum of a model.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelOptimum {
    /// The node times, s.
    pub t: Vec<f64>,
    /// Each wheel's road height at the nodes, m (`roads[wheel][node]`).
    pub roads: Vec<Vec<f64>>,
    /// The force of each corner held over each interval, N (`forces[corner][interval]`).
    pub forces: Vec<Vec<f64>>,
    /// Each corner's suspension travel at the nodes, m.
    pub travel: Vec<Vec<f64>>,
    /// The optimal objective `f*`.
    pub f_star: f64,
    /// The travel bounds every corner kept at the nodes.
    pub travel_limit: TravelBounds,
    /// Clarabel's iterations.
    pub iterations: u32,
    /// The objective of the forces replayed on the plant with the roads eight times finer.
    pub replay_f: f64,
    /// The largest travel of any corner in that replay, m.
    pub replay_peak_travel: f64,
    /// The least and the greatest travel of any corner in that replay, m.
    pub replay_travel_range: (f64, f64),
}

/// The rows of one corner in the augmented coordinates `z = [x; z_r; u; w]`: its body and
/// wheel accelerations, its travel and its tire force.
struct CornerRows {
    body: DVector<f64>,
    wheel: DVector<f64>,
    travel: DVector<f64>,
    tire: DVector<f64>,
}

/// The plant of `m` in `z = [x (n); z_r (roads); u (corners); w (roads)]`.
struct Augmented {
    n: usize,
    roads: usize,
    corners: usize,
    /// `ż = A z` (the inputs' rows zero).
    a: DMatrix<f64>,
    rows: Vec<CornerRows>,
}

impl Augmented {
    fn of(m: &LinearModel) -> Result<Augmented> {
        let (n, roads, corners) = (m.a.nrows(), m.road.ncols(), m.corner_count());
        let size = n + 2 * roads + corners;
        let mut a = DMatrix::zeros(size, size);
        a.view_mut((0, 0), (n, n)).copy_from(&m.a);
        a.view_mut((0, n), (n, roads)).copy_from(&m.road);
        a.view_mut((0, n + roads), (n, corners)).copy_from(&m.force);
        for k in 0..roads {
            a[(n + k, n + roads + corners + k)] = 1.0;
        }
        // A position output c x: its acceleration from ẍ = d/dt (A x + B_r z_r + B_f u) with
        // c B_r = c B_f = 0 (the positions' rates are velocities).
        let accel = |c: &DVector<f64>| -> DVector<f64> {
            let ca = c.transpose() * &m.a;
            let mut row = DVector::zeros(size);
            row.rows_mut(0, n).copy_from(&(&ca * &m.a).transpose());
            row.rows_mut(n, roads)
                .copy_from(&(&ca * &m.road).transpose());
            row.rows_mut(n + roads, corners)
                .copy_from(&(&ca * &m.force).transpose());
            row
        };
        let of_state = |c: &DVector<f64>, d: &DVector<f64>| {
            let mut row = DVector::zeros(size);
            row.rows_mut(0, n).copy_from(c);
            row.rows_mut(n, roads).copy_from(d);
            row
        };
        // The rows below take a position output's rate to be free of the inputs (a model that
        // breaks it is refused, not solved wrongly); the wheel's position is the body's less
        // the travel, and a road term of a position has no acceleration between the nodes,
        // where each road is linear.
        let positional = |c: &DVector<f64>, what: &str| -> Result<()> {
            let leak =
                (c.transpose() * &m.road).abs().max() + (c.transpose() * &m.force).abs().max();
            let scale = c.abs().max() * (m.road.abs().max() + m.force.abs().max());
            if leak > 1e-12 * scale {
                return Err(QvmError::Inconsistent {
                    field: "model".into(),
                    reason: format!("its output {what} is not a position: its rate takes the road or the force directly"),
                });
            }
            Ok(())
        };
        let rows = (0..corners)
            .map(|i| {
                let body = m.corner_output(i, "body_displacement")?;
                let travel = m.corner_output(i, "suspension_travel")?;
                let tire = m.corner_output(i, "tire_force")?;
                if body.order != 0 || travel.order != 0 || tire.order != 0 {
                    return Err(QvmError::Inconsistent {
                        field: "model".into(),
                        reason: format!("corner {}'s body displacement, suspension travel and tire force must be of its states and roads, not their rates", i + 1),
                    });
                }
                let wheel = &body.state - &travel.state;
                positional(&body.state, &body.name)?;
                positional(&wheel, "wheel displacement")?;
                Ok(CornerRows {
                    body: accel(&body.state),
                    wheel: accel(&wheel),
                    travel: of_state(&travel.state, &travel.road),
                    tire: of_state(&tire.state, &tire.road),
                })
            })
            .collect::<Result<_>>()?;
        Ok(Augmented {
            n,
            roads,
            corners,
            a,
            rows,
        })
    }

    fn states(&self) -> usize {
        self.n + self.roads
    }

    /// The transition over `h` (the states' rows) and the cost `zᵀ M z` of the interval, the
    /// mean over corners of `(a_b / g)^2 + α (a_u / g)^2` integrated exactly.
    fn interval(&self, h: f64, alpha: f64) -> (DMatrix<f64>, DMatrix<f64>) {
        let size = self.a.nrows();
        let mut q = DMatrix::zeros(size, size);
        let w = 1.0 / (self.corners as f64 * G * G);
        for r in &self.rows {
            q += &r.body * r.body.transpose() * w + &r.wheel * r.wheel.transpose() * (alpha * w);
        }
        let mut c = DMatrix::zeros(2 * size, 2 * size);
        c.view_mut((0, 0), (size, size))
            .copy_from(&(-self.a.transpose() * h));
        c.view_mut((0, size), (size, size)).copy_from(&(q * h));
        c.view_mut((size, size), (size, size))
            .copy_from(&(&self.a * h));
        let e = c.exp();
        let phi = e.view((size, size), (size, size)).into_owned();
        let f12 = e.view((0, size), (size, size)).into_owned();
        let m = phi.transpose() * f12;
        (
            phi.rows(0, self.states()).into_owned(),
            0.5 * (&m + m.transpose()),
        )
    }
}

/// The clairvoyant optimum of `model` on its road within `limits`.
///
/// ```
/// use qvm_core::vehicle_model::clairvoyant::{optimum, OptimumLimits};
/// use qvm_core::SimulationConfig;
/// let r = optimum(&SimulationConfig::default(), &OptimumLimits { dt: 0.01, ..Default::default() }).unwrap();
/// assert!(r.f_star > 0.0 && r.f_star < 0.4);
/// ```
pub fn optimum(model: &dyn VehicleModel, limits: &OptimumLimits) -> Result<ModelOptimum> {
    model.check()?;
    require_positive("dt", limits.dt)?;
    limits.travel.validated()?;
    if let Some(f) = limits.force_limit {
        require_positive("force_limit", f)?;
    }
    let plant = model.actuated()?;
    let (roads, t_end) = model.wheel_roads()?;
    let n_int = intervals(t_end, limits.dt)?;
    let h = t_end / n_int as f64;
    let travel = limits.travel.bounds(|| model.passive_travel(h))?;
    let aug = Augmented::of(&plant)?;
    let t: Vec<f64> = (0..=n_int).map(|k| k as f64 * h).collect();
    let heights: Vec<Vec<f64>> = roads
        .iter()
        .map(|r| t.iter().map(|&tk| r.height(tk)).collect())
        .collect();
    let (phi, m) = aug.interval(h, model.alpha());
    let scale = 1.0 / t_end;
    let qp = Qp {
        aug: &aug,
        plant: &plant,
        phi: &phi,
        m: &m,
        heights: &heights,
        h,
        scale,
        travel,
        contact: limits.contact,
        force: limits.force_limit,
    };
    let sol = match qp.solve() {
        Err(QvmError::Infeasible { .. }) => return Err(qp.infeasible()),
        Err(QvmError::Numerical { reason }) => qp
            .without_loose_limits()
            .ok_or(QvmError::Numerical { reason })?,
        other => other?,
    };
    let ns = aug.states();
    let forces: Vec<Vec<f64>> = (0..aug.corners)
        .map(|i| (0..n_int).map(|k| sol.u[k * aug.corners + i]).collect())
        .collect();
    let travel_at: Vec<Vec<f64>> = aug
        .rows
        .iter()
        .map(|r| {
            (0..=n_int)
                .map(|k| r.travel.rows(0, ns).dot(&sol.s.rows(k * ns, ns)))
                .collect()
        })
        .collect();
    let (replay_f, (lowest, highest)) = replay(&aug, model.alpha(), &roads, &sol, h, n_int, t_end);
    let off = (replay_f - sol.f).abs() > REPLAY_TOLERANCE * replay_f.abs().max(sol.f.abs());
    if off || !replay_f.is_finite() {
        return Err(QvmError::invalid(
            "dt",
            limits.dt,
            &format!(
                "the optimum on intervals of {} s (f = {}) replays with the roads eight times finer as f = {}: the interval is too coarse for the road; use a smaller dt",
                crate::error::readable(h),
                crate::error::readable(sol.f),
                crate::error::readable(replay_f)
            ),
        ));
    }
    // The limits hold at the nodes; one held only by forces that chatter between them shows
    // in the finer replay's travel (as the quarter car's check_replay refuses it).
    if let Some((side, l, reached)) = travel.passed(lowest, highest, REPLAY_TOLERANCE, 1e-6) {
        return Err(QvmError::invalid(
            "travel_limit",
            l,
            &format!(
                "is held only at the optimum's nodes, {} s apart, by forces that chatter between them: replayed with the roads eight times finer its travel reaches {} m in {side}; the limit is too tight for this road: loosen travel_limit (or, where end stops set it, widen their gaps)",
                crate::error::readable(h),
                crate::error::readable(reached)
            ),
        ));
    }
    Ok(ModelOptimum {
        t,
        roads: heights,
        forces,
        travel: travel_at,
        f_star: sol.f,
        travel_limit: travel,
        iterations: sol.iterations,
        replay_f,
        replay_peak_travel: highest.max(-lowest),
        replay_travel_range: (lowest, highest),
    })
}

/// The QP's data.
#[derive(Clone, Copy)]
struct Qp<'a> {
    aug: &'a Augmented,
    plant: &'a LinearModel,
    phi: &'a DMatrix<f64>,
    m: &'a DMatrix<f64>,
    heights: &'a [Vec<f64>],
    h: f64,
    scale: f64,
    travel: TravelBounds,
    contact: bool,
    force: Option<f64>,
}

/// The QP's optimum: the node states `[x; z_r]` and the forces, stacked, and `f*`.
struct Solution {
    s: DVector<f64>,
    u: DVector<f64>,
    f: f64,
    iterations: u32,
}

impl Qp<'_> {
    /// The error of an infeasible QP, naming the limits that make it so: the first that is
    /// infeasible alone, else the first such pair, else all of them.
    fn infeasible(&self) -> QvmError {
        let present: Vec<&str> = [
            ("travel_limit", self.travel.any()),
            ("contact", self.contact),
            ("force_limit", self.force.is_some()),
        ]
        .into_iter()
        .filter_map(|(name, on)| on.then_some(name))
        .collect();
        let feasible = |names: &[&str]| {
            let only = Qp {
                travel: if names.contains(&"travel_limit") {
                    self.travel
                } else {
                    TravelBounds::UNLIMITED
                },
                contact: self.contact && names.contains(&"contact"),
                force: self.force.filter(|_| names.contains(&"force_limit")),
                ..*self
            };
            !matches!(only.solve(), Err(QvmError::Infeasible { .. }))
        };
        let pairs = present
            .iter()
            .enumerate()
            .flat_map(|(i, a)| present[i + 1..].iter().map(move |b| vec![*a, *b]));
        if present.is_empty() {
            return QvmError::Numerical {
                reason: "the clairvoyant QP without limits is infeasible: its dynamics admit no trajectory".into(),
            };
        }
        let culprits = present
            .iter()
            .map(|n| vec![*n])
            .chain(pairs)
            .find(|names| !feasible(names))
            .unwrap_or_else(|| present.clone());
        let describe = |name: &str| match name {
            "travel_limit" => self.travel.describe(),
            "contact" => "F_z >= 0 at every wheel".to_string(),
            _ => format!(
                "the force limit {} N at every corner",
                crate::error::readable(self.force.unwrap_or(0.0))
            ),
        };
        crate::analysis::clairvoyant::infeasible_error(&culprits, describe)
    }

    /// A limit too loose to bind can upset the solver's scaling (a travel limit of 1e9 m): the
    /// optimum without the travel and force limits, where it keeps them, is the optimum with
    /// them.
    fn without_loose_limits(&self) -> Option<Solution> {
        if !self.travel.any() && self.force.is_none() {
            return None;
        }
        let free = Qp {
            travel: TravelBounds::UNLIMITED,
            force: None,
            ..*self
        }
        .solve()
        .ok()?;
        let ns = self.aug.states();
        let nodes = self.heights.first().map_or(0, Vec::len);
        let travel_kept = self.aug.rows.iter().all(|r| {
            (0..nodes).all(|k| {
                self.travel
                    .keeps(r.travel.rows(0, ns).dot(&free.s.rows(k * ns, ns)))
            })
        });
        let force_kept = self
            .force
            .is_none_or(|l| free.u.iter().all(|u| u.abs() <= l));
        (travel_kept && force_kept).then_some(free)
    }

    /// The road slopes held over interval `k`.
    fn slopes(&self, k: usize) -> Vec<f64> {
        self.heights
            .iter()
            .map(|z| (z[k + 1] - z[k]) / self.h)
            .collect()
    }

    fn solve(&self) -> Result<Solution> {
        let aug = self.aug;
        let (ns, nc, nr) = (aug.states(), aug.corners, aug.roads);
        let n_int = self.heights[0].len() - 1;
        let n_s = ns * (n_int + 1);
        let n = n_s + nc * n_int;
        let s = |k: usize, i: usize| k * ns + i;
        let u = |k: usize, i: usize| n_s + k * nc + i;
        let var = |k: usize, j: usize| if j < ns { s(k, j) } else { u(k, j - ns) };
        let su = ns + nc;
        // 1/2 vᵀ P v + qᵀ v over each interval's [s_k; u_k], its road slopes w_k as data.
        let (mut pi, mut pj, mut pv) = (Vec::new(), Vec::new(), Vec::new());
        let mut q = vec![0.0; n];
        for k in 0..n_int {
            let w = self.slopes(k);
            for a in 0..su {
                for b in a..su {
                    let v = 2.0 * self.scale * self.m[(a, b)];
                    if v != 0.0 {
                        pi.push(var(k, a));
                        pj.push(var(k, b));
                        pv.push(v);
                    }
                }
                for (r, wr) in w.iter().enumerate() {
                    q[var(k, a)] += 2.0 * self.scale * self.m[(a, su + r)] * wr;
                }
            }
        }
        let p = CscMatrix::new_from_triplets(n, n, pi, pj, pv);
        let (mut ai, mut aj, mut av, mut b) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let mut row = 0;
        let mut push = |r: usize, c: usize, v: f64| {
            if v != 0.0 {
                ai.push(r);
                aj.push(c);
                av.push(v);
            }
        };
        // The start: at rest in equilibrium on the roads' heights at t = 0, A x0 = -B_r z_r(0).
        let z0 = DVector::from_iterator(nr, self.heights.iter().map(|z| z[0]));
        let x0 = self
            .plant
            .a
            .clone()
            .lu()
            .solve(&(-(&self.plant.road * &z0)))
            .ok_or_else(|| QvmError::Inconsistent {
                field: "model".into(),
                reason: "the active plant has no equilibrium: its A is singular".into(),
            })?;
        for (i, v) in x0.iter().chain(z0.iter()).enumerate() {
            push(row, s(0, i), 1.0);
            b.push(*v);
            row += 1;
        }
        for k in 0..n_int {
            let w = self.slopes(k);
            for i in 0..ns {
                push(row, s(k + 1, i), 1.0);
                for j in 0..su {
                    push(row, var(k, j), -self.phi[(i, j)]);
                }
                b.push((0..nr).map(|r| self.phi[(i, su + r)] * w[r]).sum());
                row += 1;
            }
        }
        let n_eq = row;
        for k in 1..=n_int {
            for (i, r) in aug.rows.iter().enumerate() {
                let sides = [
                    (1.0, self.travel.extension),
                    (-1.0, self.travel.compression),
                ];
                for (sign, limit) in sides {
                    if let Some(limit) = limit {
                        for j in 0..ns {
                            push(row, s(k, j), sign * r.travel[j]);
                        }
                        b.push(limit);
                        row += 1;
                    }
                }
                if self.contact {
                    // F_t <= the static load: the contact force g (m_s + m_u) - F_t >= 0.
                    for j in 0..ns {
                        push(row, s(k, j), r.tire[j]);
                    }
                    b.push(self.plant.static_loads[i]);
                    row += 1;
                }
            }
        }
        if let Some(limit) = self.force {
            for k in 0..n_int {
                for i in 0..nc {
                    for sign in [1.0, -1.0] {
                        push(row, u(k, i), sign);
                        b.push(limit);
                        row += 1;
                    }
                }
            }
        }
        let a = CscMatrix::new_from_triplets(row, n, ai, aj, av);
        let found = clarabel(&p, &q, &a, &b, n_eq).ok_or_else(|| QvmError::Inconsistent {
            field: "clairvoyant".into(),
            reason: "the QP solver refused the problem's data".into(),
        })?;
        match found.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {}
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
                // Named by `infeasible`, which finds the limits that make it so.
                return Err(QvmError::Infeasible {
                    field: "limits".into(),
                    reason: String::new(),
                })
            }
            other => {
                return Err(QvmError::Numerical {
                    reason: format!(
                        "the QP solver (Clarabel) stopped without an optimum ({other:?}); limits that leave almost no room, or vehicle parameters far from any vehicle's, do this: loosen travel_limit or force_limit"
                    ),
                })
            }
        }
        let v = &found.x;
        let sv = DVector::from_iterator(n_s, v[..n_s].iter().copied());
        let uv = DVector::from_iterator(n - n_s, v[n_s..].iter().copied());
        // f* from the interval costs themselves, the slopes' constant term included.
        let f = (0..n_int)
            .map(|k| {
                let z = DVector::from_iterator(
                    su + nr,
                    sv.rows(k * ns, ns)
                        .iter()
                        .chain(uv.rows(k * nc, nc).iter())
                        .copied()
                        .chain(self.slopes(k)),
                );
                (z.transpose() * self.m * &z)[(0, 0)]
            })
            .sum::<f64>()
            * self.scale;
        Ok(Solution {
            s: sv,
            u: uv,
            f,
            iterations: found.iterations,
        })
    }
}

/// The forces of `sol` replayed on the plant with each road sampled eight times finer (linear
/// between the finer samples): the objective, and the least and greatest travel of any corner.
fn replay(
    aug: &Augmented,
    alpha: f64,
    roads: &[RoadInput],
    sol: &Solution,
    h: f64,
    n_int: usize,
    t_end: f64,
) -> (f64, (f64, f64)) {
    const FINER: usize = 8;
    let hf = h / FINER as f64;
    let (phi, m) = aug.interval(hf, alpha);
    let (ns, nc) = (aug.states(), aug.corners);
    let mut s: DVector<f64> = sol.s.rows(0, ns).into_owned();
    let (mut cost, mut lowest, mut highest) = (0.0, 0.0f64, 0.0f64);
    for k in 0..n_int {
        let u = sol.u.rows(k * nc, nc);
        for j in 0..FINER {
            let (t0, t1) = ((k * FINER + j) as f64 * hf, (k * FINER + j + 1) as f64 * hf);
            let w = roads.iter().map(|r| (r.height(t1) - r.height(t0)) / hf);
            let z = DVector::from_iterator(m.nrows(), s.iter().chain(u.iter()).copied().chain(w));
            cost += (z.transpose() * &m * &z)[(0, 0)];
            s = &phi * &z;
            for r in &aug.rows {
                let x = r.travel.rows(0, ns).dot(&s);
                (lowest, highest) = (lowest.min(x), highest.max(x));
            }
        }
    }
    (cost / t_end, (lowest, highest))
}
