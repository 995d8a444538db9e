//! What the on-off laws share: `c_max` while `a v > 0` for a switching factor `a`, `c_min`
//! otherwise; no force of their own to want (the variable damper's ends are the forces).

use super::LawInfo;
use crate::model::control::{ControlLaw, LawParameter, Measured, SlidingForce};

/// An on-off rule: its registry entry, its switching factor and what it holds still when it
/// slides.
pub trait SwitchingRule: Send + Sync + 'static {
    /// The law's registry entry.
    fn info(&self) -> &'static LawInfo;
    /// The switching factor `a` (`c_max` while `a v > 0`), with `z̈_s` in the state judged.
    fn factor(&self, m: &Measured, body_acceleration: f64) -> f64;
    /// What the damper holds still while it slides.
    fn sliding(&self) -> SlidingForce;
    /// Whether `factor` reads `z̈_s`.
    fn reads_acceleration(&self) -> bool {
        false
    }
    /// The rule's parameter values, in the order of its registry entry.
    fn values(&self) -> Vec<f64> {
        Vec::new()
    }
}

/// An on-off rule as a control law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OnOff<R>(pub R);

impl<R: SwitchingRule> ControlLaw for OnOff<R> {
    fn name(&self) -> &'static str {
        self.0.info().name
    }
    fn desired_force(&self, _m: &Measured) -> f64 {
        0.0
    }
    fn force_scale(&self, _m: &Measured) -> f64 {
        0.0
    }
    fn on_off(&self) -> Option<SlidingForce> {
        Some(self.0.sliding())
    }
    #[inline]
    fn switching_factor(&self, m: &Measured, body_acceleration: f64) -> f64 {
        self.0.factor(m, body_acceleration)
    }
    fn switches_on_acceleration(&self) -> bool {
        self.0.reads_acceleration()
    }
    fn parameters(&self) -> &'static [LawParameter] {
        self.0.info().parameters
    }
    fn values(&self) -> Vec<f64> {
        self.0.values()
    }
}
