//! The semi-active optimum's search: the limits at the nodes and their gradients, and the
//! augmented Lagrangian over projected L-BFGS in the command's box, from one start.

use super::super::damper_plant::{DamperPlant, Damping};
use super::super::Clairvoyant;
use super::TOLERANCE;
use crate::optimize::{projected_lbfgs, Bounds, LbfgsOptions};
use crate::road::Road;

/// The limits at the nodes, each relative to its bound.
#[derive(Debug, Clone, Copy)]
pub(super) struct NodeLimits {
    pub(super) travel: super::super::TravelBounds,
    pub(super) tire: Option<f64>,
    pub(super) force: Option<f64>,
}

/// The augmented Lagrangian's state: a multiplier per limit and node.
struct Multipliers {
    travel: Vec<f64>,
    tire: Vec<f64>,
    force: Vec<f64>,
    rho: f64,
}

impl NodeLimits {
    /// The relative excesses `g <= 0` at node `k` and their gradients, each as
    /// `(g, dg/dx, dg/dc)`.
    fn at(
        &self,
        (k, n): (usize, usize),
        x: &[f64; 4],
        c: f64,
        damping: &Damping,
    ) -> [(f64, [f64; 4], f64); 3] {
        let none = (f64::NEG_INFINITY, [0.0; 4], 0.0);
        let mut out = [none; 3];
        if k == 0 {
            return out;
        }
        if let Some((g, dg)) = self.travel.excess(x[0]) {
            out[0] = (g, [dg, 0.0, 0.0, 0.0], 0.0);
        }
        if let Some(d) = self.tire {
            out[1] = (x[2] / d - 1.0, [0.0, 0.0, 1.0 / d, 0.0], 0.0);
        }
        if let (Some(f), true) = (self.force, k < n) {
            let v = x[1] - x[3];
            let force = damping.force(v, c);
            let (fv, fc) = damping.partials(v, c);
            let s = force.signum() / f;
            out[2] = (force.abs() / f - 1.0, [0.0, s * fv, 0.0, -s * fv], s * fc);
        }
        out
    }
}

/// A search's budget: augmented-Lagrangian rounds and L-BFGS iterations per round.
#[derive(Clone, Copy)]
pub(super) struct Budget {
    rounds: usize,
    iterations: usize,
}

pub(super) const SCREEN: Budget = Budget {
    rounds: 3,
    iterations: 60,
};
pub(super) const POLISH: Budget = Budget {
    rounds: 10,
    iterations: 400,
};
/// The screened starts that are polished.
pub(super) const POLISHED: usize = 2;
/// The violation up to which a screened start competes on its objective.
pub(super) const SCREEN_TOLERANCE: f64 = 1e-3;

pub(super) struct Solver {
    pub(super) plant: DamperPlant,
    pub(super) w: Vec<f64>,
    n: usize,
    limits: NodeLimits,
}

impl Solver {
    pub(super) fn new(
        p: &Clairvoyant,
        (h, n): (f64, usize),
        substeps: usize,
        limits: NodeLimits,
        damping: Damping,
    ) -> Solver {
        let road: Vec<f64> = (0..=n).map(|k| p.road.height(k as f64 * h)).collect();
        Solver {
            plant: DamperPlant::new(&p.vehicle, damping, p.alpha, (h, n), substeps),
            w: road.windows(2).map(|z| (z[1] - z[0]) / h).collect(),
            n,
            limits,
        }
    }

    /// The objective and the largest relative violation of `c`.
    pub(super) fn evaluate(&self, c: &[f64]) -> (f64, f64) {
        let (states, f) = self.plant.simulate(c, &self.w, [0.0; 4]);
        (f, self.violation(c, &states))
    }

    fn violation(&self, c: &[f64], states: &[[f64; 4]]) -> f64 {
        states
            .iter()
            .enumerate()
            .flat_map(|(k, x)| {
                let ck = c[k.min(self.n - 1)];
                self.limits.at((k, self.n), x, ck, self.plant.damping())
            })
            .map(|(g, _, _)| g.max(0.0))
            .fold(0.0, f64::max)
    }

