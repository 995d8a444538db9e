//! How the vehicle moves along a road given by distance.

use crate::error::{require_positive, QvmError, Result};

/// How the vehicle moves along a profile: from `speed` at the start, with constant
/// acceleration, to `speed_end` at the end of the road.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Travel {
    /// Speed at the start, m/s.
    pub speed: f64,
    /// Acceleration along the road, m/s^2.
    pub accel: f64,
}

impl Travel {
    /// Constant speed or a linear ramp to `speed_end` over `length` metres.
    pub fn new(speed: f64, speed_end: Option<f64>, length: f64) -> Result<Self> {
        require_speed("speed", speed)?;
        let accel = match speed_end {
            None => 0.0,
            Some(v1) => {
                require_speed("speed_end", v1)?;
                (v1 * v1 - speed * speed) / (2.0 * length)
            }
        };
        Ok(Travel { speed, accel })
    }

    /// Distance travelled at time `t`.
    pub fn distance(&self, t: f64) -> f64 {
        self.speed * t + 0.5 * self.accel * t * t
    }

    /// Time at which the distance `x` is reached.
    pub fn time_at(&self, x: f64) -> f64 {
        if self.accel == 0.0 {
            x / self.speed
        } else {
            (-self.speed + (self.speed * self.speed + 2.0 * self.accel * x).sqrt()) / self.accel
        }
    }
}

/// The fastest a vehicle drives, m/s (3600 km/h: far beyond any ground vehicle).
pub const MAX_SPEED: f64 = 1000.0;
/// The slowest, m/s (1 mm/s: slower is standing still).
pub const MIN_SPEED: f64 = 1e-3;

/// A speed from [`MIN_SPEED`] to [`MAX_SPEED`].
pub(crate) fn require_speed(field: &str, v: f64) -> Result<f64> {
    require_positive(field, v)?;
    if !(MIN_SPEED..=MAX_SPEED).contains(&v) {
        return Err(QvmError::invalid(
            field,
            v,
            &format!("must be from {MIN_SPEED} to {MAX_SPEED} m/s"),
        ));
    }
    Ok(v)
}
