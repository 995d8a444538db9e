//! ISO 2631-1 at the full car's seat: vertical (Wk), pitch and roll (We), and their
//! combination with the seat surface's factors.

use super::sample::FullCarSample;
use crate::analysis::comfort::{assess, uniform_samples, ComfortMetrics, Weighting};
use crate::error::Result;
use crate::half_car::PITCH_FACTOR;

/// The multiplying factor of roll (`r_x`) at a seat surface for comfort, ISO 2631-1 8.2.3,
/// m/rad (pitch's is [`PITCH_FACTOR`], the vertical's 1).
pub const ROLL_FACTOR: f64 = 0.63;

/// Comfort at the full car's seat.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullCarSeatComfort {
    /// The vertical seat acceleration weighted by Wk, m/s^2.
    pub vertical: ComfortMetrics,
    /// The pitch acceleration weighted by We, rad/s^2.
    pub pitch: ComfortMetrics,
    /// The roll acceleration weighted by We, rad/s^2.
    pub roll: ComfortMetrics,
    /// `sqrt(a_wz^2 + (0.40 a_wθ)^2 + (0.63 a_wφ)^2)`, m/s^2 (ISO 2631-1 Eq. 9 with the seat
    /// surface's factors).
    pub combined: f64,
}

/// The seat's comfort over the samples of a run (a uniform grid).
pub fn full_car_seat_comfort(samples: &[FullCarSample]) -> Result<FullCarSeatComfort> {
    let t: Vec<f64> = samples.iter().map(|s| s.t).collect();
    let (n, dt) = uniform_samples(&t)?;
    let fs = 1.0 / dt;
    let of = |f: fn(&FullCarSample) -> f64| samples[..n].iter().map(f).collect::<Vec<f64>>();
    let vertical = assess(&of(|s| s.seat_acceleration), fs, Weighting::Wk)?;
    let pitch = assess(&of(|s| s.pitch[2]), fs, Weighting::We)?;
    let roll = assess(&of(|s| s.roll[2]), fs, Weighting::We)?;
    let combined = (vertical.a_w.powi(2)
        + (PITCH_FACTOR * pitch.a_w).powi(2)
        + (ROLL_FACTOR * roll.a_w).powi(2))
    .sqrt();
    Ok(FullCarSeatComfort {
        vertical,
        pitch,
        roll,
        combined,
    })
}
