//! The continuous algebraic Riccati equation with a cross term,
//!
//! ```text
//! Aᵀ X + X A - (X B + N) R⁻¹ (Bᵀ X + Nᵀ) + Q = 0,
//! ```
//!
//! for one input, by Newton-Kleinman iteration (each step a Lyapunov equation, solved as its
//! 16 x 16 Kronecker system with nalgebra's LU) from a stabilising gain. nalgebra has no
//! Riccati solver; for a 4 x 4 problem this is short, exact to rounding, and needs no ordered
//! Schur form.

use crate::error::{QvmError, Result};
use nalgebra::{Matrix4, RowVector4, SMatrix, SVector, Vector4};

/// The solution `X` and the optimal gain `K = R⁻¹ (Bᵀ X + Nᵀ)` (`u = -K x`) of the Riccati
/// equation, from the stabilising start gain `k0`.
///
/// ```
/// use nalgebra::{Matrix4, Vector4, RowVector4};
/// // Four decoupled integrators' worth of a scalar check: ẋ = u, cost x² + u², X = 1, K = 1.
/// let a = Matrix4::zeros();
/// let b = Vector4::new(1.0, 0.0, 0.0, 0.0);
/// let q = Matrix4::from_diagonal(&Vector4::new(1.0, 1.0, 1.0, 1.0));
/// let a = a - Matrix4::from_diagonal(&Vector4::new(0.0, 1.0, 1.0, 1.0));
/// let (x, k) = qvm_core::lq::solve_care(&a, &b, &q, &Vector4::zeros(), 1.0, &RowVector4::new(1.0, 0.0, 0.0, 0.0)).unwrap();
/// assert!((x[(0, 0)] - 1.0).abs() < 1e-12 && (k[0] - 1.0).abs() < 1e-12);
/// ```
pub fn solve_care(
    a: &Matrix4<f64>,
    b: &Vector4<f64>,
    q: &Matrix4<f64>,
    n: &Vector4<f64>,
    r: f64,
    k0: &RowVector4<f64>,
) -> Result<(Matrix4<f64>, RowVector4<f64>)> {
    if !(r > 0.0 && r.is_finite()) {
        return Err(QvmError::invalid(
            "r",
            r,
            "the force weight must be positive",
        ));
    }
    let mut k = *k0;
    let mut x = Matrix4::zeros();
    for _ in 0..100 {
        let acl = a - b * k;
        if !is_stable(&acl) {
            return Err(QvmError::Inconsistent {
                field: "lqr".into(),
                reason: "the Newton-Kleinman iteration lost a stabilising gain".into(),
            });
        }
        // Cost of u = -K x: xᵀ (Q - N K - Kᵀ Nᵀ + Kᵀ R K) x.
        let qk = q - n * k - k.transpose() * n.transpose() + k.transpose() * k * r;
        let next = lyapunov(&acl, &qk)?;
        let k_next = (b.transpose() * next + n.transpose()) / r;
        let change = (next - x).amax() / next.amax().max(f64::MIN_POSITIVE);
        x = next;
        k = k_next;
        if change < 1e-14 {
            break;
        }
    }
    let x = 0.5 * (x + x.transpose());
    Ok((x, k))
}

/// `X` with `Aᵀ X + X A + Q = 0`, as the Kronecker system `(I ⊗ Aᵀ + Aᵀ ⊗ I) vec X = -vec Q`.
fn lyapunov(a: &Matrix4<f64>, q: &Matrix4<f64>) -> Result<Matrix4<f64>> {
    let at = a.transpose();
    let mut m = SMatrix::<f64, 16, 16>::zeros();
    for i in 0..4 {
        for j in 0..4 {
            for p in 0..4 {
                // vec is column-major: X[(r, c)] at r + 4 c.
                m[(i + 4 * j, p + 4 * j)] += at[(i, p)];
                m[(i + 4 * j, i + 4 * p)] += at[(j, p)];
            }
        }
    }
    let rhs = SVector::<f64, 16>::from_iterator(q.iter().map(|v| -v));
    let sol = m.lu().solve(&rhs).ok_or_else(|| QvmError::Inconsistent {
        field: "lqr".into(),
        reason: "the Lyapunov equation is singular".into(),
    })?;
    Ok(Matrix4::from_iterator(sol.iter().copied()))
}

/// Whether every eigenvalue of `a` has a negative real part (nalgebra's Schur form).
fn is_stable(a: &Matrix4<f64>) -> bool {
    a.complex_eigenvalues().iter().all(|l| l.re < 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lyapunov_solution_satisfies_its_equation() {
        #[rustfmt::skip]
        let a = Matrix4::new(
            -1.0, 2.0, 0.0, 0.5,
            0.0, -3.0, 1.0, 0.0,
            0.3, 0.0, -2.0, 1.0,
            0.0, -1.0, 0.0, -1.5,
        );
        let q = Matrix4::from_diagonal(&Vector4::new(1.0, 2.0, 3.0, 4.0));
        let x = lyapunov(&a, &q).unwrap();
        assert!((a.transpose() * x + x * a + q).amax() < 1e-12);
    }
}
