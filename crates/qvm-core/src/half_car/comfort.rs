//! ISO 2631-1 at the half car's seat: vertical (Wk) and pitch (We), and their combination.

use super::sample::HalfCarSample;
use crate::analysis::comfort::{
    assess, ride_metrics, uniform_samples, ComfortMetrics, RideMetrics, Weighting,
};
use crate::error::Result;

/// The multiplying factor of pitch (`r_y`) at a seat surface for comfort, ISO 2631-1 8.2.3,
/// m/rad (the vertical's is 1).
pub const PITCH_FACTOR: f64 = 0.40;

/// Comfort at the seat.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeatComfort {
    /// The vertical seat acceleration weighted by Wk, m/s^2.
    pub vertical: ComfortMetrics,
    /// The pitch acceleration weighted by We, rad/s^2.
    pub pitch: ComfortMetrics,
    /// The combined value `sqrt(a_wz^2 + (0.40 a_wθ)^2)`, m/s^2 (ISO 2631-1 Eq. 9 with the
    /// seat's factors).
    pub combined: f64,
}

/// The seat's comfort over the samples of a run (a uniform grid; the weightings need a rate
/// of at least 4 times their upper band edge).
pub fn seat_comfort(samples: &[HalfCarSample]) -> Result<SeatComfort> {
    let t: Vec<f64> = samples.iter().map(|s| s.t).collect();
    let (n, dt) = uniform_samples(&t)?;
    let fs = 1.0 / dt;
    let seat: Vec<f64> = samples[..n].iter().map(|s| s.seat_acceleration).collect();
    let pitch: Vec<f64> = samples[..n].iter().map(|s| s.pitch[2]).collect();
    let vertical = assess(&seat, fs, Weighting::Wk)?;
    let pitch = assess(&pitch, fs, Weighting::We)?;
    Ok(SeatComfort {
        vertical,
        pitch,
        combined: vertical.a_w.hypot(PITCH_FACTOR * pitch.a_w),
    })
}

/// A half car's ride: the seat's comfort and each axle's (its body's Wk comfort, the RMS
/// dynamic tire load and its ratio to the axle's static load, the largest travel).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfCarRide {
    /// The seat.
    pub seat: SeatComfort,
    /// The axles, front first.
    pub axles: [RideMetrics; 2],
}

/// The ride of one half-car run's samples; `static_loads` are the axles' `g (m_s,i + m_u,i)`.
pub fn half_car_ride(samples: &[HalfCarSample], static_loads: [f64; 2]) -> Result<HalfCarRide> {
    let seat = seat_comfort(samples)?;
    let axle = |i: usize| {
        let s: Vec<_> = samples.iter().map(|s| s.axles[i]).collect();
        ride_metrics(&s, static_loads[i], Weighting::Wk)
    };
    Ok(HalfCarRide {
        seat,
        axles: [axle(0)?, axle(1)?],
    })
}
