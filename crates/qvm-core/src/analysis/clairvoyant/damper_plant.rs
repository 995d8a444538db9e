//! The linear plant with a variable damper `D = -F(v, u)` whose command `u` is held over each
//! interval (`c` in `F = c v`, or a measured band's share), integrated by RK4 on equal
//! substeps with the cost as a fifth state, and the exact gradient of that discrete cost (plus
//! node penalties) with respect to every interval's `u`, by the discrete adjoint of the same
//! RK4 steps.

use crate::model::{DamperBand, DamperRange, ElementTable};
use crate::vehicle::{Vehicle, G};

/// The damper the optimum commands: its force `F(v, u)` resisting `v` (the body's is `-F`),
/// with the command `u` in [`Damping::bounds`].
#[derive(Debug, Clone, PartialEq)]
pub enum Damping {
    /// `F = c v`, `c` in the range, N s/m.
    Range(DamperRange),
    /// `F = soft(v) + s (hard(v) - soft(v))`, `s` in `[0, 1]`: a measured band's softest and
    /// hardest curves (every force between them is producible).
    Band {
        /// The softest curve.
        soft: Box<ElementTable>,
        /// The hardest curve.
        hard: Box<ElementTable>,
    },
}

impl Damping {
    /// The band's softest and hardest curves.
    pub fn of_band(band: &DamperBand) -> Self {
        let t = band.tables();
        Damping::Band {
            soft: Box::new(t[0].clone()),
            hard: Box::new(t[t.len() - 1].clone()),
        }
    }

    /// The command's bounds.
    pub fn bounds(&self) -> (f64, f64) {
        match self {
            Damping::Range(r) => (r.c_min, r.c_max),
            Damping::Band { .. } => (0.0, 1.0),
        }
    }

    /// `F(v, u)`, N.
    #[inline]
    pub fn force(&self, v: f64, u: f64) -> f64 {
        match self {
            Damping::Range(_) => u * v,
            Damping::Band { soft, hard } => {
                let s = soft.force(v);
                s + u * (hard.force(v) - s)
            }
        }
    }

    /// `(∂F/∂v, ∂F/∂u)`.
    #[inline]
    pub fn partials(&self, v: f64, u: f64) -> (f64, f64) {
        let (_, fv, fu) = self.force_and_partials(v, u);
        (fv, fu)
    }

    /// `(F, ∂F/∂v, ∂F/∂u)`, each curve read once.
    #[inline]
    pub fn force_and_partials(&self, v: f64, u: f64) -> (f64, f64, f64) {
        match self {
            Damping::Range(_) => (u * v, u, v),
            Damping::Band { soft, hard } => {
                let (s, ds) = (soft.force(v), soft.slope(v));
                let (h, dh) = (hard.force(v), hard.slope(v));
                (s + u * (h - s), ds + u * (dh - ds), h - s)
            }
        }
    }
}

/// RK4's weights and stage offsets.
const B: [f64; 4] = [1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0];
const A: [f64; 3] = [0.5, 0.5, 1.0];

/// A penalty at node `k`: its value, its gradient in the node's state and in the `c` held
/// from the node (the last node takes the last interval's `c`).
pub type NodePenalty<'a> = dyn FnMut(usize, &[f64; 4], f64) -> (f64, [f64; 4], f64) + 'a;

/// The plant on the state `[z_s - z_u, ż_s, z_u - z_r, ż_u]`.
#[derive(Debug, Clone, PartialEq)]
pub struct DamperPlant {
    damping: Damping,
    ms: f64,
    mu: f64,
    ks: f64,
    kt: f64,
    alpha: f64,
    /// The interval, s.
    pub h: f64,
    /// RK4 substeps per interval.
    pub substeps: usize,
    /// `1 / (g² T)`: the cost rate's scale, so that the cost is the paper's `f`.
    kappa: f64,
}

impl DamperPlant {
    /// The tangent plant of `vehicle` (`k_s1`, `k_t1`) with `damping`, over `n` intervals of
    /// `h`.
    pub fn new(
        vehicle: &Vehicle,
        damping: Damping,
        alpha: f64,
        (h, n): (f64, usize),
        substeps: usize,
    ) -> Self {
        DamperPlant {
            damping,
            ms: vehicle.ms,
            mu: vehicle.mu,
            ks: vehicle.ks1,
            kt: vehicle.kt1,
            alpha,
            h,
            substeps,
            kappa: 1.0 / (G * G * h * n as f64),
        }
    }

    /// The damper.
    pub fn damping(&self) -> &Damping {
        &self.damping
    }

    /// Body and wheel accelerations at `x` with the command `c`.
    #[inline]
    pub fn accelerations(&self, x: &[f64; 4], c: f64) -> (f64, f64) {
        self.accelerations_with(x, self.damping.force(x[1] - x[3], c))
    }

    /// Body and wheel accelerations at `x` with the damper force `f`.
    #[inline]
    fn accelerations_with(&self, x: &[f64; 4], f: f64) -> (f64, f64) {
        (
            (-self.ks * x[0] - f) / self.ms,
            (self.ks * x[0] + f - self.kt * x[2]) / self.mu,
        )
    }

