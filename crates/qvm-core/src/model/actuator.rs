//! What the paper's ideal actuator leaves out: a force limit, a first-order lag and a sampled
//! controller with a zero-order hold, and a semi-active low state of its own.

use crate::error::{require_non_negative, QvmError, Result};

/// `f` saturated at `±limit`, in one lane or several.
#[inline(always)]
pub(crate) fn saturated<T: crate::ode::Real>(f: T, limit: T) -> T {
    f.clamp(-limit, limit)
}

/// Actuator and controller settings; the default is the paper's ideal device.
///
/// ```
/// let a = qvm_core::model::Actuator::default();
/// assert!(a.force_limit.is_infinite() && a.sample_rate.is_none());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Actuator {
    /// Largest force magnitude the actuator (active) or the controllable damper (semi-active,
    /// ON) produces, N; the command saturates there.
    pub force_limit: f64,
    /// The controller samples the state at this rate (Hz) and holds its command between
    /// samples (zero-order hold); each sample instant is an event, taken exactly. `None`: continuous.
    pub sample_rate: Option<f64>,
    /// Semi-active low (OFF) state `(c1, c2)` of `c1 v + c2 v |v|`, when it differs from the
    /// passive damper `(c_sh1, c_sh2)`.
    pub low_damping: Option<(f64, f64)>,
    /// Time constant `τ` of a first-order lag between the command and the device force
    /// (`τ dF/dt = F_cmd - F`, a fifth state), s; 0 for none.
    pub lag: f64,
}

impl Default for Actuator {
    fn default() -> Self {
        Actuator {
            force_limit: f64::INFINITY,
            sample_rate: None,
            low_damping: None,
            lag: 0.0,
        }
    }
}

impl Actuator {
    /// Check the settings; the error names the field.
    pub fn validated(self) -> Result<Self> {
        if self.force_limit.is_nan() || self.force_limit <= 0.0 {
            return Err(QvmError::invalid(
                "force_limit",
                self.force_limit,
                "must be greater than 0 (infinite for no limit)",
            ));
        }
        if let Some(fs) = self.sample_rate {
            crate::error::require_positive("sample_rate", fs)?;
        }
        require_non_negative("lag", self.lag)?;
        if let Some((c1, c2)) = self.low_damping {
            require_non_negative("low_damping", c1)?;
            require_non_negative("low_damping", c2)?;
        }
        Ok(self)
    }

    /// The command: the law's desired force, or under sampled control the command `held` since
    /// the last sample, saturated at the force limit.
    #[inline(always)]
    pub fn command(&self, held: f64, desired: impl FnOnce() -> f64) -> f64 {
        let f = if self.sample_rate.is_some() {
            held
        } else {
            desired()
        };
        saturated(f, self.force_limit)
    }

    /// The next sample instant after sample number `sample`, as a guard (`None` when the
    /// controller is continuous).
    #[inline]
    pub fn sample_guard(&self, t: f64, sample: u64) -> Option<f64> {
        self.sample_instant(sample).map(|ti| ti - t)
    }

    /// The instant of the sample after `sample`, `(sample + 1) / fs`.
    #[inline]
    pub fn sample_instant(&self, sample: u64) -> Option<f64> {
        self.sample_rate.map(|fs| (sample + 1) as f64 / fs)
    }
}
