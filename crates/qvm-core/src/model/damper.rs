//! A variable (semi-active) damper: `D = -c v` with the damping `c` anywhere in
//! `[c_min, c_max]`, so it can only dissipate (`D v <= 0`).

use crate::error::{readable, require_non_negative, QvmError, Result};
use crate::vehicle::Vehicle;

/// The damping range of a variable damper, N s/m.
///
/// The default follows the vehicle's passive damper: from half to twice its linear
/// coefficient `c_sh1` ([`DamperRange::of_vehicle`]), a 4:1 range around the passive damper (a
/// softer low state lets the wheel hop, which the paper's objective weighs five times;
/// docs/laws.md).
///
/// ```
/// use qvm_core::model::DamperRange;
/// use qvm_core::Vehicle;
/// let r = DamperRange::of_vehicle(&Vehicle::paper());
/// assert_eq!((r.c_min, r.c_max), (1741.0, 6964.0));
/// assert_eq!(r.clip(-500.0, 0.1), -500.0); // producible as it is
/// assert_eq!(r.clip(-1000.0, 0.1), -6964.0 * 0.1); // at most c_max v
/// assert_eq!(r.clip(100.0, 0.1), -1741.0 * 0.1); // it cannot push: c_min v
/// assert_eq!(r.clip(100.0, 0.0), 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DamperRange {
    /// The least damping, N s/m.
    pub c_min: f64,
    /// The most damping, N s/m.
    pub c_max: f64,
}

impl DamperRange {
    /// The default least damping as a fraction of the vehicle's `c_sh1`.
    pub const LOW_FRACTION: f64 = 0.5;
    /// The default most damping as a multiple of the vehicle's `c_sh1`.
    pub const HIGH_FRACTION: f64 = 2.0;
    /// The most damping a range may have, as a fraction of the vehicle's `c_sh1`.
    pub const MAX_FRACTION: f64 = 100.0;

    /// The default range of `vehicle`: `c_sh1 / 2` to `2 c_sh1`.
    pub fn of_vehicle(vehicle: &Vehicle) -> Self {
        DamperRange {
            c_min: DamperRange::LOW_FRACTION * vehicle.csh1,
            c_max: DamperRange::HIGH_FRACTION * vehicle.csh1,
        }
    }

    /// Check `0 <= c_min <= c_max`, both finite; the error names the field.
    pub fn validated(self) -> Result<Self> {
        require_non_negative("c_min", self.c_min)?;
        require_non_negative("c_max", self.c_max)?;
        if self.c_min > self.c_max {
            return Err(QvmError::invalid(
                "c_min",
                self.c_min,
                &format!(
                    "must not exceed c_max = {}",
                    crate::error::readable(self.c_max)
                ),
            ));
        }
        Ok(self)
    }

    /// The force on the body with the most damping at relative velocity `rel`.
    #[inline(always)]
    pub fn high(&self, rel: f64) -> f64 {
        -self.c_max * rel
    }

    /// The force on the body with the least damping at relative velocity `rel`.
    #[inline(always)]
    pub fn low(&self, rel: f64) -> f64 {
        -self.c_min * rel
    }

    /// The producible force nearest `desired` at relative velocity `rel`: `-c v` with
    /// `c = clamp(-desired / v, c_min, c_max)` (0 at `v = 0`, continuous in both).
    #[inline(always)]
    pub fn clip(&self, desired: f64, rel: f64) -> f64 {
        clip_between(desired, [self.high(rel), self.low(rel)])
    }
}

/// `desired` clipped to the forces between a variable damper's ends `[high, low]` (a range's or
/// a measured band's).
#[inline(always)]
pub(crate) fn clip_between(desired: f64, [a, b]: [f64; 2]) -> f64 {
    // max and min, not clamp: a state gone NaN gives NaN ends, on which clamp panics.
    desired.max(a.min(b)).min(a.max(b))
}

/// A variable damper's range as a run specifies it: each end given, or the vehicle's default
/// ([`DamperRange::of_vehicle`]), resolved against the run's vehicle.
///
/// ```
/// use qvm_core::model::DamperSetting;
/// use qvm_core::Vehicle;
/// let soft = Vehicle { csh1: 1000.0, ..Vehicle::paper() };
/// let r = DamperSetting::default().range(&soft).unwrap();
/// assert_eq!((r.c_min, r.c_max), (500.0, 2000.0));
/// let r = DamperSetting::given(None, Some(5000.0)).unwrap().range(&soft).unwrap();
/// assert_eq!((r.c_min, r.c_max), (500.0, 5000.0));
/// assert!(DamperSetting::given(Some(3000.0), None).unwrap().range(&soft).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DamperSetting {
    /// The least damping where given, N s/m.
    pub c_min: Option<f64>,
    /// The most damping where given, N s/m.
    pub c_max: Option<f64>,
}

impl DamperSetting {
    /// The ends given (each checked finite and non-negative, and in order when both are).
    pub fn given(c_min: Option<f64>, c_max: Option<f64>) -> Result<Self> {
        for (field, v) in [("c_min", c_min), ("c_max", c_max)] {
            if let Some(v) = v {
                require_non_negative(field, v)?;
            }
        }
        if let (Some(lo), Some(hi)) = (c_min, c_max) {
            DamperRange {
                c_min: lo,
                c_max: hi,
            }
            .validated()?;
        }
        Ok(DamperSetting { c_min, c_max })
    }

    /// The range on `vehicle`: the given ends, the vehicle's default elsewhere; a given end on
    /// the wrong side of the vehicle's other end is refused, naming both.
    pub fn range(&self, vehicle: &Vehicle) -> Result<DamperRange> {
        let r = self.resolve(vehicle);
        if r.c_min > r.c_max {
            let (lo, hi) = (DamperRange::LOW_FRACTION, DamperRange::HIGH_FRACTION);
            let (field, value, reason) = if self.c_min.is_some() {
                let c_max = readable(r.c_max);
                ("c_min", r.c_min, format!("must not exceed the default c_max = {c_max} ({hi} c_sh1 of the vehicle); give both ends"))
            } else {
                let c_min = readable(r.c_min);
                ("c_max", r.c_max, format!("must not be below the default c_min = {c_min} ({lo} c_sh1 of the vehicle); give both ends"))
            };
            return Err(QvmError::invalid(field, value, &reason));
        }
        let most = DamperRange::MAX_FRACTION * vehicle.csh1;
        if r.c_max > most {
            return Err(QvmError::invalid(
                "c_max",
                r.c_max,
                &format!(
                    "must be at most {} c_sh1 of the vehicle ({} N s/m): beyond, the damper locks the suspension and its runs are too stiff to follow",
                    DamperRange::MAX_FRACTION,
                    readable(most)
                ),
            ));
        }
        r.validated()
    }

    /// The range on `vehicle`, unchecked ([`DamperSetting::range`] checks it).
    #[inline]
    pub fn resolve(&self, vehicle: &Vehicle) -> DamperRange {
        let default = DamperRange::of_vehicle(vehicle);
        DamperRange {
            c_min: self.c_min.unwrap_or(default.c_min),
            c_max: self.c_max.unwrap_or(default.c_max),
        }
    }
}
