//! The dense output of one accepted step: Shampine's quartic for Dormand-Prince.

use super::tableau::D;
use nalgebra::SVector;

/// A step's dense output with its coefficients at hand, and the step's own solution at its
/// end.
#[derive(Clone, Copy)]
pub(super) struct Evaluator<const N: usize> {
    t_old: f64,
    y_old: SVector<f64, N>,
    dense: Dense<N>,
    t_new: f64,
    y_new: SVector<f64, N>,
}

impl<const N: usize> Evaluator<N> {
    /// The solution at `t` inside the step.
    #[inline(always)]
    pub(super) fn at(&self, t: f64) -> SVector<f64, N> {
        if t == self.t_new {
            self.y_new
        } else {
            self.dense.at(self.t_old, &self.y_old, t)
        }
    }
}

/// Shampine's quartic dense output of Dormand-Prince (the polynomial of scipy's `RK45.P`). In
/// Hairer's form (DOPRI5's `CONTD5`), with `θ = (t - t_old) / h`,
///
/// `y(t) = y_old + θ (Δ + (1 - θ) (c_3 + θ (c_4 + (1 - θ) c_5)))`,
///
/// `Δ = y_new - y_old`, `c_3 = h f_old - Δ`, `c_4 = Δ - h f_new - c_3`, `c_5 = h Σ d_j k_j`:
/// one combination of the stages instead of the four of `K^T P`. Multiplied out in powers of
/// `s = t - t_old` it is `y_old + s (R_0 + s (R_1 + s (R_2 + s R_3)))` with `R_0 = f_old`,
/// `R_1 = (c_4 + c_5 - c_3) / h²`, `R_2 = -(c_4 + 2 c_5) / h³`, `R_3 = c_5 / h⁴`, which is what
/// a sample evaluates (no division by `h` per sample). A test checks it against scipy's matrix.
#[derive(Clone, Copy)]
pub(super) struct Dense<const N: usize> {
    r: [SVector<f64, N>; 4],
}

impl<const N: usize> Dense<N> {
    #[inline(always)]
    fn new(
        h: f64,
        y_old: &SVector<f64, N>,
        y_new: &SVector<f64, N>,
        k: &[SVector<f64, N>; 7],
    ) -> Self {
        let delta = y_new - y_old;
        let c3 = k[0] * h - delta;
        let c4 = delta - k[6] * h - c3;
        let mut d = SVector::<f64, N>::zeros();
        for (kj, dj) in k.iter().zip(D.iter()) {
            if *dj != 0.0 {
                d += kj * *dj;
            }
        }
        // c_5 / h = d; divide the rest by the powers of h.
        let inv_h = 1.0 / h;
        let inv_h2 = inv_h * inv_h;
        Dense {
            r: [
                k[0],
                (c4 - c3) * inv_h2 + d * inv_h,
                -(c4 * (inv_h2 * inv_h) + d * (2.0 * inv_h2)),
                d * (inv_h2 * inv_h),
            ],
        }
    }

    #[inline(always)]
    fn at(&self, t_old: f64, y_old: &SVector<f64, N>, t: f64) -> SVector<f64, N> {
        let (r, s) = (&self.r, t - t_old);
        y_old + (((r[3] * s + r[2]) * s + r[1]) * s + r[0]) * s
    }
}

/// One accepted step with its stages: its dense output (Shampine's quartic for Dormand-Prince),
/// exact at the step's end.
pub struct Interpolant<'k, const N: usize> {
    pub(super) t_old: f64,
    pub(super) h: f64,
    pub(super) t_new: f64,
    pub(super) y_old: SVector<f64, N>,
    pub(super) y_new: SVector<f64, N>,
    pub(super) k: &'k [SVector<f64, N>; 7],
    /// The interpolant's coefficients, computed on first use.
    pub(super) dense: std::cell::OnceCell<Dense<N>>,
}

