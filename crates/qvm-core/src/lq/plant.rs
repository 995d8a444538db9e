//! The linear active plant (`k_s1`, `k_t1`, no damper, the actuator force `F` on the body) on
//! the standard quarter-car state `x = [z_s - z_u, ż_s, z_u - z_r, ż_u]`, with the road
//! velocity `ż_r` as the disturbance, and the paper's cost in the force:
//!
//! ```text
//! ẋ = A x + B F + E ż_r
//! J = ∫ z̈_s² + α z̈_u² + q_travel (z_s - z_u)² + q_tire (z_u - z_r)² + r F² dt
//!   = ∫ xᵀ Q x + 2 xᵀ N F + R F² dt
//! ```
//!
//! `z̈_s = (-k_s1 x_1 + F) / m_s` and `z̈_u = (k_s1 x_1 - k_t1 x_3 - F) / m_u` carry the force
//! directly, hence the cross term `N`.

use crate::error::{require_non_negative, Result};
use crate::vehicle::Vehicle;
use nalgebra::{Matrix2x4, Matrix4, Vector2, Vector4};

/// The weights of the cost beyond the paper's accelerations, in `(m/s²)²` per unit squared.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LqWeights {
    /// On the suspension travel `(z_s - z_u)²`, 1/s⁴.
    pub q_travel: f64,
    /// On the tire deflection `(z_u - z_r)²`, 1/s⁴.
    pub q_tire: f64,
    /// On the force `F²`, (m/s²)²/N².
    pub r: f64,
}

impl LqWeights {
    /// Check that every weight is finite and non-negative; the error names it.
    pub fn validated(self) -> Result<Self> {
        require_non_negative("q_travel", self.q_travel)?;
        require_non_negative("q_tire", self.q_tire)?;
        require_non_negative("r", self.r)?;
        Ok(self)
    }
}

/// The linear active plant and its cost matrices.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearPlant {
    /// State matrix `A`.
    pub a: Matrix4<f64>,
    /// Force input `B`.
    pub b: Vector4<f64>,
    /// Road-velocity input `E`.
    pub e: Vector4<f64>,
    /// The accelerations `[z̈_s, z̈_u] = C x + D F`.
    pub c: Matrix2x4<f64>,
    /// The accelerations' force column `D`.
    pub d: Vector2<f64>,
    /// State weight `Q`.
    pub q: Matrix4<f64>,
    /// Cross weight `N`.
    pub n: Vector4<f64>,
    /// Force weight `R`.
    pub r: f64,
}

impl LinearPlant {
    /// The plant of `vehicle` (its `k_s1`, `k_t1`, `m_s`, `m_u`) with the objective weight
    /// `alpha` on the wheel acceleration and the extra weights `w`.
    ///
    /// ```
    /// use qvm_core::lq::{LinearPlant, LqWeights};
    /// let p = LinearPlant::new(&qvm_core::Vehicle::paper(), 5.0, LqWeights::default());
    /// assert_eq!(p.a[(1, 0)], -15302.0 / 295.0);
    /// assert!((p.r - (1.0 / 295.0f64.powi(2) + 5.0 / 39.0f64.powi(2))).abs() < 1e-15);
    /// ```
    pub fn new(vehicle: &Vehicle, alpha: f64, w: LqWeights) -> Self {
        let (ms, mu, ks, kt) = (vehicle.ms, vehicle.mu, vehicle.ks1, vehicle.kt1);
        #[rustfmt::skip]
        let a = Matrix4::new(
            0.0, 1.0, 0.0, -1.0,
            -ks / ms, 0.0, 0.0, 0.0,
            0.0, 0.0, 0.0, 1.0,
            ks / mu, 0.0, -kt / mu, 0.0,
        );
        let b = Vector4::new(0.0, 1.0 / ms, 0.0, -1.0 / mu);
        let e = Vector4::new(0.0, 0.0, -1.0, 0.0);
        #[rustfmt::skip]
        let c = Matrix2x4::new(
            -ks / ms, 0.0, 0.0, 0.0,
            ks / mu, 0.0, -kt / mu, 0.0,
        );
        let d = Vector2::new(1.0 / ms, -1.0 / mu);
        let weight = nalgebra::Matrix2::new(1.0, 0.0, 0.0, alpha);
        let mut q = c.transpose() * weight * c;
        q[(0, 0)] += w.q_travel;
        q[(2, 2)] += w.q_tire;
        let n = c.transpose() * weight * d;
        let r = (d.transpose() * weight * d)[(0, 0)] + w.r;
        LinearPlant {
            a,
            b,
            e,
            c,
            d,
            q,
            n,
            r,
        }
    }

    /// The standard state `[z_s - z_u, ż_s, z_u - z_r, ż_u]` of the model state
    /// `[z_s, z_u, ż_s, ż_u]` on a road at `road_height`.
    #[inline(always)]
    pub fn state_of(x: &[f64; 4], road_height: f64) -> Vector4<f64> {
        Vector4::new(x[0] - x[1], x[2], x[1] - road_height, x[3])
    }
}
