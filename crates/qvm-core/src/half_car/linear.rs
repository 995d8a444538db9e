//! The half car's linearisation `ẏ = A y + B [z_rf, z_rr]` about equilibrium and its frequency
//! response, with the rear road the front's delayed by `L / V`.

use super::config::HalfCarConfig;
use super::vehicle::Axle;
use crate::error::{require_positive, QvmError, Result};
use nalgebra::{Complex, SMatrix, SVector};
use std::f64::consts::PI;

/// `A` (8 x 8) and `B` (8 x 2, the front road's column first).
pub type HalfCarMatrices = (SMatrix<f64, 8, 8>, SMatrix<f64, 8, 2>);

/// The linearisation of `config`'s half car about equilibrium, in the states
/// `[z, θ, z_uf, z_ur, ż, θ̇, ż_uf, ż_ur]`: each axle's (a passive system with its elements'
/// linear rates, or an actuator with a linear law); an error naming the axle otherwise.
///
/// ```
/// use qvm_core::half_car::{half_car_linearisation, AxleSetup, HalfCarConfig};
/// use qvm_core::SystemKind;
/// let linear = AxleSetup { system: SystemKind::PassiveLinear, ..Default::default() };
/// let cfg = HalfCarConfig { front: linear.clone(), rear: linear, ..Default::default() };
/// let (a, b) = half_car_linearisation(&cfg).unwrap();
/// assert_eq!(a[(0, 4)], 1.0);
/// assert!((b[(6, 0)] - 201441.0 / 39.0).abs() < 1e-9);
/// let semi = AxleSetup { system: SystemKind::SemiActive, ..Default::default() };
/// let err = half_car_linearisation(&HalfCarConfig { rear: semi, ..Default::default() });
/// assert!(err.unwrap_err().to_string().contains("rear.system"));
/// ```
pub fn half_car_linearisation(config: &HalfCarConfig) -> Result<HalfCarMatrices> {
    let config = config.clone().validated()?;
    let v = config.vehicle;
    let positions = [v.a, -v.b];
    let mut a = SMatrix::<f64, 8, 8>::zeros();
    let mut b = SMatrix::<f64, 8, 2>::zeros();
    for k in 0..4 {
        a[(k, k + 4)] = 1.0;
    }
    for axle in Axle::BOTH {
        let i = axle.index();
        let cfg = config.axle_config(axle)?;
        let (aq, bq) = cfg.linearisation()?.ok_or_else(|| QvmError::Inconsistent {
            field: format!("{}.system", axle.name()),
            reason: format!(
                "the linearisation needs linear axles (passive-linear, or active with a linear law); the {} axle is {} with the {} law",
                axle.name(),
                cfg.system,
                cfg.law.info.name
            ),
        })?;
        // The axle's corner state [z + x θ, z_u, ż + x θ̇, ż_u] from y.
        let x = positions[i];
        let mut t = SMatrix::<f64, 4, 8>::zeros();
        t[(0, 0)] = 1.0;
        t[(0, 1)] = x;
        t[(1, 2 + i)] = 1.0;
        t[(2, 4)] = 1.0;
        t[(2, 5)] = x;
        t[(3, 6 + i)] = 1.0;
        // The axle's force on the body is m_s,i times its quarter car's body acceleration.
        let ms = cfg.vehicle.ms;
        let force = aq.row(2) * t * ms;
        let force_road = bq[2] * ms;
        for c in 0..8 {
            a[(4, c)] += force[c] / v.mass;
            a[(5, c)] += x * force[c] / v.pitch_inertia;
            a[(6 + i, c)] = (aq.row(3) * t)[c];
        }
        b[(4, i)] = force_road / v.mass;
        b[(5, i)] = x * force_road / v.pitch_inertia;
        b[(6 + i, i)] = bq[3];
    }
    Ok((a, b))
}

/// The complex gains from the front road's height at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfCarResponse {
    /// Frequency, Hz.
    pub f: f64,
    /// Bounce `z`, m/m.
    pub bounce: Complex<f64>,
    /// Pitch `θ`, rad/m.
    pub pitch: Complex<f64>,
    /// Seat acceleration, (m/s^2)/m.
    pub seat_acceleration: Complex<f64>,
}

/// The response at each frequency (Hz) to the front road, the rear road being the front's
/// `L / V` later, `e^{-jωL/V}` at the vehicle's speed `V` (m/s; the run's own road and speed
/// are not read: the response is to a road of every frequency).
pub fn half_car_frequency_response(
    config: &HalfCarConfig,
    speed: Option<f64>,
    frequencies: &[f64],
) -> Result<Vec<HalfCarResponse>> {
    crate::analysis::frequency::check_frequency_count(frequencies.len())?;
    let speed = speed.ok_or_else(|| QvmError::Inconsistent {
        field: "speed".into(),
        reason: "the frequency response needs the vehicle's speed (m/s): the rear road is the front's a wheelbase over it later".into(),
    })?;
    require_positive("speed", speed)?;
    let (a, b) = half_car_linearisation(config)?;
    let delay = config.vehicle.wheelbase() / speed;
    let ac = a.map(|v| Complex::new(v, 0.0));
    let seat = config.seat;
    frequencies
        .iter()
        .map(|&f| {
            require_positive("frequency", f)?;
            let w = 2.0 * PI * f;
            let jw = Complex::new(0.0, w);
            let rear = Complex::from_polar(1.0, -w * delay);
            let u: SVector<Complex<f64>, 8> =
                b.column(0).map(|v| Complex::new(v, 0.0)) + b.column(1).map(|v| rear * v);
            let m = SMatrix::<Complex<f64>, 8, 8>::identity() * jw - ac;
            let y = m.lu().solve(&u).ok_or_else(|| QvmError::Inconsistent {
                field: "frequency".into(),
                reason: format!("{f} Hz is an undamped natural frequency"),
            })?;
            // ÿ = jω ẏ-rows: the accelerations are jω times the velocities y[4], y[5].
            Ok(HalfCarResponse {
                f,
                bounce: y[0],
                pitch: y[1],
                seat_acceleration: jw * (y[4] + y[5] * seat),
            })
        })
        .collect()
}
