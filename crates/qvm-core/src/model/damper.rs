//! A variable (semi-active) damper: `D = -c v` with the damping `c` anywhere in
//! `[c_min, c_max]`, so it can only dissipate (`D v <= 0`).

use crate::error::{require_non_negative, QvmError, Result};

/// The damping range of a variable damper, N s/m.
///
/// The default is derived from Table 1's passive damper (`c_sh1 = 3482 N s/m`): from half to
/// twice its linear coefficient, a 4:1 range around the passive damper (a softer low state
/// lets the wheel hop, which the paper's objective weighs five times; docs/laws.md).
///
/// ```
/// use qvm_core::model::DamperRange;
/// let r = DamperRange::default();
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
    /// The default least damping, N s/m (`c_sh1 / 2`).
    pub const DEFAULT_C_MIN: f64 = 1741.0;
    /// The default most damping, N s/m (`2 c_sh1`).
    pub const DEFAULT_C_MAX: f64 = 6964.0;

    /// The range with `c_min` and `c_max` where given (the defaults elsewhere), checked.
    pub fn given(c_min: Option<f64>, c_max: Option<f64>) -> Result<Self> {
        let default = DamperRange::default();
        DamperRange {
            c_min: c_min.unwrap_or(default.c_min),
            c_max: c_max.unwrap_or(default.c_max),
        }
        .validated()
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
        let (a, b) = (self.high(rel), self.low(rel));
        desired.clamp(a.min(b), a.max(b))
    }
}

impl Default for DamperRange {
    fn default() -> Self {
        DamperRange {
            c_min: DamperRange::DEFAULT_C_MIN,
            c_max: DamperRange::DEFAULT_C_MAX,
        }
    }
}
