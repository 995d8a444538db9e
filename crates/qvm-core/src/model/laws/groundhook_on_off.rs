//! On-off groundhook (Valášek et al. 1997): `c_max` while `-ż_u v > 0`, else `c_min`; it
//! slides on `ż_u = 0` with `D_eq = F_s - F_t`.

use super::{LawInfo, SEMI_ACTIVE};
use crate::model::control::{ControlLaw, LawParameter, Measured, SlidingForce};

/// The on-off groundhook law.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GroundhookOnOff;

pub(super) static INFO: LawInfo = LawInfo {
    name: "groundhook-on-off",
    summary: "on-off groundhook: c_max if -ż_u v > 0, else c_min (Valášek et al. 1997)",
    systems: SEMI_ACTIVE,
    parameters: &[],
    paper_device: false,
    build: |_, _| Ok(Box::new(GroundhookOnOff)),
};

impl ControlLaw for GroundhookOnOff {
    fn name(&self) -> &'static str {
        INFO.name
    }
    fn desired_force(&self, _m: &Measured) -> f64 {
        0.0
    }
    fn force_scale(&self, _m: &Measured) -> f64 {
        0.0
    }
    fn on_off(&self) -> Option<SlidingForce> {
        Some(SlidingForce::WheelAcceleration)
    }
    #[inline]
    fn switching_factor(&self, m: &Measured, _body_acceleration: f64, _low: f64) -> f64 {
        -m.wheel_velocity
    }
    fn parameters(&self) -> &'static [LawParameter] {
        &[]
    }
    fn values(&self) -> Vec<f64> {
        Vec::new()
    }
}