    #[inline]
    fn rate(&self, x: &[f64; 4], c: f64, w: f64) -> ([f64; 4], f64) {
        let (a_s, a_u) = self.accelerations(x, c);
        (
            [x[1] - x[3], a_s, x[3] - w, a_u],
            self.kappa * (a_s * a_s + self.alpha * a_u * a_u),
        )
    }

    /// `Jᵀ μ` of the rate at `x` (state part `mu`, cost part `mq`), and its `c` derivative
    /// `μ · ∂F/∂c`.
    #[inline]
    fn pullback(&self, x: &[f64; 4], c: f64, mu: &[f64; 4], mq: f64) -> ([f64; 4], f64) {
        let (f, fv, fc) = self.damping.force_and_partials(x[1] - x[3], c);
        let (a_s, a_u) = self.accelerations_with(x, f);
        let (ms, muu) = (self.ms, self.mu);
        // ∂a_s/∂x and ∂a_u/∂x.
        let das = [-self.ks / ms, -fv / ms, 0.0, fv / ms];
        let dau = [self.ks / muu, fv / muu, -self.kt / muu, -fv / muu];
        let (ws, wu) = (
            2.0 * self.kappa * a_s * mq,
            2.0 * self.kappa * self.alpha * a_u * mq,
        );
        let mut out = [0.0; 4];
        for i in 0..4 {
            out[i] = (mu[1] + ws) * das[i] + (mu[3] + wu) * dau[i];
        }
        out[1] += mu[0];
        out[3] += -mu[0] + mu[2];
        let dc = (mu[1] + ws) * (-fc / ms) + (mu[3] + wu) * (fc / muu);
        (out, dc)
    }

    /// The node states from `x0` with `c[k]` and the road velocity `w[k]` held over interval
    /// `k`, and the cost `f`.
    pub fn simulate(&self, c: &[f64], w: &[f64], x0: [f64; 4]) -> (Vec<[f64; 4]>, f64) {
        let mut states = Vec::with_capacity(c.len() + 1);
        let mut x = x0;
        let mut q = 0.0;
        states.push(x);
        let dt = self.h / self.substeps as f64;
        for (&ck, &wk) in c.iter().zip(w) {
            for _ in 0..self.substeps {
                let (x_next, dq) = self.rk4(&x, ck, wk, dt, None);
                x = x_next;
                q += dq;
            }
            states.push(x);
        }
        (states, q)
    }

    /// One RK4 step; `stages` keeps the four stage inputs for the adjoint.
    #[inline]
    fn rk4(
        &self,
        x: &[f64; 4],
        c: f64,
        w: f64,
        dt: f64,
        stages: Option<&mut Vec<[f64; 4]>>,
    ) -> ([f64; 4], f64) {
        let mut y = *x;
        let (mut sum, mut q) = ([0.0; 4], 0.0);
        let mut keep = stages;
        for i in 0..4 {
            if let Some(s) = keep.as_deref_mut() {
                s.push(y);
            }
            let (k, kq) = self.rate(&y, c, w);
            for j in 0..4 {
                sum[j] += B[i] * k[j];
            }
            q += B[i] * kq;
            if i < 3 {
                for j in 0..4 {
                    y[j] = x[j] + A[i] * dt * k[j];
                }
            }
        }
        let mut out = *x;
        for j in 0..4 {
            out[j] += dt * sum[j];
        }
        (out, dt * q)
    }

