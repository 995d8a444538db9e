//! On-off skyhook (Karnopp et al. 1974): `c_max` while `ż_s v > 0`, else `c_min`; it slides on
//! `ż_s = 0` with `D_eq = F_s`.

use super::{LawInfo, SEMI_ACTIVE};
use crate::model::control::{ControlLaw, LawParameter, Measured, SlidingForce};

/// The on-off skyhook law.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SkyhookOnOff;

pub(super) static INFO: LawInfo = LawInfo {
    name: "skyhook-on-off",
    summary: "on-off skyhook: c_max if ż_s v > 0, else c_min (Karnopp et al. 1974)",
    systems: SEMI_ACTIVE,
    parameters: &[],
    paper_device: false,
    build: |_, _| Ok(Box::new(SkyhookOnOff)),
};

impl ControlLaw for SkyhookOnOff {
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
        Some(SlidingForce::BodyAcceleration)
    }
    #[inline]
    fn switching_factor(&self, m: &Measured, _body_acceleration: f64, _low: f64) -> f64 {
        m.body_velocity
    }
    fn parameters(&self) -> &'static [LawParameter] {
        &[]
    }
    fn values(&self) -> Vec<f64> {
        Vec::new()
    }
}
