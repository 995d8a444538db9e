//! Exact discretisation of the linear plant with the force and the road velocity held over
//! each interval, and the cost integrated exactly over it (Van Loan 1978).

use crate::lq::LinearPlant;
use nalgebra::{SMatrix, Vector4};

/// One interval `h` of the plant: `x_{k+1} = Φ [x_k; u_k; w_k]` (the first four rows of the
/// augmented transition) and the cost `∫ xᵀQx + 2xᵀN u + R u² dt = zᵀ M z` over it, with
/// `z = [x_k; u_k; w_k]` (`u` the force, `w` the road velocity).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    /// The augmented transition `e^{A_aug h}` (6 x 6).
    pub phi: SMatrix<f64, 6, 6>,
    /// The exact interval cost matrix (6 x 6, symmetric).
    pub m: SMatrix<f64, 6, 6>,
}

impl Interval {
    /// The interval of length `h` of `plant`.
    pub fn of(plant: &LinearPlant, h: f64) -> Self {
        let mut a = SMatrix::<f64, 6, 6>::zeros();
        a.fixed_view_mut::<4, 4>(0, 0).copy_from(&plant.a);
        a.fixed_view_mut::<4, 1>(0, 4).copy_from(&plant.b);
        a.fixed_view_mut::<4, 1>(0, 5).copy_from(&plant.e);
        let mut q = SMatrix::<f64, 6, 6>::zeros();
        q.fixed_view_mut::<4, 4>(0, 0).copy_from(&plant.q);
        q.fixed_view_mut::<4, 1>(0, 4).copy_from(&plant.n);
        q.fixed_view_mut::<1, 4>(4, 0)
            .copy_from(&plant.n.transpose());
        q[(4, 4)] = plant.r;
        // Van Loan: exp([[-Aᵀ, Q], [0, A]] h) = [[., F12], [0, Φ]], M = Φᵀ F12.
        let mut c = SMatrix::<f64, 12, 12>::zeros();
        c.fixed_view_mut::<6, 6>(0, 0)
            .copy_from(&(-a.transpose() * h));
        c.fixed_view_mut::<6, 6>(0, 6).copy_from(&(q * h));
        c.fixed_view_mut::<6, 6>(6, 6).copy_from(&(a * h));
        let e = c.exp();
        let phi: SMatrix<f64, 6, 6> = e.fixed_view::<6, 6>(6, 6).into_owned();
        let f12: SMatrix<f64, 6, 6> = e.fixed_view::<6, 6>(0, 6).into_owned();
        let m = phi.transpose() * f12;
        Interval {
            phi,
            m: 0.5 * (m + m.transpose()),
        }
    }

    /// The state after the interval from `x` with the force `u` and road velocity `w`.
    pub fn step(&self, x: &Vector4<f64>, u: f64, w: f64) -> Vector4<f64> {
        let z = SMatrix::<f64, 6, 1>::from_iterator(x.iter().copied().chain([u, w]));
        (self.phi * z).fixed_rows::<4>(0).into_owned()
    }

    /// The interval's cost from `x` with `u` and `w`.
    pub fn cost(&self, x: &Vector4<f64>, u: f64, w: f64) -> f64 {
        let z = SMatrix::<f64, 6, 1>::from_iterator(x.iter().copied().chain([u, w]));
        (z.transpose() * self.m * z)[(0, 0)]
    }
}