    /// The cost plus the node penalties, and its gradient in every `c[k]` into `grad`.
    pub fn cost_and_gradient(
        &self,
        c: &[f64],
        w: &[f64],
        x0: [f64; 4],
        penalty: &mut NodePenalty<'_>,
        grad: &mut [f64],
    ) -> f64 {
        let n = c.len();
        let m = self.substeps;
        let dt = self.h / m as f64;
        let mut stages: Vec<[f64; 4]> = Vec::with_capacity(4 * m * n);
        let mut nodes = Vec::with_capacity(n + 1);
        let mut x = x0;
        let mut q = 0.0;
        nodes.push(x);
        for (&ck, &wk) in c.iter().zip(w) {
            for _ in 0..m {
                let (x_next, dq) = self.rk4(&x, ck, wk, dt, Some(&mut stages));
                x = x_next;
                q += dq;
            }
            nodes.push(x);
        }
        let mut total = q;
        grad.iter_mut().for_each(|g| *g = 0.0);
        let mut lambda = [0.0; 4];
        for k in (0..=n).rev() {
            let ck = c[k.min(n - 1)];
            let (p, dp_dx, dp_dc) = penalty(k, &nodes[k], ck);
            total += p;
            for j in 0..4 {
                lambda[j] += dp_dx[j];
            }
            grad[k.min(n - 1)] += dp_dc;
            if k == 0 {
                break;
            }
            let (iv, ck, _wk) = (k - 1, c[k - 1], w[k - 1]);
            for s in (0..m).rev() {
                let base = 4 * (iv * m + s);
                let mut nu_next = [0.0; 4];
                let mut acc = [0.0; 4];
                for i in (0..4).rev() {
                    let mut mu = [0.0; 4];
                    for j in 0..4 {
                        mu[j] = B[i] * dt * lambda[j]
                            + if i < 3 { A[i] * dt * nu_next[j] } else { 0.0 };
                    }
                    let (nu, dc) = self.pullback(&stages[base + i], ck, &mu, B[i] * dt);
                    grad[iv] += dc;
                    for j in 0..4 {
                        acc[j] += nu[j];
                    }
                    nu_next = nu;
                }
                for j in 0..4 {
                    lambda[j] += acc[j];
                }
            }
        }
        total
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;

    /// A digressive band's curves: soft and hard, bending over at 0.2 m/s, unequal in bump and
    /// rebound.
    pub(in crate::analysis::clairvoyant) fn digressive() -> [ElementTable; 2] {
        let v = [-1.0, -0.2, 0.0, 0.1, 0.3, 1.0];
        [1.0, 4.0].map(|k: f64| {
            let f: Vec<f64> = [-900.0, -420.0, 0.0, 150.0, 330.0, 600.0]
                .iter()
                .map(|f| k * f)
                .collect();
            ElementTable::damper(&v, &f).unwrap()
        })
    }

    #[test]
    fn a_band_spans_its_softest_and_hardest_curves() {
        let v = [-1.0, 0.0, 1.0];
        let line = |c: f64| ElementTable::damper(&v, &[-c, 0.0, c]).unwrap();
        let band = DamperBand::new(vec![line(1e3), line(2e3), line(5e3)], None).unwrap();
        let d = Damping::of_band(&band);
        assert_eq!(d.bounds(), (0.0, 1.0));
        assert_eq!([d.force(0.5, 0.0), d.force(0.5, 1.0)], [500.0, 2500.0]);
        assert_eq!(d.partials(0.5, 0.25), (2000.0, 2000.0));
    }

    /// The gradient of `plant`'s cost plus `pen` at `c` against central differences of step
    /// `step(c_k)` at four intervals, to 1e-6.
    fn assert_gradient(
        plant: &DamperPlant,
        c: &[f64],
        pen: &mut NodePenalty<'_>,
        step: impl Fn(f64) -> f64,
    ) -> f64 {
        let n = c.len();
        let w: Vec<f64> = (0..n).map(|k| 0.3 * (k as f64 * 0.2).sin()).collect();
        let x0 = [0.01, 0.2, -0.003, -0.1];
        let mut g = vec![0.0; n];
        let f0 = plant.cost_and_gradient(c, &w, x0, pen, &mut g);
        for k in [0, 7, 20, 39] {
            let e = step(c[k]);
            let (mut cp, mut cm) = (c.to_vec(), c.to_vec());
            cp[k] += e;
            cm[k] -= e;
            let mut scratch = vec![0.0; n];
            let fp = plant.cost_and_gradient(&cp, &w, x0, pen, &mut scratch);
            let fm = plant.cost_and_gradient(&cm, &w, x0, pen, &mut scratch);
            let fd = (fp - fm) / (2.0 * e);
            assert!(
                (fd - g[k]).abs() <= 1e-6 * g[k].abs().max(1e-12),
                "k={k}: {fd} vs {}",
                g[k]
            );
        }
        f0 - plant.simulate(c, &w, x0).1
    }

    #[test]
    fn the_band_gradient_matches_central_differences() {
        let [soft, hard] = digressive();
        let band = Damping::Band {
            soft: Box::new(soft),
            hard: Box::new(hard),
        };
        let n = 40;
        let plant = DamperPlant::new(&Vehicle::paper(), band, 5.0, (1e-3, n), 3);
        let c: Vec<f64> = (0..n).map(|k| (k as f64 / n as f64).sqrt()).collect();
        let mut pen = |k: usize, x: &[f64; 4], _ck: f64| {
            let s = 1e3 * k as f64;
            (s * x[0] * x[0], [2.0 * s * x[0], 0.0, 0.0, 0.0], 0.0)
        };
        assert_gradient(&plant, &c, &mut pen, |_| 1e-5);
    }

    #[test]
    fn the_gradient_matches_central_differences() {
        let v = Vehicle::paper();
        let n = 40;
        let range = DamperRange::of_vehicle(&v);
        let plant = DamperPlant::new(&v, Damping::Range(range), 5.0, (1e-3, n), 3);
        let c: Vec<f64> = (0..n).map(|k| 1000.0 + 300.0 * k as f64).collect();
        let mut pen = |k: usize, x: &[f64; 4], ck: f64| {
            let s = 1e3 * k as f64;
            (
                s * x[0] * x[0] + 1e-9 * ck * x[1],
                [2.0 * s * x[0], 1e-9 * ck, 0.0, 0.0],
                1e-9 * x[1],
            )
        };
        // The penalties add to the cost.
        assert!(assert_gradient(&plant, &c, &mut pen, |c| 1e-3 * c) > 0.0);
    }
}