    /// The augmented-Lagrangian search from `c0`: `(c, f, violation, iterations)`.
    pub(super) fn search(&self, c0: &[f64], budget: Budget) -> (Vec<f64>, f64, f64, usize) {
        let (lo, hi) = self.plant.damping().bounds();
        let span = hi - lo;
        let to_c = |u: &[f64]| -> Vec<f64> { u.iter().map(|&v| lo + span * v).collect() };
        if span <= 0.0 {
            let (f, v) = self.evaluate(c0);
            return (c0.to_vec(), f, v, 0);
        }
        let n = self.n;
        let mut m = Multipliers {
            travel: vec![0.0; n + 1],
            tire: vec![0.0; n + 1],
            force: vec![0.0; n + 1],
            rho: 10.0,
        };
        let mut u: Vec<f64> = c0.iter().map(|&c| (c - lo) / span).collect();
        let bounds = Bounds::new(vec![0.0; n], vec![1.0; n]).expect("a unit box");
        let mut iterations = 0;
        let (mut f, mut violation) = self.evaluate(&to_c(&u));
        let mut last_violation = f64::INFINITY;
        for _ in 0..budget.rounds {
            let mut fg = |u: &[f64], g: &mut [f64]| {
                let c = to_c(u);
                let limits = self.limits;
                let mut penalty = |k: usize, x: &[f64; 4], ck: f64| {
                    let mut value = 0.0;
                    let (mut dx, mut dc) = ([0.0; 4], 0.0);
                    let at = limits.at((k, n), x, ck, self.plant.damping());
                    for (j, (gk, gx, gc)) in at.into_iter().enumerate() {
                        let mu = [&m.travel, &m.tire, &m.force][j][k];
                        let shifted = gk + mu / m.rho;
                        if shifted > 0.0 {
                            value += 0.5 * m.rho * (shifted * shifted - (mu / m.rho).powi(2));
                            let s = m.rho * shifted;
                            for i in 0..4 {
                                dx[i] += s * gx[i];
                            }
                            dc += s * gc;
                        } else if mu > 0.0 {
                            value -= 0.5 * mu * mu / m.rho;
                        }
                    }
                    (value, dx, dc)
                };
                let v = self
                    .plant
                    .cost_and_gradient(&c, &self.w, [0.0; 4], &mut penalty, g);
                g.iter_mut().for_each(|x| *x *= span);
                v
            };
            let r = projected_lbfgs(
                &mut fg,
                &u,
                &bounds,
                &LbfgsOptions {
                    max_iterations: budget.iterations,
                    ..LbfgsOptions::default()
                },
            );
            iterations += r.iterations;
            u = r.x;
            let c = to_c(&u);
            let (states, fc) = self.plant.simulate(&c, &self.w, [0.0; 4]);
            f = fc;
            violation = self.violation(&c, &states);
            if violation <= TOLERANCE {
                break;
            }
            for (k, x) in states.iter().enumerate() {
                for (j, (gk, _, _)) in self
                    .limits
                    .at((k, n), x, c[k.min(n - 1)], self.plant.damping())
                    .into_iter()
                    .enumerate()
                {
                    let rho = m.rho;
                    let mu = match j {
                        0 => &mut m.travel,
                        1 => &mut m.tire,
                        _ => &mut m.force,
                    };
                    if gk.is_finite() {
                        mu[k] = (mu[k] + rho * gk).max(0.0);
                    }
                }
            }
            if violation > 0.25 * last_violation {
                m.rho *= 10.0;
            }
            last_violation = violation;
        }
        (to_c(&u), f, violation, iterations)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_force_limits_gradient_on_a_band_matches_central_differences() {
        let band = crate::model::DamperBand::new(
            super::super::super::damper_plant::tests::digressive().to_vec(),
            None,
        )
        .unwrap();
        let damping = Damping::of_band(&band);
        let limits = NodeLimits {
            travel: Default::default(),
            tire: None,
            force: Some(800.0),
        };
        let g = |x: &[f64; 4], c: f64| limits.at((3, 10), x, c, &damping)[2];
        for (x, c) in [([0.0, 0.25, 0.0, -0.1], 0.3), ([0.0, -0.4, 0.0, 0.2], 0.8)] {
            let (_, dx, dc) = g(&x, c);
            let e = 1e-7;
            let fd_c = (g(&x, c + e).0 - g(&x, c - e).0) / (2.0 * e);
            assert!(
                (fd_c - dc).abs() < 1e-6 * dc.abs().max(1.0),
                "{fd_c} vs {dc}"
            );
            for i in [1, 3] {
                let (mut xp, mut xm) = (x, x);
                xp[i] += e;
                xm[i] -= e;
                let fd = (g(&xp, c).0 - g(&xm, c).0) / (2.0 * e);
                assert!(
                    (fd - dx[i]).abs() < 1e-6 * dx[i].abs().max(1.0),
                    "{i}: {fd} vs {}",
                    dx[i]
                );
            }
        }
    }
}
