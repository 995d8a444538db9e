//! The road under a wheel that runs behind another: a half car's rear wheel meets what the
//! front wheel met a wheelbase earlier.

use super::bumps::Overlap;
use super::{BumpSequence, CosineBump, RoadInput, Sine};
use crate::error::{require_positive, QvmError, Result};

impl RoadInput {
    /// This road as read by a wheel `distance` metres behind the one that reads it.
    ///
    /// A profile is read by distance, so its speed profile sets the delay. A time-given road
    /// needs a speed: `speed` (m/s) when given, else each bump's own (the paper's bumps are
    /// crossed at 20 and 10 km/h, so the rear wheel meets them `L / v` later each); a sine
    /// road has none of its own. A profile has its own speed, so `speed` is refused there.
    ///
    /// ```
    /// use qvm_core::road::{Road, RoadInput};
    /// let rear = RoadInput::double_bump().behind(2.5, None).unwrap();
    /// // Bump 1 at 20 km/h starts 2.5 / (20 / 3.6) = 0.45 s later, bump 2 at 10 km/h 0.9 s.
    /// let b = rear.breakpoints(0.0, 4.0);
    /// assert!((b[0] - 0.95).abs() < 1e-12 && (b[2] - 2.9).abs() < 1e-12);
    /// assert!(RoadInput::double_bump().behind(2.5, Some(0.0)).is_err());
    /// ```
    pub fn behind(&self, distance: f64, speed: Option<f64>) -> Result<RoadInput> {
        require_positive("wheelbase", distance)?;
        if let Some(v) = speed {
            crate::road::travel::require_speed("speed", v)?;
        }
        Ok(match self {
            RoadInput::Flat if speed.is_some() => return Err(QvmError::Inconsistent {
                field: "speed".into(),
                reason:
                    "a flat road is the same under both wheels at any speed; leave the speed out"
                        .into(),
            }),
            RoadInput::Flat => RoadInput::Flat,
            RoadInput::Sine(s) => {
                let v = speed.ok_or_else(|| QvmError::Inconsistent {
                    field: "speed".into(),
                    reason: "a sine road is given in time; give the vehicle's speed (m/s) so that the rear wheel meets it a wheelbase later".into(),
                })?;
                RoadInput::Sine(Sine {
                    phase: s.phase - s.omega * distance / v,
                    ..*s
                })
            }
            RoadInput::Bumps(b) => RoadInput::Bumps(bumps_behind(b, distance, speed)?),
            RoadInput::Profile(p) => {
                if speed.is_some() {
                    return Err(QvmError::Inconsistent {
                        field: "speed".into(),
                        reason: "a road profile is driven at its own speed (set it on the road)"
                            .into(),
                    });
                }
                RoadInput::from(p.behind(distance))
            }
            RoadInput::Open(r) => r.behind(distance, speed)?,
        })
    }
}

/// Each bump `distance / v` later, `v` its own speed or `speed`.
fn bumps_behind(b: &BumpSequence, distance: f64, speed: Option<f64>) -> Result<BumpSequence> {
    let shifted = b
        .bumps()
        .iter()
        .enumerate()
        .map(|(i, bump)| {
            if let (Some(_), Some(own)) = (speed, bump.speed) {
                return Err(QvmError::Inconsistent {
                    field: "speed".into(),
                    reason: format!(
                        "bump {} is crossed at its own speed ({} m/s), under both wheels; leave the speed out, or give bumps by their duration alone",
                        i + 1,
                        crate::error::readable(own)
                    ),
                });
            }
            let v = speed.or(bump.speed).ok_or_else(|| QvmError::Inconsistent {
                field: "speed".into(),
                reason: format!(
                    "bump {} is given by its duration only; give its length and speed, or the vehicle's speed, so that the rear wheel meets it a wheelbase later",
                    i + 1
                ),
            })?;
            Ok(CosineBump {
                start: bump.start + distance / v,
                ..*bump
            })
        })
        .collect::<Result<Vec<_>>>()?;
    // Bumps crossed at different speeds shift by different delays.
    if let Some(o) = Overlap::of(&shifted) {
        return Err(QvmError::Inconsistent {
            field: o.field(),
            reason: format!(
                "under the rear wheel, a wheelbase behind, {}: they are too close for the speeds they are crossed at; start them further apart, or cross them at closer speeds",
                o.describe()
            ),
        });
    }
    BumpSequence::new(shifted)
}