impl<const N: usize> Interpolant<'_, N> {
    /// [`Interpolant::at`] for many times: the step's coefficients, computed once, with the
    /// step's end.
    #[inline]
    pub(super) fn evaluator(&self) -> Evaluator<N> {
        // Copies that a caller's stores cannot alias; coefficients nobody has asked for yet
        // are computed here rather than through the step's cell.
        let dense = match self.dense.get() {
            Some(d) => *d,
            None => self.new_coefficients(),
        };
        Evaluator {
            t_old: self.t_old,
            y_old: self.y_old,
            dense,
            t_new: self.t_new,
            y_new: self.y_new,
        }
    }

    /// The interpolant's coefficients, computed afresh.
    #[inline(always)]
    pub(super) fn new_coefficients(&self) -> Dense<N> {
        Dense::new(self.h, &self.y_old, &self.y_new, self.k)
    }

    #[inline]
    fn coefficients(&self) -> &Dense<N> {
        self.dense.get_or_init(|| self.new_coefficients())
    }

    /// The interpolating polynomial at `t`.
    #[inline]
    pub(super) fn dense(&self, t: f64) -> SVector<f64, N> {
        self.coefficients().at(self.t_old, &self.y_old, t)
    }

    /// The solution at `t` inside the step: the polynomial, but the step's own solution at its
    /// end.
    #[inline]
    pub fn at(&self, t: f64) -> SVector<f64, N> {
        if t == self.t_new {
            self.y_new
        } else {
            self.dense(t)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ode::tableau::B;

    /// scipy's `RK45.P`: `y(t_old + θ h) = y_old + h K^T P [θ, θ², θ³, θ⁴]`.
    const P: [[f64; 4]; 7] = [
        [
            1.0,
            -8048581381.0 / 2820520608.0,
            8663915743.0 / 2820520608.0,
            -12715105075.0 / 11282082432.0,
        ],
        [0.0, 0.0, 0.0, 0.0],
        [
            0.0,
            131558114200.0 / 32700410799.0,
            -68118460800.0 / 10900136933.0,
            87487479700.0 / 32700410799.0,
        ],
        [
            0.0,
            -1754552775.0 / 470086768.0,
            14199869525.0 / 1410260304.0,
            -10690763975.0 / 1880347072.0,
        ],
        [
            0.0,
            127303824393.0 / 49829197408.0,
            -318862633887.0 / 49829197408.0,
            701980252875.0 / 199316789632.0,
        ],
        [
            0.0,
            -282668133.0 / 205662961.0,
            2019193451.0 / 616988883.0,
            -1453857185.0 / 822651844.0,
        ],
        [
            0.0,
            40617522.0 / 29380423.0,
            -110615467.0 / 29380423.0,
            69997945.0 / 29380423.0,
        ],
    ];

    #[test]
    fn dense_output_is_scipys_quartic() {
        // Arbitrary stages (the identity holds for any, given y_new from the weights B).
        let mut seed = 7u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for _ in 0..50 {
            let k: [SVector<f64, 3>; 7] = std::array::from_fn(|_| SVector::from_fn(|_, _| rnd()));
            let y_old = SVector::<f64, 3>::from_fn(|_, _| rnd());
            let (t_old, h) = (1.5 + rnd(), 0.01 + 0.1 * rnd().abs());
            let y_new = y_old
                + k.iter()
                    .zip(B)
                    .fold(SVector::zeros(), |s, (kj, b)| s + kj * b)
                    * h;
            let dense = Dense::new(h, &y_old, &y_new, &k);
            for theta in [0.0f64, 0.1, 0.25, 0.5, 0.77, 0.9, 1.0] {
                let mut q = SVector::<f64, 3>::zeros();
                for (kj, pj) in k.iter().zip(P) {
                    let p: f64 = (0..4).map(|i| pj[i] * theta.powi(i as i32 + 1)).sum();
                    q += kj * p;
                }
                let scipy = y_old + q * h;
                let ours = dense.at(t_old, &y_old, t_old + theta * h);
                assert!(
                    (ours - scipy).amax() < 1e-14,
                    "θ = {theta}: {ours} vs {scipy}"
                );
            }
            assert_eq!(dense.at(t_old, &y_old, t_old), y_old);
        }
    }
}
