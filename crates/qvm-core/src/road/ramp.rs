//! A ramp: the road rises linearly by a height over a time, then stays there (a kerb taken
//! slowly, a grade's start). It is a road kind of its own, in this file and one registry line.

use super::kinds::{RoadKind, RoadParameter};
use super::{OpenRoad, Road, RoadInput};
use crate::error::{require_finite, require_positive, QvmError, Result};

/// `z_r = 0` before `start`, `height (t - start) / duration` during the ramp, `height` after.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ramp {
    /// Rise, m.
    pub height: f64,
    /// Start of the rise, s.
    pub start: f64,
    /// Duration of the rise, s.
    pub duration: f64,
}

/// The ramp's registry entry.
pub static KIND: RoadKind = RoadKind {
    name: "ramp",
    summary: "a linear rise by ramp_height over ramp_duration from ramp_start, then level",
    parameters: &[
        RoadParameter {
            name: "ramp_height",
            unit: "m",
            summary: "rise",
            default: Some(0.05),
            span: (0.0, 0.2),
        },
        RoadParameter {
            name: "ramp_start",
            unit: "s",
            summary: "start of the rise",
            default: Some(0.5),
            span: (0.0, 10.0),
        },
        RoadParameter {
            name: "ramp_duration",
            unit: "s",
            summary: "duration of the rise",
            default: Some(0.25),
            span: (0.05, 2.0),
        },
    ],
    by_distance: false,
    build: |v, _| Ok(RoadInput::open(Ramp::new(v[0], v[1], v[2])?)),
};

impl Ramp {
    /// A validated ramp: finite height and start, duration > 0.
    pub fn new(height: f64, start: f64, duration: f64) -> Result<Self> {
        Ok(Ramp {
            height: require_finite("ramp_height", height)?,
            start: require_finite("ramp_start", start)?,
            duration: require_positive("ramp_duration", duration)?,
        })
    }
}

impl Road for Ramp {
    fn height(&self, t: f64) -> f64 {
        if t <= self.start {
            0.0
        } else if t >= self.start + self.duration {
            self.height
        } else {
            self.height * (t - self.start) / self.duration
        }
    }
    fn breakpoints(&self, t0: f64, t1: f64) -> Vec<f64> {
        [self.start, self.start + self.duration]
            .into_iter()
            .filter(|&b| b > t0 && b < t1)
            .collect()
    }
}

impl OpenRoad for Ramp {
    fn kind(&self) -> &'static RoadKind {
        &KIND
    }
    fn values(&self) -> Vec<f64> {
        vec![self.height, self.start, self.duration]
    }
    fn behind(&self, distance: f64, speed: Option<f64>) -> Result<RoadInput> {
        let v = speed.ok_or_else(|| QvmError::Inconsistent {
            field: "speed".into(),
            reason: "a ramp is given in time; give the vehicle's speed (m/s) so that the rear wheel meets it a wheelbase later".into(),
        })?;
        Ok(RoadInput::open(Ramp {
            start: self.start + distance / v,
            ..*self
        }))
    }
}
