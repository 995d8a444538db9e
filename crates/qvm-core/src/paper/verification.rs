//! Closed-form response of a linear model to a sine road (the paper's section 3 check).
//!
//! For `ẋ = A x + b z_r` with `z_r = a sin(ω t)` the exact solution is
//! `x(t) = x_p(t) + e^{A t} (x(0) - x_p(0))` with the particular solution
//! `x_p = S sin(ω t) + C cos(ω t)`, where `A S + ω C = -a b` and `A C - ω S = 0`.

use crate::error::{QvmError, Result};
use crate::model::{QuarterCar, State};
use crate::road::{Flat, Sine};
use crate::{Gains, SystemKind, Vehicle};
use nalgebra::{Matrix4, SMatrix, SVector};

/// The exact response of a linear quarter car to a sine road.
///
/// ```
/// use qvm_core::paper::verification::SineResponse;
/// use qvm_core::{road::Sine, SystemKind, Vehicle};
/// let exact = SineResponse::new(SystemKind::PassiveLinear, &Vehicle::paper(), Sine::paper(), [0.0; 4]).unwrap();
/// let x0 = exact.state(0.0);
/// assert!(x0.iter().all(|v| v.abs() < 1e-12));
/// ```
#[derive(Debug, Clone)]
pub struct SineResponse {
    a: Matrix4<f64>,
    s: State,
    c: State,
    omega: f64,
    x0: State,
}

impl SineResponse {
    /// Build the closed form of the passive linear model (Eq. 21) for a vehicle, road and
    /// initial state.
    pub fn new(kind: SystemKind, vehicle: &Vehicle, road: Sine, x0: [f64; 4]) -> Result<Self> {
        if kind != SystemKind::PassiveLinear {
            return Err(QvmError::Inconsistent {
                field: "system".into(),
                reason: format!("the closed form exists for passive-linear only, not {kind}"),
            });
        }
        let vehicle = vehicle.validated()?;
        let car = QuarterCar::new(kind, vehicle, Gains::paper_best(), &Flat);
        let (a, b) = car.linearisation().expect("passive-linear is linear");
        let w = road.omega;
        let mut m = SMatrix::<f64, 8, 8>::zeros();
        m.fixed_view_mut::<4, 4>(0, 0).copy_from(&a);
        m.fixed_view_mut::<4, 4>(4, 4).copy_from(&a);
        m.fixed_view_mut::<4, 4>(0, 4)
            .copy_from(&(Matrix4::identity() * w));
        m.fixed_view_mut::<4, 4>(4, 0)
            .copy_from(&(Matrix4::identity() * -w));
        let mut rhs = SVector::<f64, 8>::zeros();
        rhs.fixed_rows_mut::<4>(0).copy_from(&(-b * road.amplitude));
        let sol = m.lu().solve(&rhs).ok_or_else(|| QvmError::Inconsistent {
            field: "omega".into(),
            reason: "the road frequency is at resonance of an undamped mode".into(),
        })?;
        let s: State = sol.fixed_rows::<4>(0).into();
        let c: State = sol.fixed_rows::<4>(4).into();
        // A phase shift of the road is a time shift of the particular solution.
        let (s, c) = {
            let (sp, cp) = road.phase.sin_cos();
            (s * cp - c * sp, c * cp + s * sp)
        };
        Ok(SineResponse {
            a,
            s,
            c,
            omega: w,
            x0: State::from(x0),
        })
    }

    fn particular(&self, t: f64) -> State {
        let (sn, cs) = (self.omega * t).sin_cos();
        self.s * sn + self.c * cs
    }

    /// The exact state at `t`.
    pub fn state(&self, t: f64) -> State {
        let homogeneous = (self.a * t).exp() * (self.x0 - self.particular(0.0));
        self.particular(t) + homogeneous
    }
}

/// One tolerance of the sine verification.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VerificationRow {
    /// Relative tolerance (the absolute tolerance is `rtol * 1e-4`).
    pub rtol: f64,
    /// Max |z_s - exact| over the output grid, m.
    pub max_abs_error_body: f64,
    /// Max |z_u - exact| over the output grid, m.
    pub max_abs_error_wheel: f64,
    /// Right-hand-side evaluations.
    pub nfev: usize,
    /// How the run ended; after a numerical failure the errors cover the time reached.
    pub status: crate::SolverStatus,
}

/// The tolerances of the verification table.
pub const VERIFICATION_RTOLS: [f64; 4] = [1e-4, 1e-6, 1e-8, 1e-10];

/// The paper's section 3 check made exact: the passive linear model under `z_r = 0.1 sin(2t)`
/// from rest over 0-10 s (10 ms output), against the closed form, at each `rtol`.
///
/// ```
/// let rows = qvm_core::paper::verification::sine_verification(&qvm_core::Vehicle::paper(), &[1e-5, 1e-8]).unwrap();
/// assert!(rows[1].max_abs_error_body < rows[0].max_abs_error_body);
/// ```
pub fn sine_verification(vehicle: &Vehicle, rtols: &[f64]) -> Result<Vec<VerificationRow>> {
    let road = Sine::paper();
    let exact = SineResponse::new(SystemKind::PassiveLinear, vehicle, road, [0.0; 4])?;
    rtols
        .iter()
        .map(|&rtol| {
            let cfg = crate::SimulationConfig {
                system: SystemKind::PassiveLinear,
                vehicle: *vehicle,
                road: crate::RoadInput::Sine(road),
                t_end: 10.0,
                dt_out: 0.01,
                solver: crate::SolverOptions::default().rtol(rtol).atol(rtol * 1e-4),
                ..Default::default()
            };
            let (mut body, mut wheel) = (0.0f64, 0.0f64);
            let summary = crate::simulate_with(&cfg, &mut |s| {
                let x = exact.state(s.t);
                body = body.max((s.body_displacement - x[0]).abs());
                wheel = wheel.max((s.wheel_displacement - x[1]).abs());
                true
            })?;
            Ok(VerificationRow {
                rtol,
                max_abs_error_body: body,
                max_abs_error_wheel: wheel,
                nfev: summary.stats.nfev,
                status: summary.status,
            })
        })
        .collect()
}
