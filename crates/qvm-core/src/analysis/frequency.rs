//! Frequency response and modes of the linear models.
//!
//! For `ẋ = A x + b z_r` (the passive linear model of Eq. 21, or the linearisation of the active
//! law about equilibrium) and an output `y = c x + d z_r`, the transfer function from the road is
//! `H(jω) = c (jω I - A)^-1 b + d`. The outputs are body displacement, body acceleration,
//! suspension travel and dynamic tire force.

use crate::error::{require_positive, QvmError, Result};
use crate::model::QuarterCar;
use crate::road::Flat;
use crate::{Gains, SystemKind, Vehicle};
use nalgebra::{Complex, Matrix4, SVector};
use std::f64::consts::PI;

/// The complex type of the responses.
pub type Complex64 = Complex<f64>;

/// One frequency of the response: complex gains from `z_r`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrequencyPoint {
    /// Frequency, Hz.
    pub f: f64,
    /// `z_s / z_r`.
    pub body_displacement: Complex<f64>,
    /// `z̈_s / z_r`, 1/s^2.
    pub body_acceleration: Complex<f64>,
    /// `(z_s - z_u) / z_r`.
    pub suspension_travel: Complex<f64>,
    /// `F_t / z_r`, N/m.
    pub tire_force: Complex<f64>,
}

/// A vibration mode from the eigenvalues of `A`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeShape {
    /// Undamped natural frequency `|λ| / 2π`, Hz.
    pub natural_frequency: f64,
    /// Damping ratio `-Re λ / |λ|`.
    pub damping_ratio: f64,
}

fn system_matrices(
    kind: SystemKind,
    vehicle: &Vehicle,
    gains: Gains,
) -> Result<(Matrix4<f64>, SVector<f64, 4>, f64)> {
    if !matches!(kind, SystemKind::PassiveLinear | SystemKind::Active) {
        return Err(QvmError::Inconsistent {
            field: "system".into(),
            reason: format!("the frequency response is for passive-linear or active, not {kind}"),
        });
    }
    let vehicle = vehicle.validated()?;
    let gains = Gains::new(gains.bs, gains.bu)?;
    let car = QuarterCar::new(kind, vehicle, gains, &Flat);
    let (a, b) = car.linearisation().expect("linear system");
    let kt = if kind == SystemKind::PassiveLinear {
        vehicle.kt
    } else {
        vehicle.kt1
    };
    Ok((a, b, kt))
}

/// The default band of a frequency response: 200 frequencies from 0.1 to 50 Hz.
pub const DEFAULT_BAND: (f64, f64, usize) = (0.1, 50.0, 200);

/// `n >= 2` frequencies spaced logarithmically from `f_min` to `f_max`, Hz.
///
/// ```
/// let f = qvm_core::analysis::frequency::log_frequencies(0.1, 10.0, 3);
/// assert_eq!(f[0], 0.1);
/// assert!((f[1] - 1.0).abs() < 1e-15 && (f[2] - 10.0).abs() < 1e-14);
/// ```
pub fn log_frequencies(f_min: f64, f_max: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| f_min * (f_max / f_min).powf(i as f64 / (n - 1) as f64))
        .collect()
}

/// The most frequencies [`frequency_response`] evaluates at once.
pub const MAX_FREQUENCIES: usize = 1 << 24;

/// Refuses more than [`MAX_FREQUENCIES`] frequencies, before anything is allocated.
///
/// ```
/// assert!(qvm_core::analysis::frequency::check_frequency_count(200).is_ok());
/// assert!(qvm_core::analysis::frequency::check_frequency_count(1 << 30).is_err());
/// ```
pub fn check_frequency_count(n: usize) -> Result<()> {
    if n > MAX_FREQUENCIES {
        return Err(QvmError::invalid(
            "frequencies",
            n as f64,
            &format!("must be at most {MAX_FREQUENCIES}"),
        ));
    }
    Ok(())
}

/// The response at each frequency (Hz) of `kind` (passive linear, or active with the linear
/// parts `k_s1`, `k_t1` of the spring and tire).
///
/// ```
/// use qvm_core::{analysis::frequency::frequency_response, Gains, SystemKind, Vehicle};
/// let r = frequency_response(SystemKind::PassiveLinear, &Vehicle::paper(), Gains::paper_best(), &[0.01, 1.0]).unwrap();
/// assert!((r[0].body_displacement.norm() - 1.0).abs() < 1e-3); // the body follows a slow road
/// ```
pub fn frequency_response(
    kind: SystemKind,
    vehicle: &Vehicle,
    gains: Gains,
    frequencies: &[f64],
) -> Result<Vec<FrequencyPoint>> {
    check_frequency_count(frequencies.len())?;
    let (a, b, kt) = system_matrices(kind, vehicle, gains)?;
    // An unstable loop has no steady state to respond with.
    if let Some(p) = a.complex_eigenvalues().iter().find(|p| p.re > 0.0) {
        return Err(QvmError::Inconsistent {
            field: "bs".into(),
            reason: format!(
                "the closed loop with b_s = {} and b_u = {} N s/m is unstable (a pole at {:.4} {:+.4}i 1/s): it has no frequency response; gains that stabilise it",
                crate::error::readable(gains.bs),
                crate::error::readable(gains.bu),
                p.re,
                p.im
            ),
        });
    }
    let ac = a.map(|v| Complex::new(v, 0.0));
    let bc = b.map(|v| Complex::new(v, 0.0));
    frequencies
        .iter()
        .map(|&f| {
            require_positive("frequency", f)?;
            let jw = Complex::new(0.0, 2.0 * PI * f);
            let m = Matrix4::<Complex<f64>>::identity() * jw - ac;
            let x = m.lu().solve(&bc).ok_or_else(|| QvmError::Inconsistent {
                field: "frequency".into(),
                reason: format!("{f} Hz is an undamped natural frequency"),
            })?;
            Ok(FrequencyPoint {
                f,
                body_displacement: x[0],
                body_acceleration: x[0] * jw * jw,
                suspension_travel: x[0] - x[1],
                tire_force: (x[1] - Complex::new(1.0, 0.0)) * kt,
            })
        })
        .collect()
}

/// The two modes (body bounce first, then wheel hop), from the eigenvalues of `A`.
///
/// ```
/// use qvm_core::{analysis::frequency::modes, Gains, SystemKind, Vehicle};
/// let m = modes(SystemKind::PassiveLinear, &Vehicle::paper(), Gains::paper_best()).unwrap();
/// assert!(m[0].natural_frequency < m[1].natural_frequency);
/// ```
pub fn modes(kind: SystemKind, vehicle: &Vehicle, gains: Gains) -> Result<Vec<ModeShape>> {
    let (a, _, _) = system_matrices(kind, vehicle, gains)?;
    let mut eig: Vec<Complex<f64>> = a.complex_eigenvalues().iter().copied().collect();
    // One of each conjugate pair (or both real roots of an overdamped mode, paired by size).
    eig.sort_by(|p, q| p.norm().total_cmp(&q.norm()));
    let mut out: Vec<ModeShape> = eig
        .chunks(2)
        .map(|pair| {
            let wn = (pair[0].norm() * pair[1].norm()).sqrt();
            let zeta = -(pair[0].re + pair[1].re) / (2.0 * wn);
            ModeShape {
                natural_frequency: wn / (2.0 * PI),
                damping_ratio: zeta,
            }
        })
        .collect();
    out.sort_by(|p, q| p.natural_frequency.total_cmp(&q.natural_frequency));
    Ok(out)
}
